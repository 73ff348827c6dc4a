// Small synthetic clips for the interop tests (no shared data needed).
#pragma once

#include <cmath>

#include "core/motion/clip.h"

namespace choros::testing {

// A 170-unit tall (centimetre-like) figure: a 6-channel root with ZXY rotations, joints with
// different rotation orders, a two-channel joint, a joint without channels, End Sites; 40 frames at
// 30 fps with a root spin past 360 degrees (exercises quaternion hemisphere continuity).
inline Clip MakeTestClip(int frames = 40) {
  Clip clip;
  clip.name = "test";
  clip.frame_rate_hz = 30.0;
  using C = Channel;
  auto add = [&clip](std::string name, int parent, Eigen::Vector3d offset,
                     std::vector<Channel> channels, bool end_site = false) {
    Joint j;
    j.name = std::move(name);
    j.parent = parent;
    j.offset = offset;
    j.channels = std::move(channels);
    j.end_site = end_site;
    clip.skeleton.joints.push_back(std::move(j));
  };
  add("Hips", -1, {0, 95, 0},
      {C::kXposition, C::kYposition, C::kZposition, C::kZrotation, C::kXrotation, C::kYrotation});
  add("Spine", 0, {0, 10, 0}, {C::kXrotation, C::kYrotation, C::kZrotation});
  add("Neck", 1, {0, 45, 2}, {});
  add("Head", 2, {0, 10, 0}, {C::kYrotation, C::kZrotation, C::kXrotation});
  add("Head_end", 3, {0, 10, 0}, {}, true);
  add("LeftArm", 1, {15, 40, 0}, {C::kZrotation, C::kYrotation, C::kXrotation});
  add("LeftHand", 5, {30, 0, 0}, {C::kZrotation, C::kXrotation});
  add("LeftHand_end", 6, {10, 0, 0}, {}, true);
  add("RightLeg", 0, {-10, -5, 0}, {C::kZrotation, C::kXrotation, C::kYrotation});
  add("RightFoot", 8, {0, -85, 0}, {C::kXrotation, C::kZrotation, C::kYrotation});
  add("RightFoot_end", 9, {0, -5, 12}, {}, true);
  clip.skeleton.AssignChannelColumns();
  clip.values.resize(frames, clip.skeleton.channel_count());
  for (int f = 0; f < frames; ++f) {
    const double t = f / clip.frame_rate_hz;
    for (int c = 0; c < clip.skeleton.channel_count(); ++c) {
      clip.values(f, c) = 40.0 * std::sin(2.0 * t + 0.7 * c) + 5.0 * c;
    }
    clip.values(f, 0) = 30.0 * t;                        // travel in x
    clip.values(f, 1) = 95.0 + 3.0 * std::sin(6.0 * t);  // bounce
    clip.values(f, 2) = -10.0 * t;
    clip.values(f, 5) = 20.0 * f;  // Yrotation of the root: spins 780 degrees
  }
  return clip;
}

}  // namespace choros::testing
