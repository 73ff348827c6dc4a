// MainWindow: docks the views around the 3D viewport and wires them to the Document. Behaviour
// lives in controllers (files, projects, export, edits, playback, view, music, character) and in
// the RecomputeController; this class creates them, builds each menu once from their actions,
// the tool bar, docks and status bar, and persists the layout (QSettings "mainWindow/...").
//
// Docks: CreateDocks() is the one place where panels are added (AddDock), so the View > Panels menu
// and the saved layout pick them up.
//
// Language: installing a translator (View > Language) sends QEvent::LanguageChange; changeEvent
// then sets the window's own texts again with tr() and calls Retranslate() on each controller
// (QObjects, which get no changeEvent). Views and dialogs retranslate themselves in theirs.
#pragma once

#include <QImage>
#include <QMainWindow>
#include <QStringList>
#include <utility>
#include <vector>

#include "ui/workers/pipeline_worker.h"

class QDockWidget;
class QMenu;

namespace choros::ui {

class CharacterController;
class Document;
class EditController;
class ExportController;
class FileController;
class GraphView;
class Inspector;
class MusicController;
class MusicPlayer;
class MusicTrack;
class PlaybackController;
class ProjectController;
class QualityBinding;
class RecomputeController;
class TimelineView;
class TransportBar;
class ViewController;
class Viewport;

struct MainWindowOptions {
  PipelineWorker::Runner runner;  // empty = the real pipeline
  bool restore_layout = true;     // restore geometry and docks from QSettings
  // false: errors only emit errorShown, no recovery offer, no question about unsaved changes
  // (opening drops them): tests and screenshots.
  bool error_dialogs = true;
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
  CharacterController* characters() { return characters_; }
  ProjectController* projects() { return projects_; }
  ExportController* exports() { return exports_; }
  EditController* edits() { return edits_; }
  MusicController* music() { return music_; }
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
  void changeEvent(QEvent* event) override;
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void CreateCentralArea();
  void CreateToolBar();
  void CreateDocks();
  // Projects, export, undoable edits (with the timeline's and graph's context menus), music.
  void CreateControllers();
  void CreateMenus();
  void CreateStatusBar();
  // Sets every text the window made itself (menus, its actions, docks) with tr(), then has the
  // controllers do the same.
  void Retranslate();
  void RefreshUndoActions();
  void UpdateTitle();
  void ShowError(const QString& title, const QString& message);
  void SaveLayout();
  void RestoreLayout();

  MainWindowOptions options_;
  Document* document_ = nullptr;
  RecomputeController* recompute_ = nullptr;
  PlaybackController* playback_ = nullptr;
  FileController* files_ = nullptr;
  ProjectController* projects_ = nullptr;
  ExportController* exports_ = nullptr;
  EditController* edits_ = nullptr;
  ViewController* view_ = nullptr;
  CharacterController* characters_ = nullptr;
  MusicController* music_ = nullptr;
  MusicPlayer* player_ = nullptr;
  QualityBinding* quality_binding_ = nullptr;
  Viewport* viewport_ = nullptr;
  QWidget* viewport_widget_ = nullptr;
  TransportBar* transport_ = nullptr;
  TimelineView* timeline_ = nullptr;
  GraphView* graph_ = nullptr;
  Inspector* inspector_ = nullptr;
  MusicTrack* music_track_ = nullptr;
  class QToolBar* tool_bar_ = nullptr;
  // The menus and the window's own actions, kept for Retranslate().
  QMenu* file_menu_ = nullptr;
  QMenu* edit_menu_ = nullptr;
  QMenu* view_menu_ = nullptr;
  QMenu* camera_menu_ = nullptr;
  QMenu* panels_menu_ = nullptr;
  QMenu* language_menu_ = nullptr;
  QMenu* playback_menu_ = nullptr;
  QMenu* pipeline_menu_ = nullptr;
  QMenu* help_menu_ = nullptr;
  QAction* quit_ = nullptr;
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  QAction* recompute_all_ = nullptr;
  QAction* cancel_ = nullptr;
  QAction* about_ = nullptr;
  // Each dock with its title's source text (translated again on a language change).
  std::vector<std::pair<QDockWidget*, const char*>> own_docks_;
};

}  // namespace choros::ui
