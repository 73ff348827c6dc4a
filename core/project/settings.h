// The pipeline settings table: every user-facing setting declared once, with its project-file
// key, type, range, unit, help text, CLI flag and inspector row. The project file (project.cpp),
// the CLI options of `segment` and `synth` (core/cli/setting_options.h), validation, change
// detection and the editor's inspector (ui/views/inspector.h: one widget per entry with a label)
// are generated from PipelineSettingTable().
//
// A setting's default is the default member initialiser of its core struct (SegmentationSettings,
// SynthesisSettings, MusicSettings): the table reads it from a default-constructed struct, so it
// is written in exactly one place.
//
// Adding a setting: add the field to the stage's settings struct (and use it there), then add one
// entry to the table in settings.cpp. The project file, the CLI flag, validation, the cache keys
// and, with a label, the inspector's widget follow (its texts go to translations/greek.py).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/analysis/segmentation.h"
#include "core/base/result.h"
#include "core/synthesis/synthesize.h"

namespace choros {

struct MusicSettings {
  std::string path;                      // audio file, absolute in memory; "" = a tempo only (bpm)
  std::optional<double> bpm;             // manual tempo; else tracked from the audio
  double tempo_factor = 1.0;             // x2 / /2 corrections: 0.5, 1 or 2
  std::optional<int> beats_per_pattern;  // else chosen automatically (least stretch)
  bool beat_locked = false;              // follow the tracked beats instead of a constant tempo
  double downbeat_s = 0.0;               // offset of the first pattern's beat
  // false: the music is only carried along (the editor shows and plays it), the dance is not
  // synchronised to it. Absent from older files = true.
  bool beat_sync = true;
  [[nodiscard]] Status Validate() const;
  friend bool operator==(const MusicSettings&, const MusicSettings&) = default;
};

// Every setting of one pipeline run (a Project adds the takes and their edits).
struct PipelineSettings {
  SegmentationSettings segmentation;  // shared by every take; pinned_frames unused (per take)
  SynthesisSettings synthesis;        // output length, graph, graph edits, walk (seed, pins), ...
  std::optional<MusicSettings> music;
  friend bool operator==(const PipelineSettings&, const PipelineSettings&) = default;
};

// The inspector's groups, in pipeline order: a change to one re-runs its stage and every later one.
enum class SettingGroup : std::uint8_t {
  kSegmentation,
  kGraph,
  kWalk,
  kStitching,
  kOutput,
  kBeatSync,
};
inline constexpr int kSettingGroupCount = 6;
// "segmentation", "graph", "walk", "stitching", "output", "beat_sync".
const char* SettingGroupName(SettingGroup group);

enum class SettingType : std::uint8_t { kBool, kInt, kUnsigned, kDouble, kChoice };

// A setting's value. monostate: an optional setting left unset ("automatic"). kChoice settings
// hold the index of their choice as an int64.
using SettingValue = std::variant<std::monostate, bool, std::int64_t, std::uint64_t, double>;

struct SettingChoice {
  std::string_view name;   // kChoice: the project-file and CLI spelling; "" for numeric choices
  double value = 0.0;      // numeric settings: the value (kChoice: unused, the index is the value)
  std::string_view label;  // the inspector's text (English; the editor translates it)
};

// Which CLI commands take a setting's flag (a bit set).
enum CliCommandBits : unsigned { kCliSegment = 1u << 0, kCliSynth = 1u << 1 };

// How the table reads and writes one field of PipelineSettings; made by the SettingField helpers
// in settings.cpp, which derive the type from the field's C++ type.
struct SettingAccess {
  SettingType type = SettingType::kDouble;
  bool optional = false;  // std::optional<T>: unset = automatic
  bool music = false;     // a field of PipelineSettings::music (absent without music)
  SettingValue (*get)(const PipelineSettings&) = nullptr;
  void (*set)(PipelineSettings&, const SettingValue&) = nullptr;
};

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct SettingSpec {
  // The project-file key path, also the setting's name: "segmentation.step_weight".
  std::string_view key = {};
  SettingGroup group = SettingGroup::kSegmentation;
  SettingAccess access = {};
  // Valid range of numbers (bounds included unless *_open); ValidateSettings and the CLI refuse
  // values outside it naming the key or flag.
  double min = -kUnbounded;
  double max = kUnbounded;
  bool min_open = false;
  bool max_open = false;
  // kChoice: its names. Numeric settings: the only values allowed (the inspector shows a list).
  std::vector<SettingChoice> choices = {};
  std::string_view unit = {};  // "s", "Hz", "%" (of ui_scale), "BPM", "× median", "frames", ""
  std::string_view help = {};  // one sentence or two: the tooltip and the CLI help
  // The inspector: its row label ("" = not shown), the check box text of a bool, the text shown
  // for an unset optional (or for the minimum with special_min), display scale, step, decimals
  // and the largest value offered for an unbounded range.
  std::string_view label = {};
  std::string_view check_text = {};
  std::string_view auto_text = {};
  bool special_min = false;
  double ui_scale = 1.0;
  double ui_step = 1.0;
  int ui_decimals = 0;
  double ui_max = kUnbounded;
  // More of the inspector's row. ui_pattern_id: the value is a pattern id, offered as a list of
  // the document's patterns (P0, P1, ...) after auto_text. ui_below: the key of a setting this one
  // stays below (at most, for integers); an edit that crosses it moves the other. ui_enabled_by:
  // the key of a bool setting without which this one does nothing (its widget is disabled then).
  // ui_seconds_label: a setting in frames is also shown in seconds, on a row with this label.
  bool ui_pattern_id = false;
  std::string_view ui_below = {};
  std::string_view ui_enabled_by = {};
  std::string_view ui_seconds_label = {};
  // The CLI: the flag(s) as CLI11 spells them ("--period,--period-seconds"; "" = none), the
  // commands that take it, and for a flag without a value the value it sets (bools: true when
  // unset here). cli_excludes: the key of a setting that is another way to say the same thing
  // (period count and period length): their flags may not be given together, and giving one
  // resets the other (a project's value included).
  std::string_view cli_flag = {};
  unsigned cli_commands = 0;
  std::optional<SettingValue> cli_switch = {};
  std::string_view cli_excludes = {};
  std::string_view cli_help = {};  // when the flag needs other words than `help` ("--no-foot-lock")

  [[nodiscard]] SettingType type() const { return access.type; }
  [[nodiscard]] bool optional() const { return access.optional; }
  [[nodiscard]] bool in_inspector() const { return !label.empty(); }
  [[nodiscard]] bool is_cli_switch() const {
    return !cli_flag.empty() && (cli_switch.has_value() || type() == SettingType::kBool);
  }
  [[nodiscard]] SettingValue Get(const PipelineSettings& settings) const {
    return access.get(settings);
  }
  // `value` must pass CheckSettingValue (a project with music gains it for a music setting).
  void Set(PipelineSettings& settings, const SettingValue& value) const {
    access.set(settings, value);
  }
};

// The table, in pipeline order (inspector order within a group).
std::span<const SettingSpec> PipelineSettingTable();
// nullptr when no setting has this key.
const SettingSpec* FindSetting(std::string_view key);

// The value of a default-constructed struct.
SettingValue DefaultSettingValue(const SettingSpec& spec);

// The number a value holds (a bool as 0 or 1, a choice as its index); 0 when unset.
double SettingValueNumber(const SettingValue& value);

// "" when `value` is valid for `spec`; else what is wrong, e.g. "must be at least 0, got -1".
std::string CheckSettingValue(const SettingSpec& spec, const SettingValue& value);

// Every table entry in range (the first problem names its key: "'segmentation.tolerance' must be
// above 0 and below 1, got 2"), then the rules between fields that the stage structs state
// (SegmentationSettings, GraphSettings, StitchSettings, MusicSettings ::Validate()).
Status ValidateSettings(const PipelineSettings& settings);

// The value as the CLI and the help show it: "0.2", "resample", "auto" (unset), "true".
std::string FormatSettingValue(const SettingSpec& spec, const SettingValue& value);
// Parses a CLI argument (numbers with from_chars, choices by name ignoring case); nullopt when it
// is not of the setting's type. Range is not checked here (CheckSettingValue).
std::optional<SettingValue> ParseSettingValue(const SettingSpec& spec, std::string_view text);

// The earliest group with a table entry whose value differs; nullopt when none does.
std::optional<SettingGroup> FirstChangedGroup(const PipelineSettings& before,
                                              const PipelineSettings& after);
// Every table entry of `group` back to its default (the music file and the edits stay).
void ResetGroup(PipelineSettings& settings, SettingGroup group);

}  // namespace choros
