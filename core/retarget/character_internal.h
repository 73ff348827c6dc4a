// Helpers shared by the character loaders (character.cpp, character_gltf.cpp,
// character_assimp.cpp); not part of the module's interface.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/result.h"
#include "core/retarget/character.h"
#include "core/retarget/character_mesh.h"

namespace tinygltf {
class Model;
struct Node;
}  // namespace tinygltf

namespace choros::retarget_internal {

// The rotation nearest to the linear part of `transform` (scale and shear removed).
Eigen::Matrix3d PureRotation(const Eigen::Matrix4d& transform);
Eigen::Matrix4d ComposeTrs(const Eigen::Vector3d& t, const Eigen::Quaterniond& r,
                           const Eigen::Vector3d& s);
void DecomposeTrs(const Eigen::Matrix4d& m, Eigen::Vector3d& t, Eigen::Quaterniond& r,
                  Eigen::Vector3d& s);
// Computes every joint's rest_world from root_parent_world and the local rest TRS.
void FinishRestWorld(Character& character);
// The nodes (depth first, parents before children) on the paths from the lowest common ancestor of
// `wanted` (stored in `root`) down to each wanted node, in a forest given by parent indices (-1 for
// roots). Empty when the wanted nodes do not share a root (root -1).
std::vector<int> TreeJointSet(const std::vector<int>& parent_of, const std::vector<int>& wanted,
                              int& root);

// Reads accessor `index` of a glTF model as doubles, `components` per element (normalised integers
// mapped to [0, 1], other integers as their value). Errors name `path` and the accessor: missing,
// sparse, past the end of its buffer, an unusable component type, a value that is not finite.
Status ReadGltfAccessor(const tinygltf::Model& model, int index, int components,
                        std::vector<double>& out, const std::string& path);

// Reads a .glb (binary) or .gltf into `model`, its images left encoded: the exporter copies their
// bytes, the editor decodes them itself. `what` names the file in errors ("file", "character").
Status ReadGltfModel(const std::string& path, tinygltf::Model& model,
                     std::string_view what = "file");
// A node's local transform: its `matrix`, else its translation, rotation and scale.
Eigen::Matrix4d GltfNodeLocal(const tinygltf::Node& node);
// Every node's parent (-1 for a root); a child index out of range, a node's own or one listed by
// two parents is an error naming the file.
Result<std::vector<int>> GltfNodeParents(const tinygltf::Model& model, const std::string& path);

// Area-weighted unit vertex normals of a triangle list (+Y where a vertex has no area).
std::vector<Eigen::Vector3f> ComputeVertexNormals(const std::vector<Eigen::Vector3f>& positions,
                                                  const std::vector<std::uint32_t>& indices);
// The four largest (weight, joint) influences of a vertex, normalised to sum to 1, into `joints`
// and `weights` (unused slots joint 0, weight 0); false when no weight is positive.
bool KeepFourLargest(std::vector<std::pair<double, int>>& influences, std::array<int, 4>& joints,
                     Eigen::Vector4f& weights);
// Binds the `selected` vertices of a primitive (positions and normals in the space of a node
// whose rest scene transform is `node_world`) rigidly to `joint`: bind-space positions that the
// skinning formula puts where the node does at rest, weight 1 on the joint.
void AttachRigidly(const Character& character, int joint, const Eigen::Matrix4d& node_world,
                   const std::vector<char>& selected, CharacterPrimitive& primitive);

Result<Character> LoadGltfCharacter(const std::string& path);
Result<Character> LoadAssimpCharacter(const std::string& path);
// LoadCharacterMesh of a character read through Assimp (character_mesh_assimp.cpp); the
// primitives may be empty.
Result<CharacterMeshData> LoadAssimpCharacterMesh(const Character& character);

}  // namespace choros::retarget_internal
