// PipelineParameters: every user-editable setting of the pipeline, as the inspector shows it.
//
// A UI-side mirror of the core stage settings (segmentation, graph, walk, stitching, output, beat
// sync) whose defaults are read from the core structs (core/project/settings.h declares every
// setting once; the inspector is not generated from that table yet). Plain data: copyable,
// comparable, no Qt, so it travels in signals and undo commands. Units are in the names.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/base/result.h"
#include "core/project/settings.h"

namespace choros::ui {

// The core structs' defaults, which every default below reads.
inline const choros::PipelineSettings& CoreDefaults() {
  static const choros::PipelineSettings defaults = [] {
    choros::PipelineSettings d;
    d.music.emplace();
    return d;
  }();
  return defaults;
}

// The inspector's groups, in pipeline order: the settings table's (a change to one group re-runs
// its stage and every later one; core_adapters.h maps a group to the editor's PipelineStage).
using ParameterGroup = choros::SettingGroup;
inline constexpr int kParameterGroupCount = choros::kSettingGroupCount;

enum class SegmentDistance : std::uint8_t {
  kResampleMse,  // exact: both segments resampled to K = round(P^) samples
  kLagMse,       // fast live preview: aligned prefix of the shorter segment
};

enum class WalkTieBreak : std::uint8_t {
  kCheapest,      // equal scores: the cheapest edge W(c, q) wins
  kSeededRandom,  // equal scores: a seeded random pick
};

struct SegmentationParameters {
  // 0 = automatic (FFT peak + the 5% rule). Takes precedence over period_override_s.
  int periods_override = 0;
  // 0 = automatic. A nominal period length; p = round(take duration / period).
  double period_override_s = 0.0;
  // delta: segment lengths stay within [(1 - delta) P^, (1 + delta) P^]. In (0, 1).
  double period_tolerance_fraction = CoreDefaults().segmentation.tolerance;
  SegmentDistance distance = SegmentDistance::kResampleMse;
  // Let the first boundary move into [0, L_max) so a lead-in is trimmed.
  bool free_start = false;
  // With free start: opening and closing stretches slower than this fraction of the take's median
  // speed are lead-in and tail (core SegmentationSettings::lead_in_speed). 0 = off, in [0, 1).
  double lead_in_speed = CoreDefaults().segmentation.lead_in_speed;
  // FFT search range of the period, T_min < T_max.
  double min_period_s = CoreDefaults().segmentation.period.min_period_s;
  double max_period_s = CoreDefaults().segmentation.period.max_period_s;
  // Step anchoring (core SegmentationSettings::step_weight): pulls consecutive period starts to
  // the same foot state. 0 = off (the default), >= 0.
  double step_weight = CoreDefaults().segmentation.step_weight;
  friend bool operator==(const SegmentationParameters&, const SegmentationParameters&) = default;
};

struct GraphParameters {
  int max_degree = CoreDefaults().synthesis.graph.max_degree;  // D: in- and out-degree cap of the
                                                               // cheapest-first insertion, >= 1
  int min_out_degree =
      CoreDefaults().synthesis.graph.min_out_degree;  // k_min: 1 = stop exactly at strong
                                                      // connectivity; 1 <= k_min <= D
  bool heading_invariant =
      CoreDefaults()
          .synthesis.graph.heading_invariant;  // also remove root yaw before comparing poses
  friend bool operator==(const GraphParameters&, const GraphParameters&) = default;
};

struct WalkParameters {
  std::uint32_t seed = static_cast<std::uint32_t>(CoreDefaults().synthesis.walk.seed);
  int start_pattern = -1;  // global pattern id, -1 = the pinned pattern, else chosen from the seed
  WalkTieBreak tie_break = WalkTieBreak::kCheapest;
  bool loop = CoreDefaults().synthesis.walk.loop;  // a seamless loop back to the first pattern
  friend bool operator==(const WalkParameters&, const WalkParameters&) = default;
};

// Mirrors core SeamTransition (core/synthesis/stitching.h).
enum class StitchTransition : std::uint8_t { kInertialize, kRaisedCosine, kEulerLowPass };

struct StitchingParameters {
  StitchTransition transition = StitchTransition::kInertialize;
  double transition_s = CoreDefaults().synthesis.stitch.transition_s;  // longest half width
  bool denoise = CoreDefaults().synthesis.stitch.denoise;  // the paper's whole-dance low-pass
  // Denoising cutoffs: the root's orientation and its translation (stored apart, as projects do),
  // every other joint.
  double root_orientation_cutoff_hz = CoreDefaults().synthesis.stitch.root_orientation_cutoff_hz;
  double root_translation_cutoff_hz = CoreDefaults().synthesis.stitch.root_translation_cutoff_hz;
  double joint_cutoff_hz = CoreDefaults().synthesis.stitch.joint_cutoff_hz;
  bool foot_lock = CoreDefaults().synthesis.stitch.foot_lock;  // restore the source's foot contacts
  bool in_place = CoreDefaults().synthesis.assembly.in_place;  // keep the horizontal root fixed
  friend bool operator==(const StitchingParameters&, const StitchingParameters&) = default;
};

struct OutputParameters {
  // Requested length of the synthesised dance; the walk stops once it is reached. 0 = as long as
  // all takes together. Frames follow from the frame rate of the takes (LengthFrames, 0 = auto).
  double length_s = 0.0;
  // How the written dance carries its travel (core RootMotion: hips, in place, root bone).
  RootMotion root_motion = CoreDefaults().synthesis.root_motion;
  [[nodiscard]] int LengthFrames(double frame_rate_hz) const;
  friend bool operator==(const OutputParameters&, const OutputParameters&) = default;
};

struct BeatSyncParameters {
  std::string music_path;  // empty = no music (nothing to show, play or follow)
  bool enabled =
      CoreDefaults().music->beat_sync;  // synchronise the dance to the music (with music loaded)
  double bpm_override = 0.0;            // 0 = the tempo tracked from the music; else 20-400 BPM
  double tempo_factor =
      CoreDefaults().music->tempo_factor;  // octave correction of the tracked tempo: 0.5, 1 or 2
  int beats_per_pattern = 0;  // 0 = automatic (least stretch among {1,2,3,4,6,8,12,16})
  bool beat_locked =
      CoreDefaults().music->beat_locked;  // follow the tracked beats instead of a constant tempo
  double downbeat_s =
      CoreDefaults()
          .music->downbeat_s;  // music time where a pattern starts; 0 = the first tracked beat
  [[nodiscard]] bool has_music() const { return !music_path.empty(); }
  // The dance follows the music.
  [[nodiscard]] bool active() const { return enabled && has_music(); }
  friend bool operator==(const BeatSyncParameters&, const BeatSyncParameters&) = default;
};

struct PipelineParameters {
  SegmentationParameters segmentation;
  GraphParameters graph;
  WalkParameters walk;
  StitchingParameters stitching;
  OutputParameters output;
  BeatSyncParameters beat_sync;

  // Every rule above; the error names the offending field and its allowed range.
  [[nodiscard]] Status Validate() const;
  friend bool operator==(const PipelineParameters&, const PipelineParameters&) = default;
};

// The earliest group whose values differ between `before` and `after`; nullopt when equal.
std::optional<ParameterGroup> FirstChangedGroup(const PipelineParameters& before,
                                                const PipelineParameters& after);
// Resets one group of `parameters` to its defaults.
void ResetGroup(PipelineParameters& parameters, ParameterGroup group);

// The beats-per-pattern values the user may pick (besides 0 = automatic).
inline constexpr int kBeatsPerPatternChoices[] = {1, 2, 3, 4, 6, 8, 12, 16};

}  // namespace choros::ui
