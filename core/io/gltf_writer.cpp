#include "core/io/gltf_writer.h"

// tinygltf is header-only; this is the one translation unit that instantiates it. We never read or
// write images, and serialise to memory only (the atomic file write is ours).
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/base/file_util.h"
#include "core/base/utf8.h"
#include "core/io/gltf_buffers.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"

namespace choros {
namespace {

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
constexpr int kArrayBuffer = TINYGLTF_TARGET_ARRAY_BUFFER;
constexpr int kElementArrayBuffer = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
constexpr int kNoTarget = 0;

// Half-width of the stick figure's boxes, relative to the skeleton's rest extent.
constexpr double kBoneHalfWidthPerExtent = 0.015;

// (x, y, z) -> (x, z, -y): a rotation of -90 degrees about X taking Z-up to Y-up.
Eigen::Matrix3d ZUpToYUp() { return AxisRotation(0, -90.0); }

int TypeComponents(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

// Appends buffer views and accessors to a model with one buffer.
class ModelBuilder {
 public:
  explicit ModelBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.resize(1); }

  int AddView(const void* bytes, size_t byte_count, int target) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    data.resize((data.size() + 3) / 4 * 4, 0);  // every view starts 4-byte aligned
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = byte_count;
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), begin, begin + byte_count);
    model_.bufferViews.push_back(std::move(view));
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  // Float data, `type` components per element; min/max filled from the stored float values.
  int AddFloats(const std::vector<float>& values, int type, bool with_min_max, int target) {
    const int components = TypeComponents(type);
    tinygltf::Accessor accessor;
    accessor.bufferView = AddView(values.data(), values.size() * sizeof(float), target);
    accessor.componentType = kFloat;
    accessor.type = type;
    accessor.count = values.size() / static_cast<size_t>(components);
    all_finite_ = all_finite_ && std::all_of(values.begin(), values.end(),
                                             [](float v) { return std::isfinite(v); });
    if (with_min_max) {
      accessor.minValues.assign(static_cast<size_t>(components),
                                std::numeric_limits<double>::max());
      accessor.maxValues.assign(static_cast<size_t>(components),
                                -std::numeric_limits<double>::max());
      for (size_t i = 0; i < values.size(); ++i) {
        const size_t c = i % static_cast<size_t>(components);
        accessor.minValues[c] = std::min(accessor.minValues[c], static_cast<double>(values[i]));
        accessor.maxValues[c] = std::max(accessor.maxValues[c], static_cast<double>(values[i]));
      }
    }
    model_.accessors.push_back(std::move(accessor));
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  template <typename Index>
  int AddIntegers(const std::vector<Index>& values, int component_type, int type, int target) {
    tinygltf::Accessor accessor;
    accessor.bufferView = AddView(values.data(), values.size() * sizeof(Index), target);
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = values.size() / static_cast<size_t>(TypeComponents(type));
    model_.accessors.push_back(std::move(accessor));
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  // False once any float added was Infinity or NaN (a double beyond float's range).
  [[nodiscard]] bool all_finite() const { return all_finite_; }

 private:
  tinygltf::Model& model_;
  bool all_finite_ = true;
};

std::string FormatValue(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// glTF stores 32-bit floats and UTF-8 text. Refuses, naming the joint, a name that is not UTF-8
// and a length that would become Infinity once scaled (a root position of 1e39).
Status CheckGltfCanHold(const Clip& clip, double scale, const GltfWriteOptions& options) {
  const auto check_name = [](const std::string& name, const std::string& what) {
    if (IsValidUtf8(name)) return Status::Ok();
    return Status(MakeError(what + " '" + ToValidUtf8(name) +
                            "' is not valid UTF-8, which glTF requires (rename it)"));
  };
  if (Status s = check_name(options.animation_name, "the animation name"); !s) return s;
  for (const NamedFrameRange& extra : options.extra_animations) {
    if (Status s = check_name(extra.name, "the animation name"); !s) return s;
  }
  constexpr double kMaxFloat = std::numeric_limits<float>::max();
  const auto too_large = [&](const Joint& joint, const std::string& what, double value) {
    return MakeError("joint '" + ToValidUtf8(joint.name) + "': " + what + " (" +
                     FormatValue(value) + " after scaling by " + FormatValue(scale) +
                     ") is too large for glTF's 32-bit floats (at most 3.4e+38)");
  };
  const Skeleton& skeleton = clip.skeleton;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    if (Status s = check_name(joint.name, "the name of joint " + std::to_string(j)); !s) return s;
    const double offset = (joint.offset * scale).cwiseAbs().maxCoeff();
    if (!(offset <= kMaxFloat)) return too_large(joint, "the offset", offset);
    const bool moves = std::any_of(joint.channels.begin(), joint.channels.end(), IsPosition);
    for (int f = 0; moves && f < clip.frame_count(); ++f) {
      const double position =
          (JointLocalTranslation(joint, clip.values.row(f)) * scale).cwiseAbs().maxCoeff();
      if (!(position <= kMaxFloat)) {
        return too_large(joint, "the position at frame " + std::to_string(f), position);
      }
    }
  }
  return Status::Ok();
}

// Rest pose of every joint in glTF space (metres, Y-up): local TRS and world transforms.
struct RestPose {
  std::vector<Eigen::Vector3d> local_translation;
  std::vector<Eigen::Matrix3d> local_rotation;
  std::vector<Eigen::Affine3d> world;
};

RestPose ComputeRestPose(const Skeleton& skeleton, double scale, bool z_up) {
  RestPose rest;
  const size_t n = skeleton.joints.size();
  rest.local_translation.resize(n);
  rest.local_rotation.resize(n);
  rest.world.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Joint& joint = skeleton.joints[i];
    Eigen::Vector3d t = joint.offset * scale;
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    if (joint.parent < 0 && z_up) {
      r = ZUpToYUp();
      t = r * t;
    }
    rest.local_translation[i] = t;
    rest.local_rotation[i] = r;
    Eigen::Affine3d local = Eigen::Affine3d::Identity();
    local.linear() = r;
    local.translation() = t;
    rest.world[i] =
        joint.parent < 0 ? local : rest.world[static_cast<size_t>(joint.parent)] * local;
  }
  return rest;
}

void AppendVector(std::vector<float>& out, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) out.push_back(static_cast<float>(v[k]));
}

// One box per bone from the parent joint to the joint, in the rest pose, weighted to the parent.
void AddStickFigureMesh(const Skeleton& skeleton, const RestPose& rest, double half_width_m,
                        ModelBuilder& builder, tinygltf::Model& model) {
  std::vector<float> positions, normals, weights;
  std::vector<std::uint16_t> joints;
  std::vector<std::uint32_t> indices;
  for (size_t j = 1; j < skeleton.joints.size(); ++j) {
    const int parent = skeleton.joints[j].parent;
    const Eigen::Vector3d a = rest.world[static_cast<size_t>(parent)].translation();
    const Eigen::Vector3d b = rest.world[j].translation();
    const double length = (b - a).norm();
    if (length < 1e-3 * half_width_m) continue;
    std::array<Eigen::Vector3d, 3> e;
    e[2] = (b - a) / length;
    const Eigen::Vector3d helper =
        std::abs(e[2].x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    e[0] = e[2].cross(helper).normalized();
    e[1] = e[2].cross(e[0]);  // right-handed: e0 x e1 = e2
    const Eigen::Vector3d half(half_width_m, half_width_m, 0.5 * length);
    const Eigen::Vector3d center = 0.5 * (a + b);
    for (int axis = 0; axis < 3; ++axis) {
      for (const double sign : {1.0, -1.0}) {
        int t1 = (axis + 1) % 3, t2 = (axis + 2) % 3;
        if (sign < 0) std::swap(t1, t2);  // keep t1 x t2 along the outward normal
        const auto base = static_cast<std::uint32_t>(positions.size() / 3);
        const Eigen::Vector3d face = center + sign * half[axis] * e[static_cast<size_t>(axis)];
        for (const auto& [s1, s2] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
          AppendVector(positions, face + s1 * half[t1] * e[static_cast<size_t>(t1)] +
                                      s2 * half[t2] * e[static_cast<size_t>(t2)]);
          AppendVector(normals, sign * e[static_cast<size_t>(axis)]);
          joints.insert(joints.end(), {static_cast<std::uint16_t>(parent), 0, 0, 0});
          weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
        }
        indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      }
    }
  }
  if (positions.empty()) return;
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] =
      builder.AddFloats(positions, TINYGLTF_TYPE_VEC3, true, kArrayBuffer);
  primitive.attributes["NORMAL"] =
      builder.AddFloats(normals, TINYGLTF_TYPE_VEC3, false, kArrayBuffer);
  primitive.attributes["JOINTS_0"] =
      builder.AddIntegers(joints, kUnsignedShort, TINYGLTF_TYPE_VEC4, kArrayBuffer);
  primitive.attributes["WEIGHTS_0"] =
      builder.AddFloats(weights, TINYGLTF_TYPE_VEC4, false, kArrayBuffer);
  if (positions.size() / 3 <= 65535) {
    const std::vector<std::uint16_t> short_indices(indices.begin(), indices.end());
    primitive.indices = builder.AddIntegers(short_indices, kUnsignedShort, TINYGLTF_TYPE_SCALAR,
                                            kElementArrayBuffer);
  } else {
    primitive.indices =
        builder.AddIntegers(indices, kUnsignedInt, TINYGLTF_TYPE_SCALAR, kElementArrayBuffer);
  }
  tinygltf::Mesh mesh;
  mesh.name = "stick_figure";
  mesh.primitives.push_back(std::move(primitive));
  model.meshes.push_back(std::move(mesh));
  tinygltf::Node node;
  node.name = "stick_figure";
  node.mesh = static_cast<int>(model.meshes.size()) - 1;
  node.skin = 0;
  model.nodes.push_back(std::move(node));
  model.scenes[0].nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
}

void AddChannel(tinygltf::Animation& animation, int time_accessor, int output_accessor, int node,
                const char* path) {
  tinygltf::AnimationSampler sampler;
  sampler.input = time_accessor;
  sampler.output = output_accessor;
  sampler.interpolation = "LINEAR";
  animation.samplers.push_back(std::move(sampler));
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
  channel.target_node = node;
  channel.target_path = path;
  animation.channels.push_back(std::move(channel));
}

// One animation over `range`: rotation, translation and scale tracks of every joint with such
// channels, sampled at every frame.
void AddAnimation(const Clip& clip, FrameRange range, const std::string& name, double scale,
                  bool z_up, int time_accessor, ModelBuilder& builder, tinygltf::Model& model) {
  tinygltf::Animation animation;
  animation.name = name;
  const Skeleton& skeleton = clip.skeleton;
  const Eigen::Matrix3d to_y_up = ZUpToYUp();
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    if (joint.end_site) continue;
    const bool root_fix = joint.parent < 0 && z_up;
    const bool has_rotation =
        root_fix || std::any_of(joint.channels.begin(), joint.channels.end(), IsRotation);
    const bool has_position = std::any_of(joint.channels.begin(), joint.channels.end(), IsPosition);
    const bool has_scale = std::any_of(joint.channels.begin(), joint.channels.end(), IsScale);
    std::vector<float> rotations, translations, scales;
    Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
    for (int f = range.begin; f < range.end; ++f) {
      const FrameRef frame = clip.values.row(f);
      Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
      Eigen::Vector3d s = Eigen::Vector3d::Ones();
      for (size_t c = 0; c < joint.channels.size(); ++c) {
        const double v = frame[joint.first_channel + static_cast<Eigen::Index>(c)];
        if (IsRotation(joint.channels[c])) r = r * AxisRotation(ChannelAxis(joint.channels[c]), v);
        if (IsScale(joint.channels[c])) s[ChannelAxis(joint.channels[c])] = v;
      }
      Eigen::Vector3d t = JointLocalTranslation(joint, frame) * scale;
      if (root_fix) {
        r = to_y_up * r;
        t = to_y_up * t;
      }
      if (has_rotation) {
        Eigen::Quaterniond q(r);
        q.normalize();
        if (f > range.begin && previous.dot(q) < 0.0) q.coeffs() = -q.coeffs();
        previous = q;
        rotations.insert(rotations.end(), {static_cast<float>(q.x()), static_cast<float>(q.y()),
                                           static_cast<float>(q.z()), static_cast<float>(q.w())});
      }
      if (has_position) AppendVector(translations, t);
      if (has_scale) AppendVector(scales, s);
    }
    if (has_rotation) {
      AddChannel(animation, time_accessor,
                 builder.AddFloats(rotations, TINYGLTF_TYPE_VEC4, false, kNoTarget), j, "rotation");
    }
    if (has_position) {
      AddChannel(animation, time_accessor,
                 builder.AddFloats(translations, TINYGLTF_TYPE_VEC3, false, kNoTarget), j,
                 "translation");
    }
    if (has_scale) {
      AddChannel(animation, time_accessor,
                 builder.AddFloats(scales, TINYGLTF_TYPE_VEC3, false, kNoTarget), j, "scale");
    }
  }
  if (!animation.channels.empty()) model.animations.push_back(std::move(animation));
}

Result<tinygltf::Model> BuildModel(const Clip& clip, const GltfWriteOptions& options) {
  if (Status s = clip.Validate(); !s) return s.error();
  if (Status s = options.Validate(clip); !s) return s.error();
  const Skeleton& skeleton = clip.skeleton;
  const double scale = options.metres_per_unit.value_or(GuessMetresPerUnit(skeleton));
  if (Status s = CheckGltfCanHold(clip, scale, options); !s) return s.error();
  const RestPose rest = ComputeRestPose(skeleton, scale, options.source_z_up);

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "Choros";
  ModelBuilder builder(model);
  model.scenes.resize(1);
  model.defaultScene = 0;

  const std::vector<int> no_children;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    tinygltf::Node node;
    node.name = skeleton.joints[static_cast<size_t>(j)].name;
    const Eigen::Vector3d& t = rest.local_translation[static_cast<size_t>(j)];
    node.translation = {t.x(), t.y(), t.z()};
    const Eigen::Quaterniond q(rest.local_rotation[static_cast<size_t>(j)]);
    if (!q.isApprox(Eigen::Quaterniond::Identity())) node.rotation = {q.x(), q.y(), q.z(), q.w()};
    node.children = skeleton.Children(j);
    model.nodes.push_back(std::move(node));
  }
  model.scenes[0].nodes.push_back(0);

  std::vector<float> inverse_binds;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    Eigen::Matrix4d m = rest.world[static_cast<size_t>(j)].inverse().matrix();
    m.row(3) << 0, 0, 0, 1;
    for (int k = 0; k < 16; ++k) inverse_binds.push_back(static_cast<float>(m(k % 4, k / 4)));
  }
  tinygltf::Skin skin;
  skin.name = "skeleton";
  skin.skeleton = 0;
  skin.inverseBindMatrices = builder.AddFloats(inverse_binds, TINYGLTF_TYPE_MAT4, false, kNoTarget);
  for (int j = 0; j < skeleton.joint_count(); ++j) skin.joints.push_back(j);
  model.skins.push_back(std::move(skin));

  if (options.mesh) {
    const double extent_m = RestPoseExtent(skeleton) * scale;
    AddStickFigureMesh(skeleton, rest, std::max(kBoneHalfWidthPerExtent * extent_m, 1e-4), builder,
                       model);
  }

  // Animations of equal length share one time accessor.
  std::map<int, int> time_accessors;
  auto time_accessor = [&](int frames) {
    auto it = time_accessors.find(frames);
    if (it != time_accessors.end()) return it->second;
    std::vector<float> times(static_cast<size_t>(frames));
    for (int i = 0; i < frames; ++i)
      times[static_cast<size_t>(i)] = static_cast<float>(i / clip.frame_rate_hz);
    const int index = builder.AddFloats(times, TINYGLTF_TYPE_SCALAR, true, kNoTarget);
    time_accessors.emplace(frames, index);
    return index;
  };
  AddAnimation(clip, clip.all_frames(), options.animation_name, scale, options.source_z_up,
               time_accessor(clip.frame_count()), builder, model);
  for (const NamedFrameRange& extra : options.extra_animations) {
    AddAnimation(extra.source != nullptr ? *extra.source : clip, extra.frames, extra.name, scale,
                 options.source_z_up, time_accessor(extra.frames.size()), builder, model);
  }
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);
  // What CheckGltfCanHold does not see joint by joint (a skeleton whose summed offsets overflow,
  // an extra animation's source clip) is still never written as Infinity.
  if (!builder.all_finite()) {
    return MakeError(
        "the clip has lengths too large for glTF's 32-bit floats (at most 3.4e+38 "
        "after scaling by " +
        FormatValue(scale) + ")");
  }
  return model;
}

// A relative URI for a file name: everything but unreserved characters percent-encoded.
std::string FileNameToUri(const std::string& name) {
  static const char* kHex = "0123456789ABCDEF";
  std::string uri;
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      uri += ch;
    } else {
      uri += '%';
      uri += kHex[c >> 4];
      uri += kHex[c & 15];
    }
  }
  return uri;
}

Result<std::string> Serialize(const tinygltf::Model& model, bool binary) {
  try {
    tinygltf::TinyGLTF gltf;
    std::ostringstream out;
    if (!gltf.WriteGltfSceneToStream(&model, out, !binary, binary)) {
      return MakeError("glTF serialisation failed");
    }
    return out.str();
  } catch (const std::exception& e) {
    // nlohmann::json throws on joint names that are not valid UTF-8.
    return MakeError(std::string("glTF serialisation failed: ") + e.what());
  }
}

}  // namespace

Status GltfWriteOptions::Validate(const Clip& clip) const {
  if (metres_per_unit && !(std::isfinite(*metres_per_unit) && *metres_per_unit > 0.0)) {
    return MakeError("the glTF scale (metres per unit) must be a finite number > 0");
  }
  if (animation_name.empty()) return MakeError("the glTF animation name must not be empty");
  for (const NamedFrameRange& extra : extra_animations) {
    if (extra.name.empty()) return MakeError("every extra glTF animation needs a name");
    const Clip& source = extra.source != nullptr ? *extra.source : clip;
    if (extra.source != nullptr) {
      if (Status s = CompareSkeletons(clip.skeleton, source.skeleton); !s) {
        return MakeError("extra glTF animation '" + extra.name +
                         "' comes from a clip with another skeleton: " + s.error().message);
      }
      if (source.frame_rate_hz != clip.frame_rate_hz ||
          source.channel_count() != clip.channel_count()) {
        return MakeError("extra glTF animation '" + extra.name +
                         "' comes from a clip with another frame rate or channel layout");
      }
    }
    if (extra.frames.empty() || extra.frames.begin < 0 || extra.frames.end > source.frame_count()) {
      return MakeError("extra glTF animation '" + extra.name + "' has frames [" +
                       std::to_string(extra.frames.begin) + ", " +
                       std::to_string(extra.frames.end) + ") outside the clip's " +
                       std::to_string(source.frame_count()) + " frames");
    }
  }
  return Status::Ok();
}

double GuessMetresPerUnit(const Skeleton& skeleton) {
  return GuessLengthUnit(skeleton).metres_per_unit;
}

Result<std::string> EncodeGlb(const Clip& clip, const GltfWriteOptions& options) {
  Result<tinygltf::Model> model = BuildModel(clip, options);
  if (!model) return model.error();
  return Serialize(*model, true);
}

Result<GltfTextFiles> EncodeGltf(const Clip& clip, const GltfWriteOptions& options,
                                 const std::string& bin_file_name) {
  Result<tinygltf::Model> model = BuildModel(clip, options);
  if (!model) return model.error();
  GltfTextFiles files;
  std::vector<unsigned char>& data = model->buffers[0].data;
  files.bin.assign(data.begin(), data.end());
  data.clear();  // tinygltf would embed it as base64; we point the buffer at the .bin instead
  Result<std::string> text = Serialize(*model, false);
  if (!text) return text.error();
  try {
    nlohmann::json json = nlohmann::json::parse(*text);
    json["buffers"] =
        nlohmann::json::array({{{"byteLength", files.bin.size()},
                                {"uri", FileNameToUri(bin_file_name)},
                                {"extras", {{kGltfChecksumKey, GltfBufferChecksum(files.bin)}}}}});
    files.json = json.dump(1);
  } catch (const std::exception& e) {
    return MakeError(std::string("glTF serialisation failed: ") + e.what());
  }
  return files;
}

Status WriteGltfFile(const Clip& clip, const std::string& path, const GltfWriteOptions& options,
                     const TaskContext& task) {
  const std::string extension = FileExtension(path);
  if (extension == "glb") {
    Result<std::string> bytes = EncodeGlb(clip, options);
    if (!bytes) return Error{bytes.error().message, path, 0, 0};
    return WriteFileAtomically(path, *bytes, task);
  }
  if (extension != "gltf") return MakeFileError(path, 0, 0, "expected a .gltf or .glb file name");
  const std::string bin_path = GltfBinPath(path);
  Result<GltfTextFiles> files =
      EncodeGltf(clip, options, std::filesystem::path(bin_path).filename().string());
  if (!files) return Error{files.error().message, path, 0, 0};
  // Both written before either replaces anything, the .bin renamed first.
  return WriteFilesAtomically({{bin_path, files->bin}, {path, files->json}}, task);
}

std::string GltfBinPath(const std::string& gltf_path) {
  return std::filesystem::path(gltf_path).replace_extension(".bin").string();
}

}  // namespace choros
