// Assembly (ALGORITHM.md section 6): concatenates the patterns of a walk into one continuous clip.
//
// Root: each pattern's horizontal root displacement relative to its own first frame is rotated by
// the accumulated heading and added to the running position (height kept, one frame of the previous
// velocity added at each seam so the path does not stall); the root orientation is turned about the
// up axis so its heading continues the previous pattern. Every rotation channel is moved to the
// 360-degree alias (or, for three-axis joints, the equivalent Euler triple) closest to the previous
// output frame, so the result is continuous across seams; then the seam blend (see settings).
#pragma once

#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/graph/pattern.h"
#include "core/synthesis/contacts.h"
#include "core/synthesis/source_analysis.h"
#include "core/synthesis/transitions.h"

namespace choros {

struct AssemblySettings {
  bool in_place = false;  // keep the horizontal root position of the first output frame throughout
  // [ours, beyond the paper] Seam blend: the remaining jump of every channel at a seam (after
  // aliasing, beyond the mean velocity of both sides) is split in half and faded out over this
  // many seconds on each side with a raised cosine, so the low-pass only has to smooth a kink, not
  // a step. 0 = off (the paper's filter alone). Clamped to half of each neighbouring pattern.
  double seam_blend_s = 0.25;
  // Larger jumps blend longer: each side lasts at least long enough that the blend adds no more
  // than this fraction of the sources' median frame-to-frame pose speed (root-relative joint
  // positions). 0 = always seam_blend_s.
  double blend_speed_ratio = 0.25;
  // Cut search: each seam may move by up to this many seconds (both patterns' cut together, so
  // lengths, beat placement and the total stay) to where the outgoing pattern's last and next
  // frames best match the incoming one's previous and first (root-relative, heading-aligned joint
  // positions). A recorded successor keeps its cut. 0 = cut at the segmentation's boundaries.
  double seam_search_s = 0.0;
  // Planted feet across a cut: the incoming pattern is moved horizontally so a foot planted near
  // the cut on both sides (the sources' contacts) lands where the outgoing pattern left it.
  bool align_planted_feet = false;
  int up_axis = 1;  // 0 X, 1 Y (BVH default), 2 Z
  [[nodiscard]] Status Validate() const;
  friend bool operator==(const AssemblySettings&, const AssemblySettings&) = default;
};

// Where the output frames of one walk entry come from.
struct SourceSpan {
  int pattern = 0;
  int take = 0;
  FrameRange source;      // the pattern's frames in its take
  int output_begin = 0;   // first output frame
  int output_frames = 0;  // its length in the output (resampled when it differs from source)
};
// The source frame (in the span's take) output frame `output_frame` of the span was made from:
// the nearest earlier one when the span is resampled.
int SourceFrameOf(const SourceSpan& span, int output_frame);
// Whether `after` plays on where `before` stops in the same take, neither resampled: the walk
// took a recorded successor, the dance is the recording across that join and nothing is cut.
bool ContinuesRecording(const SourceSpan& before, const SourceSpan& after);

struct AssembledDance {
  Clip clip;               // exactly output_frames frames; name "synthesized"
  std::vector<int> seams;  // first output frame of every walk entry after the first (< frame count)
  std::vector<int> entry_begin_frames;  // first output frame of every entry (entry 0 at 0)
  std::vector<SourceSpan> entries;      // one per entry used (the last may be cut)
  std::vector<SeamFrames> seam_frames;  // one per seam, for ApplySeamTransitions
};

// `entry_frames` as in SnakeWalk: when entry i has a target length, its pattern is resampled in
// time (linear interpolation on unwrapped angles, source time j * length / target) to that many
// frames. The last entry is cut so the clip has exactly `output_frames` frames.
// `sources` (AnalyzeSources of the takes, optional: computed when the settings need it) serves the
// cut search and the planted-feet alignment.
// Errors: empty walk, unknown pattern ids, output_frames < 1, a walk too short for output_frames,
// a source analysis of other takes.
Result<AssembledDance> AssembleDance(const PatternSet& patterns, const std::vector<int>& walk,
                                     int output_frames, const std::vector<int>& entry_frames,
                                     const AssemblySettings& settings, const TaskContext& task,
                                     const SourceAnalysis* sources = nullptr);

// Resamples `frames` (frames x channels) to `target_frames` rows by linear interpolation at source
// times j * frames.rows() / target_frames; `next_frame` (optional, 1 x channels) is the frame that
// follows, used between the last row and the end. Angles must already be unwrapped.
Eigen::MatrixXd ResampleFrames(const Eigen::Ref<const Eigen::MatrixXd>& frames, int target_frames,
                               const Eigen::RowVectorXd* next_frame = nullptr);

}  // namespace choros
