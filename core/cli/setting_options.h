// The CLI options of the pipeline settings, generated from the settings table (settings.h): one
// option per table entry that names the command in cli_commands, with the table's help, default,
// range check (a usage error naming the flag, exit 2) and exclusions.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/project/settings.h"

namespace choros::cli {

class SettingOptions {
 public:
  // Declares the options on `app`; `command` is kCliSegment or kCliSynth.
  SettingOptions(CLI::App& app, unsigned command);

  // Writes every setting whose flag was given on the command line into `settings` (a value that
  // was not given keeps what `settings` holds: the struct default, or the project's value).
  void Apply(PipelineSettings& settings) const;
  // True when the setting's flag was given.
  [[nodiscard]] bool Given(std::string_view key) const;

 private:
  struct Bound {
    const SettingSpec* spec = nullptr;
    CLI::Option* option = nullptr;
    std::string text;  // the argument as typed (checked by the option's validator)
  };
  std::vector<std::unique_ptr<Bound>> bound_;
};

}  // namespace choros::cli
