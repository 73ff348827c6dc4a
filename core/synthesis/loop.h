// Seamless loops: how far the body travels over one loop, and the loop played end to end.
//
// A loop of N frames is made so that frame N, the first of the next repetition, is frame 0 turned
// by heading_deg about the vertical line through frame 0's root and moved by `translation`: an
// engine that carries root motion repeats the clip with this transform composed once per loop.
#pragma once

#include <Eigen/Core>

#include "core/base/result.h"
#include "core/motion/clip.h"

namespace choros {

struct LoopDisplacement {
  int root_joint = 0;  // the motion root (MotionRootJoint) whose travel this is
  // World position of the root at frame 0 (the pivot of the turn), skeleton units.
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  // The root's horizontal travel from frame 0 to frame N, world axes (up component 0).
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double heading_deg = 0.0;  // turn about the up axis from frame 0 to frame N, in (-180, 180]
  // x -> pivot + translation + R(heading_deg) (x - pivot), applied `times` times.
  [[nodiscard]] Eigen::Vector3d Apply(const Eigen::Vector3d& x, int up_axis, int times = 1) const;
};

// The displacement between frames `first` and `next` of `clip` (the loop's frame 0 and the frame
// that follows its last), measured on the motion root's world transform.
LoopDisplacement MeasureLoopDisplacement(const Clip& clip, int first, int next, int up_axis);

// The loop played `times` times end to end, repetition i moved by the displacement i times (its
// root channels rewritten). Errors: times < 1, a root whose channels cannot carry the move (no
// horizontal position channels, rotation channels that are not a full Euler triple nor a single
// turn about the up axis), a size beyond the limits.
Result<Clip> RepeatLoop(const Clip& loop, const LoopDisplacement& displacement, int times,
                        int up_axis);

}  // namespace choros
