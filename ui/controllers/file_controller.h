// FileController: File menu behaviour. Open (replaces the session's takes), Add Take, the built-in
// sample dance, recent files (QSettings "recentFiles"), export of the dance. Every load goes through
// core LoadClip; failures are reported through errorOccurred() (the main window shows a dialog that
// names file and line) and leave the document as it was.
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

class QAction;
class QMenu;
class QWidget;

namespace choros::ui {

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
  QAction* export_dance_action() { return export_dance_; }
  // Filled on demand from QSettings.
  QMenu* recent_menu() { return recent_menu_; }

  // .choros projects go to `projects` (and join the recent files when opened or saved).
  void AttachProjects(ProjectController* projects);
  [[nodiscard]] static bool IsProjectFile(const QString& path);
  // File > Open's dialog: returns the chosen path (empty = cancelled) for a filter. Default: a
  // QFileDialog; tests replace it.
  void SetOpenDialog(std::function<QString(const QString& filter)> dialog) {
    open_dialog_ = std::move(dialog);
  }

  // Each returns false (and emits errorOccurred) when the file cannot be used. OpenFile routes a
  // project to the project loader; AddTakeFile refuses one.
  bool OpenFile(const QString& path);
  bool AddTakeFile(const QString& path);
  bool OpenSample();
  bool ExportDance(const QString& path);
  [[nodiscard]] static QStringList RecentFiles();
  // File-dialog filter built from core's LoadableExtensions().
  [[nodiscard]] static QString OpenFilter();

 signals:
  void errorOccurred(const QString& title, const QString& message);
  void statusMessage(const QString& message);

 private:
  void ShowOpenDialog();
  void ShowAddTakeDialog();
  void ShowExportDialog();
  void RebuildRecentMenu();
  void OpenRecent(const QString& path);
  static void RememberRecent(const QString& path);
  struct Loaded;
  bool Load(const QString& path, bool replace);

  Document* document_;
  QWidget* dialog_parent_;
  ProjectController* projects_ = nullptr;
  std::function<QString(const QString& filter)> open_dialog_;
  QAction* open_ = nullptr;
  QAction* add_take_ = nullptr;
  QAction* open_sample_ = nullptr;
  QAction* export_dance_ = nullptr;
  QMenu* recent_menu_ = nullptr;
};

}  // namespace choros::ui
