// The smallest skinned-looking take: root (6 channels, Y up) -> arm (Zrot Xrot Yrot) -> End Site.
// Header-only and gtest-free, so the benchmarks may use it too.
#pragma once

#include <array>

#include "core/motion/clip.h"

namespace choros::testing {

// The root's rotation channels (columns 3-5 of the take) in BVH's common Z Y X order.
inline constexpr std::array<Channel, 3> kRootRotationZyx = {
    Channel::kZrotation, Channel::kYrotation, Channel::kXrotation};
// Yaw first (column 3 is the root's Y rotation), as the synthesis tests index it.
inline constexpr std::array<Channel, 3> kRootRotationYxz = {
    Channel::kYrotation, Channel::kXrotation, Channel::kZrotation};

// `frames` frames of zeros at 30 fps, named "arm": the root at the origin, the arm 1 unit above it
// (columns 6-8: Z, X, Y rotation), its End Site `arm_length` along X.
inline Clip ArmClip(int frames, const std::array<Channel, 3>& root_rotation = kRootRotationZyx,
                    double arm_length = 1.0) {
  Clip clip;
  Joint root{"root",
             -1,
             {0, 0, 0},
             {Channel::kXposition, Channel::kYposition, Channel::kZposition, root_rotation[0],
              root_rotation[1], root_rotation[2]},
             0,
             false};
  Joint arm{"arm", 0,    {0, 1, 0}, {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation},
            0,     false};
  Joint tip{"arm_end", 1, {arm_length, 0, 0}, {}, 0, true};
  clip.skeleton.joints = {root, arm, tip};
  clip.skeleton.AssignChannelColumns();
  clip.values = Eigen::MatrixXd::Zero(frames, 9);
  clip.name = "arm";
  return clip;
}

}  // namespace choros::testing
