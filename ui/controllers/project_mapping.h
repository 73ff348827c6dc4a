// Document <-> core Project. The document holds loaded clips, the pipeline settings and per-take
// edits; a Project holds take paths, the same settings and edits, and the music. The mapping is the
// one place that knows both, so File > Save, the autosave, the export (RunProject on the mapped
// project, byte-identical with choros-cli synth) and the tests agree on what "the state" is.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/project/project.h"
#include "ui/document.h"

namespace choros::ui {

// The project of the document's current state. Takes keep their absolute paths (generated takes
// have an empty path: save them to a file first, see ProjectController); the music is
// settings().music (File > Load Music, the inspector's beat sync group); the character is the
// document's, with its joint map when the user edited it.
Project DocumentToProject(const Document& document);

// A project with its takes loaded, ready to replace the document's state in one step.
struct LoadedProject {
  std::vector<Take> takes;
  PipelineSettings settings;
  std::vector<std::vector<int>> pinned_boundaries;  // per take
  std::vector<std::vector<int>> manual_boundaries;  // per take, empty = none
  // The project's character, read with the takes; null when there is none or it could not be
  // read (character_note then says why: the project opens without it).
  std::shared_ptr<const LoadedCharacter> character;
  std::shared_ptr<const JointMap> character_map;
  std::string character_note;
};

// Loads every take (errors name the take's file) and the character (a character that cannot be
// read leaves the project without it, with a note); the music goes into settings.music (its file
// is decoded later by the MusicController, which reports a missing one). Touches no document, so it
// runs on a worker thread (ProjectLoader). `task`: one progress range over all takes (each take's
// share is its file size) and cancellation, checked between takes and inside LoadClip; a cancelled
// load returns CancelledError().
Result<LoadedProject> LoadProjectForEditor(const Project& project, const TaskContext& task = {});

// Replaces the document's takes, settings, edits and character; clears its undo history.
void ApplyToDocument(LoadedProject loaded, Document& document);

// Canonical text of the document's editable state (the project JSON with absolute paths); equal
// texts mean equal states. For tests and dirty checks.
std::string DocumentStateText(const Document& document);

}  // namespace choros::ui
