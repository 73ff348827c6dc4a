// SaveCharacterFbx: the character dancing as binary FBX (core/io/fbx_writer.h).
#include <cctype>
#include <filesystem>
#include <set>

#include "core/base/file_util.h"
#include "core/io/fbx_writer.h"
#include "core/io/gltf_writer.h"
#include "core/retarget/character_export.h"
#include "core/retarget/character_internal.h"
#include "core/retarget/character_mesh.h"

namespace choros {
namespace {

FbxTransform ToFbx(const JointLocalTransform& t) { return {t.translation, t.rotation, t.scale}; }

// A file name for an embedded image: its own name when it has one, with the extension of its type.
std::string ImageFileName(const CharacterImage& image, size_t index) {
  std::string stem;
  for (char c : std::filesystem::path(image.name).stem().string()) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    stem += plain ? c : '_';
  }
  if (stem.empty()) stem = "texture_" + std::to_string(index);
  return stem + (image.mime_type == "image/png" ? ".png" : ".jpg");
}

}  // namespace

Status SaveCharacterFbx(const std::string& path, const Character& character, const Clip& clip,
                        const CharacterExportOptions& options, const TaskContext& task) {
  if (Status s = options.Validate(); !s.ok()) return s;
  if (FileExtension(path) != "fbx") return MakeFileError(path, 0, 0, "this writer writes .fbx");
  if (Status s = clip.Validate(); !s.ok()) return s;
  FbxScene scene;
  scene.root_name = std::filesystem::path(character.source_path).stem().string();
  if (scene.root_name.empty()) scene.root_name = "Armature";
  scene.animation_name = options.animation_name;
  scene.frame_rate_hz = clip.frame_rate_hz;
  scene.metres_per_unit = character.format == CharacterFormat::kBvh
                              ? GuessMetresPerUnit(clip.skeleton)
                              : character.metres_per_unit;
  // What sits above the root (glTF matrix nodes, FBX axis nodes) is the Null's transform.
  retarget_internal::DecomposeTrs(character.root_parent_world, scene.root_transform.translation,
                                  scene.root_transform.rotation, scene.root_transform.scale);
  const Eigen::Matrix4d recomposed = retarget_internal::ComposeTrs(
      scene.root_transform.translation, scene.root_transform.rotation, scene.root_transform.scale);
  if (!recomposed.isApprox(character.root_parent_world, 1e-9)) {
    return MakeFileError(character.source_path, 0, 0,
                         "the transform above the character's root is sheared, which FBX "
                         "translation, rotation and scale cannot hold");
  }

  // Bones: the character's joints without End Sites, in order.
  std::vector<int> bone_of(character.joints.size(), -1);
  std::vector<int> joint_of;
  std::set<std::string> names{scene.root_name};
  for (int j = 0; j < character.joint_count(); ++j) {
    const CharacterJoint& joint = character.joints[static_cast<size_t>(j)];
    if (joint.end_site) continue;
    if (!names.insert(joint.name).second) {
      return MakeFileError(character.source_path, 0, 0,
                           "two joints (or a joint and the file's name) are called '" + joint.name +
                               "'; FBX bones need unique names");
    }
    FbxBone bone;
    bone.name = joint.name;
    bone.parent = joint.parent < 0 ? -1 : bone_of[static_cast<size_t>(joint.parent)];
    bone.rest = {joint.rest_translation, joint.rest_rotation, joint.rest_scale};
    bone_of[static_cast<size_t>(j)] = static_cast<int>(scene.bones.size());
    joint_of.push_back(j);
    scene.bones.push_back(std::move(bone));
    // Where the skin was bound: the inverse of the inverse bind matrix (scene space).
    scene.bind_world.push_back(joint.in_skin ? Eigen::Matrix4d(joint.inverse_bind.inverse())
                                             : joint.rest_world);
  }

  scene.frames.resize(static_cast<size_t>(clip.frame_count()));
  for (int f = 0; f < clip.frame_count(); ++f) {
    if (f % 256 == 0 && task.Cancelled()) return CancelledError();
    Result<std::vector<JointLocalTransform>> pose = CharacterLocalPose(character, clip, f);
    if (!pose.ok()) return pose.error();
    std::vector<FbxTransform>& frame = scene.frames[static_cast<size_t>(f)];
    frame.reserve(joint_of.size());
    for (int j : joint_of) frame.push_back(ToFbx((*pose)[static_cast<size_t>(j)]));
  }

  // Meshes: the skinned and bone-attached primitives (LoadCharacterMesh) of a character that has
  // them; a BVH skeleton or a mocap FBX's skeleton is written as its skeleton.
  if (character.has_skinned_mesh()) {
    Result<CharacterMeshData> data = LoadCharacterMesh(character);
    if (!data.ok()) return data.error();
    for (const CharacterPrimitive& primitive : data->primitives) {
      FbxMesh mesh;
      mesh.name = primitive.name;
      mesh.positions = primitive.positions;
      mesh.normals = primitive.normals;
      mesh.texcoords = primitive.texcoords;
      mesh.indices = primitive.indices;
      mesh.weights = primitive.weights;
      mesh.base_color = primitive.base_color;
      mesh.joints.reserve(primitive.joints.size());
      for (size_t v = 0; v < primitive.joints.size(); ++v) {
        std::array<int, 4> bones{};
        for (size_t k = 0; k < 4; ++k) {
          const int bone = bone_of[static_cast<size_t>(primitive.joints[v][k])];
          if (bone < 0 && primitive.weights[v][static_cast<Eigen::Index>(k)] > 0.0f) {
            return MakeFileError(character.source_path, 0, 0,
                                 "mesh '" + primitive.name + "' is weighted to an End Site");
          }
          bones[k] = std::max(bone, 0);
        }
        mesh.joints.push_back(bones);
      }
      if (primitive.texture >= 0 && primitive.texture < static_cast<int>(data->images.size()) &&
          !mesh.texcoords.empty()) {
        const CharacterImage& image = data->images[static_cast<size_t>(primitive.texture)];
        mesh.texture_file = ImageFileName(image, static_cast<size_t>(primitive.texture));
        mesh.texture_bytes.assign(image.bytes.begin(), image.bytes.end());
      }
      scene.meshes.push_back(std::move(mesh));
    }
  }
  return WriteFbxFile(path, scene, task);
}

}  // namespace choros
