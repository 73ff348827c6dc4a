#include "ui/main_window.h"

#include <algorithm>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include "core/project/staged_pipeline.h"
#include "ui/controllers/analysis_binding.h"
#include "ui/controllers/character_controller.h"
#include "ui/controllers/edit_controller.h"
#include "ui/controllers/export_controller.h"
#include "ui/controllers/file_controller.h"
#include "ui/controllers/language.h"
#include "ui/controllers/music_controller.h"
#include "ui/controllers/music_player.h"
#include "ui/controllers/playback_controller.h"
#include "ui/controllers/project_controller.h"
#include "ui/controllers/quality_binding.h"
#include "ui/controllers/recompute_controller.h"
#include "ui/controllers/transport_binding.h"
#include "ui/controllers/view_controller.h"
#include "ui/controllers/viewport_binding.h"
#include "ui/document/document.h"
#include "ui/views/graph_view.h"
#include "ui/views/history_panel.h"
#include "ui/views/inspector.h"
#include "ui/views/music_track.h"
#include "ui/views/plots_view.h"
#include "ui/views/quality_panel.h"
#include "ui/views/task_status_widget.h"
#include "ui/views/timeline_view.h"
#include "ui/views/transport_bar.h"
#include "ui/views/transport_icons.h"
#include "ui/views/viewport.h"

namespace choros::ui {

MainWindow::MainWindow(MainWindowOptions options, QWidget* parent)
    : QMainWindow(parent), options_(std::move(options)) {
  setObjectName(QStringLiteral("mainWindow"));
  setWindowIcon(TransportIcon(QStringLiteral("choros")));
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks |
                 QMainWindow::AllowTabbedDocks);
  document_ = new Document(this);
  recompute_ = new RecomputeController(document_, this, options_.runner);
  playback_ = new PlaybackController(document_, this);
  files_ = new FileController(document_, this, this);
  connect(files_, &FileController::errorOccurred, this, &MainWindow::ShowError);
  connect(recompute_, &RecomputeController::failed, this,
          [this](const QString& message) { ShowError(tr("Recompute failed"), message); });

  CreateCentralArea();
  view_ = new ViewController(document_, viewport_, this);
  characters_ = new CharacterController(document_, viewport_, this, this);
  connect(characters_, &CharacterController::errorOccurred, this, &MainWindow::ShowError);
  connect(characters_, &CharacterController::statusMessage, this,
          [this](const QString& message) { statusBar()->showMessage(message, 8000); });
  CreateToolBar();
  CreateDocks();
  CreateControllers();
  CreateMenus();
  CreateStatusBar();
  Retranslate();
  connect(document_, &Document::takesChanged, this, &MainWindow::UpdateTitle);
  connect(document_, &Document::displayedClipChanged, this, &MainWindow::UpdateTitle);
  connect(projects_, &ProjectController::projectPathChanged, this, &MainWindow::UpdateTitle);
  connect(projects_, &ProjectController::loadFinished, this, &MainWindow::UpdateTitle);
  connect(document_->undo_stack(), &QUndoStack::cleanChanged, this, &MainWindow::UpdateTitle);
  connect(document_->undo_stack(), &QUndoStack::indexChanged, this, &MainWindow::UpdateTitle);
  UpdateTitle();
  resize(1400, 900);
  if (options_.restore_layout) RestoreLayout();
  if (options_.error_dialogs) {
    QTimer::singleShot(0, projects_, &ProjectController::OfferRecovery);
  } else {
    // A window without dialogs (tests, screenshots) never asks: opening a take drops the changes.
    projects_->hooks().ask_save_changes = [] { return ProjectController::SaveChoice::kDiscard; };
  }
}

MainWindow::~MainWindow() = default;

void MainWindow::CreateCentralArea() {
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  QString reason;
  if (ProbeOpenGl(&reason)) {
    viewport_ = CreateViewport(document_, central);
    viewport_widget_ = viewport_;
  } else {
    viewport_widget_ = new ViewportMessage(reason, central);
  }
  layout->addWidget(viewport_widget_, 1);
  transport_ = CreateTransportBar(document_, playback_, central);
  layout->addWidget(transport_);
  setCentralWidget(central);
}

void MainWindow::CreateToolBar() {
  tool_bar_ = addToolBar(QString());
  tool_bar_->setObjectName(QStringLiteral("mainToolBar"));
  tool_bar_->setMovable(false);
  tool_bar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tool_bar_->addAction(files_->open_action());
  tool_bar_->addSeparator();
  tool_bar_->addWidget(view_->CreateTakeSelector(tool_bar_));
  tool_bar_->addSeparator();
  tool_bar_->addAction(view_->show_take_action());
  tool_bar_->addAction(view_->show_dance_action());
  tool_bar_->addSeparator();
  tool_bar_->addAction(view_->follow_root_action());
  tool_bar_->addAction(view_->trajectory_action());
  tool_bar_->addSeparator();
  tool_bar_->addAction(characters_->skeleton_action());
  tool_bar_->addAction(characters_->overlay_action());
}

QDockWidget* MainWindow::AddDock(QWidget* content, const QString& title, const QString& object_name,
                                 Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(object_name);
  dock->setWidget(content);
  addDockWidget(area, dock);
  panels_menu_->addAction(dock->toggleViewAction());
  return dock;
}

void MainWindow::CreateDocks() {
  // The one place panels are docked; View > Panels lists them (the menu joins View later).
  panels_menu_ = new QMenu(this);
  panels_menu_->addAction(tool_bar_->toggleViewAction());
  panels_menu_->addSeparator();
  const auto add = [this](QWidget* content, const char* title, const char* name,
                          Qt::DockWidgetArea area) {
    own_docks_.emplace_back(AddDock(content, tr(title), QString::fromLatin1(name), area), title);
  };
  // Analysis views: plain widgets kept in step with the document by one AnalysisBinding. The
  // timeline is created first so that, without a viewport, it (not an inspector field, which
  // would take Up/Down) is the first widget to get the keyboard focus.
  timeline_ = new TimelineView(this);
  graph_ = new GraphView(this);
  auto* plots = new PlotsView(this);
  inspector_ = new Inspector(this);
  add(inspector_, QT_TR_NOOP("Inspector"), "inspectorDock", Qt::LeftDockWidgetArea);
  add(graph_, QT_TR_NOOP("Motion Graph"), "graphDock", Qt::RightDockWidgetArea);
  add(plots, QT_TR_NOOP("Plots"), "plotsDock", Qt::RightDockWidgetArea);
  // Music (File > Load Music): its track under the dance track, on the timeline's time axis.
  auto* timeline_panel = new QWidget(this);
  auto* timeline_layout = new QVBoxLayout(timeline_panel);
  timeline_layout->setContentsMargins(0, 0, 0, 0);
  timeline_layout->setSpacing(0);
  timeline_layout->addWidget(timeline_, 1);
  music_track_ = new MusicTrack(timeline_, timeline_panel);
  timeline_layout->addWidget(music_track_);
  add(timeline_panel, QT_TR_NOOP("Timeline"), "timelineDock", Qt::BottomDockWidgetArea);
  new AnalysisBinding(document_, timeline_, graph_, plots, inspector_, this);
  // The dance's fidelity figures under the inspector; Playback > Jump to Worst Seam.
  auto* quality = new QualityPanel(this);
  add(quality, QT_TR_NOOP("Dance Quality"), "qualityDock", Qt::LeftDockWidgetArea);
  quality_binding_ = new QualityBinding(document_, quality, this);
  add(new HistoryPanel(document_->undo_stack(), this), QT_TR_NOOP("History"), "historyDock",
      Qt::RightDockWidgetArea);
}

void MainWindow::CreateControllers() {
  edits_ = new EditController(document_, inspector_, this);
  edits_->AttachContextMenu(timeline_, true, true);
  edits_->AttachContextMenu(graph_, false, true);
  projects_ = new ProjectController(document_, this, this);
  exports_ = new ExportController(
      document_, [this](const QString& path) { return projects_->MakeProject(path); }, this, this);
  // File > Open & co. route .choros files to the projects.
  files_->AttachProjects(projects_);
  music_ = new MusicController(document_, this, inspector_, music_track_, this);
  player_ = new MusicPlayer(document_, playback_, this);
  // Errors and messages go the main window's way (dialog + status bar + errorShown), the files'
  // signals included.
  connect(projects_, &ProjectController::errorOccurred, files_, &FileController::errorOccurred);
  connect(exports_, &ExportController::errorOccurred, files_, &FileController::errorOccurred);
  connect(music_, &MusicController::errorOccurred, this, &MainWindow::ShowError);
  connect(projects_, &ProjectController::statusMessage, files_, &FileController::statusMessage);
  connect(exports_, &ExportController::statusMessage, files_, &FileController::statusMessage);
  connect(music_, &MusicController::statusMessage, files_, &FileController::statusMessage);
  connect(player_, &MusicPlayer::statusMessage, files_, &FileController::statusMessage);
}

void MainWindow::CreateMenus() {
  file_menu_ = menuBar()->addMenu(QString());
  file_menu_->addActions({projects_->new_action(), projects_->open_action(),
                          projects_->save_action(), projects_->save_as_action()});
  file_menu_->addSeparator();
  file_menu_->addAction(files_->open_action());
  file_menu_->addMenu(files_->recent_menu());
  file_menu_->addActions({files_->add_take_action(), files_->open_sample_action(),
                          music_->load_action(), music_->remove_action(),
                          characters_->load_action(), characters_->unload_action(),
                          characters_->joint_map_action()});
  file_menu_->addSeparator();
  file_menu_->addActions({exports_->export_dance_action(), exports_->export_segmentation_action(),
                          characters_->export_action()});
  file_menu_->addSeparator();
  quit_ = file_menu_->addAction(QString(), this, &QWidget::close);
  quit_->setShortcut(QKeySequence::Quit);

  edit_menu_ = menuBar()->addMenu(QString());
  // Own undo / redo actions (not QUndoStack::createUndoAction, whose prefix would stay in the
  // language it was created in): their texts are built with tr() on every change.
  QUndoStack* stack = document_->undo_stack();
  undo_ = new QAction(this);
  undo_->setShortcut(QKeySequence::Undo);
  redo_ = new QAction(this);
  redo_->setShortcuts({QKeySequence(Qt::ControlModifier | Qt::ShiftModifier | Qt::Key_Z),
                       QKeySequence(Qt::ControlModifier | Qt::Key_Y)});
  connect(undo_, &QAction::triggered, stack, &QUndoStack::undo);
  connect(redo_, &QAction::triggered, stack, &QUndoStack::redo);
  connect(stack, &QUndoStack::indexChanged, this, &MainWindow::RefreshUndoActions);
  connect(stack, &QUndoStack::canUndoChanged, this, &MainWindow::RefreshUndoActions);
  connect(stack, &QUndoStack::canRedoChanged, this, &MainWindow::RefreshUndoActions);
  connect(stack, &QUndoStack::undoTextChanged, this, &MainWindow::RefreshUndoActions);
  connect(stack, &QUndoStack::redoTextChanged, this, &MainWindow::RefreshUndoActions);
  edit_menu_->addActions({undo_, redo_});
  edit_menu_->addSeparator();
  edit_menu_->addActions(edits_->boundary_actions());
  edit_menu_->addSeparator();
  edit_menu_->addActions(edits_->graph_actions());

  view_menu_ = menuBar()->addMenu(QString());
  view_menu_->addActions({view_->show_take_action(), view_->show_dance_action()});
  view_menu_->addSeparator();
  if (viewport_ != nullptr) {
    camera_menu_ = view_menu_->addMenu(QString());
    for (QAction* action : viewport_->camera_actions()) camera_menu_->addAction(action);
  }
  view_menu_->addActions(
      {view_->follow_root_action(), view_->trajectory_action(), view_->maya_navigation_action()});
  view_menu_->addSeparator();
  view_menu_->addActions({characters_->skeleton_action(), characters_->overlay_action()});
  view_menu_->addSeparator();
  view_menu_->addMenu(panels_menu_);
  view_menu_->addSeparator();
  language_menu_ = CreateLanguageMenu(this);
  view_menu_->addMenu(language_menu_);

  playback_menu_ = menuBar()->addMenu(QString());
  for (QAction* action : playback_->actions()) {
    playback_menu_->addAction(action);
    if (action == playback_->shuttle_forward_action() || action == playback_->to_end_action() ||
        action == playback_->next_boundary_action()) {
      playback_menu_->addSeparator();
    }
  }
  playback_menu_->addSeparator();
  playback_menu_->addAction(quality_binding_->jump_action());
  playback_menu_->addSeparator();
  playback_menu_->addAction(player_->mute_action());

  pipeline_menu_ = menuBar()->addMenu(QString());
  recompute_all_ = pipeline_menu_->addAction(
      QString(), this, [this] { recompute_->Request(PipelineStage::kSegmentation); });
  recompute_all_->setShortcut(QKeySequence(Qt::Key_F5));
  cancel_ = pipeline_menu_->addAction(QString(), recompute_, &RecomputeController::Cancel);
  cancel_->setShortcut(QKeySequence(Qt::Key_Escape));

  help_menu_ = menuBar()->addMenu(QString());
  about_ = help_menu_->addAction(QString(), this, [this] {
    QMessageBox::about(this, tr("About Choros"),
                       tr("<b>Choros</b> %1<br>Segments a periodic dance into its patterns and "
                          "synthesises new seamless dances from them.")
                               .arg(QApplication::applicationVersion()) +
                           QStringLiteral("<br><br>") +
                           tr("Test characters: CesiumMan by Cesium, CC BY 4.0; the KayKit Knight "
                              "by Kay Lousberg, CC0."));
  });

  // Window-wide shortcuts: these actions live on the window so they work whatever has focus.
  for (QAction* action : playback_->actions()) addAction(action);
  addActions({view_->follow_root_action(), view_->show_take_action(), view_->show_dance_action(),
              recompute_all_, cancel_, quality_binding_->jump_action(), music_->load_action()});
  addActions(edits_->boundary_actions());
  addActions(edits_->graph_actions());
}

void MainWindow::CreateStatusBar() {
  statusBar()->addPermanentWidget(projects_->CreateStatusWidget(statusBar()));
  statusBar()->addPermanentWidget(music_->CreateStatusWidget(statusBar()));
  statusBar()->addPermanentWidget(files_->CreateStatusWidget(statusBar()));
  statusBar()->addPermanentWidget(
      new TaskStatusWidget(recompute_, &TaskStatusWidget::RecomputeCancelTip, statusBar()));
  statusBar()->addPermanentWidget(characters_->CreateStatusWidget(statusBar()));
  // A constant height: messages and the progress widget coming and going must never resize the
  // central viewport (with software OpenGL that costs a full repaint of the window).
  statusBar()->setFixedHeight(
      std::max(statusBar()->sizeHint().height(), fontMetrics().height() + 12));
  connect(recompute_, &RecomputeController::statusMessage, this,
          [this](const QString& message) { statusBar()->showMessage(message, 8000); });
  connect(files_, &FileController::statusMessage, this,
          [this](const QString& message) { statusBar()->showMessage(message, 5000); });
}

void MainWindow::RefreshUndoActions() {
  const QUndoStack* stack = document_->undo_stack();
  undo_->setEnabled(stack->canUndo());
  undo_->setText(stack->canUndo() ? tr("&Undo %1").arg(stack->undoText()) : tr("&Undo"));
  redo_->setEnabled(stack->canRedo());
  redo_->setText(stack->canRedo() ? tr("&Redo %1").arg(stack->redoText()) : tr("&Redo"));
}

void MainWindow::Retranslate() {
  file_menu_->setTitle(tr("&File"));
  edit_menu_->setTitle(tr("&Edit"));
  view_menu_->setTitle(tr("&View"));
  if (camera_menu_ != nullptr) camera_menu_->setTitle(tr("&Camera"));
  panels_menu_->setTitle(tr("&Panels"));
  playback_menu_->setTitle(tr("&Playback"));
  pipeline_menu_->setTitle(tr("P&ipeline"));
  help_menu_->setTitle(tr("&Help"));
  quit_->setText(tr("&Quit"));
  recompute_all_->setText(tr("&Recompute All"));
  cancel_->setText(tr("&Cancel"));
  about_->setText(tr("&About Choros"));
  tool_bar_->setWindowTitle(tr("Main Tool Bar"));
  for (const auto& [dock, title] : own_docks_) dock->setWindowTitle(tr(title));
  RefreshUndoActions();
  UpdateTitle();
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    Retranslate();
    // QObjects get no changeEvent: the window hands the change on to its controllers.
    files_->Retranslate();
    projects_->Retranslate();
    exports_->Retranslate();
    edits_->Retranslate();
    view_->Retranslate();
    playback_->Retranslate();
    music_->Retranslate();
    player_->Retranslate();
    quality_binding_->Retranslate();
    characters_->Retranslate();
    // A message in the previous language would linger until its timeout.
    statusBar()->clearMessage();
  }
  QMainWindow::changeEvent(event);
}

void MainWindow::UpdateTitle() {
  // "[*]" is Qt's modified marker: shown as "*" while the project has unsaved changes.
  const bool dirty = projects_ != nullptr && projects_->dirty();
  const QString project_path = projects_ != nullptr ? projects_->project_path() : QString();
  const Take* take = document_->current_take_ptr();
  if (take == nullptr && project_path.isEmpty()) {
    setWindowTitle(tr("Choros"));
    setWindowFilePath(QString());
    setWindowModified(false);
    return;
  }
  QString name;
  if (!project_path.isEmpty()) {
    name = QFileInfo(project_path).fileName();
    setWindowFilePath(project_path);
  } else {
    name = document_->TakeName(document_->current_take());
    if (document_->takes().size() > 1) {
      name += tr(" (+%1 takes)").arg(document_->takes().size() - 1);
    }
    setWindowFilePath(take->path);
  }
  setWindowTitle(tr("%1 — Choros").arg(name + QStringLiteral("[*]")));
  setWindowModified(dirty);
}

void MainWindow::ShowError(const QString& title, const QString& message) {
  statusBar()->showMessage(message, 10000);
  emit errorShown(title, message);
  if (options_.error_dialogs) QMessageBox::warning(this, title, message);
}

bool MainWindow::OpenInitial(const QString& path) {
  return path.isEmpty() ? files_->OpenSample() : files_->OpenFile(path);
}

bool MainWindow::OpenInitial(const QStringList& paths) {
  if (paths.isEmpty()) return files_->OpenSample();
  if (!files_->OpenFile(paths.first())) return false;
  for (qsizetype i = 1; i < paths.size(); ++i) {
    if (!files_->AddTakeFile(paths[i])) return false;
  }
  return true;
}

QImage MainWindow::GrabImage() {
  QImage image = grab().toImage();
  if (viewport_ != nullptr && viewport_->gl_ready() && viewport_->isVisible()) {
    // QWidget::grab may leave the GL surface black on some platforms; paint the framebuffer in.
    const QImage frame = viewport_->GrabFramebuffer();
    QPainter painter(&image);
    painter.drawImage(QRect(viewport_->mapTo(this, QPoint(0, 0)), viewport_->size()), frame);
  }
  return image;
}

void MainWindow::SaveLayout() {
  QSettings settings;
  settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("mainWindow/state"), saveState());
}

void MainWindow::RestoreLayout() {
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (options_.error_dialogs && !projects_->MaybeSave()) {
    event->ignore();
    return;
  }
  playback_->Pause();
  if (options_.restore_layout) SaveLayout();
  recompute_->Cancel();
  QMainWindow::closeEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!event->mimeData()->hasUrls()) return;
  for (const QUrl& url : event->mimeData()->urls()) {
    if (url.isLocalFile()) {
      event->acceptProposedAction();
      return;
    }
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  // The first file replaces the session, further ones are added as takes; Ctrl adds them all.
  bool replace = !(event->modifiers() & Qt::ControlModifier);
  for (const QUrl& url : event->mimeData()->urls()) {
    if (!url.isLocalFile()) continue;
    const QString path = url.toLocalFile();
    if (MusicController::IsAudioPath(path)) {  // music joins the session, whatever Ctrl says
      music_->LoadFile(path);
      continue;
    }
    const bool ok = replace ? files_->OpenFile(path) : files_->AddTakeFile(path);
    if (!ok) break;
    replace = false;
  }
  event->acceptProposedAction();
}

}  // namespace choros::ui
