// A Choros project: the takes (by path), every pipeline parameter, the user's edits and pins, the
// seed, the music and the character. Saved as JSON (.choros) with a schema version; take, music
// and character paths are stored relative to the project file so a project folder can be moved as
// a whole.
//
// Validity rules (ParseProject checks them, Validate re-checks an in-memory project):
//  - schema_version <= kProjectSchemaVersion (a newer file is refused, never half-read);
//  - every setting passes ValidateSettings (settings.h); per-take boundaries are strictly
//  increasing;
//  - take paths and the character's path are non-empty; the character's joint map names no target
//    twice. Whether the files exist is not a validity rule (MissingTakes, MissingCharacter), nor
//    whether the map's joints exist (that needs both skeletons: CheckJointMap).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis/segmentation.h"
#include "core/base/result.h"
#include "core/project/settings.h"
#include "core/retarget/joint_map.h"
#include "core/synthesis/synthesize.h"

namespace choros {

inline constexpr int kProjectSchemaVersion = 1;

struct TakeEdits {
  std::vector<int>
      pinned_boundaries;  // frames that must be boundaries (the optimiser honours them)
  // Split/merge edits: when set, the take's boundaries are exactly these (p + 1 frames) and the
  // optimiser is not run for the take.
  std::optional<std::vector<int>> manual_boundaries;
  friend bool operator==(const TakeEdits&, const TakeEdits&) = default;
};

struct ProjectTake {
  std::string path;       // absolute while in memory; relative to the project folder on disk
  std::string animation;  // Assimp animation selector ("" = the first)
  TakeEdits edits;
};

// The rigged character the dance is shown on and exported onto. On disk:
//   "character": {"path": "chars/Knight.glb",
//                 "joint_map": {"choros_joint_map": 1, "joints": [{"source": ..., "target": ...}]}}
// The map is stored inline, in the format choros-cli's --map reads: it is part of the project's
// editable state (undone, autosaved, compared for unsaved changes like every edit) and is small
// (one entry per mapped joint), and a second file would have to be saved and moved with the
// project. The editor's Save Map... writes the same text to a file for --map.
struct ProjectCharacter {
  std::string path;  // absolute while in memory; relative to the project folder on disk
  // The user's mapping (no "joint_map" key = the automatic map, AutoMapJoints). unmapped_targets
  // is not stored: it follows from the pairs and the character (ListUnmappedTargets).
  std::optional<JointMap> joint_map;
};

// The settings (segmentation, synthesis, music: settings.h) plus the takes and their edits.
struct Project : PipelineSettings {
  int schema_version = kProjectSchemaVersion;
  std::vector<ProjectTake> takes;
  std::optional<ProjectCharacter> character;

  [[nodiscard]] Status Validate() const;
};

// JSON text of the project; paths are written relative to `project_dir` when possible.
std::string SerializeProject(const Project& project, const std::string& project_dir);

// Parses a project. `file_name` is used in error messages ("FILE:LINE:COL: ..." for JSON syntax
// errors, "FILE: 'key.path' must be ..." for wrong values); relative paths resolve against
// `project_dir`.
Result<Project> ParseProject(std::string_view text, const std::string& file_name,
                             const std::string& project_dir);

Result<Project> LoadProject(const std::string& path);
// Atomic: a temporary file is written and renamed, so a crash never leaves a broken project.
Status SaveProject(const std::string& path, const Project& project);

// Where the editor autosaves `project_path` ("" = an unsaved project: a per-user recovery file).
std::string AutosavePath(const std::string& project_path, const std::string& recovery_dir);

// Indices of the takes whose files do not exist (the editor asks for their new place).
std::vector<int> MissingTakes(const Project& project);
// True when the project names a character whose file does not exist.
bool MissingCharacter(const Project& project);
// The message for a character file not found when `project_file` opens (the project opens
// without it): "PROJECT: the character 'FILE' was not found; the project opens without it".
std::string MissingCharacterMessage(const std::string& project_file, const Project& project);

// Every file the project reads: each take (LoadedFiles: a .gltf with the buffers it names), the
// music and the character. A dance written from the project must replace none of them
// (CheckOutputFiles); choros-cli synth and the editor's exports check against this list.
std::vector<std::string> ProjectInputFiles(const Project& project);

// True when `path` names a project file (by extension).
bool IsProjectPath(const std::string& path);

}  // namespace choros
