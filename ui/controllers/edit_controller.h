// EditController: the Edit menu's segmentation, graph and walk edits, and the context menus of the
// timeline and the graph view that offer them. Each action works on what the animator points at:
// the playhead (split here, move the nearest boundary here), the selected pattern (exclude it, pin
// it) and, in the dance, the walk entry under the playhead. Every action goes through
// EditOperations, so it is one undoable step. It also keeps the inspector's widgets in step with
// settings changed by undo / redo.
#pragma once

#include <QList>
#include <QObject>

class QAction;
class QWidget;

namespace choros::ui {

class Document;
class Inspector;

class EditController : public QObject {
  Q_OBJECT

 public:
  // `inspector` may be null.
  EditController(Document* document, Inspector* inspector, QObject* parent = nullptr);

  // Adds the actions as the context menu of `widget` (timeline, graph view).
  void AttachContextMenu(QWidget* widget, bool boundary_actions, bool graph_actions);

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

 private:
  QAction* AddAction(const QString& text, const QString& tip, void (EditController::*slot)());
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
};

}  // namespace choros::ui
