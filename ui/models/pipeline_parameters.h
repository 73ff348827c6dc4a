// PipelineParameters: every user-editable setting of the pipeline, as the inspector shows it.
//
// A UI-side mirror of the core stage settings (segmentation, graph, walk, stitching, output, beat
// sync), with the defaults of ALGORITHM.md section 9. Plain data: copyable, comparable, no Qt, so
// it travels in signals, undo commands and project files. Units are in the names. `Validate()`
// states the rules once; the inspector's widget ranges keep every edit inside them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/base/result.h"

namespace choros::ui {

// The inspector's groups, in pipeline order: a change to one group re-runs its stage and every
// later one (pipeline_parameters_core.h maps a group to the editor's PipelineStage).
enum class ParameterGroup : std::uint8_t {
  kSegmentation,
  kGraph,
  kWalk,
  kStitching,
  kOutput,
  kBeatSync,
};
inline constexpr int kParameterGroupCount = 6;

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
  double period_tolerance_fraction = 0.2;
  SegmentDistance distance = SegmentDistance::kResampleMse;
  // Let the first boundary move into [0, L_max) so a lead-in is trimmed.
  bool free_start = false;
  // With free start: opening and closing stretches slower than this fraction of the take's median
  // speed are lead-in and tail (core SegmentationSettings::lead_in_speed). 0 = off, in [0, 1).
  double lead_in_speed = 0.3;
  // FFT search range of the period, T_min < T_max.
  double min_period_s = 0.8;
  double max_period_s = 12.0;
  // Step anchoring (core SegmentationSettings::step_weight): pulls consecutive period starts to
  // the same foot state. 0 = off (the default), >= 0.
  double step_weight = 0.0;
  friend bool operator==(const SegmentationParameters&, const SegmentationParameters&) = default;
};

struct GraphParameters {
  int max_degree = 10;     // D: in- and out-degree cap of the cheapest-first insertion, >= 1
  int min_out_degree = 1;  // k_min: 1 = stop exactly at strong connectivity; 1 <= k_min <= D
  bool heading_invariant = false;  // also remove root yaw before comparing poses
  friend bool operator==(const GraphParameters&, const GraphParameters&) = default;
};

struct WalkParameters {
  std::uint32_t seed = 1;
  int start_pattern = -1;  // global pattern id, -1 = the pinned pattern, else chosen from the seed
  WalkTieBreak tie_break = WalkTieBreak::kCheapest;
  friend bool operator==(const WalkParameters&, const WalkParameters&) = default;
};

// Mirrors core SeamTransition (core/synthesis/stitching.h).
enum class StitchTransition : std::uint8_t { kInertialize, kRaisedCosine, kEulerLowPass };

struct StitchingParameters {
  StitchTransition transition = StitchTransition::kInertialize;
  double transition_s = 0.3;     // longest half width of a seam's transition
  bool denoise = false;          // the paper's whole-dance low-pass, on rotations
  double root_cutoff_hz = 3.0;   // denoising: root orientation and translation (paper: 10% at 30 fps)
  double joint_cutoff_hz = 6.0;  // denoising: every other joint (paper: 20% at 30 fps)
  bool foot_lock = true;         // restore the source's foot contacts
  bool in_place = false;         // keep the horizontal root position fixed
  friend bool operator==(const StitchingParameters&, const StitchingParameters&) = default;
};

struct OutputParameters {
  // Requested length of the synthesised dance; the walk stops once it is reached. 0 = as long as
  // all takes together. Frames follow from the frame rate of the takes (LengthFrames, 0 = auto).
  double length_s = 0.0;
  [[nodiscard]] int LengthFrames(double frame_rate_hz) const;
  friend bool operator==(const OutputParameters&, const OutputParameters&) = default;
};

struct BeatSyncParameters {
  std::string music_path;     // empty = no music (nothing to show, play or follow)
  bool enabled = true;        // synchronise the dance to the music (with music loaded)
  double bpm_override = 0.0;  // 0 = the tempo tracked from the music; else 20-400 BPM
  double tempo_factor = 1.0;  // octave correction of the tracked tempo: 0.5, 1 or 2
  int beats_per_pattern = 0;  // 0 = automatic (least stretch among {1,2,3,4,6,8,12,16})
  bool beat_locked = false;   // follow the tracked beats instead of a constant tempo
  double downbeat_s = 0.0;    // music time where a pattern starts; 0 = the first tracked beat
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
