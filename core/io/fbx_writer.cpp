#include "core/io/fbx_writer.h"

#include <cmath>
#include <set>

#include "core/base/file_util.h"
#include "core/io/fbx_records.h"
#include "core/io/gltf_writer.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"

namespace choros {
namespace {

constexpr std::int64_t kKTimePerSecond = 46186158000;
constexpr double kUnchanged = 1e-9;
// FBX Euler XYZ (R = Rz Ry Rx) in our EulerToMatrix order.
constexpr EulerAxes kFbxEulerAxes = {2, 1, 0};

Eigen::Matrix4d Compose(const FbxTransform& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = t.rotation.normalized().toRotationMatrix() * t.scale.asDiagonal();
  m.topRightCorner<3, 1>() = t.translation;
  return m;
}

std::vector<double> MatrixValues(const Eigen::Matrix4d& m) {
  return std::vector<double>(m.data(), m.data() + 16);  // column-major
}

// Euler XYZ degrees (x, y, z) of a rotation, near `previous` (same layout).
Eigen::Vector3d EulerXyz(const Eigen::Quaterniond& q, const Eigen::Vector3d& previous) {
  const Eigen::Vector3d zyx =
      MatrixToEuler(kFbxEulerAxes, q.normalized().toRotationMatrix(),
                    Eigen::Vector3d(previous.z(), previous.y(), previous.x()));
  return {zyx[2], zyx[1], zyx[0]};
}

bool AllFinite(const FbxTransform& t) {
  return t.translation.allFinite() && t.rotation.coeffs().allFinite() && t.rotation.norm() > 1e-6 &&
         t.scale.allFinite();
}

class IdSource {
 public:
  std::int64_t Next() { return next_++; }

 private:
  std::int64_t next_ = 1000000;
};

FbxRecord& AddObject(FbxRecord& objects, const char* record, std::int64_t id,
                     const std::string& name, const char* object_class, const char* subclass) {
  FbxRecord& r = objects.Add(record);
  r.Int64(id).String(FbxObjectName(name, object_class)).String(subclass);
  return r;
}

void Connect(FbxRecord& connections, std::int64_t child, std::int64_t parent) {
  connections.Add("C").String("OO").Int64(child).Int64(parent);
}
void ConnectProperty(FbxRecord& connections, std::int64_t child, std::int64_t parent,
                     const char* property) {
  connections.Add("C").String("OP").Int64(child).Int64(parent).String(property);
}

void AddVector(FbxRecord& props, const char* name, const char* type, const char* label,
               const char* flags, const Eigen::Vector3d& v) {
  props.Add(FbxProperty(name, type, label, flags)).Double(v.x()).Double(v.y()).Double(v.z());
}

FbxRecord GlobalSettings(const FbxScene& scene, std::int64_t stop) {
  FbxRecord settings("GlobalSettings");
  settings.Add("Version").Int32(1000);
  FbxRecord& p = settings.Add("Properties70");
  const auto integer = [&](const char* name, int value) {
    p.Add(FbxProperty(name, "int", "Integer", "")).Int32(value);
  };
  integer("UpAxis", 1);
  integer("UpAxisSign", 1);
  integer("FrontAxis", 2);
  integer("FrontAxisSign", 1);
  integer("CoordAxis", 0);
  integer("CoordAxisSign", 1);
  integer("OriginalUpAxis", 1);
  integer("OriginalUpAxisSign", 1);
  const double centimetres = scene.metres_per_unit * 100.0;
  p.Add(FbxProperty("UnitScaleFactor", "double", "Number", "")).Double(centimetres);
  p.Add(FbxProperty("OriginalUnitScaleFactor", "double", "Number", "")).Double(centimetres);
  p.Add(FbxProperty("TimeMode", "enum", "", "")).Int32(14);  // custom frame rate
  p.Add(FbxProperty("TimeSpanStart", "KTime", "Time", "")).Int64(0);
  p.Add(FbxProperty("TimeSpanStop", "KTime", "Time", "")).Int64(stop);
  p.Add(FbxProperty("CustomFrameRate", "double", "Number", "")).Double(scene.frame_rate_hz);
  return settings;
}

FbxRecord HeaderExtension() {
  FbxRecord header("FBXHeaderExtension");
  header.Add("FBXHeaderVersion").Int32(1003);
  header.Add("FBXVersion").Int32(static_cast<std::int32_t>(kFbxVersion));
  FbxRecord& stamp = header.Add("CreationTimeStamp");
  stamp.Add("Version").Int32(1000);
  for (const auto& [field, value] : std::vector<std::pair<const char*, int>>{{"Year", 1970},
                                                                             {"Month", 1},
                                                                             {"Day", 1},
                                                                             {"Hour", 10},
                                                                             {"Minute", 0},
                                                                             {"Second", 0},
                                                                             {"Millisecond", 0}}) {
    stamp.Add(field).Int32(value);
  }
  header.Add("Creator").String("Choros");
  return header;
}

void AddModel(FbxRecord& objects, std::int64_t id, const std::string& name, const char* type,
              const FbxTransform& rest) {
  FbxRecord& model = AddObject(objects, "Model", id, name, "Model", type);
  model.Add("Version").Int32(232);
  FbxRecord& p = model.Add("Properties70");
  AddVector(p, "Lcl Translation", "Lcl Translation", "", "A", rest.translation);
  AddVector(p, "Lcl Rotation", "Lcl Rotation", "", "A",
            EulerXyz(rest.rotation, Eigen::Vector3d::Zero()));
  AddVector(p, "Lcl Scaling", "Lcl Scaling", "", "A", rest.scale);
  model.Add("Shading").Bool(true);
  model.Add("Culling").String("CullingOff");
}

void AddNodeAttribute(FbxRecord& objects, std::int64_t id, const std::string& name,
                      const char* type, const char* flags) {
  FbxRecord& attribute = AddObject(objects, "NodeAttribute", id, name, "NodeAttribute", type);
  attribute.Add("TypeFlags").String(flags);
}

// Geometry, material, texture, skin and clusters of one mesh; returns the mesh model's id.
std::int64_t AddMesh(FbxRecord& objects, FbxRecord& connections, IdSource& ids,
                     const FbxScene& scene, const std::vector<Eigen::Matrix4d>& bind_world,
                     const FbxMesh& mesh, const std::vector<std::int64_t>& bone_ids,
                     std::int64_t parent) {
  const std::int64_t model = ids.Next();
  AddModel(objects, model, mesh.name, "Mesh", FbxTransform{});
  Connect(connections, model, parent);

  const std::int64_t geometry = ids.Next();
  FbxRecord g("Geometry");
  g.Int64(geometry).String(FbxObjectName(mesh.name, "Geometry")).String("Mesh");
  g.Add("Properties70");
  g.Add("GeometryVersion").Int32(124);
  std::vector<double> vertices;
  vertices.reserve(3 * mesh.positions.size());
  for (const Eigen::Vector3f& v : mesh.positions) {
    for (int a = 0; a < 3; ++a) vertices.push_back(v[a]);
  }
  g.Add("Vertices").DoubleArray(vertices);
  std::vector<std::int32_t> polygons(mesh.indices.begin(), mesh.indices.end());
  for (size_t i = 2; i < polygons.size(); i += 3) polygons[i] = ~polygons[i];  // polygon ends
  g.Add("PolygonVertexIndex").Int32Array(polygons);
  // Layer elements, then the Layer that lists them.
  FbxRecord layer("Layer");
  layer.Int32(0);
  layer.Add("Version").Int32(100);
  const auto begin_element = [&](const char* type, const char* name, const char* mapping,
                                 const char* reference) -> FbxRecord& {
    FbxRecord& entry = layer.Add("LayerElement");
    entry.Add("Type").String(type);
    entry.Add("TypedIndex").Int32(0);
    FbxRecord& element = g.Add(type);
    element.Int32(0);
    element.Add("Version").Int32(101);
    element.Add("Name").String(name);
    element.Add("MappingInformationType").String(mapping);
    element.Add("ReferenceInformationType").String(reference);
    return element;
  };
  if (!mesh.normals.empty()) {
    std::vector<double> values;
    values.reserve(3 * mesh.normals.size());
    for (const Eigen::Vector3f& n : mesh.normals) {
      for (int a = 0; a < 3; ++a) values.push_back(n[a]);
    }
    begin_element("LayerElementNormal", "", "ByVertice", "Direct")
        .Add("Normals")
        .DoubleArray(values);
  }
  if (!mesh.texcoords.empty()) {
    std::vector<double> values;
    values.reserve(2 * mesh.texcoords.size());
    for (const Eigen::Vector2f& t : mesh.texcoords) {
      values.push_back(t.x());
      values.push_back(1.0 - t.y());  // FBX's v points up
    }
    FbxRecord& uv = begin_element("LayerElementUV", "UVMap", "ByPolygonVertex", "IndexToDirect");
    uv.Add("UV").DoubleArray(values);
    const std::vector<std::int32_t> uv_index(mesh.indices.begin(), mesh.indices.end());
    uv.Add("UVIndex").Int32Array(uv_index);
  }
  begin_element("LayerElementMaterial", "", "AllSame", "IndexToDirect")
      .Add("Materials")
      .Int32Array(std::vector<std::int32_t>{0});
  g.Add(std::move(layer));
  objects.Add(std::move(g));
  Connect(connections, geometry, model);

  const std::int64_t material = ids.Next();
  FbxRecord& m = AddObject(objects, "Material", material, mesh.name + "_material", "Material", "");
  m.Add("Version").Int32(102);
  m.Add("ShadingModel").String("phong");
  m.Add("MultiLayer").Int32(0);
  FbxRecord& mp = m.Add("Properties70");
  const Eigen::Vector3d color = mesh.base_color.head<3>().cast<double>();
  AddVector(mp, "DiffuseColor", "Color", "", "A", color);
  mp.Add(FbxProperty("DiffuseFactor", "Number", "", "A")).Double(1.0);
  mp.Add(FbxProperty("Opacity", "double", "Number", "")).Double(mesh.base_color.w());
  Connect(connections, material, model);
  if (!mesh.texture_file.empty()) {
    const std::int64_t texture = ids.Next();
    const std::int64_t video = ids.Next();
    FbxRecord& t = AddObject(objects, "Texture", texture, mesh.texture_file, "Texture", "");
    t.Add("Type").String("TextureVideoClip");
    t.Add("Version").Int32(202);
    t.Add("TextureName").String(FbxObjectName(mesh.texture_file, "Texture"));
    t.Add("Media").String(FbxObjectName(mesh.texture_file, "Video"));
    t.Add("FileName").String(mesh.texture_file);
    t.Add("RelativeFilename").String(mesh.texture_file);
    FbxRecord& v = AddObject(objects, "Video", video, mesh.texture_file, "Video", "Clip");
    v.Add("Type").String("Clip");
    v.Add("Properties70")
        .Add(FbxProperty("Path", "KString", "XRefUrl", ""))
        .String(mesh.texture_file);
    v.Add("UseMipMap").Int32(0);
    v.Add("Filename").String(mesh.texture_file);
    v.Add("RelativeFilename").String(mesh.texture_file);
    v.Add("Content").Raw(mesh.texture_bytes);
    ConnectProperty(connections, texture, material, "DiffuseColor");
    Connect(connections, video, texture);
  }

  // Skin: one cluster per bone with weights.
  const size_t bones = scene.bones.size();
  std::vector<std::vector<std::int32_t>> indexes(bones);
  std::vector<std::vector<double>> weights(bones);
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    for (int k = 0; k < 4; ++k) {
      const float w = mesh.weights[v][k];
      if (w <= 0.0f) continue;
      const auto b = static_cast<size_t>(mesh.joints[v][static_cast<size_t>(k)]);
      indexes[b].push_back(static_cast<std::int32_t>(v));
      weights[b].push_back(w);
    }
  }
  const std::int64_t skin = ids.Next();
  FbxRecord& s = AddObject(objects, "Deformer", skin, mesh.name + "_skin", "Deformer", "Skin");
  s.Add("Version").Int32(101);
  s.Add("Link_DeformAcuracy").Double(50.0);
  Connect(connections, skin, geometry);
  for (size_t b = 0; b < bones; ++b) {
    if (indexes[b].empty()) continue;
    const std::int64_t cluster = ids.Next();
    FbxRecord& c = AddObject(objects, "Deformer", cluster, mesh.name + "_" + scene.bones[b].name,
                             "SubDeformer", "Cluster");
    c.Add("Version").Int32(100);
    c.Add("UserData").String("").String("");
    c.Add("Indexes").Int32Array(indexes[b]);
    c.Add("Weights").DoubleArray(weights[b]);
    const Eigen::Matrix4d& link = bind_world[b];
    c.Add("Transform").DoubleArray(MatrixValues(link.inverse()));
    c.Add("TransformLink").DoubleArray(MatrixValues(link));
    Connect(connections, cluster, skin);
    Connect(connections, bone_ids[b], cluster);
  }
  return model;
}

// Three curves on a T/R/S curve node of one bone.
void AddCurves(FbxRecord& objects, FbxRecord& connections, IdSource& ids, std::int64_t layer,
               std::int64_t bone, const char* node_name, const char* property,
               const std::vector<std::int64_t>& times, const std::vector<Eigen::Vector3d>& values) {
  const std::int64_t node = ids.Next();
  FbxRecord& n = AddObject(objects, "AnimationCurveNode", node, node_name, "AnimCurveNode", "");
  FbxRecord& p = n.Add("Properties70");
  const char* axes[3] = {"d|X", "d|Y", "d|Z"};
  for (int a = 0; a < 3; ++a) p.Add(FbxProperty(axes[a], "Number", "", "A")).Double(values[0][a]);
  Connect(connections, node, layer);
  ConnectProperty(connections, node, bone, property);
  const std::vector<std::int32_t> flags = {0x00000004};  // linear interpolation
  const std::vector<float> attribute_data = {0.0f, 0.0f, 0.0f, 0.0f};
  const std::vector<std::int32_t> ref_count = {static_cast<std::int32_t>(times.size())};
  for (int a = 0; a < 3; ++a) {
    const std::int64_t curve = ids.Next();
    FbxRecord& c = AddObject(objects, "AnimationCurve", curve, "", "AnimCurve", "");
    c.Add("Default").Double(values[0][a]);
    c.Add("KeyVer").Int32(4008);
    c.Add("KeyTime").Int64Array(times);
    std::vector<float> keys(values.size());
    for (size_t f = 0; f < values.size(); ++f) keys[f] = static_cast<float>(values[f][a]);
    c.Add("KeyValueFloat").FloatArray(keys);
    c.Add("KeyAttrFlags").Int32Array(flags);
    c.Add("KeyAttrDataFloat").FloatArray(attribute_data);
    c.Add("KeyAttrRefCount").Int32Array(ref_count);
    ConnectProperty(connections, curve, node, axes[a]);
  }
}

bool Differs(const std::vector<Eigen::Vector3d>& values, const Eigen::Vector3d& rest) {
  for (const Eigen::Vector3d& v : values) {
    if ((v - rest).norm() > kUnchanged * std::max(1.0, rest.norm())) return true;
  }
  return false;
}

}  // namespace

Status FbxScene::Validate() const {
  if (root_name.empty() || root_name.find('\0') != std::string::npos) {
    return MakeError("the FBX root needs a name without NUL bytes");
  }
  if (bones.empty()) return MakeError("an FBX scene needs at least one bone");
  if (!AllFinite(root_transform)) return MakeError("the FBX root has a bad transform");
  std::set<std::string> names;
  for (size_t b = 0; b < bones.size(); ++b) {
    const FbxBone& bone = bones[b];
    if (bone.name.empty() || bone.name.find('\0') != std::string::npos) {
      return MakeError("bone " + std::to_string(b) + " needs a name without NUL bytes");
    }
    if (!names.insert(bone.name).second) {
      return MakeError("two bones are named '" + bone.name + "'; FBX bones need unique names");
    }
    if (bone.parent < -1 || bone.parent >= static_cast<int>(b)) {
      return MakeError("bone '" + bone.name + "' has a parent that does not precede it");
    }
    if (!AllFinite(bone.rest)) return MakeError("bone '" + bone.name + "' has a bad rest pose");
  }
  if (!bind_world.empty() && bind_world.size() != bones.size()) {
    return MakeError("the FBX bind pose has " + std::to_string(bind_world.size()) +
                     " matrices for " + std::to_string(bones.size()) + " bones");
  }
  for (const Eigen::Matrix4d& m : bind_world) {
    if (!m.allFinite() || std::abs(m.topLeftCorner<3, 3>().determinant()) < 1e-12) {
      return MakeError("the FBX bind pose has a matrix that is not finite and invertible");
    }
  }
  if (!(std::isfinite(frame_rate_hz) && frame_rate_hz > 0.0)) {
    return MakeError("the FBX frame rate must be finite and above 0");
  }
  if (!(std::isfinite(metres_per_unit) && metres_per_unit > 0.0)) {
    return MakeError("the FBX unit (metres per unit) must be finite and above 0");
  }
  if (frames.empty()) return MakeError("an FBX animation needs at least one frame");
  if (static_cast<double>(frames.size()) / frame_rate_hz > 1e8) {
    return MakeError("the FBX animation is too long for FBX times");
  }
  if (animation_name.find('\0') != std::string::npos) {
    return MakeError("the FBX animation name must not hold NUL bytes");
  }
  for (size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].size() != bones.size()) {
      return MakeError("FBX frame " + std::to_string(f) + " has " +
                       std::to_string(frames[f].size()) + " transforms for " +
                       std::to_string(bones.size()) + " bones");
    }
    for (size_t b = 0; b < bones.size(); ++b) {
      if (!AllFinite(frames[f][b])) {
        return MakeError("bone '" + bones[b].name + "' has a value that is not finite at frame " +
                         std::to_string(f));
      }
    }
  }
  for (const FbxMesh& mesh : meshes) {
    const size_t n = mesh.positions.size();
    const std::string what = "mesh '" + mesh.name + "'";
    if (mesh.name.find('\0') != std::string::npos ||
        mesh.texture_file.find('\0') != std::string::npos)
      return MakeError(what + " has a name with a NUL byte");
    if (n == 0 || mesh.indices.empty() || mesh.indices.size() % 3 != 0)
      return MakeError(what + " needs vertices and whole triangles");
    if ((!mesh.normals.empty() && mesh.normals.size() != n) ||
        (!mesh.texcoords.empty() && mesh.texcoords.size() != n) || mesh.joints.size() != n ||
        mesh.weights.size() != n) {
      return MakeError(what + " has per-vertex arrays of different lengths");
    }
    for (std::uint32_t i : mesh.indices) {
      if (i >= n) return MakeError(what + " has a triangle index beyond its vertices");
    }
    for (size_t v = 0; v < n; ++v) {
      if (!mesh.positions[v].allFinite() || !mesh.weights[v].allFinite())
        return MakeError(what + " has a value that is not finite");
      for (int k = 0; k < 4; ++k) {
        const int j = mesh.joints[v][static_cast<size_t>(k)];
        if (mesh.weights[v][k] > 0.0f && (j < 0 || j >= static_cast<int>(bones.size())))
          return MakeError(what + " weighs a vertex to a bone that does not exist");
      }
    }
  }
  return Status::Ok();
}

Result<std::string> EncodeFbx(const FbxScene& scene, const TaskContext& task) {
  if (Status s = scene.Validate(); !s.ok()) return s.error();
  const size_t bones = scene.bones.size();
  const size_t frames = scene.frames.size();
  std::vector<std::int64_t> times(frames);
  for (size_t f = 0; f < frames; ++f) {
    times[f] = static_cast<std::int64_t>(
        std::llround(static_cast<double>(f) / scene.frame_rate_hz * kKTimePerSecond));
  }
  std::vector<Eigen::Matrix4d> bind_world = scene.bind_world;  // default: the rest pose
  if (bind_world.empty()) {
    bind_world.resize(bones);
    for (size_t b = 0; b < bones; ++b) {
      const FbxBone& bone = scene.bones[b];
      const Eigen::Matrix4d local = Compose(bone.rest);
      bind_world[b] = (bone.parent < 0 ? Compose(scene.root_transform)
                                       : bind_world[static_cast<size_t>(bone.parent)]) *
                      local;
    }
  }

  IdSource ids;
  FbxRecord objects("Objects");
  FbxRecord connections("Connections");
  const std::int64_t root = ids.Next();
  AddModel(objects, root, scene.root_name, "Null", scene.root_transform);
  const std::int64_t root_attribute = ids.Next();
  AddNodeAttribute(objects, root_attribute, scene.root_name, "Null", "Null");
  Connect(connections, root, 0);
  Connect(connections, root_attribute, root);
  std::vector<std::int64_t> bone_ids(bones);
  for (size_t b = 0; b < bones; ++b) {
    const FbxBone& bone = scene.bones[b];
    bone_ids[b] = ids.Next();
    AddModel(objects, bone_ids[b], bone.name, "LimbNode", bone.rest);
    const std::int64_t attribute = ids.Next();
    AddNodeAttribute(objects, attribute, bone.name, "LimbNode", "Skeleton");
    Connect(connections, attribute, bone_ids[b]);
    Connect(connections, bone_ids[b],
            bone.parent < 0 ? root : bone_ids[static_cast<size_t>(bone.parent)]);
  }
  std::vector<std::int64_t> mesh_ids;
  for (const FbxMesh& mesh : scene.meshes) {
    mesh_ids.push_back(AddMesh(objects, connections, ids, scene, bind_world, mesh, bone_ids, 0));
  }
  if (!scene.meshes.empty()) {
    FbxRecord& pose = AddObject(objects, "Pose", ids.Next(), "BindPose", "Pose", "BindPose");
    pose.Add("Type").String("BindPose");
    pose.Add("Version").Int32(100);
    pose.Add("NbPoseNodes").Int32(static_cast<std::int32_t>(bones + mesh_ids.size()));
    for (size_t b = 0; b < bones; ++b) {
      FbxRecord& node = pose.Add("PoseNode");
      node.Add("Node").Int64(bone_ids[b]);
      node.Add("Matrix").DoubleArray(MatrixValues(bind_world[b]));
    }
    for (std::int64_t mesh : mesh_ids) {
      FbxRecord& node = pose.Add("PoseNode");
      node.Add("Node").Int64(mesh);
      node.Add("Matrix").DoubleArray(MatrixValues(Eigen::Matrix4d::Identity()));
    }
  }

  const std::int64_t stop = times.back();
  const std::int64_t stack = ids.Next();
  FbxRecord& s = AddObject(objects, "AnimationStack", stack, scene.animation_name, "AnimStack", "");
  FbxRecord& sp = s.Add("Properties70");
  for (const char* name : {"LocalStart", "ReferenceStart"})
    sp.Add(FbxProperty(name, "KTime", "Time", "")).Int64(0);
  for (const char* name : {"LocalStop", "ReferenceStop"})
    sp.Add(FbxProperty(name, "KTime", "Time", "")).Int64(stop);
  const std::int64_t layer = ids.Next();
  // An (empty) child block: Assimp reads the layer's scope.
  AddObject(objects, "AnimationLayer", layer, "BaseLayer", "AnimLayer", "").Add("Properties70");
  Connect(connections, layer, stack);
  for (size_t b = 0; b < bones; ++b) {
    if (b % 16 == 0 && task.Cancelled()) return CancelledError();
    const FbxBone& bone = scene.bones[b];
    std::vector<Eigen::Vector3d> translation(frames), rotation(frames), scale(frames);
    Eigen::Vector3d previous = EulerXyz(bone.rest.rotation, Eigen::Vector3d::Zero());
    const Eigen::Vector3d rest_rotation = previous;
    for (size_t f = 0; f < frames; ++f) {
      const FbxTransform& t = scene.frames[f][b];
      translation[f] = t.translation;
      rotation[f] = previous = EulerXyz(t.rotation, previous);
      scale[f] = t.scale;
    }
    if (Differs(translation, bone.rest.translation)) {
      AddCurves(objects, connections, ids, layer, bone_ids[b], "T", "Lcl Translation", times,
                translation);
    }
    if (Differs(rotation, rest_rotation)) {
      AddCurves(objects, connections, ids, layer, bone_ids[b], "R", "Lcl Rotation", times,
                rotation);
    }
    if (Differs(scale, bone.rest.scale)) {
      AddCurves(objects, connections, ids, layer, bone_ids[b], "S", "Lcl Scaling", times, scale);
    }
  }

  std::vector<FbxRecord> records;
  records.push_back(HeaderExtension());
  records.emplace_back("Creator").String("Choros");
  records.push_back(GlobalSettings(scene, stop));
  FbxRecord& definitions = records.emplace_back("Definitions");
  definitions.Add("Version").Int32(100);
  definitions.Add("Count").Int32(static_cast<std::int32_t>(objects.children().size()));
  std::vector<std::pair<std::string, int>> counts;
  for (const FbxRecord& object : objects.children()) {
    auto it = std::find_if(counts.begin(), counts.end(),
                           [&](const auto& c) { return c.first == object.name(); });
    if (it == counts.end()) {
      counts.emplace_back(object.name(), 1);
    } else {
      ++it->second;
    }
  }
  for (const auto& [type, count] : counts) {
    definitions.Add("ObjectType").String(type).Add("Count").Int32(count);
  }
  records.push_back(std::move(objects));
  records.push_back(std::move(connections));
  records.emplace_back("Takes").Add("Current").String("");
  return EncodeFbxDocument(std::move(records));
}

Status WriteFbxFile(const std::string& path, const FbxScene& scene, const TaskContext& task) {
  Result<std::string> bytes = EncodeFbx(scene, task);
  if (!bytes.ok()) {
    if (IsCancelledError(bytes.error())) return bytes.error();
    return MakeFileError(path, 0, 0, "cannot write FBX: " + bytes.error().message);
  }
  return WriteFileAtomically(path, *bytes, task);
}

Result<FbxScene> FbxSceneFromClip(const Clip& clip, std::optional<double> metres_per_unit) {
  if (Status s = clip.Validate(); !s.ok()) return s.error();
  FbxScene scene;
  scene.root_name = clip.name.empty() ? "Armature" : clip.name;
  scene.frame_rate_hz = clip.frame_rate_hz;
  scene.metres_per_unit = metres_per_unit ? *metres_per_unit : GuessMetresPerUnit(clip.skeleton);
  const Skeleton& skeleton = clip.skeleton;
  std::set<std::string> names;
  for (const Joint& joint : skeleton.joints) {
    FbxBone bone;
    bone.name = joint.name;
    // End Sites are often unnamed or share a name; FBX bones need unique names.
    if (bone.name.empty() || names.count(bone.name) > 0) {
      const std::string base =
          (joint.parent >= 0 ? skeleton.joints[static_cast<size_t>(joint.parent)].name
                             : std::string("joint")) +
          "_end";
      bone.name = base;
      for (int k = 2; names.count(bone.name) > 0; ++k) bone.name = base + std::to_string(k);
    }
    names.insert(bone.name);
    bone.parent = joint.parent;
    bone.rest.translation = joint.offset;
    scene.bones.push_back(std::move(bone));
  }
  scene.frames.resize(static_cast<size_t>(clip.frame_count()));
  for (int f = 0; f < clip.frame_count(); ++f) {
    const FrameRef frame = clip.values.row(f);
    std::vector<FbxTransform>& pose = scene.frames[static_cast<size_t>(f)];
    pose.resize(skeleton.joints.size());
    for (size_t j = 0; j < skeleton.joints.size(); ++j) {
      const Joint& joint = skeleton.joints[j];
      FbxTransform& t = pose[j];
      t.translation = JointLocalTranslation(joint, frame);
      const Eigen::Matrix3d m = JointLocalRotation(joint, frame);
      t.scale = m.colwise().norm().transpose();
      if (!(t.scale.minCoeff() > 0.0)) {
        return MakeError("joint '" + joint.name + "' has a zero scale at frame " +
                         std::to_string(f) + ", which FBX rotations cannot hold");
      }
      const Eigen::Matrix3d rotation = m * t.scale.cwiseInverse().asDiagonal();
      t.rotation = Eigen::Quaterniond(rotation).normalized();
    }
  }
  if (scene.root_name.find('\0') != std::string::npos) scene.root_name = "Armature";
  if (names.count(scene.root_name) > 0) scene.root_name += "_armature";
  return scene;
}

}  // namespace choros
