// MainWindow: docks the views around the 3D viewport and wires them to the Document. Behaviour
// lives in controllers (file, playback, view) and in the RecomputeController; this class only
// builds menus, tool bar, docks and status bar, and persists the layout (QSettings
// "mainWindow/...").
//
// Docks: CreateDocks() is the one place where panels are added (AddDock), so the View > Panels menu
// and the saved layout pick them up.
#pragma once

#include <QImage>
#include <QMainWindow>
#include <QStringList>

#include "ui/workers/pipeline_worker.h"

class QDockWidget;
class QMenu;

namespace choros::ui {

class Document;
class FileController;
class PlaybackController;
class RecomputeController;
class TransportBar;
class ViewController;
class Viewport;

struct MainWindowOptions {
  PipelineWorker::Runner runner;  // empty = the real pipeline
  bool restore_layout = true;     // restore geometry and docks from QSettings
  bool error_dialogs = true;      // false: errors only emit errorShown (tests, screenshots)
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(MainWindowOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() { return document_; }
  RecomputeController* recompute() { return recompute_; }
  PlaybackController* playback() { return playback_; }
  FileController* files() { return files_; }
  ViewController* view_controller() { return view_; }
  class CharacterController* characters() {
    return characters_;
  }
  // Null when OpenGL is unavailable (a message widget stands in its place).
  Viewport* viewport() { return viewport_; }
  QWidget* viewport_widget() { return viewport_widget_; }
  TransportBar* transport() { return transport_; }
  QMenu* panels_menu() { return panels_menu_; }

  // Adds a dock listed in View > Panels; object_name keys the saved layout.
  QDockWidget* AddDock(QWidget* content, const QString& title, const QString& object_name,
                       Qt::DockWidgetArea area);
  // The whole window as on screen, OpenGL content included.
  [[nodiscard]] QImage GrabImage();
  // Opens `path` (a .choros project or a take), or the built-in sample when empty. False when it
  // failed (error reported).
  bool OpenInitial(const QString& path);
  // The command line: the first file is opened, further ones are added as takes.
  bool OpenInitial(const QStringList& paths);

 signals:
  // Every error the user is told about (also when dialogs are disabled).
  void errorShown(const QString& title, const QString& message);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void CreateCentralArea();
  void CreateMenus();
  void CreateToolBar();
  void CreateDocks();
  void CreateMusic(class Inspector* inspector, class MusicTrack* track);
  // File > Load/Unload Character, View > Character Skeleton / Overlay Character, status widget.
  void CreateCharacter();
  void CreateStatusBar();
  void UpdateTitle();
  void ShowError(const QString& title, const QString& message);
  void SaveLayout();
  void RestoreLayout();

  MainWindowOptions options_;
  Document* document_ = nullptr;
  RecomputeController* recompute_ = nullptr;
  PlaybackController* playback_ = nullptr;
  FileController* files_ = nullptr;
  class ProjectController* projects_ = nullptr;
  ViewController* view_ = nullptr;
  class CharacterController* characters_ = nullptr;
  Viewport* viewport_ = nullptr;
  QWidget* viewport_widget_ = nullptr;
  TransportBar* transport_ = nullptr;
  QMenu* panels_menu_ = nullptr;
  class QToolBar* tool_bar_ = nullptr;
};

}  // namespace choros::ui
