// Character geometry from glTF/GLB through tinygltf (the implementation is compiled in
// core/io/gltf_writer.cpp; the same configuration, images are kept encoded).
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "core/retarget/character_mesh.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "core/base/file_util.h"
#include "core/retarget/character_internal.h"

namespace choros {
namespace {

// Reads one vertex attribute or index accessor of a primitive (ReadGltfAccessor), naming what it
// is in errors: "POSITION of mesh 'Knight_Body' (accessor 9: reads past the end of its buffer)".
class AccessorReader {
 public:
  AccessorReader(const tinygltf::Model& model, const std::string& path)
      : model_(model), path_(path) {}

  Status Read(int index, int components, const std::string& what, std::vector<double>& out) const {
    Status read = retarget_internal::ReadGltfAccessor(model_, index, components, out, path_);
    if (read.ok()) return read;
    return MakeFileError(path_, 0, 0, what + " (" + read.error().message + ")");
  }

 private:
  const tinygltf::Model& model_;
  const std::string& path_;
};

struct MeshContext {
  const tinygltf::Model& model;
  const Character& character;
  const std::string& path;
  AccessorReader reader;
  std::map<int, int> joint_of_node;
  std::map<int, int> image_of_texture;  // glTF texture index -> CharacterMeshData::images
};

void ReadMaterial(MeshContext& context, const tinygltf::Primitive& primitive,
                  CharacterMeshData& data, CharacterPrimitive& out) {
  if (primitive.material < 0 ||
      primitive.material >= static_cast<int>(context.model.materials.size())) {
    return;
  }
  const tinygltf::PbrMetallicRoughness& pbr =
      context.model.materials[static_cast<size_t>(primitive.material)].pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() == 4) {
    for (int k = 0; k < 4; ++k)
      out.base_color[k] = static_cast<float>(pbr.baseColorFactor[static_cast<size_t>(k)]);
  }
  const int texture = pbr.baseColorTexture.index;
  if (texture < 0 || texture >= static_cast<int>(context.model.textures.size()) ||
      out.texcoords.empty() || pbr.baseColorTexture.texCoord != 0) {
    return;
  }
  auto known = context.image_of_texture.find(texture);
  if (known != context.image_of_texture.end()) {
    out.texture = known->second;
    return;
  }
  const int source = context.model.textures[static_cast<size_t>(texture)].source;
  if (source < 0 || source >= static_cast<int>(context.model.images.size())) return;
  const tinygltf::Image& image = context.model.images[static_cast<size_t>(source)];
  CharacterImage encoded;
  encoded.name = image.name;
  encoded.mime_type = image.mimeType;
  if (image.bufferView >= 0 &&
      image.bufferView < static_cast<int>(context.model.bufferViews.size())) {
    const tinygltf::BufferView& view =
        context.model.bufferViews[static_cast<size_t>(image.bufferView)];
    if (view.buffer >= 0 && view.buffer < static_cast<int>(context.model.buffers.size())) {
      const std::vector<unsigned char>& bytes =
          context.model.buffers[static_cast<size_t>(view.buffer)].data;
      if (view.byteOffset + view.byteLength <= bytes.size()) {
        encoded.bytes.assign(
            bytes.begin() + static_cast<std::ptrdiff_t>(view.byteOffset),
            bytes.begin() + static_cast<std::ptrdiff_t>(view.byteOffset + view.byteLength));
      }
    }
  } else {
    encoded.bytes = image.image;  // a data: URI or an external file, as tinygltf read it
  }
  if (encoded.bytes.empty()) {
    data.notes.push_back("the base colour image of '" + out.name +
                         "' could not be read; drawn untextured");
    return;
  }
  out.texture = static_cast<int>(data.images.size());
  context.image_of_texture[texture] = out.texture;
  data.images.push_back(std::move(encoded));
}

// The skin weights of one primitive: every JOINTS_n/WEIGHTS_n set, the four largest per vertex.
Status ReadWeights(MeshContext& context, const tinygltf::Primitive& primitive,
                   const tinygltf::Skin& skin, CharacterPrimitive& out) {
  const size_t vertices = out.positions.size();
  std::vector<std::vector<std::pair<double, int>>> influences(vertices);
  for (int set = 0;; ++set) {
    const auto joints_attr = primitive.attributes.find("JOINTS_" + std::to_string(set));
    const auto weights_attr = primitive.attributes.find("WEIGHTS_" + std::to_string(set));
    if (joints_attr == primitive.attributes.end() || weights_attr == primitive.attributes.end()) {
      if (set == 0) {
        return MakeFileError(context.path, 0, 0,
                             "mesh '" + out.name + "' is skinned but has no JOINTS_0/WEIGHTS_0");
      }
      break;
    }
    std::vector<double> ids;
    std::vector<double> weights;
    const std::string suffix = "_" + std::to_string(set) + " of mesh '" + out.name + "'";
    if (Status s = context.reader.Read(joints_attr->second, 4, "JOINTS" + suffix, ids); !s)
      return s;
    if (Status s = context.reader.Read(weights_attr->second, 4, "WEIGHTS" + suffix, weights); !s)
      return s;
    if (ids.size() != vertices * 4 || weights.size() != vertices * 4) {
      return MakeFileError(context.path, 0, 0,
                           "mesh '" + out.name + "': JOINTS" + suffix.substr(0, 2) + " or WEIGHTS" +
                               suffix.substr(0, 2) + " does not have one element per vertex");
    }
    for (size_t i = 0; i < ids.size(); ++i) {
      if (weights[i] <= 0.0) continue;
      const double id = ids[i];
      if (id < 0 || id >= static_cast<double>(skin.joints.size())) {
        return MakeFileError(context.path, 0, 0,
                             "mesh '" + out.name + "' weights joint " +
                                 std::to_string(static_cast<long long>(id)) +
                                 ", beyond its skin's " + std::to_string(skin.joints.size()));
      }
      const int node = skin.joints[static_cast<size_t>(id)];
      const auto joint = context.joint_of_node.find(node);
      if (joint == context.joint_of_node.end()) {
        return MakeFileError(context.path, 0, 0,
                             "mesh '" + out.name + "' weights node " + std::to_string(node) +
                                 ", which is not a joint of the character");
      }
      influences[i / 4].push_back({weights[i], joint->second});
    }
  }
  out.joints.assign(vertices, {0, 0, 0, 0});
  out.weights.assign(vertices, Eigen::Vector4f::Zero());
  for (size_t v = 0; v < vertices; ++v) {
    if (!retarget_internal::KeepFourLargest(influences[v], out.joints[v], out.weights[v])) {
      return MakeFileError(
          context.path, 0, 0,
          "mesh '" + out.name + "': vertex " + std::to_string(v) + " has no joint weight");
    }
  }
  return Status::Ok();
}

// One triangle primitive: geometry, weights or the rigid attachment to `rigid_joint`, material.
Status ReadPrimitive(MeshContext& context, const tinygltf::Primitive& primitive,
                     const tinygltf::Skin* skin, int rigid_joint, const Eigen::Matrix4d& node_world,
                     CharacterMeshData& data, CharacterPrimitive& out) {
  const auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end()) {
    return MakeFileError(context.path, 0, 0, "mesh '" + out.name + "' has no POSITION");
  }
  std::vector<double> values;
  if (Status s =
          context.reader.Read(position->second, 3, "POSITION of mesh '" + out.name + "'", values);
      !s) {
    return s;
  }
  const size_t vertices = values.size() / 3;
  for (size_t v = 0; v < vertices; ++v) {
    out.positions.emplace_back(static_cast<float>(values[3 * v]),
                               static_cast<float>(values[3 * v + 1]),
                               static_cast<float>(values[3 * v + 2]));
  }
  if (primitive.indices >= 0) {
    if (Status s =
            context.reader.Read(primitive.indices, 1, "indices of mesh '" + out.name + "'", values);
        !s) {
      return s;
    }
    for (double i : values) {
      if (i < 0 || i >= static_cast<double>(vertices)) {
        return MakeFileError(context.path, 0, 0,
                             "mesh '" + out.name + "' has index " +
                                 std::to_string(static_cast<long long>(i)) + " beyond its " +
                                 std::to_string(vertices) + " vertices");
      }
      out.indices.push_back(static_cast<std::uint32_t>(i));
    }
  } else {
    out.indices.resize(vertices);
    std::iota(out.indices.begin(), out.indices.end(), 0u);
  }
  if (out.indices.size() % 3 != 0) {
    return MakeFileError(context.path, 0, 0,
                         "mesh '" + out.name + "' has an index count that is not a multiple of 3");
  }
  const auto normal = primitive.attributes.find("NORMAL");
  if (normal != primitive.attributes.end()) {
    if (Status s =
            context.reader.Read(normal->second, 3, "NORMAL of mesh '" + out.name + "'", values);
        !s) {
      return s;
    }
    if (values.size() != vertices * 3) {
      return MakeFileError(context.path, 0, 0,
                           "mesh '" + out.name + "': NORMAL does not have one element per vertex");
    }
    for (size_t v = 0; v < vertices; ++v) {
      Eigen::Vector3f n(static_cast<float>(values[3 * v]), static_cast<float>(values[3 * v + 1]),
                        static_cast<float>(values[3 * v + 2]));
      out.normals.push_back(n.norm() > 0.0f ? Eigen::Vector3f(n.normalized())
                                            : Eigen::Vector3f::UnitY());
    }
  } else {
    out.normals = retarget_internal::ComputeVertexNormals(out.positions, out.indices);
  }
  const auto texcoord = primitive.attributes.find("TEXCOORD_0");
  if (texcoord != primitive.attributes.end()) {
    if (Status s = context.reader.Read(texcoord->second, 2, "TEXCOORD_0 of mesh '" + out.name + "'",
                                       values);
        !s) {
      return s;
    }
    if (values.size() == vertices * 2) {
      for (size_t v = 0; v < vertices; ++v) {
        out.texcoords.emplace_back(static_cast<float>(values[2 * v]),
                                   static_cast<float>(values[2 * v + 1]));
      }
    }
  }
  out.node_world = node_world;
  if (skin != nullptr) {
    if (Status s = ReadWeights(context, primitive, *skin, out); !s) return s;
  } else {
    std::vector<char> all(vertices, 1);
    retarget_internal::AttachRigidly(context.character, rigid_joint, node_world, all, out);
    out.rigid = true;
  }
  ReadMaterial(context, primitive, data, out);
  return Status::Ok();
}

}  // namespace

namespace retarget_internal {

std::vector<Eigen::Vector3f> ComputeVertexNormals(const std::vector<Eigen::Vector3f>& positions,
                                                  const std::vector<std::uint32_t>& indices) {
  std::vector<Eigen::Vector3f> normals(positions.size(), Eigen::Vector3f::Zero());
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Eigen::Vector3f& a = positions[indices[t]];
    const Eigen::Vector3f n = (positions[indices[t + 1]] - a).cross(positions[indices[t + 2]] - a);
    for (size_t k = 0; k < 3; ++k) normals[indices[t + k]] += n;
  }
  for (Eigen::Vector3f& n : normals) {
    const float length = n.norm();
    n = length > 0.0f ? Eigen::Vector3f(n / length) : Eigen::Vector3f::UnitY();
  }
  return normals;
}

bool KeepFourLargest(std::vector<std::pair<double, int>>& influences, std::array<int, 4>& joints,
                     Eigen::Vector4f& weights) {
  std::sort(influences.begin(), influences.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  if (influences.size() > 4) influences.resize(4);
  double sum = 0.0;
  for (const auto& [w, j] : influences) sum += w;
  if (!(sum > 0.0)) return false;
  joints = {0, 0, 0, 0};
  weights.setZero();
  for (size_t k = 0; k < influences.size(); ++k) {
    joints[k] = influences[k].second;
    weights[static_cast<Eigen::Index>(k)] = static_cast<float>(influences[k].first / sum);
  }
  return true;
}

void AttachRigidly(const Character& character, int joint, const Eigen::Matrix4d& node_world,
                   const std::vector<char>& selected, CharacterPrimitive& primitive) {
  // Bind-space positions B v with rest_world * inverse_bind * B = node_world.
  const CharacterJoint& attached = character.joints[static_cast<size_t>(joint)];
  const Eigen::Matrix4d to_bind =
      attached.inverse_bind.inverse() * attached.rest_world.inverse() * node_world;
  const Eigen::Matrix3d normal_matrix = to_bind.block<3, 3>(0, 0).inverse().transpose();
  const size_t vertices = primitive.positions.size();
  primitive.joints.resize(vertices, {0, 0, 0, 0});
  primitive.weights.resize(vertices, Eigen::Vector4f::Zero());
  for (size_t v = 0; v < vertices && v < selected.size(); ++v) {
    if (!selected[v]) continue;
    const Eigen::Vector4d p = to_bind * primitive.positions[v].cast<double>().homogeneous();
    primitive.positions[v] = p.head<3>().cast<float>();
    primitive.normals[v] =
        (normal_matrix * primitive.normals[v].cast<double>()).normalized().cast<float>();
    primitive.joints[v] = {joint, 0, 0, 0};
    primitive.weights[v] = Eigen::Vector4f(1.0f, 0.0f, 0.0f, 0.0f);
  }
}

}  // namespace retarget_internal

int CharacterMeshData::vertex_count() const {
  int count = 0;
  for (const CharacterPrimitive& p : primitives) count += static_cast<int>(p.positions.size());
  return count;
}

int CharacterMeshData::triangle_count() const {
  int count = 0;
  for (const CharacterPrimitive& p : primitives) count += static_cast<int>(p.indices.size() / 3);
  return count;
}

namespace {

Result<CharacterMeshData> LoadGltfCharacterMesh(const Character& character) {
  const std::string& path = character.source_path;
  tinygltf::Model model;
  if (Status s = retarget_internal::ReadGltfModel(path, model); !s) return s.error();
  const int node_count = static_cast<int>(model.nodes.size());
  MeshContext context{model, character, path, AccessorReader(model, path), {}, {}};
  for (int j = 0; j < character.joint_count(); ++j) {
    const int node = character.joints[static_cast<size_t>(j)].source_node;
    if (node < 0 || node >= node_count) {
      return MakeFileError(
          path, 0, 0,
          "joint '" + character.joints[static_cast<size_t>(j)].name +
              "' does not name a node of the file (was it loaded from another file?)");
    }
    context.joint_of_node[node] = j;
  }
  Result<std::vector<int>> parents = retarget_internal::GltfNodeParents(model, path);
  if (!parents.ok()) return parents.error();
  const std::vector<int>& parent_of = *parents;
  CharacterMeshData data;
  for (int n = 0; n < node_count; ++n) {
    const tinygltf::Node& node = model.nodes[static_cast<size_t>(n)];
    if (node.mesh < 0) continue;
    if (node.mesh >= static_cast<int>(model.meshes.size())) {
      return MakeFileError(path, 0, 0,
                           "node " + std::to_string(n) + " names mesh " +
                               std::to_string(node.mesh) + ", which does not exist");
    }
    const tinygltf::Mesh& mesh = model.meshes[static_cast<size_t>(node.mesh)];
    const std::string name =
        !node.name.empty() ? node.name
                           : (!mesh.name.empty() ? mesh.name : "mesh" + std::to_string(node.mesh));
    Eigen::Matrix4d node_world = Eigen::Matrix4d::Identity();
    int rigid_joint = -1;
    int depth = 0;
    for (int a = n; a >= 0 && depth <= node_count; a = parent_of[static_cast<size_t>(a)], ++depth) {
      node_world =
          retarget_internal::GltfNodeLocal(model.nodes[static_cast<size_t>(a)]) * node_world;
      const int above = parent_of[static_cast<size_t>(a)];
      if (rigid_joint < 0 && above >= 0 && context.joint_of_node.count(above) > 0) {
        rigid_joint = context.joint_of_node.at(above);
      }
    }
    if (depth > node_count) return MakeFileError(path, 0, 0, "the node hierarchy has a cycle");
    const tinygltf::Skin* skin = nullptr;
    if (node.skin >= 0) {
      if (node.skin >= static_cast<int>(model.skins.size())) {
        return MakeFileError(path, 0, 0,
                             "node '" + name + "' names skin " + std::to_string(node.skin) +
                                 ", which does not exist");
      }
      skin = &model.skins[static_cast<size_t>(node.skin)];
    } else if (context.joint_of_node.count(n) > 0) {
      rigid_joint = context.joint_of_node.at(n);  // a mesh on a joint node itself
    }
    if (skin == nullptr && rigid_joint < 0) {
      data.notes.push_back("mesh '" + name +
                           "' is neither skinned nor below a joint; it is not drawn");
      continue;
    }
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = mesh.primitives[p];
      CharacterPrimitive out;
      out.name = mesh.primitives.size() > 1 ? name + "#" + std::to_string(p) : name;
      if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != -1) {
        data.notes.push_back("mesh '" + out.name + "' is not made of triangles; it is not drawn");
        continue;
      }
      if (Status s = ReadPrimitive(context, primitive, skin, rigid_joint, node_world, data, out);
          !s) {
        return s.error();
      }
      data.primitives.push_back(std::move(out));
    }
  }
  return data;
}

}  // namespace

Result<CharacterMeshData> LoadCharacterMesh(const Character& character) {
  const std::string& path = character.source_path;
  if (character.format == CharacterFormat::kBvh) {
    return MakeFileError(path, 0, 0,
                         "drawing the mesh of a BVH skeleton (which has none) is not supported");
  }
  Result<CharacterMeshData> data = character.format == CharacterFormat::kAssimp
                                       ? retarget_internal::LoadAssimpCharacterMesh(character)
                                       : LoadGltfCharacterMesh(character);
  if (data.ok() && data->primitives.empty()) {
    return MakeFileError(path, 0, 0,
                         "no skinned mesh: the file has no mesh bound to the character's joints");
  }
  return data;
}

std::vector<Eigen::Matrix4d> CharacterWorldMatrices(const Character& character,
                                                    const std::vector<JointLocalTransform>& pose) {
  std::vector<Eigen::Matrix4d> world(character.joints.size());
  for (size_t j = 0; j < character.joints.size() && j < pose.size(); ++j) {
    const int parent = character.joints[j].parent;
    const Eigen::Matrix4d local =
        retarget_internal::ComposeTrs(pose[j].translation, pose[j].rotation, pose[j].scale);
    world[j] =
        (parent < 0 ? character.root_parent_world : world[static_cast<size_t>(parent)]) * local;
  }
  return world;
}

std::vector<Eigen::Matrix4d> CharacterRestMatrices(const Character& character) {
  std::vector<Eigen::Matrix4d> world;
  world.reserve(character.joints.size());
  for (const CharacterJoint& joint : character.joints) world.push_back(joint.rest_world);
  return world;
}

std::vector<Eigen::Matrix4f> SkinningMatrices(const Character& character,
                                              const std::vector<Eigen::Matrix4d>& world) {
  std::vector<Eigen::Matrix4f> skinning;
  skinning.reserve(world.size());
  for (size_t j = 0; j < world.size() && j < character.joints.size(); ++j) {
    skinning.push_back((world[j] * character.joints[j].inverse_bind).cast<float>());
  }
  return skinning;
}

void SkinPrimitive(const CharacterPrimitive& primitive,
                   const std::vector<Eigen::Matrix4f>& skinning,
                   std::vector<Eigen::Vector3f>& positions, std::vector<Eigen::Vector3f>& normals) {
  const size_t count = primitive.positions.size();
  positions.resize(count);
  normals.resize(count);
  for (size_t v = 0; v < count; ++v) {
    Eigen::Matrix4f blended = Eigen::Matrix4f::Zero();
    for (int k = 0; k < 4; ++k) {
      const float w = primitive.weights[v][k];
      if (w == 0.0f) continue;
      blended += w * skinning[static_cast<size_t>(primitive.joints[v][static_cast<size_t>(k)])];
    }
    positions[v] = (blended * primitive.positions[v].homogeneous()).head<3>();
    const Eigen::Vector3f n = blended.block<3, 3>(0, 0) * primitive.normals[v];
    normals[v] = n.norm() > 0.0f ? Eigen::Vector3f(n.normalized()) : primitive.normals[v];
  }
}

}  // namespace choros
