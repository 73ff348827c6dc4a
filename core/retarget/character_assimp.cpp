// FBX, COLLADA and the other Assimp formats: the bones of the meshes, or (a file without skinned
// meshes) the skeleton of its first animation as the assimp reader builds it.
#include <assimp/config.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <cmath>
#include <map>
#include <new>

#include "core/base/file_util.h"
#include "core/io/assimp_reader.h"
#include "core/retarget/character_assimp_scene.h"
#include "core/retarget/character_internal.h"

namespace choros::retarget_internal {

Eigen::Matrix4d AssimpToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out(r, c) = m[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
  }
  return out;
}

void CollectAssimpNodes(const aiNode* node, int parent, std::vector<const aiNode*>& nodes,
                        std::vector<int>& parent_of) {
  const int index = static_cast<int>(nodes.size());
  nodes.push_back(node);
  parent_of.push_back(parent);
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    CollectAssimpNodes(node->mChildren[c], index, nodes, parent_of);
}

Result<const aiScene*> ReadAssimpScene(Assimp::Importer& importer, const std::string& path,
                                       unsigned post_processing) {
  if (Status s = CheckRegularFile(path); !s) return s.error();
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, post_processing);
  } catch (const std::bad_alloc&) {
    return MakeFileError(path, 0, 0,
                         "out of memory while Assimp read the file (damaged or too large?)");
  } catch (const std::exception& e) {
    return MakeFileError(path, 0, 0, std::string("Assimp failed: ") + e.what());
  }
  if (scene == nullptr || scene->mRootNode == nullptr) {
    const std::string why = importer.GetErrorString();
    return MakeFileError(
        path, 0, 0,
        "Assimp cannot read the file: " + (why.empty() ? std::string("no scene") : why));
  }
  return scene;
}

namespace {

// FBX files declare centimetres per unit (GlobalSettings UnitScaleFactor, which Assimp leaves in
// the scene's metadata without applying it); 1 when absent or unusable.
double DeclaredMetresPerUnit(const aiScene& scene) {
  if (scene.mMetaData == nullptr) return 1.0;
  double centimetres = 0.0;
  float centimetres_float = 0.0f;
  if (!scene.mMetaData->Get("UnitScaleFactor", centimetres) &&
      scene.mMetaData->Get("UnitScaleFactor", centimetres_float)) {
    centimetres = centimetres_float;
  }
  return std::isfinite(centimetres) && centimetres > 0.0 ? centimetres / 100.0 : 1.0;
}

}  // namespace

Result<Character> LoadAssimpCharacter(const std::string& path) {
  Assimp::Importer importer;
  Result<const aiScene*> read = ReadAssimpScene(importer, path, 0);
  if (!read.ok()) return read.error();
  const aiScene* scene = *read;
  std::vector<const aiNode*> nodes;
  std::vector<int> parent_of;
  CollectAssimpNodes(scene->mRootNode, -1, nodes, parent_of);
  std::map<std::string, int> node_of_name;
  for (size_t n = 0; n < nodes.size(); ++n)
    node_of_name.emplace(nodes[n]->mName.C_Str(), static_cast<int>(n));

  std::vector<int> wanted;
  std::map<int, Eigen::Matrix4d> offsets;
  std::map<int, bool> weighted;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiBone* bone = mesh->mBones[b];
      auto it = node_of_name.find(bone->mName.C_Str());
      if (it == node_of_name.end()) {
        return MakeFileError(path, 0, 0,
                             std::string("bone '") + bone->mName.C_Str() + "' has no node");
      }
      wanted.push_back(it->second);
      offsets[it->second] = AssimpToEigen(bone->mOffsetMatrix);
      bool any = false;
      for (unsigned w = 0; w < bone->mNumWeights; ++w)
        any = any || bone->mWeights[w].mWeight > 0.0f;
      weighted[it->second] = weighted[it->second] || any;
    }
  }
  Character character;
  character.source_path = path;
  character.format = CharacterFormat::kAssimp;
  character.metres_per_unit = DeclaredMetresPerUnit(*scene);
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    const std::string name = scene->mAnimations[a]->mName.C_Str();
    character.clip_names.push_back(name.empty() ? "animation " + std::to_string(a) : name);
  }
  if (wanted.empty()) {
    // No skinned mesh: the animated skeleton, if there is one (mocap FBX files).
    if (scene->mNumAnimations == 0) {
      return MakeFileError(path, 0, 0, "no skeleton: the file has no mesh bones and no animation");
    }
    Result<AssimpReadResult> clip = ReadAssimpFile(path);
    if (!clip.ok()) return clip.error();
    Character skeleton = CharacterFromSkeleton(clip->clip.skeleton, path);
    skeleton.format = CharacterFormat::kAssimp;
    skeleton.metres_per_unit = character.metres_per_unit;
    skeleton.clip_names = character.clip_names;
    return skeleton;
  }
  int root = -1;
  const std::vector<int> members = TreeJointSet(parent_of, wanted, root);
  if (members.empty()) return MakeFileError(path, 0, 0, "the mesh bones do not form one tree");
  std::map<int, int> joint_of_node;
  for (size_t i = 0; i < members.size(); ++i) joint_of_node[members[i]] = static_cast<int>(i);
  for (int n = parent_of[static_cast<size_t>(root)]; n >= 0;
       n = parent_of[static_cast<size_t>(n)]) {
    character.root_parent_world =
        AssimpToEigen(nodes[static_cast<size_t>(n)]->mTransformation) * character.root_parent_world;
  }
  for (int n : members) {
    CharacterJoint joint;
    joint.name = nodes[static_cast<size_t>(n)]->mName.C_Str();
    if (joint.name.empty()) joint.name = "node" + std::to_string(n);
    joint.parent = n == root ? -1 : joint_of_node.at(parent_of[static_cast<size_t>(n)]);
    joint.source_node = n;
    DecomposeTrs(AssimpToEigen(nodes[static_cast<size_t>(n)]->mTransformation),
                 joint.rest_translation, joint.rest_rotation, joint.rest_scale);
    auto offset = offsets.find(n);
    if (offset != offsets.end()) {
      joint.in_skin = true;
      joint.inverse_bind = offset->second;
      joint.deforming = weighted[n];
    }
    character.joints.push_back(std::move(joint));
  }
  FinishRestWorld(character);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    CharacterMesh out;
    out.name = mesh->mName.C_Str();
    if (out.name.empty()) out.name = "mesh" + std::to_string(m);
    out.vertex_count = static_cast<int>(mesh->mNumVertices);
    if (mesh->mNumBones > 0) {
      out.skin = 0;
      if (character.skins.empty()) character.skins.push_back({"bones", {}});
      for (unsigned b = 0; b < mesh->mNumBones; ++b) {
        const int j = joint_of_node.at(node_of_name.at(mesh->mBones[b]->mName.C_Str()));
        std::vector<int>& list = character.skins[0].joints;
        if (std::find(list.begin(), list.end(), j) == list.end()) list.push_back(j);
      }
    }
    character.meshes.push_back(std::move(out));
  }
  return character;
}

}  // namespace choros::retarget_internal
