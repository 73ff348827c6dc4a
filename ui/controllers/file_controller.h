// FileController: File menu behaviour. Open (replaces the session's takes), Add Take, the built-in
// sample dance, recent files (QSettings "recentFiles"), export of the dance. Every load goes through
// core LoadClip; failures are reported through errorOccurred() (the main window shows a dialog that
// names file and line) and leave the document as it was.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

class QAction;
class QMenu;
class QWidget;

namespace choros::ui {

class Document;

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

  // Each returns false (and emits errorOccurred) when the file cannot be used.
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
  static void RememberRecent(const QString& path);
  struct Loaded;
  bool Load(const QString& path, bool replace);

  Document* document_;
  QWidget* dialog_parent_;
  QAction* open_ = nullptr;
  QAction* add_take_ = nullptr;
  QAction* open_sample_ = nullptr;
  QAction* export_dance_ = nullptr;
  QMenu* recent_menu_ = nullptr;
};

}  // namespace choros::ui
