// EditController: the Edit menu's segmentation, graph and walk edits, and the context menus of the
// timeline and the graph view that offer them. Each action works on what the animator points at:
// the playhead (split here, move the nearest boundary here), the selected pattern (exclude it, pin
// it) and, in the dance, the walk entry under the playhead. Every action goes through
// EditOperations, so it is one undoable step. It also keeps the inspector's widgets in step with
// settings changed by undo / redo.
//
// Boundary drags on the timeline (AttachTimeline): a drag is one undo step. Every new frame is
// checked against the optimiser's rules first (EditOperations::MoveProblem); a feasible one is
// pushed at once (merged into the drag's step), so the pipeline recomputes the latest position
// while stale runs are dropped by the RecomputeController. An infeasible frame is drawn as refused
// and never pushed; dropping there, or Escape, puts the take back as it was before the drag and
// leaves no history. The outcome goes to statusMessage (and the window's status bar).
#pragma once

#include <QList>
#include <QObject>
#include <optional>

#include "ui/commands/edit_operations.h"

class QAction;
class QWidget;

namespace choros::ui {

class Document;
class Inspector;
class TimelineView;

class EditController : public QObject {
  Q_OBJECT

 public:
  // `inspector` may be null.
  EditController(Document* document, Inspector* inspector, QObject* parent = nullptr);

  // Adds the actions as the context menu of `widget` (timeline, graph view). A TimelineView also
  // gets its boundary drags handled (AttachTimeline).
  void AttachContextMenu(QWidget* widget, bool boundary_actions, bool graph_actions);
  // Answers the timeline's boundary drags (track t < number of takes is take t).
  void AttachTimeline(TimelineView* timeline);

  // Sets the actions' texts with tr() again (the main window calls it on a language change).
  void Retranslate();

  [[nodiscard]] QList<QAction*> boundary_actions() const;
  [[nodiscard]] QList<QAction*> graph_actions() const;

  QAction* split_action() { return split_; }
  QAction* merge_action() { return merge_; }
  QAction* move_boundary_action() { return move_boundary_; }
  QAction* move_only_boundary_action() { return move_only_boundary_; }
  QAction* reset_take_action() { return reset_take_; }
  QAction* exclude_pattern_action() { return exclude_pattern_; }
  QAction* pin_start_action() { return pin_start_; }
  QAction* pin_at_position_action() { return pin_at_position_; }
  QAction* pin_end_action() { return pin_end_; }
  QAction* clear_pins_action() { return clear_pins_; }
  QAction* add_edge_action() { return add_edge_; }
  QAction* remove_edge_action() { return remove_edge_; }

  // Index of the interior boundary of the current take nearest to the playhead; -1 if none.
  [[nodiscard]] int NearestBoundary() const;
  // Walk position (entry index) under the playhead in the dance; -1 when not showing the dance.
  [[nodiscard]] int WalkPositionAtPlayhead() const;
  [[nodiscard]] bool dragging() const { return drag_.has_value(); }

 signals:
  // Outcome of a boundary drag (moved, refused and why, cancelled).
  void statusMessage(const QString& message);

 private:
  void OnDragStarted(int track, int boundary, int frame, bool only_this);
  void OnDragMoved(int track, int boundary, int frame, bool only_this);
  void OnDropped(int track, int boundary, int frame, bool only_this);
  void OnDragCancelled();
  void OnResultDuringDrag();
  void EndDrag();

  QAction* AddAction(void (EditController::*slot)());
  void UpdateActions();
  void RefreshInspector();
  void Split();
  void Merge();
  void MoveBoundary();
  void MoveOnlyBoundary();
  void ResetTake();
  void ToggleExcluded();
  void PinStart();
  void PinAtPosition();
  void PinEnd();
  void ClearPins();
  void AddEdge();
  void RemoveEdge();

  Document* document_;
  Inspector* inspector_;
  QAction* split_ = nullptr;
  QAction* merge_ = nullptr;
  QAction* move_boundary_ = nullptr;
  QAction* move_only_boundary_ = nullptr;
  QAction* reset_take_ = nullptr;
  QAction* exclude_pattern_ = nullptr;
  QAction* pin_start_ = nullptr;
  QAction* pin_at_position_ = nullptr;
  QAction* pin_end_ = nullptr;
  QAction* clear_pins_ = nullptr;
  QAction* add_edge_ = nullptr;
  QAction* remove_edge_ = nullptr;

  TimelineView* timeline_ = nullptr;
  std::optional<BoundaryDragOrigin> drag_;
  bool drag_only_this_ = false;
  bool drag_moved_ = false;  // the document shows a preview of the drag (not on the undo stack)
  int drag_pushed_frame_ = -1;
};

}  // namespace choros::ui
