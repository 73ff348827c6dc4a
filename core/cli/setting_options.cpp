#include "core/cli/setting_options.h"

namespace choros::cli {
namespace {

std::string TypeName(const SettingSpec& spec) {
  switch (spec.type()) {
    case SettingType::kBool:
      return "BOOL";
    case SettingType::kInt:
      return "INT";
    case SettingType::kUnsigned:
      return "UINT";
    case SettingType::kDouble:
      return "FLOAT";
    case SettingType::kChoice: {
      std::string names;
      for (const SettingChoice& choice : spec.choices) {
        names += (names.empty() ? "" : "|") + std::string(choice.name);
      }
      return "{" + names + "}";
    }
  }
  return "VALUE";
}

std::string HelpText(const SettingSpec& spec) {
  std::string help(spec.cli_help.empty() ? spec.help : spec.cli_help);
  if (!spec.unit.empty() && spec.ui_scale == 1.0) help += " [" + std::string(spec.unit) + "]";
  return help;
}

}  // namespace

SettingOptions::SettingOptions(CLI::App& app, unsigned command) {
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if ((spec.cli_commands & command) == 0 || spec.cli_flag.empty()) continue;
    auto bound = std::make_unique<Bound>();
    bound->spec = &spec;
    const std::string flag(spec.cli_flag);
    std::string help = HelpText(spec);
    if (spec.is_cli_switch()) {
      bound->option = app.add_flag(flag)->description(help);
    } else {
      const SettingSpec* s = &spec;
      CLI::Validator check(
          [s](std::string& input) -> std::string {
            const std::optional<SettingValue> value = ParseSettingValue(*s, input);
            if (!value) return "'" + input + "' is not a valid " + TypeName(*s);
            return CheckSettingValue(*s, *value);
          },
          "");
      bound->option =
          app.add_option(flag, bound->text, help)->check(check)->type_name(TypeName(spec));
      const SettingValue fallback = DefaultSettingValue(spec);
      if (!std::holds_alternative<std::monostate>(fallback)) {
        bound->option->default_str(FormatSettingValue(spec, fallback));
      }
    }
    bound_.push_back(std::move(bound));
  }
  for (const auto& b : bound_) {
    if (b->spec->cli_excludes.empty()) continue;
    for (const auto& other : bound_) {
      if (other->spec->key == b->spec->cli_excludes) b->option->excludes(other->option);
    }
  }
}

void SettingOptions::Apply(PipelineSettings& settings) const {
  for (const auto& b : bound_) {
    if (b->option->count() == 0) continue;
    const SettingSpec& spec = *b->spec;
    for (const SettingSpec& other : PipelineSettingTable()) {
      if (other.key == spec.cli_excludes || other.cli_excludes == spec.key) {
        other.Set(settings, DefaultSettingValue(other));
      }
    }
    if (spec.is_cli_switch()) {
      spec.Set(settings, spec.cli_switch.value_or(SettingValue(true)));
    } else {
      // The validator accepted the text, so it parses.
      spec.Set(settings, *ParseSettingValue(spec, b->text));
    }
  }
}

bool SettingOptions::Given(std::string_view key) const {
  for (const auto& b : bound_) {
    if (b->spec->key == key) return b->option->count() > 0;
  }
  return false;
}

}  // namespace choros::cli
