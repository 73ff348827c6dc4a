// LoadCharacterMesh for FBX, COLLADA and the other formats read through Assimp.
//
// Assimp's skinning convention matches ours: a vertex v of a mesh is at
//   sum_b w_b * global(bone b) * mOffsetMatrix_b * v
// in scene space, and character_assimp.cpp stores mOffsetMatrix as the joint's inverse_bind. When
// several meshes share a bone, the joint keeps one mesh's offset; the vertices of a mesh whose
// offsets differ by one common transform (a mesh node moved since binding) are mapped by it.
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/LU>
#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/base/file_util.h"
#include "core/retarget/character_assimp_scene.h"
#include "core/retarget/character_internal.h"
#include "core/retarget/character_mesh.h"

namespace choros::retarget_internal {
namespace {

// The MIME type of PNG or JPEG bytes; empty for anything else.
std::string ImageMimeType(const std::vector<unsigned char>& bytes) {
  if (bytes.size() >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' &&
      bytes[3] == 'G') {
    return "image/png";
  }
  if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) {
    return "image/jpeg";
  }
  return {};
}

struct AssimpMeshContext {
  const aiScene& scene;
  const Character& character;
  const std::string& path;
  std::map<std::string, int> joint_of_name;
  std::map<std::string, int> image_of_texture;  // texture path -> CharacterMeshData::images
};

// The encoded image a material's texture path names: embedded ("*N" or an embedded file name) or a
// file beside the model (as written, or its file name alone).
std::vector<unsigned char> TextureBytes(const AssimpMeshContext& context, const std::string& uri,
                                        std::string& why_not) {
  if (const aiTexture* embedded = context.scene.GetEmbeddedTexture(uri.c_str())) {
    if (embedded->mHeight != 0 || embedded->pcData == nullptr) {
      why_not = "it is embedded as raw texels, not as a PNG or JPEG file";
      return {};
    }
    const auto* begin = reinterpret_cast<const unsigned char*>(embedded->pcData);
    return std::vector<unsigned char>(begin, begin + embedded->mWidth);
  }
  if (!uri.empty() && uri[0] == '*') {
    why_not = "the file has no embedded texture " + uri;
    return {};
  }
  std::string relative = uri;
  std::replace(relative.begin(), relative.end(), '\\', '/');
  const std::filesystem::path folder = std::filesystem::path(context.path).parent_path();
  for (const std::filesystem::path& candidate :
       {folder / relative, folder / std::filesystem::path(relative).filename()}) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(candidate, error)) continue;
    Result<std::string> bytes = ReadFileBytes(candidate.string());
    if (bytes.ok()) return std::vector<unsigned char>(bytes->begin(), bytes->end());
  }
  why_not = "the image file '" + uri + "' is not beside the model";
  return {};
}

// Base colour factor (glTF's base colour, else the diffuse colour and opacity) and the base colour
// or diffuse texture.
void ReadAssimpMaterial(AssimpMeshContext& context, const aiMesh& mesh, CharacterMeshData& data,
                        CharacterPrimitive& out) {
  if (mesh.mMaterialIndex >= context.scene.mNumMaterials) return;
  const aiMaterial& material = *context.scene.mMaterials[mesh.mMaterialIndex];
  aiColor4D color;
  if (material.Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS) {
    out.base_color = Eigen::Vector4f(color.r, color.g, color.b, color.a);
  } else if (material.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
    float opacity = 1.0f;
    if (material.Get(AI_MATKEY_OPACITY, opacity) != AI_SUCCESS) opacity = 1.0f;
    out.base_color = Eigen::Vector4f(color.r, color.g, color.b, opacity);
  }
  if (out.texcoords.empty()) return;
  aiString texture;
  bool found = false;
  for (aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}) {
    if (material.GetTextureCount(type) > 0 &&
        material.GetTexture(type, 0, &texture) == AI_SUCCESS && texture.length > 0) {
      found = true;
      break;
    }
  }
  if (!found) return;
  const std::string uri = texture.C_Str();
  auto known = context.image_of_texture.find(uri);
  if (known != context.image_of_texture.end()) {
    out.texture = known->second;
    return;
  }
  std::string why_not;
  CharacterImage image;
  image.bytes = TextureBytes(context, uri, why_not);
  if (!image.bytes.empty()) {
    image.mime_type = ImageMimeType(image.bytes);
    if (image.mime_type.empty()) why_not = "'" + uri + "' is neither PNG nor JPEG";
  }
  if (image.mime_type.empty()) {
    data.notes.push_back("the base colour image of '" + out.name + "' could not be read (" +
                         why_not + "); drawn untextured");
    context.image_of_texture[uri] = -1;
    return;
  }
  image.name = std::filesystem::path(uri).stem().string();
  out.texture = static_cast<int>(data.images.size());
  context.image_of_texture[uri] = out.texture;
  data.images.push_back(std::move(image));
}

// The skin of one mesh: up to four weights per vertex; vertices without any weight hang rigidly
// from `rigid_joint` (the mesh node's nearest joint).
Status ReadAssimpWeights(const AssimpMeshContext& context, const aiMesh& mesh,
                         const std::vector<int>& vertex_of, int rigid_joint,
                         const Eigen::Matrix4d& node_world, CharacterPrimitive& out) {
  const size_t vertices = out.positions.size();
  std::vector<std::vector<std::pair<double, int>>> influences(vertices);
  Eigen::Matrix4d rebind = Eigen::Matrix4d::Identity();
  for (unsigned b = 0; b < mesh.mNumBones; ++b) {
    const aiBone& bone = *mesh.mBones[b];
    const auto joint = context.joint_of_name.find(bone.mName.C_Str());
    if (joint == context.joint_of_name.end()) {
      return MakeFileError(context.path, 0, 0,
                           "mesh '" + out.name + "' is weighted to bone '" + bone.mName.C_Str() +
                               "', which is not a joint of the character");
    }
    // inverse_bind^-1 * offset maps this mesh's vertices into the joint's bind space.
    const CharacterJoint& bound = context.character.joints[static_cast<size_t>(joint->second)];
    const Eigen::Matrix4d to_joint =
        bound.inverse_bind.inverse() * AssimpToEigen(bone.mOffsetMatrix);
    if (b == 0) {
      rebind = to_joint;
    } else if ((to_joint - rebind).cwiseAbs().maxCoeff() >
               1e-5 * std::max(1.0, rebind.cwiseAbs().maxCoeff())) {
      return MakeFileError(context.path, 0, 0,
                           "mesh '" + out.name + "' binds bone '" + bone.mName.C_Str() +
                               "' in another pose than its other bones and meshes do");
    }
    for (unsigned w = 0; w < bone.mNumWeights; ++w) {
      const aiVertexWeight& weight = bone.mWeights[w];
      if (weight.mVertexId >= mesh.mNumVertices) {
        return MakeFileError(context.path, 0, 0,
                             "mesh '" + out.name + "': bone '" + bone.mName.C_Str() +
                                 "' weighs vertex " + std::to_string(weight.mVertexId) +
                                 " beyond its " + std::to_string(mesh.mNumVertices));
      }
      if (!(weight.mWeight > 0.0f)) continue;
      const int v = vertex_of[weight.mVertexId];
      if (v >= 0) influences[static_cast<size_t>(v)].push_back({weight.mWeight, joint->second});
    }
  }
  out.joints.assign(vertices, {0, 0, 0, 0});
  out.weights.assign(vertices, Eigen::Vector4f::Zero());
  std::vector<char> unweighted(vertices, 0);
  const Eigen::Matrix3d normal_rebind = rebind.block<3, 3>(0, 0).inverse().transpose();
  for (size_t v = 0; v < vertices; ++v) {
    if (!KeepFourLargest(influences[v], out.joints[v], out.weights[v])) {
      unweighted[v] = 1;
      continue;
    }
    out.positions[v] =
        (rebind * out.positions[v].cast<double>().homogeneous()).head<3>().cast<float>();
    out.normals[v] = (normal_rebind * out.normals[v].cast<double>()).normalized().cast<float>();
  }
  if (std::find(unweighted.begin(), unweighted.end(), 1) != unweighted.end()) {
    AttachRigidly(context.character, rigid_joint, node_world, unweighted, out);
  }
  return Status::Ok();
}

// One aiMesh of a node: its triangles (points and lines are dropped), normals (computed when the
// file has none), first UV set (flipped to glTF's v-down), skin or rigid attachment, material.
Status ReadAssimpMesh(AssimpMeshContext& context, const aiMesh& mesh, int rigid_joint,
                      const Eigen::Matrix4d& node_world, CharacterMeshData& data,
                      CharacterPrimitive& out) {
  // Only vertices used by triangles are kept (renumbered in order).
  std::vector<int> vertex_of(mesh.mNumVertices, -1);
  std::vector<unsigned> used;
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;
    for (unsigned k = 0; k < 3; ++k) {
      const unsigned i = face.mIndices[k];
      if (i >= mesh.mNumVertices) {
        return MakeFileError(context.path, 0, 0,
                             "mesh '" + out.name + "' has index " + std::to_string(i) +
                                 " beyond its " + std::to_string(mesh.mNumVertices) + " vertices");
      }
      if (vertex_of[i] < 0) {
        vertex_of[i] = static_cast<int>(used.size());
        used.push_back(i);
      }
      out.indices.push_back(static_cast<std::uint32_t>(vertex_of[i]));
    }
  }
  for (unsigned i : used) {
    const aiVector3D& p = mesh.mVertices[i];
    const Eigen::Vector3f position(p.x, p.y, p.z);
    if (!position.allFinite()) {
      return MakeFileError(context.path, 0, 0,
                           "mesh '" + out.name + "': vertex " + std::to_string(i) +
                               " has a position that is not finite");
    }
    out.positions.push_back(position);
    if (mesh.HasTextureCoords(0)) {
      const aiVector3D& uv = mesh.mTextureCoords[0][i];
      out.texcoords.emplace_back(uv.x, 1.0f - uv.y);
    }
  }
  if (mesh.HasNormals()) {
    for (unsigned i : used) {
      const Eigen::Vector3f n(mesh.mNormals[i].x, mesh.mNormals[i].y, mesh.mNormals[i].z);
      out.normals.push_back(n.allFinite() && n.norm() > 0.0f ? Eigen::Vector3f(n.normalized())
                                                             : Eigen::Vector3f::UnitY());
    }
  } else {
    out.normals = ComputeVertexNormals(out.positions, out.indices);
  }
  out.node_world = node_world;
  if (mesh.mNumBones > 0) {
    if (Status s = ReadAssimpWeights(context, mesh, vertex_of, rigid_joint, node_world, out); !s)
      return s;
  } else {
    AttachRigidly(context.character, rigid_joint, node_world,
                  std::vector<char>(out.positions.size(), 1), out);
    out.rigid = true;
  }
  ReadAssimpMaterial(context, mesh, data, out);
  return Status::Ok();
}

}  // namespace

Result<CharacterMeshData> LoadAssimpCharacterMesh(const Character& character) {
  const std::string& path = character.source_path;
  if (!character.has_skinned_mesh()) {
    // A skeleton read from the file's animation (mocap FBX): its joints are not mesh bones.
    return MakeFileError(path, 0, 0,
                         "no skinned mesh: the character is the skeleton of the file's animation");
  }
  Assimp::Importer importer;
  Result<const aiScene*> read =
      ReadAssimpScene(importer, path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!read.ok()) return read.error();
  const aiScene& scene = **read;
  std::vector<const aiNode*> nodes;
  std::vector<int> parent_of;
  CollectAssimpNodes(scene.mRootNode, -1, nodes, parent_of);
  AssimpMeshContext context{scene, character, path, {}, {}};
  std::vector<int> joint_of_node(nodes.size(), -1);
  for (int j = 0; j < character.joint_count(); ++j) {
    const CharacterJoint& joint = character.joints[static_cast<size_t>(j)];
    const int n = joint.source_node;
    const bool named = n >= 0 && n < static_cast<int>(nodes.size()) &&
                       (nodes[static_cast<size_t>(n)]->mName.C_Str() == joint.name ||
                        joint.name == "node" + std::to_string(n));
    if (!named) {
      return MakeFileError(
          path, 0, 0,
          "joint '" + joint.name +
              "' does not name a node of the file (was it loaded from another file?)");
    }
    joint_of_node[static_cast<size_t>(n)] = j;
    context.joint_of_name[joint.name] = j;
  }
  // Scene transforms at rest, and the nearest joint at or above every node.
  std::vector<Eigen::Matrix4d> world(nodes.size());
  std::vector<int> nearest_joint(nodes.size(), -1);
  for (size_t n = 0; n < nodes.size(); ++n) {
    const int parent = parent_of[n];
    const Eigen::Matrix4d local = AssimpToEigen(nodes[n]->mTransformation);
    world[n] = parent < 0 ? local : Eigen::Matrix4d(world[static_cast<size_t>(parent)] * local);
    nearest_joint[n] = joint_of_node[n] >= 0
                           ? joint_of_node[n]
                           : (parent < 0 ? -1 : nearest_joint[static_cast<size_t>(parent)]);
  }
  CharacterMeshData data;
  for (size_t n = 0; n < nodes.size(); ++n) {
    const aiNode& node = *nodes[n];
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
      if (node.mMeshes[k] >= scene.mNumMeshes) {
        return MakeFileError(path, 0, 0,
                             std::string("node '") + node.mName.C_Str() + "' names mesh " +
                                 std::to_string(node.mMeshes[k]) + ", which does not exist");
      }
      const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
      CharacterPrimitive out;
      std::string name = node.mName.C_Str();
      if (name.empty()) name = mesh.mName.C_Str();
      if (name.empty()) name = "mesh" + std::to_string(node.mMeshes[k]);
      out.name = node.mNumMeshes > 1 ? name + "#" + std::to_string(k) : name;
      if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) {
        data.notes.push_back("mesh '" + out.name + "' has no triangles; it is not drawn");
        continue;
      }
      // Unweighted vertices (or a mesh without bones) follow the mesh node's nearest joint; a
      // skinned mesh outside the skeleton falls back to the root joint.
      int rigid_joint = nearest_joint[n];
      if (rigid_joint < 0 && mesh.mNumBones > 0) rigid_joint = 0;
      if (rigid_joint < 0) {
        data.notes.push_back("mesh '" + out.name +
                             "' is neither skinned nor below a joint; it is not drawn");
        continue;
      }
      if (Status s = ReadAssimpMesh(context, mesh, rigid_joint, world[n], data, out); !s) {
        return s.error();
      }
      data.primitives.push_back(std::move(out));
    }
  }
  return data;  // LoadCharacterMesh refuses an empty one
}

}  // namespace choros::retarget_internal
