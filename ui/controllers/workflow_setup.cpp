#include "ui/controllers/workflow_setup.h"

#include <QAction>
#include <QCloseEvent>
#include <QMenu>
#include <QMenuBar>
#include <QTimer>

#include "ui/controllers/edit_controller.h"
#include "ui/controllers/export_controller.h"
#include "ui/controllers/file_controller.h"
#include "ui/controllers/language.h"
#include "ui/controllers/project_controller.h"
#include "ui/document.h"
#include "ui/main_window.h"
#include "ui/views/graph_view.h"
#include "ui/views/history_panel.h"
#include "ui/views/inspector.h"
#include "ui/views/timeline_view.h"

namespace choros::ui {
namespace {

QMenu* TopMenu(MainWindow* window, int index) {
  const QList<QAction*> actions = window->menuBar()->actions();
  return index < actions.size() ? actions[index]->menu() : nullptr;
}

}  // namespace

WorkflowSetup::WorkflowSetup(MainWindow* window, bool interactive)
    : QObject(window), window_(window) {
  setObjectName(QStringLiteral("workflowSetup"));
  Document* document = window->document();
  edits_ = new EditController(document, window->findChild<Inspector*>(), this);
  if (auto* timeline = window->findChild<TimelineView*>()) {
    edits_->AttachContextMenu(timeline, true, true);
  }
  if (auto* graph = window->findChild<GraphView*>()) edits_->AttachContextMenu(graph, false, true);
  for (QAction* action : edits_->boundary_actions() + edits_->graph_actions()) {
    window->addAction(action);  // shortcuts work wherever the focus is
  }

  projects_ = new ProjectController(document, window, this);
  exports_ = new ExportController(
      document, [this](const QString& path) { return projects_->MakeProject(path); }, window, this);
  // Errors and messages go the main window's way (dialog + status bar + errorShown).
  connect(projects_, &ProjectController::errorOccurred, window->files(),
          &FileController::errorOccurred);
  connect(projects_, &ProjectController::statusMessage, window->files(),
          &FileController::statusMessage);
  connect(exports_, &ExportController::errorOccurred, window->files(),
          &FileController::errorOccurred);
  connect(exports_, &ExportController::statusMessage, window->files(),
          &FileController::statusMessage);

  AddMenus();
  window->AddDock(new HistoryPanel(document->undo_stack(), window), tr("History"),
                  QStringLiteral("historyDock"), Qt::RightDockWidgetArea);
  if (interactive) {
    window->installEventFilter(this);
    QTimer::singleShot(0, projects_, &ProjectController::OfferRecovery);
  } else {
    // A window without dialogs (tests, screenshots) never asks: opening a take drops the changes.
    projects_->hooks().ask_save_changes = [] { return ProjectController::SaveChoice::kDiscard; };
  }
}

WorkflowSetup* WorkflowSetup::Of(MainWindow* window) {
  return window->findChild<WorkflowSetup*>(QStringLiteral("workflowSetup"),
                                           Qt::FindDirectChildrenOnly);
}

void WorkflowSetup::AddMenus() {
  if (QMenu* file = TopMenu(window_, 0)) {
    const QList<QAction*> existing = file->actions();
    QAction* first = existing.isEmpty() ? nullptr : existing.front();
    file->insertActions(first, {projects_->new_action(), projects_->open_action(),
                                projects_->save_action(), projects_->save_as_action()});
    file->insertSeparator(first);
    // The project export (RunProject, same bytes as the CLI) replaces the preview export.
    QAction* old_export = window_->files()->export_dance_action();
    old_export->setVisible(false);
    old_export->setShortcut(QKeySequence());
    exports_->export_dance_action()->setShortcut(QKeySequence(Qt::ControlModifier | Qt::Key_E));
    file->insertActions(old_export,
                        {exports_->export_dance_action(), exports_->export_segmentation_action()});
  }
  if (QMenu* edit = TopMenu(window_, 1)) {
    edit->addSeparator();
    edit->addActions(edits_->boundary_actions());
    edit->addSeparator();
    edit->addActions(edits_->graph_actions());
  }
  if (QMenu* view = TopMenu(window_, 2)) {
    view->addSeparator();
    view->addMenu(CreateLanguageMenu(window_));
  }
}

bool WorkflowSetup::eventFilter(QObject* watched, QEvent* event) {
  if (watched == window_ && event->type() == QEvent::Close && !projects_->MaybeSave()) {
    event->ignore();
    return true;
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace choros::ui
