// Character: a rigged target for retargeting, loaded with or without clips of its own.
//
// What a Character holds (Character::Validate checks the rules):
//  - joints: the joint hierarchy, joints[0] the root, every parent preceding its children. For
//    glTF/GLB the joints are the nodes of every skin plus the nodes between them and their lowest
//    common ancestor (which becomes the root); FBX/DAE likewise from the bones of Assimp's meshes;
//    for a BVH skeleton, every joint (End Sites as end_site joints).
//  - Each joint keeps its rest pose as in the file: the local translation, rotation and scale
//    relative to its parent (glTF rest rotations are generally not identity), and rest_world, its
//    transform in scene space. Scene space is the file's world: what sits above the root (glTF
//    `matrix` nodes such as CesiumMan's Z_UP and Armature, FBX axis nodes) is root_parent_world.
//  - in_skin: the joint is listed by a skin (glTF) or is a mesh bone (Assimp); inverse_bind is the
//    skin's inverse bind matrix (identity when none). deforming: some vertex carries a weight > 0
//    for it. IK targets and control bones (KayKit's kneeIK.l, control-heel-roll.l, ...) are in the
//    skin but deform nothing, so they are not deforming and retargeting leaves them at rest.
//  - meshes, skins and clip names are listed for `choros-cli info`; source_path lets an exporter
//    copy the mesh, materials and textures from the original file.
//
// Clips on a character (what retargeting produces; CharacterClipSkeleton builds the skeleton):
//  - Joint j of the clip's skeleton is joint j of the character (same name and parent); End Sites
//    are appended after the character's joints, one per leaf that is not already an End Site.
//  - Offsets are the rest-pose vectors from parent to joint in the parent's world-rotation frame
//    (rest translations with the ancestors' scale baked in), in the file's units.
//  - Root: channels Xposition Yposition Zposition Zrotation Xrotation Yrotation hold its position
//    and rotation in *scene space* (root_parent_world baked in), so forward kinematics of the clip
//    gives scene-space joint positions directly (glTF: +Y up, metres).
//  - Every other joint: Zrotation Xrotation Yrotation = its local rotation relative to its parent,
//    the same quantity as a glTF node's `rotation` (at rest it equals rest_rotation); a joint that
//    moves relative to its parent (hips below a floor-level root) also has Xposition Yposition
//    Zposition, its local translation in the parent's frame with scale baked in like the offset.
//  - CharacterLocalPose turns one frame back into per-joint local TRS for the file's own nodes:
//    for the root it removes root_parent_world again; scales stay the rest scales.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"

namespace choros {

enum class CharacterFormat { kGltf, kAssimp, kBvh };

struct CharacterJoint {
  std::string name;
  int parent = -1;  // index into Character::joints; -1 for the root
  Eigen::Vector3d rest_translation = Eigen::Vector3d::Zero();         // local, file units
  Eigen::Quaterniond rest_rotation = Eigen::Quaterniond::Identity();  // local
  Eigen::Vector3d rest_scale = Eigen::Vector3d::Ones();               // local
  Eigen::Matrix4d rest_world = Eigen::Matrix4d::Identity();           // scene space
  Eigen::Matrix4d inverse_bind = Eigen::Matrix4d::Identity();
  bool in_skin = false;
  bool deforming = false;
  bool end_site = false;  // BVH End Site (no channels, never mapped)
  int source_node = -1;   // glTF node index or Assimp node order; -1 for BVH joints
};

struct CharacterMesh {
  std::string name;
  int vertex_count = 0;
  int skin = -1;  // index into Character::skins; -1 when not skinned
};

struct CharacterSkin {
  std::string name;
  std::vector<int> joints;  // character joint indices in the skin's own order
};

struct Character {
  std::string source_path;
  CharacterFormat format = CharacterFormat::kGltf;
  std::vector<CharacterJoint> joints;
  Eigen::Matrix4d root_parent_world = Eigen::Matrix4d::Identity();
  std::vector<CharacterMesh> meshes;
  std::vector<CharacterSkin> skins;
  std::vector<std::string> clip_names;  // the file's own animations
  int up_axis = 1;  // of scene space: glTF, FBX/DAE through Assimp and BVH are +Y up
  // Metres per scene unit as the file declares it: 1 for glTF, an FBX file's UnitScaleFactor / 100
  // (Assimp keeps FBX coordinates in file units; it scales COLLADA to metres itself), 1 for BVH.
  double metres_per_unit = 1.0;

  [[nodiscard]] int joint_count() const { return static_cast<int>(joints.size()); }
  [[nodiscard]] int FindJoint(std::string_view name) const;  // -1 when absent
  [[nodiscard]] int deforming_joint_count() const;
  // True when the file holds a mesh skinned to the joints, which the exporters carry: a glTF/GLB
  // character, or an FBX/DAE one with a skin. A BVH skeleton, or a mocap FBX loaded as the
  // skeleton of its animation, has none and is written as its skeleton.
  [[nodiscard]] bool has_skinned_mesh() const;
  // Scene-space rest position of a joint.
  [[nodiscard]] Eigen::Vector3d RestPosition(int joint) const;
  [[nodiscard]] Status Validate() const;
};

// Loads a character from .glb/.gltf (tinygltf), .fbx/.dae and the other Assimp formats, or .bvh.
// Errors name the file: unreadable, no skeleton (no skin and no animated hierarchy), a joint
// hierarchy that is not a tree below one root.
Result<Character> LoadCharacter(const std::string& path);

// A character from a clip's skeleton (BVH targets): rest = offsets with identity rotations.
Character CharacterFromSkeleton(const Skeleton& skeleton, std::string source_path);

// The skeleton of clips on this character (layout in the header comment). `moving_joints` get
// position channels besides the root (e.g. the hips below a floor-level root).
Skeleton CharacterClipSkeleton(const Character& character,
                               const std::vector<int>& moving_joints = {});

// One frame holding the rest pose, on CharacterClipSkeleton(character, moving_joints).
Clip CharacterRestClip(const Character& character, double frame_rate_hz,
                       const std::vector<int>& moving_joints = {});

// Local TRS of every character joint for one frame of a clip on CharacterClipSkeleton: what an
// exporter writes into the file's own nodes.
struct JointLocalTransform {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};
Result<std::vector<JointLocalTransform>> CharacterLocalPose(const Character& character,
                                                            const Clip& clip, int frame);

// Scene-space world positions of the character's joints for one local pose (3 x joints).
Eigen::Matrix3Xd CharacterWorldPositions(const Character& character,
                                         const std::vector<JointLocalTransform>& pose);

}  // namespace choros
