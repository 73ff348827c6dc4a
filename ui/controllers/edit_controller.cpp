#include "ui/controllers/edit_controller.h"

#include <QAction>
#include <QMainWindow>
#include <QStatusBar>
#include <QWidget>
#include <algorithm>
#include <cstdlib>

#include "core/project/staged_pipeline.h"
#include "ui/commands/edit_operations.h"
#include "ui/data/core_adapters.h"
#include "ui/document/document.h"
#include "ui/views/inspector.h"
#include "ui/views/timeline_view.h"

namespace choros::ui {

EditController::EditController(Document* document, Inspector* inspector, QObject* parent)
    : QObject(parent), document_(document), inspector_(inspector) {
  split_ = AddAction(&EditController::Split);
  split_->setShortcut(QKeySequence(Qt::ControlModifier | Qt::Key_K));
  merge_ = AddAction(&EditController::Merge);
  merge_->setShortcut(QKeySequence(Qt::ControlModifier | Qt::ShiftModifier | Qt::Key_K));
  move_boundary_ = AddAction(&EditController::MoveBoundary);
  move_only_boundary_ = AddAction(&EditController::MoveOnlyBoundary);
  reset_take_ = AddAction(&EditController::ResetTake);
  exclude_pattern_ = AddAction(&EditController::ToggleExcluded);
  exclude_pattern_->setCheckable(true);
  pin_start_ = AddAction(&EditController::PinStart);
  pin_at_position_ = AddAction(&EditController::PinAtPosition);
  pin_end_ = AddAction(&EditController::PinEnd);
  clear_pins_ = AddAction(&EditController::ClearPins);
  add_edge_ = AddAction(&EditController::AddEdge);
  remove_edge_ = AddAction(&EditController::RemoveEdge);
  Retranslate();

  connect(document_, &Document::resultChanged, this, &EditController::UpdateActions);
  connect(document_, &Document::takesChanged, this, &EditController::UpdateActions);
  connect(document_, &Document::displayedClipChanged, this, &EditController::UpdateActions);
  connect(document_, &Document::currentFrameChanged, this, &EditController::UpdateActions);
  connect(document_, &Document::selectedPatternChanged, this, &EditController::UpdateActions);
  connect(document_, &Document::settingsChanged, this, &EditController::UpdateActions);
  connect(document_, &Document::settingsChanged, this, &EditController::RefreshInspector);
  UpdateActions();
}

QAction* EditController::AddAction(void (EditController::*slot)()) {
  auto* action = new QAction(this);
  connect(action, &QAction::triggered, this, slot);
  return action;
}

void EditController::Retranslate() {
  const std::pair<QAction*, std::pair<QString, QString>> texts[] = {
      {split_,
       {tr("&Split Pattern at Playhead"),
        tr("Split the pattern under the playhead in two (manual boundaries)")}},
      {merge_,
       {tr("&Merge at Nearest Boundary"),
        tr("Join the two patterns on both sides of the boundary nearest the playhead")}},
      {move_boundary_,
       {tr("Move Nearest &Boundary to Playhead"),
        tr("Pin the nearest boundary at the playhead and re-optimise the others")}},
      {move_only_boundary_,
       {tr("Move &Only Nearest Boundary to Playhead"),
        tr("Move just this boundary (Alt-drag): the take's boundaries become manual")}},
      {reset_take_,
       {tr("&Reset Take to Automatic"), tr("Drop the take's pins and manual boundaries")}},
      {exclude_pattern_,
       {tr("E&xclude Selected Pattern"),
        tr("Keep the selected pattern (graph node) out of the dance")}},
      {pin_start_,
       {tr("Pin Selected Pattern as &Start"), tr("The dance starts with the selected pattern")}},
      {pin_at_position_,
       {tr("Pin Selected Pattern at &Walk Position"),
        tr("The walk entry under the playhead must be the selected pattern")}},
      {pin_end_,
       {tr("Pin Selected Pattern as &Last"), tr("The dance ends with the selected pattern")}},
      {clear_pins_,
       {tr("&Clear Walk Pins"), tr("Unpin the start, the last pattern and every "
                                   "walk position")}},
      {add_edge_,
       {tr("&Add Edge from Selected to Playhead Pattern"),
        tr("Allow the dance to go from the selected pattern to the pattern under "
           "the playhead")}},
      {remove_edge_,
       {tr("Remove &Edge into Playhead Pattern"),
        tr("Forbid the transition the dance takes into the pattern under the "
           "playhead (or from the selected pattern to it)")}},
  };
  for (const auto& [action, text] : texts) {
    const auto& [label, tip] = text;
    action->setText(label);
    action->setStatusTip(tip);
    action->setToolTip(action->shortcut().isEmpty()
                           ? tip
                           : QStringLiteral("%1 (%2)").arg(
                                 tip, action->shortcut().toString(QKeySequence::NativeText)));
  }
}

QList<QAction*> EditController::boundary_actions() const {
  return {split_, merge_, move_boundary_, move_only_boundary_, reset_take_};
}

QList<QAction*> EditController::graph_actions() const {
  return {exclude_pattern_, pin_start_, pin_at_position_, pin_end_,
          clear_pins_,      add_edge_,  remove_edge_};
}

void EditController::AttachContextMenu(QWidget* widget, bool boundary_actions_too,
                                       bool graph_actions_too) {
  widget->setContextMenuPolicy(Qt::ActionsContextMenu);
  if (boundary_actions_too) widget->addActions(boundary_actions());
  if (boundary_actions_too && graph_actions_too) {
    auto* separator = new QAction(widget);
    separator->setSeparator(true);
    widget->addAction(separator);
  }
  if (graph_actions_too) widget->addActions(graph_actions());
  if (auto* timeline = qobject_cast<TimelineView*>(widget)) AttachTimeline(timeline);
}

void EditController::AttachTimeline(TimelineView* timeline) {
  if (timeline_ == timeline) return;
  timeline_ = timeline;
  connect(timeline, &TimelineView::boundaryDragStarted, this, &EditController::OnDragStarted);
  connect(timeline, &TimelineView::boundaryDragMoved, this, &EditController::OnDragMoved);
  connect(timeline, &TimelineView::boundaryDropped, this, &EditController::OnDropped);
  connect(timeline, &TimelineView::boundaryDragCancelled, this, &EditController::OnDragCancelled);
  connect(document_, &Document::resultChanged, this, &EditController::OnResultDuringDrag);
  connect(this, &EditController::statusMessage, timeline, [timeline](const QString& message) {
    for (QWidget* w = timeline; w != nullptr; w = w->parentWidget()) {
      if (auto* window = qobject_cast<QMainWindow*>(w)) {
        window->statusBar()->showMessage(message, 8000);
        return;
      }
    }
  });
}

// ---- boundary drags ----------------------------------------------------------------------------

void EditController::OnDragStarted(int track, int boundary, int frame, bool only_this) {
  EndDrag();
  drag_ = EditOperations::DragOrigin(*document_, track, boundary, frame);
  if (!drag_) {
    // The timeline shows a result older than the take's edits (a recompute is on its way).
    timeline_->CancelBoundaryDrag();
    emit statusMessage(tr("The timeline is being updated; drag the boundary again in a moment"));
    return;
  }
  drag_only_this_ = only_this;
  drag_moved_ = false;
  drag_pushed_frame_ = drag_->frame();
  timeline_->SetDragFeedback(
      only_this ? tr("Only this boundary moves") : tr("Pinned here, the others re-optimised"),
      true);
}

void EditController::OnDragMoved(int track, int boundary, int frame, bool only_this) {
  if (!drag_ || drag_->take != track || drag_->index != boundary) return;
  const QString problem = EditOperations::MoveProblem(*document_, *drag_, frame, only_this);
  if (!problem.isEmpty()) {
    // Refused: the document keeps the last feasible position until the drop decides.
    timeline_->SetDragFeedback(tr("Cannot drop here: %1").arg(problem), false);
    return;
  }
  // The preview changes the document only: the undo stack gets one step at the drop.
  if (frame == drag_->frame()) {
    EditOperations::RestoreDragOrigin(*document_, *drag_);
    drag_moved_ = false;
  } else if (frame != drag_pushed_frame_ || !drag_moved_) {
    drag_moved_ =
        EditOperations::PreviewBoundaryMove(*document_, *drag_, frame, only_this) || drag_moved_;
  }
  drag_pushed_frame_ = frame;
  if (only_this) {
    const size_t i = static_cast<size_t>(drag_->index);
    timeline_->SetDragFeedback(tr("Only this boundary: %1 f | %2 f")
                                   .arg(frame - drag_->boundaries[i - 1])
                                   .arg(drag_->boundaries[i + 1] - frame),
                               true);
  } else {
    timeline_->SetDragFeedback(tr("Pinned here, re-optimising the others…"), true);
  }
}

void EditController::OnResultDuringDrag() {
  if (!drag_ || drag_only_this_ || !drag_moved_ || timeline_ == nullptr) return;
  const std::shared_ptr<const PipelineResult>& result = document_->result();
  if (!result || drag_->take >= static_cast<int>(result->boundaries.size())) return;
  const std::vector<int>& b = result->boundaries[static_cast<size_t>(drag_->take)];
  if (std::find(b.begin(), b.end(), drag_pushed_frame_) != b.end()) {
    timeline_->SetDragFeedback(tr("Pinned here, the others re-optimised"), true);
  }
}

void EditController::OnDropped(int track, int boundary, int frame, bool only_this) {
  if (!drag_ || drag_->take != track || drag_->index != boundary) return;
  const BoundaryDragOrigin origin = *drag_;
  const QString problem = EditOperations::MoveProblem(*document_, origin, frame, only_this);
  if (!problem.isEmpty()) {
    EditOperations::RestoreDragOrigin(*document_, origin);
    emit statusMessage(tr("Boundary %1 not moved: %2").arg(origin.index).arg(problem));
  } else if (frame == origin.frame()) {
    EditOperations::RestoreDragOrigin(*document_, origin);
  } else {
    EditOperations::CommitBoundaryMove(*document_, origin, frame, only_this);
    emit statusMessage(
        only_this
            ? tr("Boundary %1 moved to frame %2; the others stay").arg(origin.index).arg(frame)
            : tr("Boundary %1 pinned at frame %2; the others are re-optimised")
                  .arg(origin.index)
                  .arg(frame));
  }
  EndDrag();
}

void EditController::OnDragCancelled() {
  if (!drag_) return;
  EditOperations::RestoreDragOrigin(*document_, *drag_);
  emit statusMessage(tr("Boundary drag cancelled"));
  EndDrag();
}

void EditController::EndDrag() {
  drag_.reset();
  drag_moved_ = false;
  drag_pushed_frame_ = -1;
}

int EditController::NearestBoundary() const {
  if (document_->showing_dance()) return -1;
  const std::vector<int> b =
      EditOperations::CurrentBoundaries(*document_, document_->current_take());
  int best = -1;
  for (int i = 1; i + 1 < static_cast<int>(b.size()); ++i) {
    const int distance = std::abs(b[static_cast<size_t>(i)] - document_->current_frame());
    if (best < 0 ||
        distance < std::abs(b[static_cast<size_t>(best)] - document_->current_frame())) {
      best = i;
    }
  }
  return best;
}

int EditController::WalkPositionAtPlayhead() const {
  if (!document_->showing_dance()) return -1;
  const std::vector<int> starts = document_->DisplayedBoundaries();  // 0, then the seams
  const auto it = std::upper_bound(starts.begin(), starts.end(), document_->current_frame());
  return static_cast<int>(it - starts.begin()) - 1;
}

void EditController::UpdateActions() {
  const bool on_take = !document_->showing_dance() && document_->current_take() >= 0;
  const bool boundary = NearestBoundary() >= 0;
  const bool selected = document_->selected_pattern() >= 0;
  split_->setEnabled(
      on_take && !EditOperations::CurrentBoundaries(*document_, document_->current_take()).empty());
  merge_->setEnabled(boundary);
  move_boundary_->setEnabled(boundary);
  move_only_boundary_->setEnabled(boundary);
  reset_take_->setEnabled(on_take);
  exclude_pattern_->setEnabled(selected);
  const std::vector<int>& excluded = document_->settings().synthesis.edits.excluded_patterns;
  exclude_pattern_->setChecked(
      selected &&
      std::find(excluded.begin(), excluded.end(), document_->selected_pattern()) != excluded.end());
  pin_start_->setEnabled(selected);
  pin_at_position_->setEnabled(selected && WalkPositionAtPlayhead() >= 0);
  pin_end_->setEnabled(selected);
  clear_pins_->setEnabled(document_->current_take() >= 0);
  add_edge_->setEnabled(selected && document_->current_pattern() >= 0);
  remove_edge_->setEnabled(document_->current_pattern() >= 0 &&
                           (selected || WalkPositionAtPlayhead() > 0));
}

void EditController::RefreshInspector() {
  if (inspector_ == nullptr) return;
  // Equal while the user types (the edit came from the inspector): leave the widgets alone.
  if (document_->settings() == inspector_->settings()) return;
  inspector_->SetSettings(document_->settings());
}

void EditController::Split() {
  EditOperations::SplitAt(*document_, document_->current_take(), document_->current_frame());
}

void EditController::Merge() {
  EditOperations::MergeAt(*document_, document_->current_take(), NearestBoundary());
}

void EditController::MoveBoundary() {
  EditOperations::MoveBoundary(*document_, document_->current_take(), NearestBoundary(),
                               document_->current_frame(), false);
}

void EditController::MoveOnlyBoundary() {
  EditOperations::MoveBoundary(*document_, document_->current_take(), NearestBoundary(),
                               document_->current_frame(), true);
}

void EditController::ResetTake() {
  EditOperations::ResetTake(*document_, document_->current_take());
}

void EditController::ToggleExcluded() {
  const int pattern = document_->selected_pattern();
  const std::vector<int>& excluded = document_->settings().synthesis.edits.excluded_patterns;
  const bool is_excluded = std::find(excluded.begin(), excluded.end(), pattern) != excluded.end();
  EditOperations::SetPatternExcluded(*document_, pattern, !is_excluded);
  UpdateActions();
}

void EditController::PinStart() {
  EditOperations::PinStartPattern(*document_, document_->selected_pattern());
}

void EditController::PinAtPosition() {
  EditOperations::PinPatternAt(*document_, WalkPositionAtPlayhead(), document_->selected_pattern());
}

void EditController::PinEnd() {
  EditOperations::PinEndPattern(*document_, document_->selected_pattern());
}

void EditController::ClearPins() {
  PipelineSettings settings = document_->settings();
  WalkSettings& walk = settings.synthesis.walk;
  if (!walk.start_pattern && !walk.end_pattern && walk.pins.empty()) return;
  walk.start_pattern.reset();
  walk.end_pattern.reset();
  walk.pins.clear();
  EditOperations::ChangeSettings(*document_, settings, PipelineStage::kSynthesis,
                                 tr("Clear Walk Pins"));
}

void EditController::AddEdge() {
  EditOperations::AddEdge(*document_, document_->selected_pattern(), document_->current_pattern());
}

void EditController::RemoveEdge() {
  const int to = document_->current_pattern();
  int from = document_->selected_pattern();
  const int position = WalkPositionAtPlayhead();
  const std::shared_ptr<const PipelineResult>& result = document_->result();
  if (position > 0 && result && result->dance &&
      position < static_cast<int>(result->dance->walk.patterns.size())) {
    from = result->dance->walk.patterns[static_cast<size_t>(position - 1)];
  }
  EditOperations::RemoveEdge(*document_, from, to);
}

}  // namespace choros::ui
