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

namespace choros::ui {

class Document;
struct LoadedProject;  // ui/workers/project_loader.h

// The project of the document's current state. Takes keep their absolute paths (generated takes
// have an empty path: save them to a file first, see ProjectController); the music is
// settings().music (File > Load Music, the inspector's beat sync group); the character is the
// document's, with its joint map when the user edited it.
Project DocumentToProject(const Document& document);

// Replaces the document's takes, settings, edits and character; clears its undo history.
void ApplyToDocument(LoadedProject loaded, Document& document);

// Canonical text of the document's editable state (the project JSON with absolute paths); equal
// texts mean equal states. For tests and dirty checks.
std::string DocumentStateText(const Document& document);

}  // namespace choros::ui
