#include "core/synthesis/synthesize.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/base/limits.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/synthesis/channel_layout.h"
#include "core/synthesis/fidelity.h"
#include "core/synthesis/loop.h"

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

namespace {

// The dance a walk makes: assembly, seam transitions, the optional denoiser, foot locking.
struct StitchedWalk {
  Clip clip;
  std::vector<int> seams;
  std::vector<SourceSpan> entries;
  std::array<std::vector<std::uint8_t>, 2> contacts;
  FootLockReport foot_lock;
  double filter_rms_deg = 0.0;
};

Result<StitchedWalk> StitchWalk(const PatternSet& patterns, const std::vector<int>& walk,
                                int output_frames, const SynthesisSettings& settings,
                                std::shared_ptr<const SourceAnalysis>& sources,
                                const TaskContext& task) {
  const StitchSettings& stitch = settings.stitch;
  const int up = settings.graph.up_axis;
  AssemblySettings assembly = settings.assembly;
  assembly.up_axis = up;
  const bool inertialize = stitch.transition == SeamTransition::kInertialize;
  if (inertialize) {
    assembly.seam_blend_s = 0.0;
    assembly.seam_search_s = stitch.cut_search_s;
  }
  if ((inertialize || stitch.foot_lock) && (!sources || !sources->Fits(patterns.takes, up))) {
    sources = AnalyzeSources(patterns.takes, up);
  }
  assembly.align_planted_feet = stitch.foot_lock;
  Result<AssembledDance> assembled =
      AssembleDance(patterns, walk, output_frames, settings.target_frames, assembly,
                    task.Sub(0.0, 0.35), sources.get());
  if (!assembled.ok()) return assembled.error();
  StitchedWalk out;
  out.clip = std::move(assembled->clip);
  out.seams = std::move(assembled->seams);
  out.entries = std::move(assembled->entries);
  const int n = out.clip.frame_count();
  // Frames the stitching changes, for foot locking.
  std::vector<std::uint8_t> changed(static_cast<size_t>(n), 0);
  if (inertialize) {
    TransitionSettings transitions;
    transitions.max_half_width_s = stitch.transition_s;
    transitions.min_half_width_s = std::min(stitch.transition_s, kShortestTransitionS);
    transitions.acceleration_budget = kTransitionAccelerationShare * sources->joint_acceleration;
    transitions.pose_acceleration_budget =
        kTransitionAccelerationShare * sources->pose_acceleration;
    transitions.up_axis = up;
    Result<std::vector<int>> widths =
        ApplySeamTransitions(out.clip, assembled->seam_frames, transitions);
    if (!widths.ok()) return widths.error();
    for (size_t i = 0; i < assembled->seam_frames.size(); ++i) {
      // A recorded successor has nothing to absorb; its frames are the recording.
      if (ContinuesRecording(out.entries[i], out.entries[i + 1])) continue;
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
    const int margin = static_cast<int>(std::ceil(out.clip.frame_rate_hz / (2.0 * lowest_hz)));
    Result<StitchReport> stitched =
        StitchClip(out.clip, out.seams, stitch, task.Sub(0.35, 0.95), margin);
    if (!stitched.ok()) return stitched.error();
    out.filter_rms_deg = stitched->filter_rms_deg;
  }
  if (stitch.denoise) {
    Result<StitchReport> denoised = DenoiseClip(out.clip, stitch, up, task.Sub(0.35, 0.95));
    if (!denoised.ok()) return denoised.error();
    out.filter_rms_deg = denoised->filter_rms_deg;
    std::fill(changed.begin(), changed.end(), 1);
  }
  if (stitch.foot_lock) {
    FootLockSettings lock;
    lock.up_axis = up;
    Result<FootLockReport> locked = LockFeet(out.clip, out.entries, patterns.takes,
                                             sources->contacts, changed, lock, sources->knee_axes);
    if (!locked.ok()) return locked.error();
    out.foot_lock = *locked;
    for (int foot = 0; foot < 2; ++foot) {
      out.contacts[static_cast<size_t>(foot)] =
          DanceContacts(out.entries, sources->contacts, foot, n);
    }
  }
  return out;
}

// The wrap's cut: the source frame of the loop's first pattern (in both copies) where the third
// copy's frames played into the second copy's, turned and moved as the loop moves, accelerate
// least (largest root-relative joint acceleration within `window` frames), so the wrap lands on
// calm recording rather than on a spike of it. Ties: nearer the middle.
int ChooseLoopCut(const Clip& clip, const SourceSpan& second, const SourceSpan& third,
                  int shared_begin, int shared_end, int up, int window) {
  const int middle = (shared_begin + shared_end) / 2;
  const int root = MotionRootJoint(clip);
  const int n = clip.frame_count();
  const auto output_of = [](const SourceSpan& span, int source) {
    return span.output_begin + (source - span.source.begin);
  };
  // Root-relative positions and root headings of a range of output frames.
  struct Frames {
    int first = 0;
    std::vector<Eigen::Matrix3Xd> relative;
    std::vector<double> heading;
  };
  WorldPose pose;
  const auto measure = [&](int first, int last) {
    Frames frames;
    frames.first = std::max(0, first);
    for (int f = frames.first; f <= std::min(last, n - 1); ++f) {
      ComputeWorldPose(clip.skeleton, clip.values.row(f), pose);
      frames.relative.push_back(pose.positions.colwise() - pose.positions.col(root));
      frames.heading.push_back(Heading(pose.rotations[static_cast<size_t>(root)], up));
    }
    return frames;
  };
  const Frames incoming =
      measure(output_of(third, shared_begin) - window - 2, output_of(third, shared_end) + 1);
  const Frames outgoing =
      measure(output_of(second, shared_begin) - 1, output_of(second, shared_end) + window + 2);
  const auto at = [](const Frames& frames, int f) -> const Eigen::Matrix3Xd* {
    const int i = f - frames.first;
    return i >= 0 && i < static_cast<int>(frames.relative.size()) ? &frames.relative[i] : nullptr;
  };
  int best = middle;
  double best_cost = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Matrix3Xd> played(static_cast<size_t>(2 * window + 3));
  for (int c = shared_begin; c < shared_end; ++c) {
    const int p2 = output_of(second, c), p3 = output_of(third, c);
    const Eigen::Matrix3Xd* last = at(incoming, p3);
    const Eigen::Matrix3Xd* first = at(outgoing, p2);
    if (last == nullptr || first == nullptr) continue;
    const double turn = incoming.heading[static_cast<size_t>(p3 - incoming.first)] -
                        outgoing.heading[static_cast<size_t>(p2 - outgoing.first)];
    const Eigen::Matrix3d rotation = AxisRotation(up, turn);
    bool complete = true;
    for (int t = -window - 1; t <= window + 1 && complete; ++t) {
      const Eigen::Matrix3Xd* frame = t < 0 ? at(incoming, p3 + t) : at(outgoing, p2 + t);
      if (frame == nullptr) {
        complete = false;
        break;
      }
      played[static_cast<size_t>(t + window + 1)] =
          t < 0 ? *frame : Eigen::Matrix3Xd(rotation * *frame);
    }
    if (!complete) continue;
    double cost = 0.0;
    for (size_t i = 1; i + 1 < played.size(); ++i) {
      const Eigen::Matrix3Xd acceleration = played[i + 1] - 2.0 * played[i] + played[i - 1];
      cost = std::max(cost, acceleration.colwise().norm().maxCoeff());
    }
    cost += 1e-12 * std::abs(c - middle);
    if (cost < best_cost) {
      best_cost = cost;
      best = c;
    }
  }
  return best;
}

// A loop: the cycle is stitched as part of a longer walk (cycle, cycle, its first two patterns
// again), so the seam back into the first pattern is made like every other seam, and the loop is
// cut from within the second copy of the first pattern (ChooseLoopCut) to the same source frame
// of the third: across the wrap the recording plays on. Both copies sit between the same patterns,
// so they match up to the root's travel (LoopDisplacement).
Result<StitchedWalk> StitchLoop(const PatternSet& patterns, const Walk& cycle,
                                const SynthesisSettings& settings,
                                std::shared_ptr<const SourceAnalysis>& sources,
                                const TaskContext& task, LoopDisplacement& displacement) {
  const std::vector<int>& c = cycle.patterns;
  const size_t k = c.size();
  std::vector<int> walk = c;
  walk.insert(walk.end(), c.begin(), c.end());
  walk.push_back(c[0]);
  walk.push_back(c[1 % k]);
  long long total = 0;
  for (int p : walk) total += patterns.FramesOf(p);
  if (Status s = CheckClipSize(static_cast<double>(total), patterns.takes.front().channel_count(),
                               "the loop with its stitching context");
      !s.ok()) {
    return s.error();
  }
  Result<StitchedWalk> long_walk =
      StitchWalk(patterns, walk, static_cast<int>(total), settings, sources, task);
  if (!long_walk.ok()) return long_walk.error();
  const StitchedWalk& whole = *long_walk;
  const SourceSpan& second = whole.entries[k];
  const SourceSpan& third = whole.entries[2 * k];
  const int shared_begin = std::max(second.source.begin, third.source.begin);
  const int shared_end = std::min(second.source.end, third.source.end);
  if (shared_end <= shared_begin) return MakeError("the loop's first pattern was cut away");
  const int window =
      static_cast<int>(std::lround(FidelitySettings{}.near_seam_s * whole.clip.frame_rate_hz));
  const int cut_source = ChooseLoopCut(whole.clip, second, third, shared_begin, shared_end,
                                       settings.graph.up_axis, window);
  const int begin = second.output_begin + (cut_source - second.source.begin);
  const int end = third.output_begin + (cut_source - third.source.begin);
  if (end - begin != cycle.frames) {
    return MakeError("the loop lasts " + std::to_string(end - begin) + " frames instead of " +
                     std::to_string(cycle.frames));
  }
  StitchedWalk out;
  out.clip = whole.clip.Slice({begin, end});
  out.clip.name = whole.clip.name;
  out.foot_lock = whole.foot_lock;
  out.filter_rms_deg = whole.filter_rms_deg;
  for (size_t e = k; e <= 2 * k; ++e) {
    SourceSpan span = whole.entries[e];
    if (e == k) {
      span.source.begin = cut_source;
      span.output_begin = begin;
    }
    if (e == 2 * k) span.source.end = cut_source;
    span.output_frames = span.source.size();
    span.output_begin -= begin;
    out.entries.push_back(span);
    if (e > k) out.seams.push_back(span.output_begin);
  }
  for (size_t foot = 0; foot < 2; ++foot) {
    if (whole.contacts[foot].empty()) continue;
    out.contacts[foot].assign(whole.contacts[foot].begin() + begin,
                              whole.contacts[foot].begin() + end);
  }
  displacement = MeasureLoopDisplacement(whole.clip, begin, end, settings.graph.up_axis);
  return out;
}

}  // namespace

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
  Result<StitchedWalk> stitched =
      settings.walk.loop
          ? StitchLoop(patterns, *walk, settings, sources, task.Sub(0.1, 0.95), dance.loop)
          : StitchWalk(patterns, walk->patterns, settings.output_frames, settings, sources,
                       task.Sub(0.1, 0.95));
  if (!stitched.ok()) return stitched.error();
  dance.looped = settings.walk.loop;
  dance.clip = std::move(stitched->clip);
  dance.seams = std::move(stitched->seams);
  dance.entries = std::move(stitched->entries);
  dance.contacts = std::move(stitched->contacts);
  dance.foot_lock = stitched->foot_lock;
  const double filter_rms_deg = stitched->filter_rms_deg;
  task.Report(0.95);
  dance.metrics = ComputeMetrics(patterns, graph->excluded, walk->patterns, dance.clip, dance.seams,
                                 filter_rms_deg);
  dance.sources = std::move(sources);
  dance.graph = std::move(graph).value();
  dance.walk = std::move(walk).value();
  // A loop's output ends with the second half of its first pattern: one walk entry per output
  // entry, as in every other dance.
  if (dance.looped) dance.walk.patterns.push_back(dance.walk.patterns.front());
  dance.patterns = std::move(patterns);
  task.Report(1.0);
  return dance;
}

Result<WrittenDance> DanceAsWritten(const Dance& dance, const SynthesisSettings& settings) {
  RootMotionSettings root;
  root.mode = settings.root_motion;
  root.up_axis = settings.graph.up_axis;
  Result<Clip> clip = ApplyRootMotion(dance.clip, root);
  if (!clip.ok()) return clip.error();
  WrittenDance written;
  written.clip = std::move(clip).value();
  written.loop = dance.loop;
  if (settings.root_motion == RootMotion::kInPlace) written.loop.translation.setZero();
  if (settings.root_motion == RootMotion::kRootBone) written.loop.root_joint = 0;
  return written;
}

}  // namespace choros
