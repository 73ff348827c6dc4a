// The animator's workflow on top of the main window: project files, autosave and recovery, export,
// undoable edits with their context menus, the History panel and the Language menu. One call from
// the main window's constructor; the pieces live in their controllers.
#pragma once

#include <QObject>

namespace choros::ui {

class EditController;
class ExportController;
class MainWindow;
class ProjectController;

class WorkflowSetup : public QObject {
  Q_OBJECT

 public:
  // `interactive`: offer a recovery file after start and ask to save unsaved changes on close
  // (off in tests and screenshot runs).
  WorkflowSetup(MainWindow* window, bool interactive);

  EditController* edits() { return edits_; }
  ProjectController* projects() { return projects_; }
  ExportController* exports() { return exports_; }

  // The WorkflowSetup of `window` (null when none was installed).
  static WorkflowSetup* Of(MainWindow* window);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void AddMenus();

  MainWindow* window_;
  EditController* edits_ = nullptr;
  ProjectController* projects_ = nullptr;
  ExportController* exports_ = nullptr;
};

}  // namespace choros::ui
