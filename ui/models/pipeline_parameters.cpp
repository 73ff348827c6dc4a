#include "ui/models/pipeline_parameters.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace choros::ui {

int OutputParameters::LengthFrames(double frame_rate_hz) const {
  if (!(frame_rate_hz > 0.0) || !(length_s > 0.0) || !std::isfinite(length_s)) return 0;
  return static_cast<int>(std::lround(length_s * frame_rate_hz));
}

Status PipelineParameters::Validate() const {
  const SegmentationParameters& s = segmentation;
  if (s.periods_override < 0) return MakeError("The period count must be 0 (automatic) or more.");
  if (!(s.period_override_s >= 0.0)) {
    return MakeError("The period length must be 0 s (automatic) or more.");
  }
  if (!(s.period_tolerance_fraction > 0.0 && s.period_tolerance_fraction < 1.0)) {
    return MakeError("The period tolerance must lie strictly between 0% and 100%.");
  }
  if (!(s.min_period_s > 0.0 && s.min_period_s < s.max_period_s)) {
    return MakeError("The minimum period must be above 0 s and below the maximum period.");
  }
  if (!(s.lead_in_speed >= 0.0 && s.lead_in_speed < 1.0)) {
    return MakeError("The lead-in speed must be 0 (off) or more, and below 1.");
  }
  if (!(s.step_weight >= 0.0) || !std::isfinite(s.step_weight)) {
    return MakeError("The step anchoring weight must be 0 (off) or more.");
  }
  if (graph.max_degree < 1) return MakeError("The maximum degree D must be at least 1.");
  if (graph.min_out_degree < 1 || graph.min_out_degree > graph.max_degree) {
    return MakeError("k_min must lie between 1 and the maximum degree D.");
  }
  if (walk.start_pattern < -1)
    return MakeError("The start pattern must be -1 (automatic) or an id.");
  if (!(stitching.transition_s >= 0.0) || !std::isfinite(stitching.transition_s)) {
    return MakeError("The transition length must be 0 s or more.");
  }
  if (!(stitching.root_orientation_cutoff_hz > 0.0) ||
      !(stitching.root_translation_cutoff_hz > 0.0) || !(stitching.joint_cutoff_hz > 0.0)) {
    return MakeError("Stitching cutoffs must be above 0 Hz.");
  }
  if (!(output.length_s >= 0.0) || !std::isfinite(output.length_s)) {
    return MakeError("The output length must be 0 s (as long as the takes) or more.");
  }
  const BeatSyncParameters& b = beat_sync;
  if (!(b.bpm_override == 0.0 || (b.bpm_override >= 20.0 && b.bpm_override <= 400.0))) {
    return MakeError("The BPM override must be 0 (detected) or between 20 and 400 BPM.");
  }
  if (b.tempo_factor != 0.5 && b.tempo_factor != 1.0 && b.tempo_factor != 2.0) {
    return MakeError("The tempo factor must be 0.5, 1 or 2.");
  }
  const bool valid_beats =
      b.beats_per_pattern == 0 ||
      std::find(std::begin(kBeatsPerPatternChoices), std::end(kBeatsPerPatternChoices),
                b.beats_per_pattern) != std::end(kBeatsPerPatternChoices);
  if (!valid_beats) return MakeError("Beats per pattern must be automatic or one of 1-16.");
  if (!(b.downbeat_s >= 0.0) || !std::isfinite(b.downbeat_s)) {
    return MakeError("The downbeat must be 0 s (the first beat) or later.");
  }
  return Status::Ok();
}

std::optional<ParameterGroup> FirstChangedGroup(const PipelineParameters& before,
                                                const PipelineParameters& after) {
  if (!(before.segmentation == after.segmentation)) return ParameterGroup::kSegmentation;
  if (!(before.graph == after.graph)) return ParameterGroup::kGraph;
  if (!(before.walk == after.walk)) return ParameterGroup::kWalk;
  if (!(before.stitching == after.stitching)) return ParameterGroup::kStitching;
  if (!(before.output == after.output)) return ParameterGroup::kOutput;
  if (!(before.beat_sync == after.beat_sync)) return ParameterGroup::kBeatSync;
  return std::nullopt;
}

void ResetGroup(PipelineParameters& parameters, ParameterGroup group) {
  const PipelineParameters defaults;
  switch (group) {
    case ParameterGroup::kSegmentation:
      parameters.segmentation = defaults.segmentation;
      break;
    case ParameterGroup::kGraph:
      parameters.graph = defaults.graph;
      break;
    case ParameterGroup::kWalk:
      parameters.walk = defaults.walk;
      break;
    case ParameterGroup::kStitching:
      parameters.stitching = defaults.stitching;
      break;
    case ParameterGroup::kOutput:
      parameters.output = defaults.output;
      break;
    case ParameterGroup::kBeatSync: {
      // Resetting the settings keeps the music (File > Remove Music removes it).
      const std::string music_path = parameters.beat_sync.music_path;
      parameters.beat_sync = defaults.beat_sync;
      parameters.beat_sync.music_path = music_path;
      break;
    }
  }
}

}  // namespace choros::ui
