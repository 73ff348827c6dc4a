// The character dancing, as GLB: the character's own glTF document (meshes, skins, materials,
// textures, node hierarchy, extensions) with a clip on its skeleton added as a new animation.
//
// What changes in the document:
//  - A new animation `animation_name` (a number is appended when a kept clip has that name): one
//    shared time accessor t_i = i / fps, LINEAR samplers, for every character joint whose pose
//    moves in the clip a rotation track (unit quaternions, hemisphere-continuous) and, when its
//    translation moves (the root, the hips below a floor root), a translation track. The values
//    are CharacterLocalPose of each frame, so the nodes carry the rest scales and every untracked
//    property keeps its rest value.
//  - The character's own animations are kept, or dropped (`keep_clips` false) with the data only
//    they used.
//  - Buffers are merged into the GLB's one binary chunk; images stored as files beside a .gltf
//    are embedded; a skinned mesh node that has a parent is moved to the scene's root (glTF ignores
//    the transforms above a skinned mesh, and the validator warns about such nodes), which changes
//    nothing a viewer draws.
// FBX, DAE and the other Assimp formats: the document is built from the character and its
// LoadCharacterMesh data: a node named after the file holding root_parent_world, the joints below
// it with their rest TRS, one skin over every joint (inverse_bind as its inverse bind matrices),
// and one skinned mesh node at the scene root per primitive (bind-space positions, normals, UVs,
// JOINTS_0/WEIGHTS_0, a material with the base colour factor, metallic 0, and the base colour
// texture embedded). Metres: the top node also scales by metres_per_unit (an FBX in centimetres).
// The character's own Assimp animations are not carried: the dance is the only animation
// (`keep_clips` does not apply). BVH skeletons (no mesh) are refused. Written atomically
// (WriteFileAtomically).
#pragma once

#include <string>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"
#include "core/retarget/character.h"

namespace choros {

struct CharacterExportOptions {
  std::string animation_name = "dance";  // non-empty
  bool keep_clips = true;                // keep the character's own animations
  [[nodiscard]] Status Validate() const;
};

// `clip`: a clip on CharacterClipSkeleton(character, ...) (what Retarget returns). Errors name the
// file: a BVH character, a source file (or its mesh) that no longer reads, a clip of another
// skeleton, an output path that is not .glb.
Status SaveCharacterGlb(const std::string& path, const Character& character, const Clip& clip,
                        const CharacterExportOptions& options = {}, const TaskContext& task = {});

// The character dancing as binary FBX 7.4 (core/io/fbx_writer.h), any character format:
//  - Bones: the character's joints (End Sites left out) with their rest TRS below a Null named
//    after the file, whose transform is root_parent_world (CesiumMan's Z-up and Armature nodes);
//    the dance is CharacterLocalPose of every frame as T/R/S curves (animation_name).
//  - glTF/GLB, FBX, DAE (any Assimp format) characters also carry their meshes as
//    LoadCharacterMesh reads them (skinned and bone-attached primitives, normals, UVs, base
//    colour, the base colour texture embedded), each a Mesh at the scene root with a Skin whose
//    clusters bind it where the file's inverse bind matrices do (TransformLink =
//    inverse(inverse_bind)). BVH characters are written as the skeleton dancing. `keep_clips` does
//    not apply: the file holds the dance only.
// Units: Character::metres_per_unit (metres for glTF, the declared unit of an FBX); for BVH
// skeletons GuessMetresPerUnit of the clip. Written atomically; errors name
// the file: an output that is not .fbx, a clip of another skeleton, a character whose mesh no
// longer reads, a sheared transform above the root, two joints with one name.
Status SaveCharacterFbx(const std::string& path, const Character& character, const Clip& clip,
                        const CharacterExportOptions& options = {}, const TaskContext& task = {});

}  // namespace choros
