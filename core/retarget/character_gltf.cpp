// glTF/GLB characters through tinygltf (its implementation is compiled in core/io/gltf_writer.cpp).
// The same configuration as that translation unit (no image codecs), or the inline constructor
// would refer to image functions that are not compiled.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <map>

#include "core/base/file_util.h"
#include "core/retarget/character_internal.h"

namespace choros::retarget_internal {
namespace {

// Images stay encoded: the exporter copies their bytes, the editor decodes them itself.
bool LeaveImageEncoded(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                       const unsigned char*, int, void*) {
  return true;
}

}  // namespace

Eigen::Matrix4d GltfNodeLocal(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    Eigen::Matrix4d m;
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) m(r, c) = node.matrix[static_cast<size_t>(c * 4 + r)];
    }
    return m;
  }
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d s = Eigen::Vector3d::Ones();
  if (node.translation.size() == 3)
    t = {node.translation[0], node.translation[1], node.translation[2]};
  if (node.rotation.size() == 4) {
    q = Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
  }
  if (node.scale.size() == 3) s = {node.scale[0], node.scale[1], node.scale[2]};
  return ComposeTrs(t, q, s);
}

Status ReadGltfAccessor(const tinygltf::Model& model, int index, int components,
                        std::vector<double>& out, const std::string& path) {
  auto fail = [&](const std::string& why) {
    return Status(MakeFileError(path, 0, 0, "accessor " + std::to_string(index) + ": " + why));
  };
  if (index < 0 || index >= static_cast<int>(model.accessors.size())) return fail("does not exist");
  const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
  if (tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)) != components) {
    return fail("has " +
                std::to_string(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type))) +
                " components, expected " + std::to_string(components));
  }
  if (a.sparse.isSparse) return fail("is sparse, which is not supported");
  out.assign(a.count * static_cast<size_t>(components), 0.0);
  if (a.bufferView < 0) return Status::Ok();  // all zeros
  if (a.bufferView >= static_cast<int>(model.bufferViews.size()))
    return fail("names a missing buffer view");
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(a.bufferView)];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) {
    return fail("names a missing buffer");
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<size_t>(view.buffer)].data;
  const int component_size =
      tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  if (component_size <= 0) return fail("has an unknown component type");
  const size_t element = static_cast<size_t>(component_size * components);
  const size_t stride = view.byteStride > 0 ? view.byteStride : element;
  const size_t start = view.byteOffset + a.byteOffset;
  if (a.count > 0 &&
      (start + (a.count - 1) * stride + element > data.size() ||
       start + (a.count - 1) * stride + element > view.byteOffset + view.byteLength)) {
    return fail("reads past the end of its buffer");
  }
  for (size_t i = 0; i < a.count; ++i) {
    for (int k = 0; k < components; ++k) {
      const unsigned char* p =
          data.data() + start + i * stride + static_cast<size_t>(k * component_size);
      double v = 0.0;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
          float f;
          std::memcpy(&f, p, 4);
          v = f;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          v = a.normalized ? *p / 255.0 : *p;
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          std::uint16_t u;
          std::memcpy(&u, p, 2);
          v = a.normalized ? u / 65535.0 : u;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
          std::uint32_t u;
          std::memcpy(&u, p, 4);
          v = u;
          break;
        }
        default:
          return fail("has a component type a skin cannot use");
      }
      if (!std::isfinite(v)) return fail("holds a value that is not finite");
      out[i * static_cast<size_t>(components) + static_cast<size_t>(k)] = v;
    }
  }
  return Status::Ok();
}

Status ReadGltfModel(const std::string& path, tinygltf::Model& model, std::string_view what) {
  if (Status s = CheckRegularFile(path, what); !s) return s;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(LeaveImageEncoded, nullptr);
  std::string err;
  std::string warn;
  const bool ok = FileExtension(path) == "glb"
                      ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                      : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    return MakeFileError(path, 0, 0,
                         "cannot read glTF: " + (err.empty() ? std::string("unknown error") : err));
  }
  return Status::Ok();
}

Result<std::vector<int>> GltfNodeParents(const tinygltf::Model& model, const std::string& path) {
  const int node_count = static_cast<int>(model.nodes.size());
  std::vector<int> parent_of(static_cast<size_t>(node_count), -1);
  for (int n = 0; n < node_count; ++n) {
    for (int c : model.nodes[static_cast<size_t>(n)].children) {
      if (c < 0 || c >= node_count || parent_of[static_cast<size_t>(c)] >= 0 || c == n) {
        return MakeFileError(
            path, 0, 0,
            "node " + std::to_string(n) + " has an invalid or shared child " + std::to_string(c));
      }
      parent_of[static_cast<size_t>(c)] = n;
    }
  }
  return parent_of;
}

Result<Character> LoadGltfCharacter(const std::string& path) {
  tinygltf::Model model;
  if (Status s = ReadGltfModel(path, model); !s) return s.error();
  const int node_count = static_cast<int>(model.nodes.size());
  Result<std::vector<int>> parents = GltfNodeParents(model, path);
  if (!parents.ok()) return parents.error();
  const std::vector<int>& parent_of = *parents;
  // The joints: every skin's joints; without a skin, the animated nodes (a skeleton-only file).
  std::vector<int> wanted;
  for (const tinygltf::Skin& skin : model.skins) {
    for (int j : skin.joints) {
      if (j < 0 || j >= node_count) {
        return MakeFileError(
            path, 0, 0,
            "skin '" + skin.name + "' names node " + std::to_string(j) + ", which does not exist");
      }
      wanted.push_back(j);
    }
  }
  if (wanted.empty()) {
    for (const tinygltf::Animation& animation : model.animations) {
      for (const tinygltf::AnimationChannel& channel : animation.channels) {
        if (channel.target_node >= 0 && channel.target_node < node_count)
          wanted.push_back(channel.target_node);
      }
    }
  }
  if (wanted.empty()) {
    return MakeFileError(path, 0, 0, "no skeleton: the file has no skin and no animated nodes");
  }
  int root = -1;
  const std::vector<int> nodes = TreeJointSet(parent_of, wanted, root);
  if (nodes.empty()) {
    return MakeFileError(path, 0, 0,
                         "the skin's joints do not form one tree (no common root node)");
  }
  std::map<int, int> joint_of_node;
  for (size_t i = 0; i < nodes.size(); ++i) joint_of_node[nodes[i]] = static_cast<int>(i);

  Character character;
  character.source_path = path;
  character.format = CharacterFormat::kGltf;
  for (int n = parent_of[static_cast<size_t>(root)]; n >= 0;
       n = parent_of[static_cast<size_t>(n)]) {
    character.root_parent_world =
        GltfNodeLocal(model.nodes[static_cast<size_t>(n)]) * character.root_parent_world;
  }
  for (int n : nodes) {
    const tinygltf::Node& node = model.nodes[static_cast<size_t>(n)];
    CharacterJoint joint;
    joint.name = node.name.empty() ? "node" + std::to_string(n) : node.name;
    joint.parent = n == root ? -1 : joint_of_node.at(parent_of[static_cast<size_t>(n)]);
    joint.source_node = n;
    DecomposeTrs(GltfNodeLocal(node), joint.rest_translation, joint.rest_rotation,
                 joint.rest_scale);
    character.joints.push_back(std::move(joint));
  }
  FinishRestWorld(character);

  for (size_t s = 0; s < model.skins.size(); ++s) {
    const tinygltf::Skin& skin = model.skins[s];
    CharacterSkin out;
    out.name = skin.name;
    std::vector<double> inverse_binds;
    if (skin.inverseBindMatrices >= 0) {
      if (Status st = ReadGltfAccessor(model, skin.inverseBindMatrices, 16, inverse_binds, path);
          !st) {
        return st.error();
      }
      if (inverse_binds.size() < skin.joints.size() * 16) {
        return MakeFileError(
            path, 0, 0, "skin '" + skin.name + "' has fewer inverse bind matrices than joints");
      }
    }
    for (size_t i = 0; i < skin.joints.size(); ++i) {
      const int j = joint_of_node.at(skin.joints[i]);
      out.joints.push_back(j);
      CharacterJoint& joint = character.joints[static_cast<size_t>(j)];
      joint.in_skin = true;
      if (!inverse_binds.empty()) {
        for (int c = 0; c < 4; ++c) {
          for (int r = 0; r < 4; ++r)
            joint.inverse_bind(r, c) = inverse_binds[i * 16 + static_cast<size_t>(c * 4 + r)];
        }
      }
    }
    character.skins.push_back(std::move(out));
  }

  // Meshes, and which joints carry vertex weights.
  for (int n = 0; n < node_count; ++n) {
    const tinygltf::Node& node = model.nodes[static_cast<size_t>(n)];
    if (node.mesh < 0 || node.mesh >= static_cast<int>(model.meshes.size())) continue;
    const tinygltf::Mesh& mesh = model.meshes[static_cast<size_t>(node.mesh)];
    CharacterMesh out;
    out.name = mesh.name.empty()
                   ? (node.name.empty() ? "mesh" + std::to_string(node.mesh) : node.name)
                   : mesh.name;
    out.skin = node.skin >= 0 && node.skin < static_cast<int>(model.skins.size()) ? node.skin : -1;
    for (const tinygltf::Primitive& primitive : mesh.primitives) {
      auto position = primitive.attributes.find("POSITION");
      if (position != primitive.attributes.end() && position->second >= 0 &&
          position->second < static_cast<int>(model.accessors.size())) {
        out.vertex_count +=
            static_cast<int>(model.accessors[static_cast<size_t>(position->second)].count);
      }
      if (out.skin < 0) continue;
      const tinygltf::Skin& skin = model.skins[static_cast<size_t>(out.skin)];
      for (int set = 0;; ++set) {
        auto joints_attr = primitive.attributes.find("JOINTS_" + std::to_string(set));
        auto weights_attr = primitive.attributes.find("WEIGHTS_" + std::to_string(set));
        if (joints_attr == primitive.attributes.end() || weights_attr == primitive.attributes.end())
          break;
        std::vector<double> joint_ids;
        std::vector<double> weights;
        if (Status st = ReadGltfAccessor(model, joints_attr->second, 4, joint_ids, path); !st)
          return st.error();
        if (Status st = ReadGltfAccessor(model, weights_attr->second, 4, weights, path); !st)
          return st.error();
        if (joint_ids.size() != weights.size()) {
          return MakeFileError(path, 0, 0,
                               "mesh '" + out.name + "': JOINTS_" + std::to_string(set) +
                                   " and WEIGHTS_" + std::to_string(set) + " differ in length");
        }
        for (size_t i = 0; i < weights.size(); ++i) {
          if (weights[i] <= 0.0) continue;
          const size_t id = static_cast<size_t>(joint_ids[i]);
          if (id >= skin.joints.size()) {
            return MakeFileError(path, 0, 0,
                                 "mesh '" + out.name + "' weights joint " + std::to_string(id) +
                                     ", beyond its skin's " + std::to_string(skin.joints.size()));
          }
          character.joints[static_cast<size_t>(joint_of_node.at(skin.joints[id]))].deforming = true;
        }
      }
    }
    character.meshes.push_back(std::move(out));
  }
  // A skeleton without a skin: nothing to tell deformation from, so every joint is a body part.
  if (model.skins.empty()) {
    for (CharacterJoint& joint : character.joints) joint.deforming = true;
  }
  for (size_t a = 0; a < model.animations.size(); ++a) {
    const std::string& name = model.animations[a].name;
    character.clip_names.push_back(name.empty() ? "animation " + std::to_string(a) : name);
  }
  return character;
}

}  // namespace choros::retarget_internal
