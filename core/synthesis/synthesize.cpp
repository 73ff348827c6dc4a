#include "core/synthesis/synthesize.h"

#include <cmath>
#include <string>

namespace choros {

Status SynthesisSettings::Validate() const {
  if (output_frames < 1) return MakeError("the output must have at least 1 frame");
  if (Status s = graph.Validate(); !s.ok()) return s;
  if (Status s = walk.Validate(); !s.ok()) return s;
  if (Status s = assembly.Validate(); !s.ok()) return s;
  if (Status s = stitch.Validate(); !s.ok()) return s;
  for (size_t i = 0; i < target_frames.size(); ++i) {
    if (target_frames[i] < 1) {
      return MakeError("target length of walk entry " + std::to_string(i) +
                       " must be at least 1 frame");
    }
  }
  return Status::Ok();
}

Result<Dance> SynthesizeDance(const std::vector<Clip>& takes,
                              const std::vector<std::vector<int>>& boundaries,
                              const SynthesisSettings& settings, const TaskContext& task) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  Result<PatternSet> patterns = BuildPatternSet(takes, boundaries);
  if (!patterns.ok()) return patterns.error();
  return SynthesizeFromPatterns(std::move(patterns).value(), settings, task);
}

Result<Dance> SynthesizeFromPatterns(PatternSet patterns, const SynthesisSettings& settings,
                                     const TaskContext& task) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  if (patterns.size() < 2) {
    return MakeError("need at least 2 patterns to synthesize a dance, got " +
                     std::to_string(patterns.size()));
  }
  Dance dance;
  Result<MotionGraph> graph =
      BuildMotionGraph(patterns, settings.graph, settings.edits, task.Sub(0.0, 0.05));
  if (!graph.ok()) return graph.error();
  Result<Walk> walk = SnakeWalk(*graph, patterns, settings.walk, settings.output_frames,
                                settings.target_frames, task.Sub(0.05, 0.1));
  if (!walk.ok()) return walk.error();
  AssemblySettings assembly = settings.assembly;
  assembly.up_axis = settings.graph.up_axis;
  Result<AssembledDance> assembled =
      AssembleDance(patterns, walk->patterns, settings.output_frames, settings.target_frames,
                    assembly, task.Sub(0.1, 0.4));
  if (!assembled.ok()) return assembled.error();
  dance.clip = std::move(assembled->clip);
  dance.seams = std::move(assembled->seams);
  // Frames within half a period of the lowest cutoff of a seam count as "seam" frames.
  const double lowest_hz =
      std::min({settings.stitch.root_orientation_cutoff_hz,
                settings.stitch.root_translation_cutoff_hz, settings.stitch.joint_cutoff_hz});
  const int margin = static_cast<int>(std::ceil(dance.clip.frame_rate_hz / (2.0 * lowest_hz)));
  Result<StitchReport> stitched =
      StitchClip(dance.clip, dance.seams, settings.stitch, task.Sub(0.4, 0.95), margin);
  if (!stitched.ok()) return stitched.error();
  dance.metrics = ComputeMetrics(patterns, graph->excluded, walk->patterns, dance.clip, dance.seams,
                                 stitched->filter_rms_deg);
  dance.graph = std::move(graph).value();
  dance.walk = std::move(walk).value();
  dance.patterns = std::move(patterns);
  task.Report(1.0);
  return dance;
}

}  // namespace choros
