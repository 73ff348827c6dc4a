// Reading a character's file through Assimp, shared by the skeleton loader (character_assimp.cpp)
// and the mesh loader (character_mesh_assimp.cpp); not part of the module's interface. Both walk
// the node tree in the same order (CollectAssimpNodes), so a joint's source_node is the index of
// its node in that walk whatever post-processing the mesh loader asks for.
#pragma once

#include <assimp/scene.h>

#include <Eigen/Core>
#include <assimp/Importer.hpp>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace choros::retarget_internal {

Eigen::Matrix4d AssimpToEigen(const aiMatrix4x4& m);

// Every node depth first, parents before children, with its parent's index (-1 for the root).
void CollectAssimpNodes(const aiNode* node, int parent, std::vector<const aiNode*>& nodes,
                        std::vector<int>& parent_of);

// importer.ReadFile(path, post_processing) with FBX pivots folded into the nodes; Assimp's
// exceptions and failures become errors naming the file. The scene belongs to `importer`.
Result<const aiScene*> ReadAssimpScene(Assimp::Importer& importer, const std::string& path,
                                       unsigned post_processing);

}  // namespace choros::retarget_internal
