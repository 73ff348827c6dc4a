// A Choros project: the takes (by path), every pipeline parameter, the user's edits and pins, the
// seed and the music. Saved as JSON (.choros) with a schema version; take and music paths are
// stored relative to the project file so a project folder can be moved as a whole.
//
// Validity rules (ParseProject checks them, Validate re-checks an in-memory project):
//  - schema_version <= kProjectSchemaVersion (a newer file is refused, never half-read);
//  - every setting passes its own Validate(); per-take boundaries are strictly increasing;
//  - take paths are non-empty. Whether the files exist is not a validity rule (MissingTakes).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis/segmentation.h"
#include "core/base/result.h"
#include "core/synthesis/synthesize.h"

namespace choros {

inline constexpr int kProjectSchemaVersion = 1;

struct TakeEdits {
  std::vector<int> pinned_boundaries;  // frames that must be boundaries (the optimiser honours them)
  // Split/merge edits: when set, the take's boundaries are exactly these (p + 1 frames) and the
  // optimiser is not run for the take.
  std::optional<std::vector<int>> manual_boundaries;
  friend bool operator==(const TakeEdits&, const TakeEdits&) = default;
};

struct ProjectTake {
  std::string path;  // absolute while in memory; relative to the project folder on disk
  std::string animation;  // Assimp animation selector ("" = the first)
  TakeEdits edits;
};

struct MusicSettings {
  std::string path;                      // audio file, absolute in memory; "" = a tempo only (bpm)
  std::optional<double> bpm;             // manual tempo; else tracked from the audio
  double tempo_factor = 1.0;             // x2 / /2 corrections: 0.5, 1 or 2
  std::optional<int> beats_per_pattern;  // else chosen automatically (least stretch)
  bool beat_locked = false;              // follow the tracked beats instead of a constant tempo
  double downbeat_s = 0.0;               // offset of the first pattern's beat
  // false: the music is only carried along (the editor shows and plays it), the dance is not
  // synchronised to it. Absent from older files = true.
  bool beat_sync = true;
  [[nodiscard]] Status Validate() const;
};

struct Project {
  int schema_version = kProjectSchemaVersion;
  std::vector<ProjectTake> takes;
  SegmentationSettings segmentation;  // shared by every take; pinned_frames unused (per take)
  SynthesisSettings synthesis;        // output length, graph, graph edits, walk (seed, pins), ...
  std::optional<MusicSettings> music;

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

// True when `path` names a project file (by extension).
bool IsProjectPath(const std::string& path);

}  // namespace choros
