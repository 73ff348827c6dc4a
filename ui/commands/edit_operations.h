// Every undoable edit of the editor as one call: computes the new document state from the current
// one and pushes the matching command on the document's undo stack. Views and controllers call
// these (never the document setters directly) so that each edit appears in Edit > Undo and the
// History panel. Each returns false, pushing nothing, when the edit does not apply (no such
// boundary, a split outside the take, an edge already present, ...).
#pragma once

#include <QCoreApplication>
#include <optional>
#include <vector>

#include "core/project/settings.h"
#include "ui/data/take.h"

namespace choros {
enum class PipelineStage;  // core/project/staged_pipeline.h
}  // namespace choros

namespace choros::ui {

class Document;

// A boundary as it was when a drag began. Every position of the drag is computed from this state,
// so re-optimised results landing mid-drag never change which boundary is dragged or its limits.
struct BoundaryDragOrigin {
  int take = -1;
  int index = -1;               // interior boundary, 1..p-1
  std::vector<int> boundaries;  // the take's boundaries at the start
  std::vector<int> pinned;      // its pins and manual boundaries at the start
  std::vector<int> manual;
  [[nodiscard]] int frame() const { return boundaries[static_cast<size_t>(index)]; }
  // The frames the boundary may take: strictly between its neighbours.
  [[nodiscard]] int min_frame() const { return boundaries[static_cast<size_t>(index) - 1] + 1; }
  [[nodiscard]] int max_frame() const { return boundaries[static_cast<size_t>(index) + 1] - 1; }
};

class EditOperations {
  Q_DECLARE_TR_FUNCTIONS(EditOperations)

 public:
  // Boundaries of a take: its manual boundaries, else the last result's. Empty when unknown.
  static std::vector<int> CurrentBoundaries(const Document& document, int take);

  // History text of an inspector edit of `group` ("Change Graph Settings").
  static QString SettingsText(SettingGroup group);
  // Inspector and other settings edits. `merge_key` >= 0 merges quick successive edits with the
  // same key (typing in one field) into one step.
  static bool ChangeSettings(Document& document, const PipelineSettings& settings,
                             PipelineStage first_affected, const QString& text, int merge_key = -1);

  // Moves interior boundary `index` (1..p-1) of `take` to `frame`. Default: the new frame becomes a
  // pinned boundary (the old pin, if any, is dropped) and the optimiser re-places the others.
  // `only_this` (Alt-drag): the take's boundaries become manual with just this one moved. Repeated
  // moves of the same boundary merge into one undo step (a drag).
  static bool MoveBoundary(Document& document, int take, int index, int frame, bool only_this);

  // Boundary drags (the timeline). DragOrigin: nullopt unless `index` is an interior boundary of
  // `take` and its frame is `expected_frame` (what the user grabbed; the timeline may show a result
  // older than the document's manual boundaries).
  static std::optional<BoundaryDragOrigin> DragOrigin(const Document& document, int take, int index,
                                                      int expected_frame);
  // Why the drag cannot be dropped at `frame` (BoundaryLimits against the take's last
  // segmentation); empty when it can. Frames outside the neighbours are never accepted.
  static QString MoveProblem(const Document& document, const BoundaryDragOrigin& origin, int frame,
                             bool only_this);
  // Sets the take's edits to "origin with its boundary at `frame`", merging with the previous
  // command of the same `merge_key` (one step per drag). False when `frame` is outside the
  // neighbours. Does not check MoveProblem.
  static bool MoveBoundaryFrom(Document& document, const BoundaryDragOrigin& origin, int frame,
                               bool only_this, int merge_key);
  // Live preview while dragging: sets the take's edits to "origin with its boundary at `frame`"
  // on the document only, never on the undo stack, so the history (redo entries included) stays
  // as it was until the drop. False when `frame` is outside the neighbours.
  static bool PreviewBoundaryMove(Document& document, const BoundaryDragOrigin& origin, int frame,
                                  bool only_this);
  // Puts the take's edits back as they were at `origin`, on the document only (a cancelled or
  // refused drag, or before the drop's one undo step is pushed). No-op when they already are.
  static void RestoreDragOrigin(Document& document, const BoundaryDragOrigin& origin);
  // The drop: restores `origin` and pushes the move as one undo step (from the origin's edits).
  static bool CommitBoundaryMove(Document& document, const BoundaryDragOrigin& origin, int frame,
                                 bool only_this);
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
