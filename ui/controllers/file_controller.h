// FileController: File menu behaviour. Open (a take starts a new project: the previous project's
// settings, music included, are reset to the defaults, after the offer to save unsaved changes),
// Add Take (the explicit way to add a take to the current project), the built-in
// sample dance, recent files (QSettings "recentFiles"). Every take load goes
// through core LoadClip on a worker thread (ClipLoader): OpenFile / AddTakeFile return once the
// load is queued, the window stays responsive, the status bar shows progress and Cancel
// (CreateStatusWidget), and the loaded clip then enters the document exactly as a synchronous load
// did (Open: ResetTakes; Add Take: one undo step). Failures are reported through errorOccurred()
// (the main window shows a dialog that names file and line) and leave the document as it was, as
// does Cancel. Opening anything else (another take, a project, the sample) while a take loads
// cancels that load; Add Take waits behind it. loadFinished() tells when each load ended.
//
// Routing: once AttachProjects() was called, every way of opening a file (File > Open, Open Recent,
// drag and drop onto the window, the command line) sends .choros files to the project loader and
// everything else to the take loader. Recent files list both (at most 10, newest first); a recent
// file that no longer exists is removed from the list with a message.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>

#include "core/base/result.h"
#include "core/motion/clip.h"

class QAction;
class QMenu;
class QWidget;

namespace choros::ui {

class ClipLoader;
class Document;
class ProjectController;

class FileController : public QObject {
  Q_OBJECT

 public:
  // `dialog_parent` owns the file dialogs.
  FileController(Document* document, QWidget* dialog_parent, QObject* parent = nullptr);

  QAction* open_action() { return open_; }
  QAction* add_take_action() { return add_take_; }
  QAction* open_sample_action() { return open_sample_; }
  // Filled on demand from QSettings.
  QMenu* recent_menu() { return recent_menu_; }

  // Sets the actions' and menu's texts with tr() again (the main window calls it on a language
  // change).
  void Retranslate();

  // .choros projects go to `projects` (and join the recent files when opened or saved).
  void AttachProjects(ProjectController* projects);
  [[nodiscard]] static bool IsProjectFile(const QString& path);
  // File > Open's dialog: returns the chosen path (empty = cancelled) for a filter. Default: a
  // QFileDialog; tests replace it.
  void SetOpenDialog(std::function<QString(const QString& filter)> dialog) {
    open_dialog_ = std::move(dialog);
  }

  // OpenFile routes a project to ProjectController::OpenProject (false at once when the project
  // file is unreadable or a moved take was not found; otherwise its takes load on a worker and
  // the outcome arrives through ProjectController::loadFinished); a take is queued for the
  // ClipLoader and true returned, its outcome arriving later through loadFinished() (and
  // errorOccurred); false at once when the user cancelled the offer to save unsaved changes.
  // AddTakeFile refuses a project at once (false).
  bool OpenFile(const QString& path);
  bool AddTakeFile(const QString& path);
  // True while a take is loading or queued, or the attached projects load one.
  [[nodiscard]] bool loading() const;
  // Stops the running take load and drops the queued ones; the document stays as it was.
  void CancelLoading();
  ClipLoader* loader() { return loader_; }
  // Label, progress bar and Cancel for the status bar (a TaskStatusWidget), shown while loading.
  QWidget* CreateStatusWidget(QWidget* parent);
  bool OpenSample();
  [[nodiscard]] static QStringList RecentFiles();
  // File-dialog filter built from core's LoadableExtensions().
  [[nodiscard]] static QString OpenFilter();

 signals:
  void errorOccurred(const QString& title, const QString& message);
  void statusMessage(const QString& message);
  // A queued take load ended: `ok` when the take entered the document (after errorOccurred when
  // not). Not emitted for cancelled or superseded loads.
  void loadFinished(const QString& path, bool ok);

 private:
  void ShowOpenDialog();
  void ShowAddTakeDialog();
  void RebuildRecentMenu();
  void OpenRecent(const QString& path);
  static void RememberRecent(const QString& path);
  bool Load(const QString& path, bool replace);
  void Apply(const QString& path, bool replace, Result<Clip> clip);

  Document* document_;
  QWidget* dialog_parent_;
  ProjectController* projects_ = nullptr;
  std::function<QString(const QString& filter)> open_dialog_;
  QAction* open_ = nullptr;
  QAction* add_take_ = nullptr;
  QAction* open_sample_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  ClipLoader* loader_ = nullptr;
};

}  // namespace choros::ui
