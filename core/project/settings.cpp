#include "core/project/settings.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>

// The texts the editor shows are marked for Qt's lupdate (context "SettingTable"), for the
// inspector generated from this table to translate; core has no Qt, so the marker is a no-op.
#define QT_TRANSLATE_NOOP(context, text) text

namespace choros {
namespace {

// Field access, derived from the member's C++ type ------------------------------------------

template <typename T>
struct IsOptional : std::false_type {};
template <typename T>
struct IsOptional<std::optional<T>> : std::true_type {};

template <typename T>
struct ValueType {
  using type = T;
};
template <typename T>
struct ValueType<std::optional<T>> {
  using type = T;
};

template <typename T>
constexpr SettingType TypeOf() {
  if constexpr (std::is_same_v<T, bool>) {
    return SettingType::kBool;
  } else if constexpr (std::is_enum_v<T>) {
    return SettingType::kChoice;
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    return SettingType::kUnsigned;
  } else if constexpr (std::is_integral_v<T>) {
    return SettingType::kInt;
  } else {
    static_assert(std::is_floating_point_v<T>);
    return SettingType::kDouble;
  }
}

double AsDouble(const SettingValue& value) { return SettingValueNumber(value); }

std::int64_t AsInt(const SettingValue& value) {
  if (const auto* i = std::get_if<std::int64_t>(&value)) return *i;
  if (const auto* u = std::get_if<std::uint64_t>(&value)) return static_cast<std::int64_t>(*u);
  if (const auto* b = std::get_if<bool>(&value)) return *b ? 1 : 0;
  return static_cast<std::int64_t>(std::llround(AsDouble(value)));
}

template <typename T>
SettingValue ToValue(const T& field) {
  if constexpr (IsOptional<T>::value) {
    if (!field) return std::monostate{};
    return ToValue(*field);
  } else if constexpr (std::is_same_v<T, bool>) {
    return field;
  } else if constexpr (std::is_enum_v<T>) {
    return static_cast<std::int64_t>(field);
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    return field;
  } else if constexpr (std::is_integral_v<T>) {
    return static_cast<std::int64_t>(field);
  } else {
    return static_cast<double>(field);
  }
}

template <typename T>
void FromValue(const SettingValue& value, T& field) {
  if constexpr (IsOptional<T>::value) {
    if (std::holds_alternative<std::monostate>(value)) {
      field.reset();
    } else {
      typename T::value_type inner{};
      FromValue(value, inner);
      field = inner;
    }
  } else if constexpr (std::is_same_v<T, bool>) {
    const bool* b = std::get_if<bool>(&value);
    field = b != nullptr ? *b : AsDouble(value) != 0.0;
  } else if constexpr (std::is_enum_v<T>) {
    field = static_cast<T>(AsInt(value));
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    const std::uint64_t* u = std::get_if<std::uint64_t>(&value);
    field = u != nullptr ? *u : static_cast<std::uint64_t>(AsInt(value));
  } else if constexpr (std::is_integral_v<T>) {
    field = static_cast<T>(AsInt(value));
  } else {
    field = static_cast<T>(AsDouble(value));
  }
}

template <auto First, auto... Rest, typename Object>
auto& Member(Object& object) {
  if constexpr (sizeof...(Rest) == 0) {
    return object.*First;
  } else {
    return Member<Rest...>(object.*First);
  }
}

// A field of PipelineSettings by its member path: Field<&PipelineSettings::segmentation,
// &SegmentationSettings::step_weight>().
template <auto... Path>
SettingAccess Field() {
  using T = std::remove_cvref_t<decltype(Member<Path...>(std::declval<PipelineSettings&>()))>;
  SettingAccess access;
  access.type = TypeOf<typename ValueType<T>::type>();
  access.optional = IsOptional<T>::value;
  access.get = [](const PipelineSettings& s) { return ToValue(Member<Path...>(s)); };
  access.set = [](PipelineSettings& s, const SettingValue& v) { FromValue(v, Member<Path...>(s)); };
  return access;
}

// A field of the music settings; without music it reads as the default and writing one adds music.
template <auto... Path>
SettingAccess MusicField() {
  using T = std::remove_cvref_t<decltype(Member<Path...>(std::declval<MusicSettings&>()))>;
  SettingAccess access;
  access.type = TypeOf<typename ValueType<T>::type>();
  access.optional = IsOptional<T>::value;
  access.music = true;
  access.get = [](const PipelineSettings& s) {
    static const MusicSettings kDefaults;
    return ToValue(Member<Path...>(s.music ? *s.music : kDefaults));
  };
  access.set = [](PipelineSettings& s, const SettingValue& v) {
    if (!s.music) s.music.emplace();
    FromValue(v, Member<Path...>(*s.music));
  };
  return access;
}

using P = PipelineSettings;
using Seg = SegmentationSettings;
using Syn = SynthesisSettings;

// The table ----------------------------------------------------------------------------------

std::vector<SettingSpec> BuildTable() {
  using G = SettingGroup;
  std::vector<SettingSpec> t;
  // Segmentation.
  t.push_back({
      .key = "segmentation.periods",
      .group = G::kSegmentation,
      .access = Field<&P::segmentation, &Seg::periods>(),
      .min = 2,
      .max = 100000,
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Number of periods p of each take. Auto uses the FFT peak and the p-1/p/p+1 "
          "rule; setting it clears the period length."),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Periods p"),
      .auto_text = QT_TRANSLATE_NOOP("SettingTable", "Auto"),
      .ui_max = 999,
      .cli_flag = "--periods",
      .cli_commands = kCliSegment | kCliSynth,
      .cli_excludes = "segmentation.period_s",
  });
  t.push_back({
      .key = "segmentation.period_s",
      .group = G::kSegmentation,
      .access = Field<&P::segmentation, &Seg::period_s>(),
      .min = 0,
      .min_open = true,
      .unit = QT_TRANSLATE_NOOP("SettingTable", "s"),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Nominal period length; p follows from the take length. Setting it clears "
          "the period count."),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Period length"),
      .auto_text = QT_TRANSLATE_NOOP("SettingTable", "Auto"),
      .ui_step = 0.05,
      .ui_decimals = 2,
      .ui_max = 120,
      .cli_flag = "--period-seconds,--period",
      .cli_commands = kCliSegment | kCliSynth,
  });
  t.push_back({
      .key = "segmentation.tolerance",
      .group = G::kSegmentation,
      .access = Field<&P::segmentation, &Seg::tolerance>(),
      .min = 0,
      .max = 1,
      .min_open = true,
      .max_open = true,
      .unit = QT_TRANSLATE_NOOP("SettingTable", "%"),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable", "delta: segment lengths may deviate this much from the nominal period"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Tolerance"),
      .ui_scale = 100,
      .ui_max = 0.9,
      .cli_flag = "--tolerance",
      .cli_commands = kCliSegment | kCliSynth,
  });
  t.push_back({
      .key = "segmentation.distance",
      .group = G::kSegmentation,
      .access = Field<&P::segmentation, &Seg::distance>(),
      .choices = {{"resample", 0, QT_TRANSLATE_NOOP("SettingTable", "Resample-MSE (exact)")},
                  {"lag", 0, QT_TRANSLATE_NOOP("SettingTable", "Lag-MSE (fast preview)")}},
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Distance between consecutive segments. Lag-MSE is a fast approximation for "
          "live previews."),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Distance"),
      .cli_flag = "--distance",
      .cli_commands = kCliSegment,
  });
  t.push_back({
      .key = "segmentation.free_start",
      .group = G::kSegmentation,
      .access = Field<&P::segmentation, &Seg::free_start>(),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Let the first period start, and the last end, anywhere within one period of "
          "where the dance starts and ends (instead of exactly there)"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Free start"),
      .check_text = QT_TRANSLATE_NOOP("SettingTable", "Ends float"),
      .cli_flag = "--free-start",
      .cli_commands = kCliSegment | kCliSynth,
  });
  t.push_back({
      .key = "segmentation.lead_in_speed",
      .group = G::kSegmentation,
      .access = Field<&P::segmentation, &Seg::lead_in_speed>(),
      .min = 0,
      .max = 1,
      .max_open = true,
      .unit = QT_TRANSLATE_NOOP("SettingTable", "× median"),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Where the dancer moves slower than this fraction of the take's median speed "
          "at the start and end of the take, that is lead-in and tail, never a period. "
          "Lower it to keep a slow start; 0 = off (the whole take is danced)."),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Lead-in speed"),
      .auto_text = QT_TRANSLATE_NOOP("SettingTable", "Off"),
      .special_min = true,
      .ui_step = 0.05,
      .ui_decimals = 2,
      .ui_max = 0.95,
      .cli_flag = "--lead-in-speed",
      .cli_commands = kCliSegment | kCliSynth,
  });
  t.push_back({
      .key = "segmentation.min_period_s",
      .group = G::kSegmentation,
      .access = Field<&P::segmentation, &Seg::period, &PeriodSettings::min_period_s>(),
      .min = 0,
      .min_open = true,
      .unit = QT_TRANSLATE_NOOP("SettingTable", "s"),
      .help = QT_TRANSLATE_NOOP("SettingTable", "Shortest period the FFT search considers"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Min period"),
      .ui_step = 0.1,
      .ui_decimals = 2,
      .ui_max = 60,
      .ui_below = "segmentation.max_period_s",
      .cli_flag = "--min-period-seconds",
      .cli_commands = kCliSegment | kCliSynth,
  });
  t.push_back({
      .key = "segmentation.max_period_s",
      .group = G::kSegmentation,
      .access = Field<&P::segmentation, &Seg::period, &PeriodSettings::max_period_s>(),
      .min = 0,
      .min_open = true,
      .unit = QT_TRANSLATE_NOOP("SettingTable", "s"),
      .help = QT_TRANSLATE_NOOP("SettingTable", "Longest period the FFT search considers"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Max period"),
      .ui_step = 0.5,
      .ui_decimals = 2,
      .ui_max = 120,
      .cli_flag = "--max-period-seconds",
      .cli_commands = kCliSegment | kCliSynth,
  });
  t.push_back({
      .key = "segmentation.step_weight",
      .group = G::kSegmentation,
      .access = Field<&P::segmentation, &Seg::step_weight>(),
      .min = 0,
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Step anchoring: how strongly consecutive periods must start with the feet in "
          "the same state (same foot lifting or planted). 0 = off: boundaries follow the "
          "whole-body pose only. Loosely periodic step dances (salsa) get more "
          "consistent starts at about 0.15; use it with Free start, without which their "
          "seams get rougher."),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Step anchoring"),
      .auto_text = QT_TRANSLATE_NOOP("SettingTable", "Off"),
      .special_min = true,
      .ui_step = 0.05,
      .ui_decimals = 2,
      .ui_max = 5,
      .cli_flag = "--step-weight",
      .cli_commands = kCliSegment | kCliSynth,
  });
  t.push_back({
      .key = "segmentation.q_rule_tolerance",
      .group = G::kSegmentation,
      .access = Field<&P::segmentation, &Seg::q_rule_tolerance>(),
      .min = 0,
      .help = "Period-count rule: a neighbouring p replaces the FFT's when its mean pair energy "
              "is lower by more than this fraction",
  });
  t.push_back({
      .key = "segmentation.detrend_root_orientation",
      .group = G::kSegmentation,
      .access = Field<&P::segmentation, &Seg::signal, &SignalSettings::detrend_root_orientation>(),
      .help = "Remove the root orientation's slow drift before segmenting",
  });
  // Motion graph.
  t.push_back({
      .key = "synthesis.graph.max_degree",
      .group = G::kGraph,
      .access = Field<&P::synthesis, &Syn::graph, &GraphSettings::max_degree>(),
      .min = 1,
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "D: cap on the in- and out-degree of every node while the cheapest edges are "
          "inserted"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Max degree D"),
      .ui_max = 99,
      .cli_flag = "--degree",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "synthesis.graph.min_out_degree",
      .group = G::kGraph,
      .access = Field<&P::synthesis, &Syn::graph, &GraphSettings::min_out_degree>(),
      .min = 1,
      .help =
          QT_TRANSLATE_NOOP("SettingTable",
                            "k_min: keep inserting edges until every node has at least this many "
                            "successors (1 = stop at strong connectivity)"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Min out-degree"),
      .ui_max = 99,
      .ui_below = "synthesis.graph.max_degree",
      .cli_flag = "--min-out-degree",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "synthesis.graph.heading_invariant",
      .group = G::kGraph,
      .access = Field<&P::synthesis, &Syn::graph, &GraphSettings::heading_invariant>(),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Remove the root yaw before comparing poses, so a figure may follow one "
          "danced facing elsewhere"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Heading"),
      .check_text = QT_TRANSLATE_NOOP("SettingTable", "Ignore facing direction"),
      .cli_flag = "--heading-invariant",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "synthesis.graph.up_axis",
      .group = G::kGraph,
      .access = Field<&P::synthesis, &Syn::graph, &GraphSettings::up_axis>(),
      .min = 0,
      .max = 2,
      .help = "Vertical axis: 0 X, 1 Y, 2 Z",
      .cli_flag = "--up-axis",
      .cli_commands = kCliSynth,
  });
  // Walk.
  t.push_back({
      .key = "synthesis.walk.seed",
      .group = G::kWalk,
      .access = Field<&P::synthesis, &Syn::walk, &WalkSettings::seed>(),
      .help = QT_TRANSLATE_NOOP("SettingTable",
                                "Chooses the start pattern (unless one is set) and breaks ties in "
                                "seeded-random mode"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Seed"),
      .ui_max = INT_MAX,
      .cli_flag = "--seed",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "synthesis.walk.start_pattern",
      .group = G::kWalk,
      .access = Field<&P::synthesis, &Syn::walk, &WalkSettings::start_pattern>(),
      .help = QT_TRANSLATE_NOOP("SettingTable", "Pattern the dance starts with"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Start pattern"),
      .auto_text = QT_TRANSLATE_NOOP("SettingTable", "Pinned, else from seed"),
      .ui_pattern_id = true,
      .cli_flag = "--start",
      .cli_commands = kCliSynth,
      .cli_help = "Pattern id the dance starts with (see --report; default: the pinned pattern, "
                  "else from the seed)",
  });
  t.push_back({
      .key = "synthesis.walk.end_pattern",
      .group = G::kWalk,
      .access = Field<&P::synthesis, &Syn::walk, &WalkSettings::end_pattern>(),
      .help = "Pattern id the dance ends with",
      .cli_flag = "--end",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "synthesis.walk.tie_break",
      .group = G::kWalk,
      .access = Field<&P::synthesis, &Syn::walk, &WalkSettings::tie_break>(),
      .choices = {{"cheapest", 0, QT_TRANSLATE_NOOP("SettingTable", "Cheapest transition")},
                  {"seeded_random", 0, QT_TRANSLATE_NOOP("SettingTable", "Seeded random")}},
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Equal snake scores: take the cheapest transition, or a seeded random one"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Tie-break"),
      .cli_flag = "--random-ties",
      .cli_commands = kCliSynth,
      .cli_switch = SettingValue(std::int64_t{static_cast<int>(TieBreak::kSeededRandom)}),
      .cli_help = "Break walk ties with the seed instead of the cheapest edge",
  });
  t.push_back({
      .key = "synthesis.walk.loop",
      .group = G::kWalk,
      .access = Field<&P::synthesis, &Syn::walk, &WalkSettings::loop>(),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "A seamless loop: the walk returns to its first pattern through an edge of "
          "the graph and the last frame flows into the first; the length is rounded to "
          "whole patterns when no closed walk lasts exactly as long"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Loop"),
      .check_text = QT_TRANSLATE_NOOP("SettingTable", "Seamless loop"),
      .cli_flag = "--loop",
      .cli_commands = kCliSynth,
  });
  // Stitching.
  t.push_back({
      .key = "synthesis.stitching.transition",
      .group = G::kStitching,
      .access = Field<&P::synthesis, &Syn::stitch, &StitchSettings::transition>(),
      .choices = {{"inertialize", 0, QT_TRANSLATE_NOOP("SettingTable", "Inertialization")},
                  {"raised-cosine", 0, QT_TRANSLATE_NOOP("SettingTable", "Raised cosine")},
                  {"euler-lowpass", 0, QT_TRANSLATE_NOOP("SettingTable", "Euler low-pass")}},
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Seam transition. Inertialization: a short transition on rotations around "
          "each seam only. Raised cosine: a blend of every channel. Euler low-pass: the "
          "blend, then the paper's filter per Euler channel over the whole dance (tilts "
          "turning dancers; for comparison)."),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Transition"),
      .cli_flag = "--transition",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "synthesis.stitching.transition_s",
      .group = G::kStitching,
      .access = Field<&P::synthesis, &Syn::stitch, &StitchSettings::transition_s>(),
      .min = 0,
      .unit = QT_TRANSLATE_NOOP("SettingTable", "s"),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Longest time a transition takes on either side of a seam (shorter where the "
          "poses agree)"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Transition length"),
      .ui_step = 0.05,
      .ui_decimals = 2,
      .ui_max = 2,
      .cli_flag = "--transition-seconds",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "synthesis.stitching.foot_lock",
      .group = G::kStitching,
      .access = Field<&P::synthesis, &Syn::stitch, &StitchSettings::foot_lock>(),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Hold each foot where the recording plants it while the transitions move the "
          "legs (two-bone leg IK)"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Feet"),
      .check_text = QT_TRANSLATE_NOOP("SettingTable", "Keep planted feet planted"),
      .cli_flag = "--no-foot-lock",
      .cli_commands = kCliSynth,
      .cli_switch = SettingValue(false),
      .cli_help = "Do not restore the source's foot contacts after stitching",
  });
  t.push_back({
      .key = "synthesis.stitching.denoise",
      .group = G::kStitching,
      .access = Field<&P::synthesis, &Syn::stitch, &StitchSettings::denoise>(),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "For noisy (markerless) input: the paper's FFT low-pass over the whole dance, "
          "on rotations, then foot locking"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Filter"),
      .check_text = QT_TRANSLATE_NOOP("SettingTable", "Denoise"),
      .cli_flag = "--denoise",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "synthesis.stitching.root_orientation_cutoff_hz",
      .group = G::kStitching,
      .access = Field<&P::synthesis, &Syn::stitch, &StitchSettings::root_orientation_cutoff_hz>(),
      .min = 0,
      .min_open = true,
      .unit = QT_TRANSLATE_NOOP("SettingTable", "Hz"),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable", "Denoising cutoff for the root orientation (paper: 10% of the spectrum)"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Root turn cutoff"),
      .ui_step = 0.25,
      .ui_decimals = 2,
      .ui_max = 15,
      .cli_flag = "--cutoff-root-orientation",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "synthesis.stitching.root_translation_cutoff_hz",
      .group = G::kStitching,
      .access = Field<&P::synthesis, &Syn::stitch, &StitchSettings::root_translation_cutoff_hz>(),
      .min = 0,
      .min_open = true,
      .unit = QT_TRANSLATE_NOOP("SettingTable", "Hz"),
      .help = QT_TRANSLATE_NOOP("SettingTable", "Denoising cutoff for the root position"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Root path cutoff"),
      .ui_step = 0.25,
      .ui_decimals = 2,
      .ui_max = 15,
      .cli_flag = "--cutoff-root-translation",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "synthesis.stitching.joint_cutoff_hz",
      .group = G::kStitching,
      .access = Field<&P::synthesis, &Syn::stitch, &StitchSettings::joint_cutoff_hz>(),
      .min = 0,
      .min_open = true,
      .unit = QT_TRANSLATE_NOOP("SettingTable", "Hz"),
      .help =
          QT_TRANSLATE_NOOP("SettingTable", "Denoising cutoff for every other joint (paper: 20%)"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Joint cutoff"),
      .ui_step = 0.25,
      .ui_decimals = 2,
      .ui_max = 15,
      .cli_flag = "--cutoff-joints",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "synthesis.assembly.in_place",
      .group = G::kStitching,
      .access = Field<&P::synthesis, &Syn::assembly, &AssemblySettings::in_place>(),
      .help = QT_TRANSLATE_NOOP("SettingTable", "Keep the horizontal root position fixed"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Root"),
      .check_text = QT_TRANSLATE_NOOP("SettingTable", "Dance in place"),
      .cli_flag = "--in-place",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "synthesis.root_motion",
      .group = G::kOutput,
      .access = Field<&P::synthesis, &Syn::root_motion>(),
      .choices = {{"hips", 0, QT_TRANSLATE_NOOP("SettingTable", "On the hips")},
                  {"in-place", 0, QT_TRANSLATE_NOOP("SettingTable", "In place")},
                  {"root-bone", 0, QT_TRANSLATE_NOOP("SettingTable", "Root bone")}},
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "How the written dance carries its travel: on the hips, in place (the hips "
          "keep their first horizontal position, height and heading kept), or on a root "
          "bone at the floor that carries the horizontal motion and heading (Unreal/Unity)"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Root motion"),
      .cli_flag = "--root-motion",
      .cli_commands = kCliSynth,
  });
  // Output (the CLI spells the length --frames or --seconds: cmd_synth.cpp).
  t.push_back({
      .key = "synthesis.output_frames",
      .group = G::kOutput,
      .access = Field<&P::synthesis, &Syn::output_frames>(),
      .min = 0,
      .unit = QT_TRANSLATE_NOOP("SettingTable", "frames"),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Length of the new dance; the walk stops once it is reached. Auto = as long "
          "as all takes together."),
      .label = QT_TRANSLATE_NOOP("SettingTable", "in frames"),
      .auto_text = QT_TRANSLATE_NOOP("SettingTable", "Auto"),
      .special_min = true,
      .ui_max = 10'000'000,
      .ui_seconds_label = QT_TRANSLATE_NOOP("SettingTable", "Length"),
  });
  // Beat sync (the music file itself is not a setting: Project, --music, File > Load Music).
  t.push_back({
      .key = "music.beat_sync",
      .group = G::kBeatSync,
      .access = MusicField<&MusicSettings::beat_sync>(),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Lay the pattern seams on the music's beat grid; off keeps the music for "
          "playback only"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Sync"),
      .check_text = QT_TRANSLATE_NOOP("SettingTable", "Follow the beat"),
  });
  t.push_back({
      .key = "music.bpm",
      .group = G::kBeatSync,
      .access = MusicField<&MusicSettings::bpm>(),
      .min = 20,
      .max = 400,
      .unit = QT_TRANSLATE_NOOP("SettingTable", "BPM"),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Tempo to follow instead of the tracked one (20-400 BPM); the beats are "
          "tracked again at this tempo"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Override"),
      .auto_text = QT_TRANSLATE_NOOP("SettingTable", "Detected"),
      .ui_step = 0.5,
      .ui_decimals = 2,
      .cli_flag = "--bpm",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "music.tempo_factor",
      .group = G::kBeatSync,
      .access = MusicField<&MusicSettings::tempo_factor>(),
      .choices = {{"", 1.0, "×1"},
                  {"", 2.0, QT_TRANSLATE_NOOP("SettingTable", "×2 (double)")},
                  {"", 0.5, QT_TRANSLATE_NOOP("SettingTable", "×½ (half)")}},
      .help = QT_TRANSLATE_NOOP("SettingTable", "Correct a tempo tracked at half or double speed"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Octave"),
      .cli_flag = "--tempo-factor",
      .cli_commands = kCliSynth,
      .cli_help = "Correct a tempo tracked at half or double speed: 0.5, 1 or 2",
  });
  t.push_back({
      .key = "music.beat_locked",
      .group = G::kBeatSync,
      .access = MusicField<&MusicSettings::beat_locked>(),
      .choices = {{"", 0.0, QT_TRANSLATE_NOOP("SettingTable", "Constant tempo")},
                  {"", 1.0, QT_TRANSLATE_NOOP("SettingTable", "Beat-locked")}},
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Constant tempo: a regular grid at the BPM. Beat-locked: each pattern spans "
          "tracked beats, following tempo changes"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Mode"),
      .ui_enabled_by = "music.beat_sync",
      .cli_flag = "--beat-locked",
      .cli_commands = kCliSynth,
      .cli_help = "Start each pattern on a tracked beat (default: a constant tempo grid)",
  });
  t.push_back({
      .key = "music.beats_per_pattern",
      .group = G::kBeatSync,
      .access = MusicField<&MusicSettings::beats_per_pattern>(),
      .min = 1,
      .max = 64,
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Beats one pattern spans; Auto picks the value that stretches the motion "
          "least"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Beats / pattern"),
      .auto_text = QT_TRANSLATE_NOOP("SettingTable", "Auto"),
      .ui_enabled_by = "music.beat_sync",
      .cli_flag = "--beats-per-pattern",
      .cli_commands = kCliSynth,
  });
  t.push_back({
      .key = "music.downbeat_s",
      .group = G::kBeatSync,
      .access = MusicField<&MusicSettings::downbeat_s>(),
      .min = 0,
      .unit = QT_TRANSLATE_NOOP("SettingTable", "s"),
      .help = QT_TRANSLATE_NOOP(
          "SettingTable",
          "Music time where a pattern starts; Auto: the constant grid whose phase fits "
          "the tracked beats best"),
      .label = QT_TRANSLATE_NOOP("SettingTable", "Downbeat"),
      .auto_text = QT_TRANSLATE_NOOP("SettingTable", "Auto"),
      .special_min = true,
      .ui_step = 0.01,
      .ui_decimals = 3,
      .ui_max = 36000,
      .ui_enabled_by = "music.beat_sync",
      .cli_flag = "--downbeat",
      .cli_commands = kCliSynth,
  });
  return t;
}

std::string FormatDouble(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

std::string Quoted(const std::vector<SettingChoice>& choices) {
  std::string out;
  for (size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) out += i + 1 == choices.size() ? " or " : ", ";
    if (choices[i].name.empty()) {
      out += FormatDouble(choices[i].value);
    } else {
      out += "\"" + std::string(choices[i].name) + "\"";
    }
  }
  return out;
}

std::string RangeText(const SettingSpec& spec) {
  const bool has_min = std::isfinite(spec.min), has_max = std::isfinite(spec.max);
  const std::string lo = (spec.min_open ? "above " : "at least ") + FormatDouble(spec.min);
  const std::string hi = (spec.max_open ? "below " : "at most ") + FormatDouble(spec.max);
  if (has_min && has_max) {
    if (!spec.min_open && !spec.max_open) {
      return "from " + FormatDouble(spec.min) + " to " + FormatDouble(spec.max);
    }
    return lo + " and " + hi;
  }
  if (has_min) return lo;
  if (has_max) return hi;
  return "finite";
}

}  // namespace

const char* SettingGroupName(SettingGroup group) {
  static constexpr const char* kNames[kSettingGroupCount] = {"segmentation", "graph",  "walk",
                                                             "stitching",    "output", "beat_sync"};
  return kNames[static_cast<size_t>(group)];
}

std::span<const SettingSpec> PipelineSettingTable() {
  static const std::vector<SettingSpec> kTable = BuildTable();
  return kTable;
}

const SettingSpec* FindSetting(std::string_view key) {
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

double SettingValueNumber(const SettingValue& value) {
  return std::visit(
      [](const auto& v) -> double {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::monostate>) {
          return 0.0;
        } else {
          return static_cast<double>(v);
        }
      },
      value);
}

SettingValue DefaultSettingValue(const SettingSpec& spec) {
  static const PipelineSettings kDefaults = [] {
    PipelineSettings defaults;
    defaults.music.emplace();
    return defaults;
  }();
  return spec.Get(kDefaults);
}

std::string CheckSettingValue(const SettingSpec& spec, const SettingValue& value) {
  if (std::holds_alternative<std::monostate>(value)) {
    return spec.optional() ? std::string() : std::string("must be set");
  }
  switch (spec.type()) {
    case SettingType::kBool:
      return std::holds_alternative<bool>(value) ? "" : "must be true or false";
    case SettingType::kChoice: {
      const std::int64_t* index = std::get_if<std::int64_t>(&value);
      if (index == nullptr || *index < 0 ||
          *index >= static_cast<std::int64_t>(spec.choices.size())) {
        return "must be " + Quoted(spec.choices);
      }
      return "";
    }
    case SettingType::kInt: {
      const std::int64_t* i = std::get_if<std::int64_t>(&value);
      if (i == nullptr || *i < INT_MIN || *i > INT_MAX) {
        return "must be an integer from -2147483648 to 2147483647";
      }
      break;
    }
    case SettingType::kUnsigned:
      if (!std::holds_alternative<std::uint64_t>(value)) return "must be a non-negative integer";
      break;
    case SettingType::kDouble:
      if (!std::holds_alternative<double>(value) || !std::isfinite(std::get<double>(value))) {
        return "must be a finite number";
      }
      break;
  }
  const double x = AsDouble(value);
  if (!spec.choices.empty()) {
    const bool listed = std::any_of(spec.choices.begin(), spec.choices.end(),
                                    [&](const SettingChoice& c) { return c.value == x; });
    if (!listed)
      return "must be " + Quoted(spec.choices) + ", got " + FormatSettingValue(spec, value);
  }
  const bool below = spec.min_open ? !(x > spec.min) : !(x >= spec.min);
  const bool above = spec.max_open ? !(x < spec.max) : !(x <= spec.max);
  if (below || above)
    return "must be " + RangeText(spec) + ", got " + FormatSettingValue(spec, value);
  return "";
}

Status ValidateSettings(const PipelineSettings& settings) {
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (spec.access.music && !settings.music) continue;
    const std::string problem = CheckSettingValue(spec, spec.Get(settings));
    if (!problem.empty()) return MakeError("'" + std::string(spec.key) + "' " + problem);
  }
  if (Status s = settings.segmentation.Validate(); !s) return s;
  if (Status s = settings.synthesis.graph.Validate(); !s) return s;
  if (Status s = settings.synthesis.stitch.Validate(); !s) return s;
  if (settings.music) {
    if (Status s = settings.music->Validate(); !s) return s;
  }
  return Status::Ok();
}

std::string FormatSettingValue(const SettingSpec& spec, const SettingValue& value) {
  if (std::holds_alternative<std::monostate>(value)) return "auto";
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (spec.type() == SettingType::kChoice) {
    const std::int64_t index = AsInt(value);
    if (index >= 0 && index < static_cast<std::int64_t>(spec.choices.size())) {
      return std::string(spec.choices[static_cast<size_t>(index)].name);
    }
    return std::to_string(index);
  }
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&value)) return std::to_string(*u);
  return FormatDouble(std::get<double>(value));
}

std::optional<SettingValue> ParseSettingValue(const SettingSpec& spec, std::string_view text) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  switch (spec.type()) {
    case SettingType::kBool:
      if (text == "true" || text == "1" || text == "on") return SettingValue(true);
      if (text == "false" || text == "0" || text == "off") return SettingValue(false);
      return std::nullopt;
    case SettingType::kChoice:
      for (size_t i = 0; i < spec.choices.size(); ++i) {
        const std::string_view name = spec.choices[i].name;
        const bool same = name.size() == text.size() &&
                          std::equal(name.begin(), name.end(), text.begin(), [](char a, char b) {
                            return std::tolower(static_cast<unsigned char>(a)) ==
                                   std::tolower(static_cast<unsigned char>(b));
                          });
        if (same) return SettingValue(static_cast<std::int64_t>(i));
      }
      return std::nullopt;
    case SettingType::kInt: {
      std::int64_t v = 0;
      const auto [ptr, ec] = std::from_chars(begin, end, v);
      if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
      return SettingValue(v);
    }
    case SettingType::kUnsigned: {
      std::uint64_t v = 0;
      const auto [ptr, ec] = std::from_chars(begin, end, v);
      if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
      return SettingValue(v);
    }
    case SettingType::kDouble: {
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(begin, end, v);
      if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
      return SettingValue(v);
    }
  }
  return std::nullopt;
}

std::optional<SettingGroup> FirstChangedGroup(const PipelineSettings& before,
                                              const PipelineSettings& after) {
  std::optional<SettingGroup> first;
  const auto note = [&](SettingGroup group) {
    if (!first || static_cast<int>(group) < static_cast<int>(*first)) first = group;
  };
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (!(spec.Get(before) == spec.Get(after))) note(spec.group);
  }
  // Adding, removing or replacing the music changes what the beat sync follows.
  const bool music_before = before.music.has_value(), music_after = after.music.has_value();
  if (music_before != music_after || (music_before && before.music->path != after.music->path)) {
    note(SettingGroup::kBeatSync);
  }
  return first;
}

void ResetGroup(PipelineSettings& settings, SettingGroup group) {
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (spec.group != group || (spec.access.music && !settings.music)) continue;
    spec.Set(settings, DefaultSettingValue(spec));
  }
}

Status MusicSettings::Validate() const {
  if (path.empty() && !bpm) return MakeError("music: give an audio file or a tempo (BPM)");
  if (bpm && (!std::isfinite(*bpm) || *bpm < 20.0 || *bpm > 400.0))
    return MakeError("music: tempo must be between 20 and 400 BPM");
  if (tempo_factor != 0.5 && tempo_factor != 1.0 && tempo_factor != 2.0)
    return MakeError("music: tempo factor must be 0.5, 1 or 2");
  if (beats_per_pattern && (*beats_per_pattern < 1 || *beats_per_pattern > 64))
    return MakeError("music: beats per pattern must be between 1 and 64");
  if (!std::isfinite(downbeat_s) || downbeat_s < 0.0)
    return MakeError("music: downbeat must be >= 0 s");
  return Status::Ok();
}

}  // namespace choros
