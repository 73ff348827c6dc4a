// Comparing two characters' skinned meshes as point sets (Assimp splits, joins and reorders the
// vertices of a mesh, so vertex i of one file is not vertex i of another). Used by the Assimp
// mesh tests here and the export tests in tests/interop.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/retarget/character.h"
#include "core/retarget/character_mesh.h"

namespace choros::mesh_compare {

struct Loaded {
  Character character;
  CharacterMeshData mesh;
};

// LoadCharacter and LoadCharacterMesh of `path` into `out`; the error text on failure.
::testing::AssertionResult LoadWithMesh(const std::string& path, Loaded& out);

struct SkinnedPoints {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector2f> texcoords;  // NaN where the primitive has none
};

// Every primitive skinned by SkinPrimitive with the joints' scene transforms `world`.
SkinnedPoints SkinAll(const Character& character, const CharacterMeshData& mesh,
                      const std::vector<Eigen::Matrix4d>& world);

// Y extent of the rest-pose skin.
double RestSkinHeight(const Character& character, const CharacterMeshData& mesh);

// Local poses of `character`: the rest pose, then every deforming joint (what retargeting moves)
// turned by up to 23 degrees about an axis of its own and the root moved by a tenth of `height`.
std::vector<std::vector<JointLocalTransform>> TestPoses(const Character& character, double height);

// Scene transforms of `target`'s joints taken by name from `source` in pose `pose`; an error when
// a joint of the target is not in the source, or the two characters' rest poses disagree (the
// scene spaces of the files differ: units, axes).
Result<std::vector<Eigen::Matrix4d>> WorldByName(const Character& target, const Character& source,
                                                 const std::vector<JointLocalTransform>& pose,
                                                 double height);

struct PointSetGap {
  double worst_position = 0.0;    // largest distance from a point to the other set's nearest
  double worst_texcoord = 0.0;    // largest UV gap to the best-matching coincident point
  double worst_normal_deg = 0.0;  // likewise for normals
  int unmatched = 0;              // points with nothing of the other set within `tolerance`
};

// Both directions: every point of `a` against `b` and every point of `b` against `a`.
PointSetGap ComparePointSets(const SkinnedPoints& a, const SkinnedPoints& b, double tolerance);

// Base colours (within 1e-5) and textures (identical bytes) by primitive name (or the name with
// '_' in front, as Assimp's COLLADA reader names nodes whose names start with a digit).
void ExpectSameMaterials(const CharacterMeshData& expected, const CharacterMeshData& actual);

}  // namespace choros::mesh_compare
