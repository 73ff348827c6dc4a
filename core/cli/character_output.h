// A dance written on a character: the one path `choros-cli retarget` and `choros-cli synth
// --character` share, from loading the character to the file and the figures.
//
//  1. LoadCharacterTarget: the character file read and its legs and head found, and the joint map
//     given by file (--map) or by a project read, before any dance is read or made.
//  2. ResolveJointMap: the map against the dance's skeleton (the automatic one when none was
//     given), then a trial retarget of the first frames, so that every error Retarget would give
//     (a map without the legs, a source whose legs cannot be found) comes before a long synthesis.
//  3. RetargetAndSave: Retarget, MeasureRetarget and the file: .fbx SaveCharacterFbx (any
//     character), .glb of a character with a skinned mesh (glTF/GLB, FBX, DAE) SaveCharacterGlb
//     (its mesh, skin and textures with the dance added), anything else SaveClip of the
//     character's skeleton (.bvh; .gltf/.glb with a stick figure).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"
#include "core/retarget/character.h"
#include "core/retarget/joint_map.h"
#include "core/retarget/retarget.h"

namespace choros::cli {

struct CharacterTarget {
  Character character;
  RigView rig;
  // The map given (a --map file, or a project's inline map), not yet checked against the dance's
  // skeleton; nullopt = the automatic map.
  std::optional<JointMap> given_map;
  std::string map_file;  // what names the given map in messages (the JSON file or the project)
};

// Reads the character at `path` and finds its legs and head; reads `map_file` when not empty
// (else takes `inline_map`, named `inline_map_file` in messages). Errors name the file.
Result<CharacterTarget> LoadCharacterTarget(const std::string& path, const std::string& map_file,
                                            const std::optional<JointMap>& inline_map = {},
                                            const std::string& inline_map_file = "");

// The map onto `target` of a dance on `sample`'s skeleton (`source_file` names it in messages),
// checked with a retarget of `sample`'s first frames.
Result<JointMap> ResolveJointMap(const CharacterTarget& target, const Clip& sample,
                                 const std::string& source_file,
                                 const RetargetSettings& settings = {});

struct CharacterWriteOptions {
  RetargetSettings retarget;
  bool keep_clips = true;  // the character's own animations in its .glb
  // The character's root bone carries the hips' travel and heading
  // (CarryRootMotionOnCharacterRoot, RootMotion::kRootBone); the dance must be the hips' own.
  bool root_bone = false;
};

struct CharacterWrite {
  RetargetResult result;
  RetargetQuality quality;
  std::string what;  // ", the character's mesh and clips, the dance added" etc. ("" for a skeleton)
};

// Retargets `dance` with `map` and writes it to `output` (atomically). Errors name the file.
Result<CharacterWrite> RetargetAndSave(const Clip& dance, const CharacterTarget& target,
                                       const JointMap& map, const std::string& output,
                                       const CharacterWriteOptions& options,
                                       const TaskContext& task = {});

// The figures of `retarget --json` and of synth's report: {"joints", "unmapped_targets",
// "quality"}.
nlohmann::json RetargetJson(const JointMap& map, const CharacterWrite& write);

// The mapping table and the figures as `retarget` prints them.
void PrintRetarget(const JointMap& map, const CharacterWrite& write);

}  // namespace choros::cli
