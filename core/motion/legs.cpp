#include "core/motion/legs.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace choros {

FootJoints FindFootJoints(const Skeleton& skeleton) {
  const auto side_of = [](std::string name) {
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (name.find("foot") == std::string::npos) return 0;
    const bool ends_l = name.size() >= 2 && name.compare(name.size() - 2, 2, "_l") == 0;
    const bool ends_r = name.size() >= 2 && name.compare(name.size() - 2, 2, "_r") == 0;
    const bool left = name.find("left") != std::string::npos || name.front() == 'l' || ends_l;
    const bool right = name.find("right") != std::string::npos || name.front() == 'r' || ends_r;
    return left == right ? 0 : (left ? -1 : 1);
  };
  FootJoints feet;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    if (joint.end_site) continue;
    const int side = side_of(joint.name);
    if (side < 0 && feet.left < 0) feet.left = j;
    if (side > 0 && feet.right < 0) feet.right = j;
  }
  return feet;
}

std::array<LegChain, 2> FindLegs(const Skeleton& skeleton) {
  const FootJoints feet = FindFootJoints(skeleton);
  std::array<LegChain, 2> legs;
  const int foot[2] = {feet.left, feet.right};
  for (int s = 0; s < 2; ++s) {
    if (foot[s] < 0) continue;
    const int knee = skeleton.joints[static_cast<size_t>(foot[s])].parent;
    const int hip = knee > 0 ? skeleton.joints[static_cast<size_t>(knee)].parent : -1;
    if (knee <= 0 || hip < 0) continue;
    LegChain leg{hip, knee, foot[s], -1};
    for (int child : skeleton.Children(foot[s])) {
      if (!skeleton.joints[static_cast<size_t>(child)].end_site) {
        leg.toe = child;
        break;
      }
    }
    legs[static_cast<size_t>(s)] = leg;
  }
  return legs;
}

}  // namespace choros
