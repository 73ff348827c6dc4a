// Binary FBX 7.4 export of a skeleton dancing, optionally with skinned meshes: what Blender 3.4's
// and Assimp's importers read (Assimp 5.2.4's own FBX exporter writes files Blender refuses).
//
// What the file contains (the record layer is fbx_records.h):
//  - GlobalSettings: +Y up, +Z front, +X right (the scene space of our clips and of glTF), the
//    unit (UnitScaleFactor = centimetres per file unit, from `metres_per_unit`), a custom frame
//    rate (TimeMode 14, CustomFrameRate) and the time span.
//  - Models: a Null `root_name` at the scene root (transform `root_transform`) holding the
//    skeleton, one LimbNode per bone in
//    the bones' order (each with a LimbNode NodeAttribute), Lcl Translation / Rotation / Scaling =
//    the bone's rest TRS, rotations as Euler XYZ in degrees (R = Rz Ry Rx, FBX's default
//    RotationOrder) with no pre/post rotation or pivots, so a bone's world transform is
//    parent * T * R * S.
//  - Per mesh: a Mesh Model at the scene root with identity transform, a Geometry (Vertices,
//    triangles in PolygonVertexIndex, normals by vertex, UVs by polygon vertex, one material), a
//    Phong Material (the base colour) with, when the mesh has one, a Texture and a Video holding
//    the image's bytes (embedded), a Skin deformer and one Cluster per bone that weighs any vertex
//    (Indexes, Weights, Transform = inverse(bind world) * mesh world, TransformLink = bind world),
//    and a BindPose with every bone's and mesh's bind matrix.
//  - One AnimationStack `animation_name` with one layer: for every bone whose translation,
//    rotation or scale leaves its rest value, a curve node (T, R or S) on Lcl Translation /
//    Rotation / Scaling with three curves (d|X, d|Y, d|Z), one linear key per frame at
//    KTime = frame / fps * 46186158000. Euler angles are kept continuous from frame to frame.
//  - Connections linking all of the above.
// Matrices are stored column by column (the layout Blender and Assimp read).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"

namespace choros {

struct FbxTransform {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

struct FbxBone {
  std::string name;  // non-empty, unique, no NUL byte
  int parent = -1;   // earlier bone, or -1 for a bone directly below the root Null
  FbxTransform rest;
};

// A triangle mesh skinned to the bones, in scene space at the bind pose.
struct FbxMesh {
  std::string name;
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;    // per vertex, or empty
  std::vector<Eigen::Vector2f> texcoords;  // per vertex (glTF orientation: v down), or empty
  std::vector<std::uint32_t> indices;      // three per triangle
  std::vector<std::array<int, 4>> joints;  // bone indices per vertex
  std::vector<Eigen::Vector4f> weights;    // per vertex; zero weights are ignored
  Eigen::Vector4f base_color = Eigen::Vector4f::Ones();
  std::string texture_file;   // file name of the embedded image ("" = no texture)
  std::string texture_bytes;  // its encoded bytes (PNG or JPEG)
};

struct FbxScene {
  std::string root_name = "Armature";
  FbxTransform root_transform;  // the root Null's own TRS (what sits above the skeleton)
  std::vector<FbxBone> bones;
  // Scene-space bind matrix of every bone (where the meshes were bound); empty = the rest pose.
  std::vector<Eigen::Matrix4d> bind_world;
  std::vector<FbxMesh> meshes;
  std::string animation_name = "dance";
  double frame_rate_hz = 30.0;
  std::vector<std::vector<FbxTransform>> frames;  // [frame][bone], local TRS
  double metres_per_unit = 1.0;

  // The rules of the comments above: sizes, indices, names, finite values.
  [[nodiscard]] Status Validate() const;
};

// The file's bytes. `task` is polled between bones.
Result<std::string> EncodeFbx(const FbxScene& scene, const TaskContext& task = {});

// Writes the file atomically (WriteFileAtomically). Errors name the file.
Status WriteFbxFile(const std::string& path, const FbxScene& scene, const TaskContext& task = {});

// A clip as a skeleton-only scene: one bone per joint (End Sites included, as leaves), the rest
// pose its OFFSETs with identity rotations, every frame's local translation and rotation (scale
// channels as the rotation's column lengths). Units: `metres_per_unit`, or GuessMetresPerUnit.
Result<FbxScene> FbxSceneFromClip(const Clip& clip, std::optional<double> metres_per_unit = {});

}  // namespace choros
