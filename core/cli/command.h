// choros-cli command framework. Each command lives in its own cmd_<name>.cpp and registers itself
// at static-initialisation time (the library is linked whole-archive into choros-cli, so nothing is
// dropped). Exit codes everywhere: 0 ok, 1 bad input, 2 usage.
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <functional>
#include <iosfwd>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/base/result.h"
#include "core/base/task.h"

namespace choros::cli {

enum ExitCode : int { kExitOk = 0, kExitBadInput = 1, kExitUsage = 2 };

struct Command {
  std::string name;
  std::string description;
  // Declares the subcommand's options on `app` (bind them to state the returned runner captures,
  // e.g. a shared_ptr<Options>) and returns the runner, which is called after a successful parse.
  // The runner prints results on stdout, errors on stderr (ReportError), and returns an exit code.
  std::function<std::function<int()>(CLI::App& app)> setup;
};

// Registers a command; returns true so it can initialise a namespace-scope constant:
//   const bool kRegistered = choros::cli::RegisterCommand({"info", "...", SetupInfo});
bool RegisterCommand(Command command);

// Parses argv and runs the chosen command; used by app/cli_main.cpp and by in-process tests.
int RunCli(int argc, const char* const* argv);

// Prints `error.Format()` on stderr prefixed by "error: " after the location and returns 1.
int ReportError(const Error& error);

// The text of a JSON output (--json, --report), indented by 2, without a final newline. File and
// joint names are bytes and JSON is UTF-8: bytes that are not UTF-8 become U+FFFD rather than an
// exception.
std::string JsonText(const nlohmann::json& value);

// A one-line progress bar on stderr (only drawn when stderr is a terminal or `force` is set).
// Ctrl-C during a command sets the shared cancel flag, which every TaskContext from here observes
// (writes included: the file being replaced stays as it was); the command then returns the
// cancelled error and the CLI exits 130. A second Ctrl-C, SIGTERM or SIGHUP removes the temporary
// files of writes in progress and ends the process by that signal.
class ConsoleProgress {
 public:
  explicit ConsoleProgress(std::string label, bool force = false);
  ~ConsoleProgress();
  ConsoleProgress(const ConsoleProgress&) = delete;
  ConsoleProgress& operator=(const ConsoleProgress&) = delete;

  [[nodiscard]] TaskContext context();
  void Finish();

 private:
  void Draw(double fraction);
  std::string label_;
  bool enabled_;
  int last_percent_ = -1;
  bool finished_ = false;
};

// The process-wide cancel flag set by SIGINT.
const std::atomic<bool>& CancelFlag();

}  // namespace choros::cli
