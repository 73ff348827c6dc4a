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
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include "ui/controllers/character_controller.h"
#include "ui/controllers/file_controller.h"
#include "ui/controllers/music_controller.h"
#include "ui/controllers/music_player.h"
#include "ui/controllers/playback_controller.h"
#include "ui/controllers/project_controller.h"
#include "ui/controllers/view_controller.h"
#include "ui/controllers/workflow_setup.h"
#include "ui/document.h"
#include "ui/models/analysis_binding.h"
#include "ui/models/quality_binding.h"
#include "ui/views/graph_view.h"
#include "ui/views/inspector.h"
#include "ui/views/music_track.h"
#include "ui/views/plots_view.h"
#include "ui/views/quality_panel.h"
#include "ui/views/timeline_view.h"
#include "ui/views/transport_bar.h"
#include "ui/views/transport_icons.h"
#include "ui/views/viewport.h"
#include "ui/workers/recompute_controller.h"
#include "ui/workers/task_status_widget.h"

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
  CreateMenus();
  CreateToolBar();
  CreateDocks();
  CreateStatusBar();
  CreateCharacter();
  // Projects, export, undoable edits, history; File > Open & co. route .choros files to projects.
  ProjectController* projects = (new WorkflowSetup(this, options_.error_dialogs))->projects();
  projects_ = projects;
  files_->AttachProjects(projects);
  // Opening a project: its takes load with one progress bar and Cancel, left of the take loader's.
  statusBar()->insertPermanentWidget(0, projects->CreateStatusWidget(statusBar()));
  connect(document_, &Document::takesChanged, this, &MainWindow::UpdateTitle);
  connect(document_, &Document::displayedClipChanged, this, &MainWindow::UpdateTitle);
  connect(projects, &ProjectController::projectPathChanged, this, &MainWindow::UpdateTitle);
  connect(projects, &ProjectController::loadFinished, this, &MainWindow::UpdateTitle);
  connect(document_->undo_stack(), &QUndoStack::cleanChanged, this, &MainWindow::UpdateTitle);
  connect(document_->undo_stack(), &QUndoStack::indexChanged, this, &MainWindow::UpdateTitle);
  UpdateTitle();
  resize(1400, 900);
  if (options_.restore_layout) RestoreLayout();
}

MainWindow::~MainWindow() = default;

void MainWindow::CreateCentralArea() {
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  QString reason;
  if (ProbeOpenGl(&reason)) {
    viewport_ = new Viewport(document_, central);
    viewport_widget_ = viewport_;
  } else {
    viewport_widget_ = new ViewportMessage(reason, central);
  }
  layout->addWidget(viewport_widget_, 1);
  transport_ = new TransportBar(document_, playback_, central);
  layout->addWidget(transport_);
  setCentralWidget(central);
  // Window-wide shortcuts: the actions live on the window so they work whatever has focus.
  for (QAction* action : playback_->actions()) addAction(action);
}

void MainWindow::CreateMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(files_->open_action());
  file->addMenu(files_->recent_menu());
  file->addAction(files_->add_take_action());
  file->addAction(files_->open_sample_action());
  file->addSeparator();
  file->addAction(files_->export_dance_action());
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  // Own undo / redo actions (not QUndoStack::createUndoAction, whose prefix would stay in the
  // language it was created in): their texts are built with tr() on every change.
  QUndoStack* stack = document_->undo_stack();
  auto* undo = new QAction(tr("&Undo"), this);
  undo->setShortcut(QKeySequence::Undo);
  auto* redo = new QAction(tr("&Redo"), this);
  redo->setShortcuts({QKeySequence(Qt::ControlModifier | Qt::ShiftModifier | Qt::Key_Z),
                      QKeySequence(Qt::ControlModifier | Qt::Key_Y)});
  connect(undo, &QAction::triggered, stack, &QUndoStack::undo);
  connect(redo, &QAction::triggered, stack, &QUndoStack::redo);
  const auto refresh_undo = [this, stack, undo, redo] {
    undo->setEnabled(stack->canUndo());
    undo->setText(stack->canUndo() ? tr("&Undo %1").arg(stack->undoText()) : tr("&Undo"));
    redo->setEnabled(stack->canRedo());
    redo->setText(stack->canRedo() ? tr("&Redo %1").arg(stack->redoText()) : tr("&Redo"));
  };
  connect(stack, &QUndoStack::indexChanged, this, refresh_undo);
  connect(stack, &QUndoStack::canUndoChanged, this, refresh_undo);
  connect(stack, &QUndoStack::canRedoChanged, this, refresh_undo);
  connect(stack, &QUndoStack::undoTextChanged, this, refresh_undo);
  connect(stack, &QUndoStack::redoTextChanged, this, refresh_undo);
  refresh_undo();
  edit->addAction(undo);
  edit->addAction(redo);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(view_->show_take_action());
  view->addAction(view_->show_dance_action());
  view->addSeparator();
  if (viewport_ != nullptr) {
    QMenu* camera = view->addMenu(tr("&Camera"));
    for (QAction* action : viewport_->camera_actions()) camera->addAction(action);
  }
  view->addAction(view_->follow_root_action());
  view->addAction(view_->trajectory_action());
  view->addAction(view_->maya_navigation_action());
  addAction(view_->follow_root_action());
  addAction(view_->show_take_action());
  addAction(view_->show_dance_action());
  view->addSeparator();
  panels_menu_ = view->addMenu(tr("&Panels"));

  QMenu* playback = menuBar()->addMenu(tr("&Playback"));
  for (QAction* action : playback_->actions()) {
    playback->addAction(action);
    if (action == playback_->shuttle_forward_action() || action == playback_->to_end_action() ||
        action == playback_->next_boundary_action()) {
      playback->addSeparator();
    }
  }

  QMenu* pipeline = menuBar()->addMenu(tr("P&ipeline"));
  QAction* recompute = pipeline->addAction(
      tr("&Recompute All"), this, [this] { recompute_->Request(PipelineStage::kSegmentation); });
  recompute->setShortcut(QKeySequence(Qt::Key_F5));
  QAction* cancel = pipeline->addAction(tr("&Cancel"), recompute_, &RecomputeController::Cancel);
  cancel->setShortcut(QKeySequence(Qt::Key_Escape));
  addAction(recompute);
  addAction(cancel);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Choros"), this, [this] {
    QMessageBox::about(this, tr("About Choros"),
                       tr("<b>Choros</b> %1<br>Segments a periodic dance into its patterns and "
                          "synthesises new seamless dances from them.")
                               .arg(QApplication::applicationVersion()) +
                           QStringLiteral("<br><br>") +
                           tr("Test characters: CesiumMan by Cesium, CC BY 4.0; the KayKit Knight "
                              "by Kay Lousberg, CC0."));
  });
}

void MainWindow::CreateToolBar() {
  tool_bar_ = addToolBar(tr("Main Tool Bar"));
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
  // The one place panels are docked (timeline, graph, plots, inspector join here).
  panels_menu_->addAction(tool_bar_->toggleViewAction());
  panels_menu_->addSeparator();
  // Analysis views: plain widgets kept in step with the document by one AnalysisBinding. The
  // timeline is created first so that, without a viewport, it (not an inspector field, which
  // would take Up/Down) is the first widget to get the keyboard focus.
  auto* timeline = new TimelineView(this);
  auto* graph = new GraphView(this);
  auto* plots = new PlotsView(this);
  auto* inspector = new Inspector(this);
  AddDock(inspector, tr("Inspector"), QStringLiteral("inspectorDock"), Qt::LeftDockWidgetArea);
  AddDock(graph, tr("Motion Graph"), QStringLiteral("graphDock"), Qt::RightDockWidgetArea);
  AddDock(plots, tr("Plots"), QStringLiteral("plotsDock"), Qt::RightDockWidgetArea);
  // Music (File > Load Music): its track under the dance track, on the timeline's time axis.
  auto* timeline_panel = new QWidget(this);
  auto* timeline_layout = new QVBoxLayout(timeline_panel);
  timeline_layout->setContentsMargins(0, 0, 0, 0);
  timeline_layout->setSpacing(0);
  timeline_layout->addWidget(timeline, 1);
  auto* music_track = new MusicTrack(timeline, timeline_panel);
  timeline_layout->addWidget(music_track);
  AddDock(timeline_panel, tr("Timeline"), QStringLiteral("timelineDock"), Qt::BottomDockWidgetArea);
  new AnalysisBinding(document_, timeline, graph, plots, inspector, this);
  // The dance's fidelity figures under the inspector; Playback > Jump to Worst Seam.
  auto* quality = new QualityPanel(this);
  AddDock(quality, tr("Dance Quality"), QStringLiteral("qualityDock"), Qt::LeftDockWidgetArea);
  auto* quality_binding = new QualityBinding(document_, quality, this);
  addAction(quality_binding->jump_action());
  for (QAction* menu : menuBar()->actions()) {
    if (menu->menu() == nullptr || menu->text() != tr("&Playback")) continue;
    menu->menu()->addSeparator();
    menu->menu()->addAction(quality_binding->jump_action());
  }
  CreateMusic(inspector, music_track);
}

void MainWindow::CreateMusic(Inspector* inspector, MusicTrack* track) {
  auto* music = new MusicController(document_, this, inspector, track, this);
  auto* player = new MusicPlayer(document_, playback_, this);
  connect(music, &MusicController::errorOccurred, this, &MainWindow::ShowError);
  for (QObject* source : {static_cast<QObject*>(music), static_cast<QObject*>(player)}) {
    connect(source, SIGNAL(statusMessage(QString)), files_, SIGNAL(statusMessage(QString)));
  }
  const QList<QAction*> menus = menuBar()->actions();
  if (QMenu* file = menus.isEmpty() ? nullptr : menus.front()->menu()) {
    const QList<QAction*> items = file->actions();
    const qsizetype after = items.indexOf(files_->open_sample_action());
    QAction* before = after >= 0 && after + 1 < items.size() ? items[after + 1] : nullptr;
    file->insertActions(before, {music->load_action(), music->remove_action()});
  }
  if (QMenu* playback = menus.size() > 3 ? menus[3]->menu() : nullptr) {
    playback->addSeparator();
    playback->addAction(player->mute_action());
  }
  addAction(music->load_action());
  statusBar()->addPermanentWidget(music->CreateStatusWidget(statusBar()));
}

void MainWindow::CreateCharacter() {
  characters_ = new CharacterController(document_, viewport_, this, this);
  connect(characters_, &CharacterController::errorOccurred, this, &MainWindow::ShowError);
  connect(characters_, &CharacterController::statusMessage, this,
          [this](const QString& message) { statusBar()->showMessage(message, 8000); });
  const QList<QAction*> menus = menuBar()->actions();
  if (QMenu* file = menus.isEmpty() ? nullptr : menus.front()->menu()) {
    // After Load Music / Remove Music, before the export section.
    const QList<QAction*> items = file->actions();
    const qsizetype after = items.indexOf(files_->export_dance_action());
    QAction* before = after > 0 ? items[after - 1] : nullptr;  // the separator above Export
    file->insertActions(before, {characters_->load_action(), characters_->unload_action()});
    // Beside Export Dance.
    const qsizetype export_at = file->actions().indexOf(files_->export_dance_action());
    const QList<QAction*> now = file->actions();
    file->insertAction(export_at + 1 < now.size() ? now[export_at + 1] : nullptr,
                       characters_->export_action());
  }
  for (QAction* menu : menus) {
    if (menu->menu() == nullptr || menu->text() != tr("&View")) continue;
    QAction* panels = panels_menu_->menuAction();
    menu->menu()->insertActions(panels,
                                {characters_->skeleton_action(), characters_->overlay_action()});
    menu->menu()->insertSeparator(panels);
  }
  tool_bar_->addSeparator();
  tool_bar_->addAction(characters_->skeleton_action());
  tool_bar_->addAction(characters_->overlay_action());
  statusBar()->addPermanentWidget(characters_->CreateStatusWidget(statusBar()));
}

void MainWindow::CreateStatusBar() {
  statusBar()->addPermanentWidget(files_->CreateStatusWidget(statusBar()));
  statusBar()->addPermanentWidget(new TaskStatusWidget(recompute_, statusBar()));
  // A constant height: messages and the progress widget coming and going must never resize the
  // central viewport (with software OpenGL that costs a full repaint of the window).
  statusBar()->setFixedHeight(
      std::max(statusBar()->sizeHint().height(), fontMetrics().height() + 12));
  connect(recompute_, &RecomputeController::statusMessage, this,
          [this](const QString& message) { statusBar()->showMessage(message, 8000); });
  connect(files_, &FileController::statusMessage, this,
          [this](const QString& message) { statusBar()->showMessage(message, 5000); });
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
    const QImage frame = viewport_->grabFramebuffer();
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
      if (auto* music = findChild<MusicController*>(QStringLiteral("musicController"))) {
        music->LoadFile(path);
      }
      continue;
    }
    const bool ok = replace ? files_->OpenFile(path) : files_->AddTakeFile(path);
    if (!ok) break;
    replace = false;
  }
  event->acceptProposedAction();
}

}  // namespace choros::ui
