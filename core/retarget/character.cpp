#include "core/retarget/character.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/base/file_util.h"
#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/retarget/character_internal.h"

namespace choros {

int Character::FindJoint(std::string_view name) const {
  for (int j = 0; j < joint_count(); ++j) {
    if (joints[static_cast<size_t>(j)].name == name) return j;
  }
  return -1;
}

int Character::deforming_joint_count() const {
  return static_cast<int>(std::count_if(joints.begin(), joints.end(),
                                        [](const CharacterJoint& j) { return j.deforming; }));
}

bool Character::has_skinned_mesh() const {
  return format == CharacterFormat::kGltf || (format == CharacterFormat::kAssimp && !skins.empty());
}

Eigen::Vector3d Character::RestPosition(int joint) const {
  return joints[static_cast<size_t>(joint)].rest_world.block<3, 1>(0, 3);
}

Status Character::Validate() const {
  const std::string where = source_path.empty() ? "character" : source_path;
  if (joints.empty()) return MakeFileError(where, 0, 0, "the character has no joints");
  if (joints[0].parent != -1) return MakeFileError(where, 0, 0, "the first joint is not the root");
  for (int j = 0; j < joint_count(); ++j) {
    const CharacterJoint& joint = joints[static_cast<size_t>(j)];
    if (joint.name.empty())
      return MakeFileError(where, 0, 0, "joint " + std::to_string(j) + " has no name");
    if (j > 0 && (joint.parent < 0 || joint.parent >= j)) {
      return MakeFileError(where, 0, 0, "joint '" + joint.name + "' does not follow its parent");
    }
    if (!joint.rest_world.allFinite() || !joint.rest_translation.allFinite() ||
        !joint.rest_rotation.coeffs().allFinite() || !joint.rest_scale.allFinite()) {
      return MakeFileError(where, 0, 0, "joint '" + joint.name + "' has a non-finite rest pose");
    }
  }
  if (up_axis < 0 || up_axis > 2) return MakeFileError(where, 0, 0, "the up axis is not 0, 1 or 2");
  return Status::Ok();
}

namespace retarget_internal {

Eigen::Matrix3d PureRotation(const Eigen::Matrix4d& transform) {
  const Eigen::Matrix3d linear = transform.block<3, 3>(0, 0);
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(linear, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d rotation = svd.matrixU() * svd.matrixV().transpose();
  if (rotation.determinant() < 0) {
    Eigen::Matrix3d u = svd.matrixU();
    u.col(2) *= -1.0;
    rotation = u * svd.matrixV().transpose();
  }
  return rotation;
}

Eigen::Matrix4d ComposeTrs(const Eigen::Vector3d& t, const Eigen::Quaterniond& r,
                           const Eigen::Vector3d& s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = r.normalized().toRotationMatrix() * s.asDiagonal();
  m.block<3, 1>(0, 3) = t;
  return m;
}

void DecomposeTrs(const Eigen::Matrix4d& m, Eigen::Vector3d& t, Eigen::Quaterniond& r,
                  Eigen::Vector3d& s) {
  t = m.block<3, 1>(0, 3);
  const Eigen::Matrix3d rotation = PureRotation(m);
  r = Eigen::Quaterniond(rotation);
  // Scale along the rotated axes: R^T M = diag(s) for a TRS matrix.
  const Eigen::Matrix3d scaled = rotation.transpose() * m.block<3, 3>(0, 0);
  s = scaled.diagonal();
}

void FinishRestWorld(Character& character) {
  for (int j = 0; j < character.joint_count(); ++j) {
    CharacterJoint& joint = character.joints[static_cast<size_t>(j)];
    const Eigen::Matrix4d parent =
        joint.parent < 0 ? character.root_parent_world
                         : character.joints[static_cast<size_t>(joint.parent)].rest_world;
    joint.rest_world =
        parent * ComposeTrs(joint.rest_translation, joint.rest_rotation, joint.rest_scale);
  }
}

std::vector<int> TreeJointSet(const std::vector<int>& parent_of, const std::vector<int>& wanted,
                              int& root) {
  root = -1;
  if (wanted.empty()) return {};
  // Lowest common ancestor: the deepest node on the first wanted node's chain that every other
  // wanted node descends from.
  auto chain = [&](int node) {
    std::vector<int> c;
    for (int n = node; n >= 0; n = parent_of[static_cast<size_t>(n)]) {
      c.push_back(n);
      if (c.size() > parent_of.size()) return std::vector<int>{};  // a cycle
    }
    std::reverse(c.begin(), c.end());
    return c;
  };
  std::vector<int> common = chain(wanted[0]);
  if (common.empty()) return {};
  for (size_t i = 1; i < wanted.size(); ++i) {
    const std::vector<int> c = chain(wanted[i]);
    if (c.empty()) return {};
    size_t k = 0;
    while (k < common.size() && k < c.size() && common[k] == c[k]) ++k;
    common.resize(k);
  }
  if (common.empty()) return {};  // no single tree
  root = common.back();
  std::set<int> members = {root};
  for (int w : wanted) {
    for (int n = w; n != root; n = parent_of[static_cast<size_t>(n)]) members.insert(n);
  }
  // Depth first from the root, children in index order, so every parent precedes its children.
  std::vector<std::vector<int>> children(parent_of.size());
  for (int n : members) {
    if (n != root) children[static_cast<size_t>(parent_of[static_cast<size_t>(n)])].push_back(n);
  }
  std::vector<int> order;
  std::vector<int> stack = {root};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    order.push_back(n);
    const std::vector<int>& c = children[static_cast<size_t>(n)];
    stack.insert(stack.end(), c.rbegin(), c.rend());
  }
  return order;
}

}  // namespace retarget_internal

Character CharacterFromSkeleton(const Skeleton& skeleton, std::string source_path) {
  Character character;
  character.source_path = std::move(source_path);
  character.format = CharacterFormat::kBvh;
  for (const Joint& joint : skeleton.joints) {
    CharacterJoint c;
    c.name = joint.name;
    c.parent = joint.parent;
    c.rest_translation = joint.offset;
    c.end_site = joint.end_site;
    c.in_skin = !joint.end_site;
    c.deforming = !joint.end_site;
    character.joints.push_back(std::move(c));
  }
  retarget_internal::FinishRestWorld(character);
  return character;
}

Result<Character> LoadCharacter(const std::string& path) {
  const std::string ext = FileExtension(path);
  Result<Character> loaded = [&]() -> Result<Character> {
    if (ext == "glb" || ext == "gltf") return retarget_internal::LoadGltfCharacter(path);
    if (ext == "bvh") {
      Result<Clip> clip = LoadClip(path);
      if (!clip.ok()) return clip.error();
      return CharacterFromSkeleton(clip->skeleton, path);
    }
    return retarget_internal::LoadAssimpCharacter(path);
  }();
  if (!loaded.ok()) return loaded;
  if (Status s = loaded->Validate(); !s) return s.error();
  return loaded;
}

namespace {

// Scene-space rotation of a joint at rest (scale removed).
Eigen::Matrix3d RestWorldRotation(const Character& character, int joint) {
  if (joint < 0) return retarget_internal::PureRotation(character.root_parent_world);
  return retarget_internal::PureRotation(character.joints[static_cast<size_t>(joint)].rest_world);
}

}  // namespace

Skeleton CharacterClipSkeleton(const Character& character, const std::vector<int>& moving_joints) {
  Skeleton skeleton;
  const std::vector<Channel> rotations = {Channel::kZrotation, Channel::kXrotation,
                                          Channel::kYrotation};
  const std::vector<Channel> positions = {Channel::kXposition, Channel::kYposition,
                                          Channel::kZposition};
  std::vector<int> child_count(character.joints.size(), 0);
  for (const CharacterJoint& joint : character.joints) {
    if (joint.parent >= 0) ++child_count[static_cast<size_t>(joint.parent)];
  }
  for (int j = 0; j < character.joint_count(); ++j) {
    const CharacterJoint& c = character.joints[static_cast<size_t>(j)];
    Joint joint;
    joint.name = c.name;
    joint.parent = c.parent;
    joint.end_site = c.end_site;
    if (c.parent < 0) {
      joint.offset = character.RestPosition(j);
    } else {
      joint.offset = RestWorldRotation(character, c.parent).transpose() *
                     (character.RestPosition(j) - character.RestPosition(c.parent));
    }
    if (!c.end_site) {
      const bool moving = c.parent < 0 || std::find(moving_joints.begin(), moving_joints.end(),
                                                    j) != moving_joints.end();
      if (moving) joint.channels = positions;
      joint.channels.insert(joint.channels.end(), rotations.begin(), rotations.end());
    }
    skeleton.joints.push_back(std::move(joint));
  }
  // An End Site past every leaf, a quarter of the incoming bone further along it (in the leaf's
  // own rest frame), so BVH viewers draw the last bone.
  for (int j = 0; j < character.joint_count(); ++j) {
    const CharacterJoint& c = character.joints[static_cast<size_t>(j)];
    if (c.end_site || child_count[static_cast<size_t>(j)] > 0) continue;
    Joint end;
    end.name = c.name + "_end";
    end.parent = j;
    end.end_site = true;
    if (c.parent >= 0) {
      const Eigen::Vector3d bone = character.RestPosition(j) - character.RestPosition(c.parent);
      end.offset = RestWorldRotation(character, j).transpose() * (0.25 * bone);
    }
    skeleton.joints.push_back(std::move(end));
  }
  skeleton.AssignChannelColumns();
  return skeleton;
}

Clip CharacterRestClip(const Character& character, double frame_rate_hz,
                       const std::vector<int>& moving_joints) {
  Clip clip;
  clip.skeleton = CharacterClipSkeleton(character, moving_joints);
  clip.frame_rate_hz = frame_rate_hz;
  clip.values = Eigen::MatrixXd::Zero(1, clip.skeleton.channel_count());
  const EulerAxes zxy = {2, 0, 1};
  for (int j = 0; j < character.joint_count(); ++j) {
    const Joint& joint = clip.skeleton.joints[static_cast<size_t>(j)];
    if (joint.end_site) continue;
    const int parent = joint.parent;
    const Eigen::Matrix3d local =
        RestWorldRotation(character, parent).transpose() * RestWorldRotation(character, j);
    const Eigen::Vector3d euler =
        MatrixToEuler(zxy, parent < 0 ? RestWorldRotation(character, j) : local);
    const int rx = clip.skeleton.ChannelColumn(j, Channel::kZrotation);
    for (int k = 0; k < 3; ++k) clip.values(0, rx + k) = euler[k];
    const int px = clip.skeleton.ChannelColumn(j, Channel::kXposition);
    if (px >= 0) {
      for (int k = 0; k < 3; ++k) clip.values(0, px + k) = joint.offset[k];
    }
  }
  return clip;
}

Result<std::vector<JointLocalTransform>> CharacterLocalPose(const Character& character,
                                                            const Clip& clip, int frame) {
  if (clip.skeleton.joint_count() < character.joint_count()) {
    return MakeError("the clip has fewer joints than the character");
  }
  for (int j = 0; j < character.joint_count(); ++j) {
    if (clip.skeleton.joints[static_cast<size_t>(j)].name !=
        character.joints[static_cast<size_t>(j)].name) {
      return MakeError("the clip's joint " + std::to_string(j) + " '" +
                       clip.skeleton.joints[static_cast<size_t>(j)].name +
                       "' is not the character's '" +
                       character.joints[static_cast<size_t>(j)].name + "'");
    }
  }
  if (frame < 0 || frame >= clip.frame_count()) return MakeError("frame out of range");
  const FrameRef row = clip.values.row(frame);
  std::vector<JointLocalTransform> pose(character.joints.size());
  for (int j = 0; j < character.joint_count(); ++j) {
    const CharacterJoint& c = character.joints[static_cast<size_t>(j)];
    const Joint& joint = clip.skeleton.joints[static_cast<size_t>(j)];
    JointLocalTransform& out = pose[static_cast<size_t>(j)];
    out.scale = c.rest_scale;
    out.translation = c.rest_translation;
    out.rotation = c.rest_rotation;
    if (c.end_site) continue;
    const Eigen::Matrix3d rotation = JointLocalRotation(joint, row);
    const bool moving = clip.skeleton.ChannelColumn(j, Channel::kXposition) >= 0;
    const Eigen::Vector3d translation = JointLocalTranslation(joint, row);
    if (c.parent < 0) {
      // Scene space -> the root's own parent space.
      const Eigen::Matrix4d parent_inverse = character.root_parent_world.inverse();
      const Eigen::Matrix3d parent_rotation = RestWorldRotation(character, -1);
      out.rotation = Eigen::Quaterniond(parent_rotation.transpose() * rotation).normalized();
      out.translation = (parent_inverse * translation.homogeneous()).head<3>();
    } else {
      out.rotation = Eigen::Quaterniond(rotation).normalized();
      if (moving) {
        // The channel is in the parent's rotation frame with scale baked in; the node's translation
        // is in the parent's scaled frame.
        const Eigen::Matrix4d& parent_world =
            character.joints[static_cast<size_t>(c.parent)].rest_world;
        const Eigen::Matrix3d parent_rotation = RestWorldRotation(character, c.parent);
        out.translation =
            parent_world.block<3, 3>(0, 0).inverse() * (parent_rotation * translation);
      }
    }
  }
  return pose;
}

Eigen::Matrix3Xd CharacterWorldPositions(const Character& character,
                                         const std::vector<JointLocalTransform>& pose) {
  Eigen::Matrix3Xd positions(3, character.joint_count());
  std::vector<Eigen::Matrix4d> world(character.joints.size());
  for (int j = 0; j < character.joint_count(); ++j) {
    const CharacterJoint& c = character.joints[static_cast<size_t>(j)];
    const JointLocalTransform& p = pose[static_cast<size_t>(j)];
    const Eigen::Matrix4d& parent =
        c.parent < 0 ? character.root_parent_world : world[static_cast<size_t>(c.parent)];
    world[static_cast<size_t>(j)] =
        parent * retarget_internal::ComposeTrs(p.translation, p.rotation, p.scale);
    positions.col(j) = world[static_cast<size_t>(j)].block<3, 1>(0, 3);
  }
  return positions;
}

}  // namespace choros
