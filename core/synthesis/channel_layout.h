// How the rotation channels of each joint are laid out in a clip: shared by assembly, transitions
// and foot locking, which all rewrite a joint's rotation as Euler channels.
#pragma once

#include <vector>

#include "core/motion/rotation.h"
#include "core/motion/skeleton.h"

namespace choros {

struct JointRotations {
  std::vector<int> columns;   // rotation channel columns in channel order
  bool euler_triple = false;  // three distinct axes and no scale: a full rotation, as Euler angles
  EulerAxes axes{0, 1, 2};
};

// One entry per joint of `skeleton` (End Sites: no columns).
std::vector<JointRotations> RotationLayout(const Skeleton& skeleton);

// Heading of a rotation about the up axis, degrees: the angle of its forward axis ((up + 1) % 3)
// in the horizontal plane, so that AxisRotation(up, Heading(R, up))^-1 R has heading 0.
double Heading(const Eigen::Matrix3d& rotation, int up_axis);

}  // namespace choros
