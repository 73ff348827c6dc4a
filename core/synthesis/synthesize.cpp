#include "core/synthesis/synthesize.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/limits.h"
#include "core/motion/kinematics.h"

namespace choros {
namespace {

// Seam transitions: the shortest half width, and the share of the recording's 99.5th percentile
// joint acceleration a transition may add (TransitionSettings::acceleration_budget).
constexpr double kShortestTransitionS = 0.1;
constexpr double kTransitionAccelerationShare = 0.5;

}  // namespace

Status SynthesisSettings::Validate() const {
  if (output_frames < 1) return MakeError("the output must have at least 1 frame");
  if (Status s = CheckClipSize(output_frames, 1, "the dance"); !s.ok()) return s;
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
                              const SynthesisSettings& settings, const TaskContext& task,
                              std::shared_ptr<const SourceAnalysis> sources) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  Result<PatternSet> patterns = BuildPatternSet(takes, boundaries);
  if (!patterns.ok()) return patterns.error();
  return SynthesizeFromPatterns(std::move(patterns).value(), settings, task, std::move(sources));
}

Result<Dance> SynthesizeFromPatterns(PatternSet patterns, const SynthesisSettings& settings,
                                     const TaskContext& task,
                                     std::shared_ptr<const SourceAnalysis> sources) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  if (patterns.size() < 2) {
    return MakeError("need at least 2 patterns to synthesize a dance, got " +
                     std::to_string(patterns.size()));
  }
  // Before the walk: its entries, the assembly and every stage after it are sized by the output.
  if (Status s = CheckClipSize(settings.output_frames, patterns.takes.front().channel_count(),
                               "the dance");
      !s.ok()) {
    return s.error();
  }
  Dance dance;
  Result<MotionGraph> graph =
      BuildMotionGraph(patterns, settings.graph, settings.edits, task.Sub(0.0, 0.05));
  if (!graph.ok()) return graph.error();
  Result<Walk> walk = SnakeWalk(*graph, patterns, settings.walk, settings.output_frames,
                                settings.target_frames, task.Sub(0.05, 0.1));
  if (!walk.ok()) return walk.error();
  const StitchSettings& stitch = settings.stitch;
  const int up = settings.graph.up_axis;
  AssemblySettings assembly = settings.assembly;
  assembly.up_axis = up;
  if (stitch.transition == SeamTransition::kInertialize) {
    assembly.seam_blend_s = 0.0;
    assembly.seam_search_s = stitch.cut_search_s;
  }
  const bool inertialize = stitch.transition == SeamTransition::kInertialize;
  if ((inertialize || stitch.foot_lock) && (!sources || !sources->Fits(patterns.takes, up))) {
    sources = AnalyzeSources(patterns.takes, up);
  }
  assembly.align_planted_feet = stitch.foot_lock;
  Result<AssembledDance> assembled =
      AssembleDance(patterns, walk->patterns, settings.output_frames, settings.target_frames,
                    assembly, task.Sub(0.1, 0.4), sources.get());
  if (!assembled.ok()) return assembled.error();
  dance.clip = std::move(assembled->clip);
  dance.seams = std::move(assembled->seams);
  dance.entries = std::move(assembled->entries);
  const int n = dance.clip.frame_count();
  // Frames the stitching changes, for foot locking.
  std::vector<std::uint8_t> changed(static_cast<size_t>(n), 0);
  double filter_rms_deg = 0.0;
  if (stitch.transition == SeamTransition::kInertialize) {
    TransitionSettings transitions;
    transitions.max_half_width_s = stitch.transition_s;
    transitions.min_half_width_s = std::min(stitch.transition_s, kShortestTransitionS);
    transitions.acceleration_budget = kTransitionAccelerationShare * sources->joint_acceleration;
    transitions.pose_acceleration_budget =
        kTransitionAccelerationShare * sources->pose_acceleration;
    transitions.up_axis = up;
    Result<std::vector<int>> widths =
        ApplySeamTransitions(dance.clip, assembled->seam_frames, transitions);
    if (!widths.ok()) return widths.error();
    for (size_t i = 0; i < assembled->seam_frames.size(); ++i) {
      // A recorded successor has nothing to absorb; its frames are the recording.
      if (ContinuesRecording(dance.entries[i], dance.entries[i + 1])) continue;
      const int seam = assembled->seam_frames[i].frame;
      const int w = (*widths)[i];
      std::fill(changed.begin() + std::max(0, seam - w), changed.begin() + std::min(n, seam + w),
                1);
    }
  } else {
    std::fill(changed.begin(), changed.end(), 1);
  }
  if (task.Cancelled()) return CancelledError();
  if (stitch.transition == SeamTransition::kEulerLowPass) {
    // Frames within half a period of the lowest cutoff of a seam count as "seam" frames.
    const double lowest_hz = std::min({stitch.root_orientation_cutoff_hz,
                                       stitch.root_translation_cutoff_hz, stitch.joint_cutoff_hz});
    const int margin = static_cast<int>(std::ceil(dance.clip.frame_rate_hz / (2.0 * lowest_hz)));
    Result<StitchReport> stitched =
        StitchClip(dance.clip, dance.seams, stitch, task.Sub(0.4, 0.9), margin);
    if (!stitched.ok()) return stitched.error();
    filter_rms_deg = stitched->filter_rms_deg;
  }
  if (stitch.denoise) {
    Result<StitchReport> denoised = DenoiseClip(dance.clip, stitch, up, task.Sub(0.4, 0.9));
    if (!denoised.ok()) return denoised.error();
    filter_rms_deg = denoised->filter_rms_deg;
    std::fill(changed.begin(), changed.end(), 1);
  }
  if (stitch.foot_lock) {
    FootLockSettings lock;
    lock.up_axis = up;
    Result<FootLockReport> locked = LockFeet(dance.clip, dance.entries, patterns.takes,
                                             sources->contacts, changed, lock, sources->knee_axes);
    if (!locked.ok()) return locked.error();
    dance.foot_lock = *locked;
    for (int foot = 0; foot < 2; ++foot) {
      dance.contacts[static_cast<size_t>(foot)] =
          DanceContacts(dance.entries, sources->contacts, foot, n);
    }
  }
  task.Report(0.95);
  dance.metrics = ComputeMetrics(patterns, graph->excluded, walk->patterns, dance.clip, dance.seams,
                                 filter_rms_deg);
  dance.sources = std::move(sources);
  dance.graph = std::move(graph).value();
  dance.walk = std::move(walk).value();
  dance.patterns = std::move(patterns);
  task.Report(1.0);
  return dance;
}

}  // namespace choros
