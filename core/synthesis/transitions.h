// Seam-local transitions computed on rotations (ALGORITHM.md section 7): away from seams the
// dance is the recording.
//
// At a seam the outgoing pattern u and the incoming pattern v disagree in pose and velocity. Both
// are known beyond the cut (u's next source frame, v's previous one), so the disagreement is
// measured at the cut's midpoint: D = v - u and dV = v' - u', per root position axis, for the
// root's heading (degrees about the up axis) and tilt (the rest of its rotation) separately, and
// for every other joint's local rotation as a rotation vector (log map, quaternion hemisphere
// chosen continuous). An offset that starts at +D/2 with slope dV/2 on u's side and at -D/2 with
// slope -dV/2 on v's side decays to zero, with zero slope and curvature, over `half_width` frames
// (a quintic, like an inertialization of both sides: Bollo, GDC 2018). Rotations are corrected as
// exp(offset) * q, never per Euler channel; the result is written back as the joint's own Euler
// channels, closest to the previous frame. Joints whose rotation is not three distinct Euler axes,
// and position channels, are corrected per channel.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"

namespace choros {

// One cut of an assembled dance, with the two frames the transition needs beyond it.
struct SeamFrames {
  int frame = 0;                         // first output frame of the incoming pattern
  Eigen::RowVectorXd outgoing_next;      // u's source frame after its last, placed like u
  Eigen::RowVectorXd incoming_previous;  // v's source frame before its first, placed like v
};

// Offset weights of the transition at normalised distance s in [0, 1] from the cut: value basis
// (1 at 0) and slope basis (slope 1 at 0), both with zero value, slope and curvature at 1.
double TransitionValueWeight(double s);
double TransitionSlopeWeight(double s);

struct TransitionSettings {
  double max_half_width_s = 0.3;  // longest half width of a seam's transition
  double min_half_width_s = 0.1;  // shortest, used when the gap is small enough
  // Acceleration (root-relative, skeleton units / s^2) a transition may add, of the largest joint
  // and of the whole pose (the norm over all joints): each seam gets the shortest half width in
  // [min, max] whose offsets stay within both (estimated from the pose and velocity gap at the
  // cut). 0 = no limit of that kind; both 0 = always the longest.
  double acceleration_budget = 0.0;
  double pose_acceleration_budget = 0.0;
  int up_axis = 1;
  [[nodiscard]] Status Validate() const;
};

// Applies the transitions to `clip` in place and returns each seam's half width in frames (it
// changed frames [frame - w, frame + w)). A half width is also limited to half of each
// neighbouring pattern (the distance to the next seam or the clip end). Seams must be strictly
// increasing and inside (0, frame count); their frames must have the clip's channel count.
Result<std::vector<int>> ApplySeamTransitions(Clip& clip, const std::vector<SeamFrames>& seams,
                                              const TransitionSettings& settings);

}  // namespace choros
