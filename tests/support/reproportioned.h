// A character made from a dancer's skeleton with longer legs and a shorter back, so that nothing
// cancels out when a dance is retargeted onto it: the retargeting benchmark's target and the pinned
// retargeting test's (which pins the benchmark's output). Gtest-free.
#pragma once

#include <string>

#include "core/motion/skeleton.h"
#include "core/retarget/character.h"

namespace choros::testing {

// Every joint whose name holds "Leg" or "Foot" 15% longer, every other joint 10% shorter.
inline Character ReproportionedCharacter(const Skeleton& skeleton) {
  Skeleton other = skeleton;
  for (Joint& joint : other.joints) {
    const bool leg =
        joint.name.find("Leg") != std::string::npos || joint.name.find("Foot") != std::string::npos;
    joint.offset *= leg ? 1.15 : 0.9;
  }
  return CharacterFromSkeleton(other, "target.bvh");
}

}  // namespace choros::testing
