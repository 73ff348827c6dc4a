// CharacterMeshData: the geometry of a character for drawing it skinned (the editor's viewport),
// and a CPU linear-blend skinning that is the ground truth for the GPU's.
//
// Skinning (glTF's definition): a vertex v of a primitive, with joints j_k and weights w_k, is at
//   sum_k w_k * world_{j_k} * inverse_bind_{j_k} * v
// in scene space, where world_j is the joint's scene-space transform in the pose drawn and
// inverse_bind_j is Character::joints[j].inverse_bind. At rest (world = rest_world) that is where
// the file puts the mesh.
//
// What LoadCharacterMesh holds (per primitive; indices are triangles, positions in bind space):
//  - Skinned primitives (glTF JOINTS_n/WEIGHTS_n): the file's joint indices mapped to Character
//    joint indices; the four largest weights of every vertex, normalised to sum to 1 (a vertex
//    whose weights are all zero, or a joint index beyond its skin, is an error naming the file).
//  - Rigid primitives: a mesh node without a skin below a joint (KayKit's swords, shields, helmet,
//    cape hang from bones) follows its nearest ancestor joint with weight 1; its positions are
//    mapped so that the formula above puts them where the file does at rest. Mesh nodes outside
//    the skeleton are left out (listed in `notes`).
//  - Material: the base colour factor, and the base colour texture as the file's encoded image
//    (PNG or JPEG bytes; the caller decodes it) with TEXCOORD_0, when the material has one.
// FBX, DAE and the other Assimp formats (character_mesh_assimp.cpp) give the same: every mesh of a
// node, triangles only (Assimp triangulates polygons and joins identical vertices), normals
// (computed when the file has none), the first UV set flipped to glTF's v-down; the bones'
// weights (the four largest, normalised) with bind space where Character::joints[].inverse_bind
// (aiBone::mOffsetMatrix) puts it; a skinned mesh's vertices without any weight, and meshes
// without bones below a joint, follow the mesh node's nearest joint rigidly; the material's base
// colour (else diffuse colour and opacity) and its base colour or diffuse texture, embedded ("*N"
// or by file name) or a PNG/JPEG file beside the model (else a note, drawn untextured).
// BVH skeletons have no mesh: an error naming the file, and the caller draws the skeleton.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/retarget/character.h"

namespace choros {

struct CharacterPrimitive {
  std::string name;                        // "<mesh>" or "<mesh>#<primitive>"
  std::vector<Eigen::Vector3f> positions;  // bind space (see the header comment)
  std::vector<Eigen::Vector3f> normals;    // bind space, unit length
  std::vector<Eigen::Vector2f> texcoords;  // TEXCOORD_0; empty when the primitive has none
  std::vector<std::array<int, 4>> joints;  // Character joint indices
  std::vector<Eigen::Vector4f> weights;    // sum to 1; unused slots weigh 0 (their joint is 0)
  std::vector<std::uint32_t> indices;      // triangles, three per face
  Eigen::Vector4f base_color = Eigen::Vector4f::Ones();  // linear RGBA factor
  int texture = -1;    // index into CharacterMeshData::images, -1 for none
  bool rigid = false;  // a mesh node hanging from a joint, not a skin
  // The mesh node's scene-space transform at rest (where a viewer that ignores skinning would put
  // the positions); for skinned primitives the tests compare the rest-pose skin with it.
  Eigen::Matrix4d node_world = Eigen::Matrix4d::Identity();
};

struct CharacterImage {
  std::string name;
  std::string mime_type;  // image/png, image/jpeg
  std::vector<unsigned char> bytes;
};

struct CharacterMeshData {
  std::vector<CharacterPrimitive> primitives;
  std::vector<CharacterImage> images;
  std::vector<std::string> notes;
  [[nodiscard]] int vertex_count() const;
  [[nodiscard]] int triangle_count() const;
};

// Reads the mesh of `character` from character.source_path (the .glb/.gltf, .fbx, .dae, ... the
// character was loaded from). Errors name the file: unreadable, no skinned or bone-attached mesh, a
// broken accessor (missing, wrong type, past the end of its buffer), indices beyond the vertices,
// bad weights.
Result<CharacterMeshData> LoadCharacterMesh(const Character& character);

// Scene-space transforms of every character joint for one local pose (CharacterLocalPose), and at
// rest (the joints' rest_world).
std::vector<Eigen::Matrix4d> CharacterWorldMatrices(const Character& character,
                                                    const std::vector<JointLocalTransform>& pose);
std::vector<Eigen::Matrix4d> CharacterRestMatrices(const Character& character);

// world_j * inverse_bind_j for every joint: what the skinning multiplies vertices by.
std::vector<Eigen::Matrix4f> SkinningMatrices(const Character& character,
                                              const std::vector<Eigen::Matrix4d>& world);

// CPU linear blend skinning of one primitive (scene-space positions and unit normals).
void SkinPrimitive(const CharacterPrimitive& primitive,
                   const std::vector<Eigen::Matrix4f>& skinning,
                   std::vector<Eigen::Vector3f>& positions, std::vector<Eigen::Vector3f>& normals);

}  // namespace choros
