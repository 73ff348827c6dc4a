// Root motion as game engines expect it, applied to a finished clip (any dance or take).
//
//  - kHips (default): as made; the motion root (the hips, MotionRootJoint) carries the travel and
//    the heading.
//  - kInPlace: the hips keep the horizontal position they have at frame 0 in every frame; height,
//    heading and every other channel are kept, so the dancer still turns and bounces where it
//    stands. The loop's travel (LoopDisplacement::translation) is then zero; its turn is kept.
//  - kRootBone (the Unreal / Unity convention): a new joint `root_name` above the skeleton's root,
//    on the floor (the up coordinate of the clip's floor: the 1st percentile over frames of the
//    lowest joint), carries the hips' horizontal position and heading (position channels and one
//    rotation about the up axis); the old root is its child and carries the rest: its height,
//    lean and sway relative to the root bone. Forward kinematics give every original joint the
//    world position it had. Needs a root with position channels and a three-axis rotation.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/motion/clip.h"

namespace choros {

enum class RootMotion { kHips, kInPlace, kRootBone };

// "hips", "in-place", "root-bone".
std::string_view RootMotionName(RootMotion mode);
std::optional<RootMotion> ParseRootMotion(std::string_view name);

struct RootMotionSettings {
  RootMotion mode = RootMotion::kHips;
  int up_axis = 1;                 // 0 X, 1 Y, 2 Z
  std::string root_name = "root";  // the root bone's name (kRootBone); must be new to the skeleton
  [[nodiscard]] Status Validate() const;
};

// The clip with its root motion arranged as `settings.mode` says. Errors name the joint whose
// channels cannot carry it.
Result<Clip> ApplyRootMotion(const Clip& clip, const RootMotionSettings& settings);

}  // namespace choros
