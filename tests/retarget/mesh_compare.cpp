#include "mesh_compare.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace choros::mesh_compare {
namespace {

// Points bucketed in cubes of side `cell`: every point within `cell` of a query is in one of the
// 27 cubes around it.
class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector3f>& points, double cell)
      : points_(points), cell_(cell) {
    for (size_t i = 0; i < points.size(); ++i) cells_[Key(points[i])].push_back(i);
  }

  template <typename Visit>
  void ForNear(const Eigen::Vector3f& p, Visit visit) const {
    const auto [x, y, z] = Key(p);
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find({x + dx, y + dy, z + dz});
          if (it == cells_.end()) continue;
          for (size_t i : it->second) {
            const double d = (points_[i] - p).cast<double>().norm();
            if (d <= cell_) visit(i, d);
          }
        }
      }
    }
  }

 private:
  using Cell = std::tuple<long, long, long>;
  Cell Key(const Eigen::Vector3f& p) const {
    return {std::lround(std::floor(p.x() / cell_)), std::lround(std::floor(p.y() / cell_)),
            std::lround(std::floor(p.z() / cell_))};
  }
  const std::vector<Eigen::Vector3f>& points_;
  double cell_;
  std::map<Cell, std::vector<size_t>> cells_;
};

void CompareOneWay(const SkinnedPoints& a, const SkinnedPoints& b, double tolerance,
                   PointSetGap& gap) {
  const PointGrid grid(b.positions, tolerance);
  for (size_t i = 0; i < a.positions.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    double best_uv = std::numeric_limits<double>::infinity();
    double best_normal = std::numeric_limits<double>::infinity();
    grid.ForNear(a.positions[i], [&](size_t k, double d) {
      nearest = std::min(nearest, d);
      if (a.texcoords[i].allFinite() && b.texcoords[k].allFinite()) {
        best_uv = std::min(best_uv, (a.texcoords[i] - b.texcoords[k]).cast<double>().norm());
      }
      const double cosine = std::clamp<double>(a.normals[i].dot(b.normals[k]), -1.0, 1.0);
      best_normal = std::min(best_normal, std::acos(cosine) * 180.0 / M_PI);
    });
    if (!std::isfinite(nearest)) {
      ++gap.unmatched;
      continue;
    }
    gap.worst_position = std::max(gap.worst_position, nearest);
    if (std::isfinite(best_uv)) gap.worst_texcoord = std::max(gap.worst_texcoord, best_uv);
    gap.worst_normal_deg = std::max(gap.worst_normal_deg, best_normal);
  }
}

}  // namespace

::testing::AssertionResult LoadWithMesh(const std::string& path, Loaded& out) {
  Result<Character> character = LoadCharacter(path);
  if (!character.ok()) return ::testing::AssertionFailure() << character.error().Format();
  Result<CharacterMeshData> mesh = LoadCharacterMesh(*character);
  if (!mesh.ok()) return ::testing::AssertionFailure() << mesh.error().Format();
  out.character = std::move(*character);
  out.mesh = std::move(*mesh);
  return ::testing::AssertionSuccess();
}

SkinnedPoints SkinAll(const Character& character, const CharacterMeshData& mesh,
                      const std::vector<Eigen::Matrix4d>& world) {
  const std::vector<Eigen::Matrix4f> skinning = SkinningMatrices(character, world);
  SkinnedPoints out;
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  for (const CharacterPrimitive& primitive : mesh.primitives) {
    SkinPrimitive(primitive, skinning, positions, normals);
    out.positions.insert(out.positions.end(), positions.begin(), positions.end());
    out.normals.insert(out.normals.end(), normals.begin(), normals.end());
    for (size_t v = 0; v < positions.size(); ++v) {
      out.texcoords.push_back(v < primitive.texcoords.size()
                                  ? primitive.texcoords[v]
                                  : Eigen::Vector2f::Constant(std::nanf("")));
    }
  }
  return out;
}

double RestSkinHeight(const Character& character, const CharacterMeshData& mesh) {
  const SkinnedPoints rest = SkinAll(character, mesh, CharacterRestMatrices(character));
  float lo = std::numeric_limits<float>::max();
  float hi = -lo;
  for (const Eigen::Vector3f& p : rest.positions) {
    lo = std::min(lo, p.y());
    hi = std::max(hi, p.y());
  }
  return hi - lo;
}

std::vector<std::vector<JointLocalTransform>> TestPoses(const Character& character, double height) {
  std::vector<JointLocalTransform> rest;
  for (const CharacterJoint& joint : character.joints) {
    rest.push_back({joint.rest_translation, joint.rest_rotation, joint.rest_scale});
  }
  std::vector<JointLocalTransform> pose = rest;
  for (size_t j = 0; j < pose.size(); ++j) {
    if (j > 0 && !character.joints[j].deforming) continue;
    const double phase = static_cast<double>(j) + 1.0;
    const Eigen::Vector3d axis =
        Eigen::Vector3d(std::sin(phase), std::cos(2.0 * phase), 0.5).normalized();
    pose[j].rotation = rest[j].rotation * Eigen::AngleAxisd(0.4 * std::sin(phase), axis);
  }
  pose[0].translation += Eigen::Vector3d(0.1, 0.05, -0.07) * height;
  return {rest, pose};
}

Result<std::vector<Eigen::Matrix4d>> WorldByName(const Character& target, const Character& source,
                                                 const std::vector<JointLocalTransform>& pose,
                                                 double height) {
  const std::vector<Eigen::Matrix4d> source_world = CharacterWorldMatrices(source, pose);
  std::vector<Eigen::Matrix4d> world;
  for (const CharacterJoint& joint : target.joints) {
    const int s = source.FindJoint(joint.name);
    if (s < 0) return MakeError("joint '" + joint.name + "' is not a joint of the source");
    const Eigen::Matrix4d& source_rest = source.joints[static_cast<size_t>(s)].rest_world;
    const double gap = (joint.rest_world - source_rest).block<3, 4>(0, 0).cwiseAbs().maxCoeff();
    if (gap > 1e-5 * std::max(1.0, height)) {
      return MakeError("joint '" + joint.name + "' rests elsewhere in the two files (gap " +
                       std::to_string(gap) + ")");
    }
    world.push_back(source_world[static_cast<size_t>(s)]);
  }
  return world;
}

PointSetGap ComparePointSets(const SkinnedPoints& a, const SkinnedPoints& b, double tolerance) {
  PointSetGap gap;
  CompareOneWay(a, b, tolerance, gap);
  CompareOneWay(b, a, tolerance, gap);
  return gap;
}

void ExpectSameMaterials(const CharacterMeshData& expected, const CharacterMeshData& actual) {
  std::map<std::string, const CharacterPrimitive*> by_name;
  for (const CharacterPrimitive& p : actual.primitives) by_name[p.name] = &p;
  for (const CharacterPrimitive& p : expected.primitives) {
    // Assimp names COLLADA nodes by their XML id, which its exporter prefixes with '_' when the
    // name starts with a digit (KayKit's 1H_Sword).
    auto it = by_name.find(p.name);
    if (it == by_name.end()) it = by_name.find("_" + p.name);
    if (it == by_name.end()) {
      ADD_FAILURE() << "no primitive " << p.name;
      continue;
    }
    const CharacterPrimitive& q = *it->second;
    EXPECT_LT((p.base_color - q.base_color).cwiseAbs().maxCoeff(), 1e-5f) << p.name;
    ASSERT_EQ(p.texture >= 0, q.texture >= 0) << p.name;
    if (p.texture < 0) continue;
    const CharacterImage& a = expected.images[static_cast<size_t>(p.texture)];
    const CharacterImage& b = actual.images[static_cast<size_t>(q.texture)];
    EXPECT_EQ(a.mime_type, b.mime_type) << p.name;
    EXPECT_TRUE(a.bytes == b.bytes) << p.name << ": the texture's bytes differ";
  }
}

}  // namespace choros::mesh_compare
