#include "core/retarget/character_root_motion.h"

#include <array>
#include <vector>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/retarget/joint_map.h"
#include "core/synthesis/channel_layout.h"

namespace choros {
namespace {

// Columns of a joint's X, Y, Z position channels (-1 where absent).
std::array<int, 3> PositionColumns(const Skeleton& skeleton, int joint) {
  return {skeleton.ChannelColumn(joint, Channel::kXposition),
          skeleton.ChannelColumn(joint, Channel::kYposition),
          skeleton.ChannelColumn(joint, Channel::kZposition)};
}

bool AllPresent(const std::array<int, 3>& columns) {
  return columns[0] >= 0 && columns[1] >= 0 && columns[2] >= 0;
}

Result<int> CharacterHips(const Character& character) {
  Result<HumanoidRoles> roles = FindHumanoidRoles(MakeRigView(character));
  if (!roles.ok()) return roles.error();
  if (roles->hips <= 0) {
    const std::string hips =
        roles->hips == 0 ? "'" + character.joints[0].name + "' " : std::string();
    return MakeFileError(character.source_path, 0, 0,
                         "the hips " + hips +
                             "are the character's root: it has no root bone to carry the root "
                             "motion");
  }
  return roles->hips;
}

}  // namespace

Status CheckCharacterRootBone(const Character& character) {
  Result<int> hips = CharacterHips(character);
  if (!hips.ok()) return hips.error();
  return Status::Ok();
}

Result<Clip> CarryRootMotionOnCharacterRoot(const Character& character, const Clip& clip) {
  Result<int> found = CharacterHips(character);
  if (!found.ok()) return found.error();
  const int hips = *found;
  const Skeleton& skeleton = clip.skeleton;
  const std::vector<JointRotations> layout = RotationLayout(skeleton);
  const auto not_on_character = [&](const std::string& why) {
    return MakeFileError(character.source_path, 0, 0,
                         "the dance is not a clip on the character's skeleton: " + why);
  };
  if (skeleton.joint_count() < character.joint_count() ||
      skeleton.joints[static_cast<size_t>(hips)].name !=
          character.joints[static_cast<size_t>(hips)].name ||
      skeleton.joints[0].parent >= 0) {
    return not_on_character("its joints are not the character's");
  }
  const Joint& hips_joint = skeleton.joints[static_cast<size_t>(hips)];
  const std::array<int, 3> root_positions = PositionColumns(skeleton, 0);
  const std::array<int, 3> hips_positions = PositionColumns(skeleton, hips);
  if (!AllPresent(root_positions) || !AllPresent(hips_positions) || !layout[0].euler_triple ||
      !layout[static_cast<size_t>(hips)].euler_triple) {
    return not_on_character("the root and the hips need position and rotation channels");
  }
  const int up = character.up_axis;
  const int parent = hips_joint.parent;

  // The rest pose as clips on the character hold it.
  WorldPose rest;
  const Clip rest_clip = CharacterRestClip(character, clip.frame_rate_hz, {hips});
  ComputeWorldPose(rest_clip.skeleton, rest_clip.values.row(0), rest);
  const Eigen::Matrix3d hips_rest_rotation = rest.rotations[static_cast<size_t>(hips)];
  const Eigen::Matrix3d root_rest_rotation = rest.rotations[0];
  const Eigen::Vector3d root_from_hips = rest.positions.col(0) - rest.positions.col(hips);
  const double root_height = rest.positions(up, 0);

  Clip out = clip;
  WorldPose pose;
  double last_heading = 0.0;
  Eigen::Vector3d root_near = Eigen::Vector3d::Zero();
  Eigen::Vector3d hips_near = Eigen::Vector3d::Zero();
  for (int a = 0; a < 3; ++a) {
    root_near[a] = clip.values(0, layout[0].columns[static_cast<size_t>(a)]);
    hips_near[a] =
        clip.values(0, layout[static_cast<size_t>(hips)].columns[static_cast<size_t>(a)]);
  }
  for (int f = 0; f < clip.frame_count(); ++f) {
    ComputeWorldPose(skeleton, clip.values.row(f), pose);
    const Eigen::Matrix3d& hips_rotation = pose.rotations[static_cast<size_t>(hips)];
    const Eigen::Vector3d hips_position = pose.positions.col(hips);
    double heading = Heading(hips_rotation * hips_rest_rotation.transpose(), up);
    heading = f == 0 ? heading : NearestAlias(heading, last_heading);
    last_heading = heading;
    const Eigen::Matrix3d turn = AxisRotation(up, heading);
    Eigen::Vector3d root_position = hips_position + turn * root_from_hips;
    root_position[up] = root_height;
    const Eigen::Matrix3d root_rotation = turn * root_rest_rotation;
    // The joints between the root and the hips move rigidly with the root.
    const Eigen::Matrix3d carry = root_rotation * pose.rotations[0].transpose();
    const Eigen::Matrix3d parent_rotation = carry * pose.rotations[static_cast<size_t>(parent)];
    const Eigen::Vector3d parent_position =
        root_position + carry * (pose.positions.col(parent) - pose.positions.col(0));
    const Eigen::Vector3d hips_local =
        parent_rotation.transpose() * (hips_position - parent_position);
    root_near = MatrixToEuler(layout[0].axes, root_rotation, root_near);
    hips_near = MatrixToEuler(layout[static_cast<size_t>(hips)].axes,
                              parent_rotation.transpose() * hips_rotation, hips_near);
    for (int a = 0; a < 3; ++a) {
      const size_t i = static_cast<size_t>(a);
      out.values(f, root_positions[i]) = root_position[a];
      out.values(f, hips_positions[i]) = hips_local[a];
      out.values(f, layout[0].columns[i]) = root_near[a];
      out.values(f, layout[static_cast<size_t>(hips)].columns[i]) = hips_near[a];
    }
  }
  return out;
}

}  // namespace choros
