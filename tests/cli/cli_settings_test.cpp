// The CLI options generated from the settings table (core/cli/setting_options.h): every entry with
// a flag parses into its setting, giving no flag keeps the core structs' defaults, and a value out
// of range is a usage error naming the flag.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/cli/setting_options.h"

namespace choros::cli {
namespace {

struct Parsed {
  PipelineSettings settings;
  std::string error;  // the CLI11 message of a refused command line
};

Parsed Parse(unsigned command, const std::vector<std::string>& args, PipelineSettings start = {}) {
  CLI::App app;
  SettingOptions options(app, command);
  std::vector<const char*> argv = {"choros-cli"};
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  Parsed out;
  out.settings = std::move(start);
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    out.error = e.what();
    return out;
  }
  options.Apply(out.settings);
  return out;
}

// A valid value other than the default, as a CLI argument.
std::string OtherArgument(const SettingSpec& spec) {
  const SettingValue fallback = DefaultSettingValue(spec);
  std::vector<SettingValue> candidates;
  if (spec.type() == SettingType::kChoice) {
    for (size_t i = 0; i < spec.choices.size(); ++i)
      candidates.emplace_back(static_cast<std::int64_t>(i));
  } else if (spec.type() == SettingType::kUnsigned) {
    candidates = {SettingValue(std::uint64_t{18446744073709551615ull})};
  } else {
    std::vector<double> numbers;
    for (const SettingChoice& choice : spec.choices) numbers.push_back(choice.value);
    for (double x : {spec.min + 1, spec.min, spec.max - 1, 3.0, 1.25, 0.35}) {
      if (std::isfinite(x)) numbers.push_back(x);
    }
    for (double x : numbers) {
      candidates.push_back(spec.type() == SettingType::kInt
                               ? SettingValue(static_cast<std::int64_t>(std::llround(x)))
                               : SettingValue(x));
    }
  }
  for (const SettingValue& v : candidates) {
    if (!(v == fallback) && CheckSettingValue(spec, v).empty()) return FormatSettingValue(spec, v);
  }
  ADD_FAILURE() << spec.key;
  return "";
}

std::string FirstFlag(const SettingSpec& spec) {
  const std::string flags(spec.cli_flag);
  return flags.substr(0, flags.find(','));
}

TEST(CliSettings, NoFlagKeepsTheCoreDefaults) {
  for (unsigned command : {kCliSegment, kCliSynth}) {
    const Parsed parsed = Parse(command, {});
    ASSERT_EQ(parsed.error, "");
    EXPECT_TRUE(parsed.settings == PipelineSettings{});
  }
}

TEST(CliSettings, EveryFlagParsesIntoItsSetting) {
  int flags = 0;
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (spec.cli_flag.empty()) continue;
    for (unsigned command : {kCliSegment, kCliSynth}) {
      if ((spec.cli_commands & command) == 0) continue;
      std::vector<std::string> args = {FirstFlag(spec)};
      SettingValue expected;
      if (spec.is_cli_switch()) {
        expected = spec.cli_switch.value_or(SettingValue(true));
      } else {
        args.push_back(OtherArgument(spec));
        expected = *ParseSettingValue(spec, args.back());
      }
      const Parsed parsed = Parse(command, args);
      ASSERT_EQ(parsed.error, "") << spec.key;
      EXPECT_EQ(spec.Get(parsed.settings), expected) << spec.key << " " << args.back();
      EXPECT_FALSE(spec.Get(parsed.settings) == DefaultSettingValue(spec)) << spec.key;
      // Only that setting changed.
      PipelineSettings only = {};
      spec.Set(only, expected);
      EXPECT_TRUE(parsed.settings == only) << spec.key;
      ++flags;
    }
  }
  EXPECT_GT(flags, 30);
}

TEST(CliSettings, OutOfRangeValuesAreUsageErrorsNamingTheFlag) {
  int checked = 0;
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (spec.cli_flag.empty() || spec.is_cli_switch()) continue;
    const unsigned command = (spec.cli_commands & kCliSynth) != 0 ? kCliSynth : kCliSegment;
    std::vector<std::string> bad = {"not-a-value"};
    if (std::isfinite(spec.min))
      bad.push_back(FormatSettingValue(spec, spec.min_open ? spec.min : spec.min - 1));
    if (std::isfinite(spec.max))
      bad.push_back(FormatSettingValue(spec, spec.max_open ? spec.max : spec.max + 1));
    for (const std::string& text : bad) {
      const Parsed parsed = Parse(command, {FirstFlag(spec), text});
      EXPECT_NE(parsed.error.find(FirstFlag(spec)), std::string::npos)
          << spec.key << " " << text << ": " << parsed.error;
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
  EXPECT_NE(
      Parse(kCliSegment, {"--tolerance", "1"}).error.find("must be above 0 and below 1, got 1"),
      std::string::npos);
}

// A project's value is kept unless its flag is given; the period count and length replace each
// other, and their flags exclude each other.
TEST(CliSettings, FlagsOverrideAProjectsValuesAndPeriodSpellingsReplaceEachOther) {
  PipelineSettings project;
  project.segmentation.period_s = 2.0;
  project.segmentation.tolerance = 0.3;
  Parsed parsed = Parse(kCliSynth, {"--periods", "6"}, project);
  ASSERT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.settings.segmentation.periods, 6);
  EXPECT_EQ(parsed.settings.segmentation.period_s, std::nullopt);
  EXPECT_EQ(parsed.settings.segmentation.tolerance, 0.3);
  parsed = Parse(kCliSegment, {"--periods", "6", "--period-seconds", "1"});
  EXPECT_NE(parsed.error.find("excludes"), std::string::npos) << parsed.error;
  parsed = Parse(kCliSynth, {"--period", "1.5"});
  EXPECT_EQ(parsed.settings.segmentation.period_s, 1.5);
}

}  // namespace
}  // namespace choros::cli
