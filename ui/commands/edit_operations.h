// Every undoable edit of the editor as one call: computes the new document state from the current
// one and pushes the matching command on the document's undo stack. Views and controllers call
// these (never the document setters directly) so that each edit appears in Edit > Undo and the
// History panel. Each returns false, pushing nothing, when the edit does not apply (no such
// boundary, a split outside the take, an edge already present, ...).
#pragma once

#include <QCoreApplication>
#include <optional>
#include <vector>

#include "ui/document.h"
#include "ui/models/pipeline_parameters.h"

namespace choros::ui {

class EditOperations {
  Q_DECLARE_TR_FUNCTIONS(EditOperations)

 public:
  // Boundaries of a take: its manual boundaries, else the last result's. Empty when unknown.
  static std::vector<int> CurrentBoundaries(const Document& document, int take);

  // History text of an inspector edit of `group` ("Change Graph Settings").
  static QString SettingsText(ParameterGroup group);
  // Inspector and other settings edits. `merge_key` >= 0 merges quick successive edits with the
  // same key (typing in one field) into one step.
  static bool ChangeSettings(Document& document, const PipelineSettings& settings,
                             PipelineStage first_affected, const QString& text, int merge_key = -1);

  // Moves interior boundary `index` (1..p-1) of `take` to `frame`. Default: the new frame becomes a
  // pinned boundary (the old pin, if any, is dropped) and the optimiser re-places the others.
  // `only_this` (Alt-drag): the take's boundaries become manual with just this one moved. Repeated
  // moves of the same boundary merge into one undo step (a drag).
  static bool MoveBoundary(Document& document, int take, int index, int frame, bool only_this);
  // Splits the pattern containing `frame` at `frame` (manual boundaries).
  static bool SplitAt(Document& document, int take, int frame);
  // Merges the patterns on both sides of interior boundary `index` (manual boundaries).
  static bool MergeAt(Document& document, int take, int index);
  // Drops the take's pins and manual boundaries: back to the optimiser's segmentation.
  static bool ResetTake(Document& document, int take);

  // Graph edits. Excluding a pattern removes its node from the walk; `excluded` false re-includes.
  static bool SetPatternExcluded(Document& document, int pattern, bool excluded);
  static bool AddEdge(Document& document, int from, int to);
  static bool RemoveEdge(Document& document, int from, int to);

  // Walk pins (nullopt clears). Position 0 is the start pattern.
  static bool PinStartPattern(Document& document, std::optional<int> pattern);
  static bool PinPatternAt(Document& document, int position, std::optional<int> pattern);
  static bool PinEndPattern(Document& document, std::optional<int> pattern);

  // Appends a take (undo removes it). Needs a take already loaded.
  static bool AddTake(Document& document, Take take);
};

}  // namespace choros::ui
