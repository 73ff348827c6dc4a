#include "core/retarget/character_export.h"

// The configuration of tinygltf's one implementation unit (core/io/gltf_writer.cpp): no image
// codecs (images are copied as bytes).
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/base/file_util.h"
#include "core/retarget/character_internal.h"
#include "core/retarget/character_mesh.h"

namespace choros {
namespace {

constexpr double kUnchanged = 1e-7;

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// A relative URI's file name: %XX escapes decoded (malformed ones kept as written).
std::string PercentDecoded(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// Appends `bytes` to the buffer, 4-byte aligned; returns the offset.
size_t Append(std::vector<unsigned char>& buffer, const void* bytes, size_t size) {
  while (buffer.size() % 4 != 0) buffer.push_back(0);
  const size_t offset = buffer.size();
  const auto* begin = static_cast<const unsigned char*>(bytes);
  buffer.insert(buffer.end(), begin, begin + size);
  return offset;
}

int AddView(tinygltf::Model& model, size_t offset, size_t size) {
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = size;
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

// A float accessor of `type` (TINYGLTF_TYPE_*) over `values`, in a view of its own.
int AddFloats(tinygltf::Model& model, const std::vector<float>& values, int type, bool min_max) {
  const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(type));
  const size_t offset = Append(model.buffers[0].data, values.data(), values.size() * sizeof(float));
  tinygltf::Accessor accessor;
  accessor.bufferView = AddView(model, offset, values.size() * sizeof(float));
  accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  accessor.type = type;
  accessor.count = values.size() / static_cast<size_t>(components);
  if (min_max) {
    accessor.minValues.assign(static_cast<size_t>(components), 0.0);
    accessor.maxValues.assign(static_cast<size_t>(components), 0.0);
    for (int c = 0; c < components; ++c) {
      double lo = values[static_cast<size_t>(c)], hi = lo;
      for (size_t i = static_cast<size_t>(c); i < values.size();
           i += static_cast<size_t>(components)) {
        lo = std::min<double>(lo, values[i]);
        hi = std::max<double>(hi, values[i]);
      }
      accessor.minValues[static_cast<size_t>(c)] = lo;
      accessor.maxValues[static_cast<size_t>(c)] = hi;
    }
  }
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size()) - 1;
}

// Every buffer into buffer 0 (the GLB binary chunk); images stored as files beside the source
// into buffer views.
Status MergeBuffers(tinygltf::Model& model, const std::string& source) {
  std::vector<unsigned char> merged;
  std::vector<size_t> offsets;
  for (const tinygltf::Buffer& buffer : model.buffers) {
    offsets.push_back(Append(merged, buffer.data.data(), buffer.data.size()));
  }
  for (tinygltf::BufferView& view : model.bufferViews) {
    if (view.buffer < 0 || view.buffer >= static_cast<int>(offsets.size())) {
      return MakeFileError(
          source, 0, 0,
          "a buffer view names buffer " + std::to_string(view.buffer) + ", which does not exist");
    }
    view.byteOffset += offsets[static_cast<size_t>(view.buffer)];
    view.buffer = 0;
  }
  model.buffers.assign(1, tinygltf::Buffer{});
  model.buffers[0].data = std::move(merged);
  const std::filesystem::path folder = std::filesystem::path(source).parent_path();
  for (tinygltf::Image& image : model.images) {
    if (image.bufferView >= 0 || image.uri.empty() || image.uri.rfind("data:", 0) == 0) continue;
    const std::string file = PercentDecoded(image.uri);
    const std::string path = (folder / file).string();
    Result<std::string> bytes = ReadFileBytes(path);
    if (!bytes.ok()) return bytes.error();
    const std::string extension = Lower(std::filesystem::path(file).extension().string());
    image.mimeType = extension == ".png" ? "image/png" : "image/jpeg";
    const size_t offset = Append(model.buffers[0].data, bytes->data(), bytes->size());
    image.bufferView = AddView(model, offset, bytes->size());
    image.uri.clear();
  }
  return Status::Ok();
}

// Drops the character's own animations and the accessors, buffer views and bytes only they used
// (files with compressed meshes, whose extensions refer to buffer views, keep their bytes).
void DropAnimations(tinygltf::Model& model) {
  std::vector<char> animation_data(model.accessors.size(), 0);
  for (const tinygltf::Animation& animation : model.animations) {
    for (const tinygltf::AnimationSampler& sampler : animation.samplers) {
      for (int a : {sampler.input, sampler.output}) {
        if (a >= 0 && a < static_cast<int>(animation_data.size()))
          animation_data[static_cast<size_t>(a)] = 1;
      }
    }
  }
  model.animations.clear();
  if (!model.extensionsUsed.empty()) {
    for (const std::string& extension : model.extensionsUsed) {
      if (extension == "KHR_draco_mesh_compression" || extension == "EXT_meshopt_compression" ||
          extension == "EXT_mesh_gpu_instancing") {
        return;
      }
    }
  }
  std::vector<char> keep_accessor(model.accessors.size(), 0);
  const auto use = [&](int a) {
    if (a >= 0 && a < static_cast<int>(keep_accessor.size()))
      keep_accessor[static_cast<size_t>(a)] = 1;
  };
  for (size_t a = 0; a < model.accessors.size(); ++a) {
    if (!animation_data[a]) keep_accessor[a] = 1;
  }
  for (const tinygltf::Mesh& mesh : model.meshes) {
    for (const tinygltf::Primitive& primitive : mesh.primitives) {
      use(primitive.indices);
      for (const auto& [name, a] : primitive.attributes) use(a);
      for (const auto& target : primitive.targets) {
        for (const auto& [name, a] : target) use(a);
      }
    }
  }
  for (const tinygltf::Skin& skin : model.skins) use(skin.inverseBindMatrices);
  std::vector<char> keep_view(model.bufferViews.size(), 0);
  const auto use_view = [&](int v) {
    if (v >= 0 && v < static_cast<int>(keep_view.size())) keep_view[static_cast<size_t>(v)] = 1;
  };
  for (size_t a = 0; a < model.accessors.size(); ++a) {
    if (!keep_accessor[a]) continue;
    const tinygltf::Accessor& accessor = model.accessors[a];
    use_view(accessor.bufferView);
    if (accessor.sparse.isSparse) {
      use_view(accessor.sparse.indices.bufferView);
      use_view(accessor.sparse.values.bufferView);
    }
  }
  for (const tinygltf::Image& image : model.images) use_view(image.bufferView);
  // Views no accessor ever named (extension data) stay.
  std::vector<char> named(model.bufferViews.size(), 0);
  for (const tinygltf::Accessor& accessor : model.accessors) {
    if (accessor.bufferView >= 0) named[static_cast<size_t>(accessor.bufferView)] = 1;
  }
  for (size_t v = 0; v < keep_view.size(); ++v) keep_view[v] = keep_view[v] || !named[v];
  // Renumber and repack the bytes of the views kept.
  std::vector<int> new_view(model.bufferViews.size(), -1);
  std::vector<tinygltf::BufferView> views;
  std::vector<unsigned char> data;
  const std::vector<unsigned char>& old = model.buffers[0].data;
  for (size_t v = 0; v < model.bufferViews.size(); ++v) {
    if (!keep_view[v]) continue;
    tinygltf::BufferView view = model.bufferViews[v];
    view.byteOffset = Append(data, old.data() + view.byteOffset, view.byteLength);
    new_view[v] = static_cast<int>(views.size());
    views.push_back(std::move(view));
  }
  const auto view_of = [&](int v) { return v < 0 ? v : new_view[static_cast<size_t>(v)]; };
  std::vector<int> new_accessor(model.accessors.size(), -1);
  std::vector<tinygltf::Accessor> accessors;
  for (size_t a = 0; a < model.accessors.size(); ++a) {
    if (!keep_accessor[a]) continue;
    tinygltf::Accessor accessor = model.accessors[a];
    accessor.bufferView = view_of(accessor.bufferView);
    if (accessor.sparse.isSparse) {
      accessor.sparse.indices.bufferView = view_of(accessor.sparse.indices.bufferView);
      accessor.sparse.values.bufferView = view_of(accessor.sparse.values.bufferView);
    }
    new_accessor[a] = static_cast<int>(accessors.size());
    accessors.push_back(std::move(accessor));
  }
  const auto accessor_of = [&](int a) { return a < 0 ? a : new_accessor[static_cast<size_t>(a)]; };
  for (tinygltf::Mesh& mesh : model.meshes) {
    for (tinygltf::Primitive& primitive : mesh.primitives) {
      primitive.indices = accessor_of(primitive.indices);
      for (auto& [name, a] : primitive.attributes) a = accessor_of(a);
      for (auto& target : primitive.targets) {
        for (auto& [name, a] : target) a = accessor_of(a);
      }
    }
  }
  for (tinygltf::Skin& skin : model.skins)
    skin.inverseBindMatrices = accessor_of(skin.inverseBindMatrices);
  for (tinygltf::Image& image : model.images) image.bufferView = view_of(image.bufferView);
  model.accessors = std::move(accessors);
  model.bufferViews = std::move(views);
  model.buffers[0].data = std::move(data);
}

// Skinned mesh nodes with a parent move to the root of the scenes that hold them.
void RaiseSkinnedMeshes(tinygltf::Model& model) {
  const int n = static_cast<int>(model.nodes.size());
  std::vector<int> parent(static_cast<size_t>(n), -1);
  for (int p = 0; p < n; ++p) {
    for (int c : model.nodes[static_cast<size_t>(p)].children) {
      if (c >= 0 && c < n) parent[static_cast<size_t>(c)] = p;
    }
  }
  const auto top_of = [&](int node) {
    while (parent[static_cast<size_t>(node)] >= 0) node = parent[static_cast<size_t>(node)];
    return node;
  };
  for (int node = 0; node < n; ++node) {
    const tinygltf::Node& mesh_node = model.nodes[static_cast<size_t>(node)];
    if (mesh_node.mesh < 0 || mesh_node.skin < 0 || parent[static_cast<size_t>(node)] < 0) continue;
    const int top = top_of(node);
    std::vector<int>& siblings =
        model.nodes[static_cast<size_t>(parent[static_cast<size_t>(node)])].children;
    siblings.erase(std::remove(siblings.begin(), siblings.end(), node), siblings.end());
    parent[static_cast<size_t>(node)] = -1;
    for (tinygltf::Scene& scene : model.scenes) {
      if (std::find(scene.nodes.begin(), scene.nodes.end(), top) != scene.nodes.end()) {
        scene.nodes.push_back(node);
      }
    }
  }
}

// An accessor of unsigned integers (UNSIGNED_SHORT or UNSIGNED_INT) over `values`.
template <typename T>
int AddIntegers(tinygltf::Model& model, const std::vector<T>& values, int type, int target) {
  const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(type));
  const size_t offset = Append(model.buffers[0].data, values.data(), values.size() * sizeof(T));
  tinygltf::Accessor accessor;
  accessor.bufferView = AddView(model, offset, values.size() * sizeof(T));
  model.bufferViews.back().target = target;
  accessor.componentType = sizeof(T) == 2 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                          : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  accessor.type = type;
  accessor.count = values.size() / static_cast<size_t>(components);
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size()) - 1;
}

int AddVertexFloats(tinygltf::Model& model, const std::vector<float>& values, int type,
                    bool min_max) {
  const int accessor = AddFloats(model, values, type, min_max);
  model.bufferViews.back().target = TINYGLTF_TARGET_ARRAY_BUFFER;
  return accessor;
}

void SetTrs(const Eigen::Vector3d& t, const Eigen::Quaterniond& r, const Eigen::Vector3d& s,
            tinygltf::Node& node) {
  if (!t.isZero(0.0)) node.translation = {t.x(), t.y(), t.z()};
  const Eigen::Quaterniond q = r.normalized();
  if (!q.isApprox(Eigen::Quaterniond::Identity(), 0.0))
    node.rotation = {q.x(), q.y(), q.z(), q.w()};
  if (!s.isOnes(0.0)) node.scale = {s.x(), s.y(), s.z()};
}

// A glTF document for a character that does not come from glTF (FBX, DAE, ... through Assimp):
// a node named after the file holding root_parent_world scaled to metres (metres_per_unit), the
// joints below it with their rest TRS, one skin over every joint (inverse_bind as its inverse bind
// matrices), and one skinned mesh node at the scene root per primitive of `mesh` (bind-space
// positions, normals, UVs, four joints and weights, a material with the base colour and the base
// colour texture). `node_of_joint` receives every joint's node.
Status BuildCharacterModel(const Character& character, const CharacterMeshData& mesh,
                           tinygltf::Model& model, std::vector<int>& node_of_joint) {
  model = tinygltf::Model{};
  model.asset.version = "2.0";
  model.buffers.resize(1);
  tinygltf::Node top;
  top.name = std::filesystem::path(character.source_path).stem().string();
  if (top.name.empty()) top.name = "Armature";
  Eigen::Vector3d t, s;
  Eigen::Quaterniond r;
  // glTF is in metres: the top node also scales the file's units.
  Eigen::Matrix4d top_world = character.root_parent_world;
  top_world.topRows<3>() *= character.metres_per_unit;
  retarget_internal::DecomposeTrs(top_world, t, r, s);
  if (!retarget_internal::ComposeTrs(t, r, s).isApprox(top_world, 1e-9)) {
    return MakeFileError(character.source_path, 0, 0,
                         "the transform above the character's root is sheared, which glTF "
                         "translation, rotation and scale cannot hold");
  }
  SetTrs(t, r, s, top);
  model.nodes.push_back(top);
  tinygltf::Skin skin;
  skin.name = "skin";
  std::vector<int> slot_of_joint(character.joints.size(), -1);
  std::vector<float> inverse_binds;
  node_of_joint.assign(character.joints.size(), -1);
  for (size_t j = 0; j < character.joints.size(); ++j) {
    const CharacterJoint& joint = character.joints[j];
    if (joint.end_site) continue;
    tinygltf::Node node;
    node.name = joint.name;
    SetTrs(joint.rest_translation, joint.rest_rotation, joint.rest_scale, node);
    const int index = static_cast<int>(model.nodes.size());
    const int parent = joint.parent < 0 ? 0 : node_of_joint[static_cast<size_t>(joint.parent)];
    model.nodes.push_back(node);
    model.nodes[static_cast<size_t>(parent)].children.push_back(index);
    node_of_joint[j] = index;
    slot_of_joint[j] = static_cast<int>(skin.joints.size());
    skin.joints.push_back(index);
    Eigen::Matrix4d inverse_bind = joint.inverse_bind;
    inverse_bind.row(3) << 0.0, 0.0, 0.0, 1.0;
    for (int c = 0; c < 4; ++c) {
      for (int k = 0; k < 4; ++k) inverse_binds.push_back(static_cast<float>(inverse_bind(k, c)));
    }
  }
  skin.skeleton = node_of_joint[0];
  skin.inverseBindMatrices = AddFloats(model, inverse_binds, TINYGLTF_TYPE_MAT4, false);
  model.skins.push_back(skin);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);

  std::vector<int> texture_of_image(mesh.images.size(), -1);
  for (const CharacterPrimitive& primitive : mesh.primitives) {
    const size_t vertices = primitive.positions.size();
    std::vector<float> positions, normals, texcoords, weights;
    std::vector<std::uint16_t> joints;
    for (size_t v = 0; v < vertices; ++v) {
      for (int a = 0; a < 3; ++a) {
        positions.push_back(primitive.positions[v][a]);
        normals.push_back(primitive.normals[v][a]);
      }
      if (v < primitive.texcoords.size()) {
        texcoords.push_back(primitive.texcoords[v].x());
        texcoords.push_back(primitive.texcoords[v].y());
      }
      for (int k = 0; k < 4; ++k) {
        const float w = primitive.weights[v][k];
        const int slot =
            slot_of_joint[static_cast<size_t>(primitive.joints[v][static_cast<size_t>(k)])];
        if (w > 0.0f && slot < 0) {
          return MakeFileError(character.source_path, 0, 0,
                               "mesh '" + primitive.name + "' is weighted to an End Site");
        }
        joints.push_back(static_cast<std::uint16_t>(w > 0.0f ? slot : 0));
        weights.push_back(w);
      }
    }
    tinygltf::Primitive out;
    out.mode = TINYGLTF_MODE_TRIANGLES;
    out.attributes["POSITION"] = AddVertexFloats(model, positions, TINYGLTF_TYPE_VEC3, true);
    out.attributes["NORMAL"] = AddVertexFloats(model, normals, TINYGLTF_TYPE_VEC3, false);
    const bool textured = texcoords.size() == 2 * vertices && vertices > 0;
    if (textured) {
      out.attributes["TEXCOORD_0"] = AddVertexFloats(model, texcoords, TINYGLTF_TYPE_VEC2, false);
    }
    out.attributes["JOINTS_0"] =
        AddIntegers(model, joints, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
    out.attributes["WEIGHTS_0"] = AddVertexFloats(model, weights, TINYGLTF_TYPE_VEC4, false);
    out.indices = AddIntegers(model, primitive.indices, TINYGLTF_TYPE_SCALAR,
                              TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    tinygltf::Material material;
    material.name = primitive.name;
    material.pbrMetallicRoughness.baseColorFactor.assign(primitive.base_color.data(),
                                                         primitive.base_color.data() + 4);
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    const int image = primitive.texture;
    if (textured && image >= 0 && image < static_cast<int>(mesh.images.size())) {
      if (texture_of_image[static_cast<size_t>(image)] < 0) {
        const CharacterImage& encoded = mesh.images[static_cast<size_t>(image)];
        tinygltf::Image out_image;
        out_image.name = encoded.name;
        out_image.mimeType = encoded.mime_type;
        const size_t offset =
            Append(model.buffers[0].data, encoded.bytes.data(), encoded.bytes.size());
        out_image.bufferView = AddView(model, offset, encoded.bytes.size());
        model.images.push_back(out_image);
        if (model.samplers.empty()) model.samplers.emplace_back();
        tinygltf::Texture texture;
        texture.source = static_cast<int>(model.images.size()) - 1;
        texture.sampler = 0;
        model.textures.push_back(texture);
        texture_of_image[static_cast<size_t>(image)] = static_cast<int>(model.textures.size()) - 1;
      }
      material.pbrMetallicRoughness.baseColorTexture.index =
          texture_of_image[static_cast<size_t>(image)];
    }
    model.materials.push_back(material);
    out.material = static_cast<int>(model.materials.size()) - 1;
    tinygltf::Mesh out_mesh;
    out_mesh.name = primitive.name;
    out_mesh.primitives.push_back(out);
    model.meshes.push_back(out_mesh);
    tinygltf::Node node;
    node.name = primitive.name;
    node.mesh = static_cast<int>(model.meshes.size()) - 1;
    node.skin = 0;
    scene.nodes.push_back(static_cast<int>(model.nodes.size()));
    model.nodes.push_back(node);
  }
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return Status::Ok();
}

Result<std::string> Serialize(tinygltf::Model& model) {
  try {
    tinygltf::TinyGLTF gltf;
    std::ostringstream out;
    if (!gltf.WriteGltfSceneToStream(&model, out, false, true)) {
      return MakeError("glTF serialisation failed");
    }
    return out.str();
  } catch (const std::exception& e) {
    return MakeError(std::string("glTF serialisation failed: ") + e.what());
  }
}

}  // namespace

Status CharacterExportOptions::Validate() const {
  if (animation_name.empty()) return MakeError("the dance's animation name must not be empty");
  return Status::Ok();
}

Status SaveCharacterGlb(const std::string& path, const Character& character, const Clip& clip,
                        const CharacterExportOptions& options, const TaskContext& task) {
  if (Status s = options.Validate(); !s.ok()) return s;
  if (Lower(std::filesystem::path(path).extension().string()) != ".glb") {
    return MakeFileError(path, 0, 0, "a character is written as .glb");
  }
  if (character.format == CharacterFormat::kBvh) {
    return MakeFileError(character.source_path, 0, 0,
                         "only a glTF, GLB, FBX or DAE character can be written with its mesh");
  }
  if (Status s = clip.Validate(); !s.ok()) return s;
  tinygltf::Model model;
  std::vector<int> node_of_joint;
  if (character.format == CharacterFormat::kGltf) {
    if (Status s = retarget_internal::ReadGltfModel(character.source_path, model, "character");
        !s.ok()) {
      return s;
    }
    for (const CharacterJoint& joint : character.joints) {
      if (!joint.end_site &&
          (joint.source_node < 0 || joint.source_node >= static_cast<int>(model.nodes.size()))) {
        return MakeFileError(character.source_path, 0, 0,
                             "joint '" + joint.name + "' is not a node of the file any more");
      }
      node_of_joint.push_back(joint.source_node);
    }
  } else {
    Result<CharacterMeshData> mesh = LoadCharacterMesh(character);
    if (!mesh.ok()) return mesh.error();
    if (Status s = BuildCharacterModel(character, *mesh, model, node_of_joint); !s.ok()) return s;
  }
  // Every frame's local pose, checked against the character first.
  const int frames = clip.frame_count();
  const int joints = character.joint_count();
  std::vector<std::vector<JointLocalTransform>> poses;
  poses.reserve(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    if (f % 256 == 0 && task.Cancelled()) return CancelledError();
    Result<std::vector<JointLocalTransform>> pose = CharacterLocalPose(character, clip, f);
    if (!pose.ok()) return pose.error();
    poses.push_back(std::move(pose).value());
  }
  if (character.format == CharacterFormat::kGltf) {
    if (Status s = MergeBuffers(model, character.source_path); !s.ok()) return s;
    RaiseSkinnedMeshes(model);
    if (!options.keep_clips) DropAnimations(model);
  }

  tinygltf::Animation animation;
  animation.name = options.animation_name;
  for (int suffix = 2;; ++suffix) {
    const bool taken =
        std::any_of(model.animations.begin(), model.animations.end(),
                    [&](const tinygltf::Animation& a) { return a.name == animation.name; });
    if (!taken) break;
    animation.name = options.animation_name + " " + std::to_string(suffix);
  }
  std::vector<float> times(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f)
    times[static_cast<size_t>(f)] = static_cast<float>(f / clip.frame_rate_hz);
  int time_accessor = -1;
  const auto add_track = [&](int node, const std::vector<float>& values, int type,
                             const char* property) {
    if (time_accessor < 0) time_accessor = AddFloats(model, times, TINYGLTF_TYPE_SCALAR, true);
    tinygltf::AnimationSampler sampler;
    sampler.input = time_accessor;
    sampler.output = AddFloats(model, values, type, false);
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = property;
    animation.channels.push_back(channel);
  };
  for (int j = 0; j < joints; ++j) {
    const CharacterJoint& joint = character.joints[static_cast<size_t>(j)];
    if (joint.end_site) continue;
    bool rotates = false, moves = false;
    for (const std::vector<JointLocalTransform>& pose : poses) {
      const JointLocalTransform& t = pose[static_cast<size_t>(j)];
      rotates = rotates || t.rotation.angularDistance(joint.rest_rotation) > kUnchanged;
      moves = moves || (t.translation - joint.rest_translation).norm() >
                           kUnchanged * std::max(1.0, joint.rest_translation.norm());
    }
    if (rotates) {
      std::vector<float> values;
      values.reserve(4 * static_cast<size_t>(frames));
      Eigen::Quaterniond previous = joint.rest_rotation;
      for (const std::vector<JointLocalTransform>& pose : poses) {
        Eigen::Quaterniond q = pose[static_cast<size_t>(j)].rotation.normalized();
        if (q.dot(previous) < 0.0) q.coeffs() = -q.coeffs();
        previous = q;
        for (double v : {q.x(), q.y(), q.z(), q.w()}) values.push_back(static_cast<float>(v));
      }
      add_track(node_of_joint[static_cast<size_t>(j)], values, TINYGLTF_TYPE_VEC4, "rotation");
    }
    if (moves) {
      std::vector<float> values;
      values.reserve(3 * static_cast<size_t>(frames));
      for (const std::vector<JointLocalTransform>& pose : poses) {
        const Eigen::Vector3d& t = pose[static_cast<size_t>(j)].translation;
        for (int a = 0; a < 3; ++a) values.push_back(static_cast<float>(t[a]));
      }
      add_track(node_of_joint[static_cast<size_t>(j)], values, TINYGLTF_TYPE_VEC3, "translation");
    }
  }
  if (animation.channels.empty()) {
    return MakeError("the dance does not move the character: no joint leaves its rest pose");
  }
  model.animations.push_back(std::move(animation));
  model.buffers[0].uri.clear();
  if (model.asset.generator.empty() || model.asset.generator.find("Choros") == std::string::npos) {
    model.asset.generator =
        (model.asset.generator.empty() ? "" : model.asset.generator + ", ") + std::string("Choros");
  }
  Result<std::string> bytes = Serialize(model);
  if (!bytes.ok()) return MakeFileError(path, 0, 0, bytes.error().message);
  return WriteFileAtomically(path, *bytes, task);
}

}  // namespace choros
