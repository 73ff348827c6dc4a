// The legs of a rig, found by joint name: what foot contacts, foot locking and the segmentation's
// step term need to know about a skeleton.
#pragma once

#include "core/motion/skeleton.h"

namespace choros {

// The foot joints of a rig, found by name (not End Sites): the first joint whose lower-case name
// contains "foot" and marks the side ("left"/"l..."/"..._l", "right"/"r..."/"..._r": LeftFoot,
// lFoot, foot_l). -1 where none is found.
struct FootJoints {
  int left = -1;
  int right = -1;
  [[nodiscard]] bool found() const { return left >= 0 && right >= 0; }
};
FootJoints FindFootJoints(const Skeleton& skeleton);

// One leg as a two-bone chain: hip (upper leg) -> knee (lower leg) -> ankle (the foot joint), plus
// the toe (the ankle's first child that is not an End Site, -1 when there is none).
struct LegChain {
  int hip = -1;
  int knee = -1;
  int ankle = -1;
  int toe = -1;
  [[nodiscard]] bool valid() const { return hip >= 0 && knee >= 0 && ankle >= 0; }
};

// Both legs (index 0 left, 1 right) from FindFootJoints and the two parents of each foot. A leg is
// invalid (all -1) when its foot is missing or has fewer than two ancestors below the root.
std::array<LegChain, 2> FindLegs(const Skeleton& skeleton);

}  // namespace choros
