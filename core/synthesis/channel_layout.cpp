#include "core/synthesis/channel_layout.h"

#include <cmath>

namespace choros {

std::vector<JointRotations> RotationLayout(const Skeleton& skeleton) {
  std::vector<JointRotations> layout(skeleton.joints.size());
  for (size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    std::vector<int> axes;
    bool has_scale = false;
    for (size_t i = 0; i < joint.channels.size(); ++i) {
      if (IsRotation(joint.channels[i])) {
        layout[j].columns.push_back(joint.first_channel + static_cast<int>(i));
        axes.push_back(ChannelAxis(joint.channels[i]));
      }
      has_scale = has_scale || IsScale(joint.channels[i]);
    }
    if (axes.size() == 3 && !has_scale && axes[0] != axes[1] && axes[1] != axes[2] &&
        axes[0] != axes[2]) {
      layout[j].euler_triple = true;
      layout[j].axes = {axes[0], axes[1], axes[2]};
    }
  }
  return layout;
}

double Heading(const Eigen::Matrix3d& rotation, int up_axis) {
  const Eigen::Vector3d forward = rotation.col((up_axis + 1) % 3);
  return std::atan2(forward[(up_axis + 2) % 3], forward[(up_axis + 1) % 3]) * 180.0 / M_PI;
}

}  // namespace choros
