#include "ui/controllers/file_controller.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <memory>

#include "core/project/staged_pipeline.h"
#include "ui/commands/edit_operations.h"
#include "ui/controllers/project_controller.h"
#include "ui/document/document.h"
#include "ui/views/task_status_widget.h"
#include "ui/views/transport_icons.h"
#include "ui/workers/clip_loader.h"

#include "core/io/clip_io.h"
#include "core/sample/sample_dance.h"

namespace choros::ui {
namespace {

constexpr int kMaxRecentFiles = 10;
const char* const kRecentKey = "recentFiles";

// "*.bvh *.fbx ..." from core's LoadableExtensions().
QString MotionPatterns() {
  QStringList patterns;
  for (const std::string& ext : LoadableExtensions()) {
    patterns << QStringLiteral("*.%1").arg(QString::fromStdString(ext));
  }
  return patterns.join(QLatin1Char(' '));
}

}  // namespace

FileController::FileController(Document* document, QWidget* dialog_parent, QObject* parent)
    : QObject(parent), document_(document), dialog_parent_(dialog_parent) {
  open_ = new QAction(TransportIcon(QStringLiteral("open")), QString(), this);
  open_->setShortcut(QKeySequence::Open);
  connect(open_, &QAction::triggered, this, &FileController::ShowOpenDialog);

  add_take_ = new QAction(this);
  add_take_->setShortcut(QKeySequence(Qt::ControlModifier | Qt::ShiftModifier | Qt::Key_O));
  connect(add_take_, &QAction::triggered, this, &FileController::ShowAddTakeDialog);

  open_sample_ = new QAction(this);
  connect(open_sample_, &QAction::triggered, this, &FileController::OpenSample);

  recent_menu_ = new QMenu(dialog_parent_);
  connect(recent_menu_, &QMenu::aboutToShow, this, &FileController::RebuildRecentMenu);
  Retranslate();

  loader_ = new ClipLoader(
      [this](const ClipLoader::Request& request, Result<Clip> clip) {
        Apply(request.path, request.replace, std::move(clip));
      },
      this);
  connect(loader_, &ClipLoader::cancelled, this, [this](const QString& path) {
    emit statusMessage(tr("Loading %1 cancelled").arg(QFileInfo(path).fileName()));
  });
}

void FileController::Retranslate() {
  open_->setText(tr("&Open…"));
  const QString shortcut = open_->shortcut().toString(QKeySequence::NativeText);
  open_->setToolTip(
      projects_ != nullptr
          ? tr("Open a project or a take, replacing the current session (%1)").arg(shortcut)
          : tr("Open a take, replacing the current ones (%1)").arg(shortcut));
  add_take_->setText(tr("&Add Take…"));
  add_take_->setToolTip(tr("Add another take of the same dancer; all takes feed one graph"));
  open_sample_->setText(tr("Open &Sample Dance"));
  open_sample_->setToolTip(tr("The built-in seeded folk dance (16 periods, 3 figures)"));
  recent_menu_->setTitle(tr("Open &Recent"));
}

bool FileController::loading() const {
  return loader_->busy() || (projects_ != nullptr && projects_->loading());
}

void FileController::CancelLoading() { loader_->Cancel(); }

QWidget* FileController::CreateStatusWidget(QWidget* parent) {
  auto* widget = new TaskStatusWidget(
      loader_, [] { return tr("Stop loading the take; the document stays as it was"); }, parent);
  widget->setObjectName(QStringLiteral("loadStatus"));
  // Hidden while idle (the recompute's widget keeps its place; this one appears with a load).
  widget->setVisible(loader_->busy());
  connect(loader_, &ClipLoader::busyChanged, widget, &QWidget::setVisible);
  return widget;
}

QString FileController::OpenFilter() {
  return tr("Motion capture (%1);;All files (*)").arg(MotionPatterns());
}

void FileController::ShowOpenDialog() {
  QString filter = OpenFilter();
  if (projects_ != nullptr) {
    filter =
        tr("Projects and takes (*.choros %1);;Choros project (*.choros);;").arg(MotionPatterns()) +
        filter;
  }
  const QString path =
      open_dialog_ ? open_dialog_(filter)
                   : QFileDialog::getOpenFileName(dialog_parent_, tr("Open"), QString(), filter);
  if (!path.isEmpty()) OpenFile(path);
}

void FileController::ShowAddTakeDialog() {
  const QStringList paths =
      QFileDialog::getOpenFileNames(dialog_parent_, tr("Add Takes"), QString(), OpenFilter());
  for (const QString& path : paths) {
    if (!AddTakeFile(path)) break;
  }
}

void FileController::AttachProjects(ProjectController* projects) {
  projects_ = projects;
  Retranslate();  // the tool tip now names projects
  connect(projects, &ProjectController::projectPathChanged, this, [](const QString& path) {
    if (!path.isEmpty()) RememberRecent(QFileInfo(path).absoluteFilePath());
  });
  // File > New Project, a project opened from its own action or a recovery replaces the session a
  // pending take would have replaced.
  connect(projects, &ProjectController::sessionReplaced, loader_, &ClipLoader::Cancel);
}

bool FileController::IsProjectFile(const QString& path) {
  return QFileInfo(path).suffix().compare(QLatin1String("choros"), Qt::CaseInsensitive) == 0;
}

bool FileController::OpenFile(const QString& path) {
  if (projects_ != nullptr && IsProjectFile(path)) {
    if (!projects_->MaybeSave()) return false;
    loader_->Cancel();  // the project replaces the session a pending take would have replaced
    return projects_->OpenProject(path);
  }
  // A take opened on its own starts a new project: unsaved changes are offered for saving first.
  if (projects_ != nullptr && !projects_->MaybeSave()) return false;
  return Load(path, true);
}

bool FileController::AddTakeFile(const QString& path) {
  if (IsProjectFile(path)) {
    emit errorOccurred(tr("Cannot add take"),
                       tr("%1 is a Choros project, not a take; open it on its own").arg(path));
    return false;
  }
  return Load(path, false);
}

bool FileController::Load(const QString& path, bool replace) {
  loader_->Load(path, replace);
  return true;
}

void FileController::Apply(const QString& path, bool replace, Result<Clip> clip) {
  const QString title = replace ? tr("Cannot open take") : tr("Cannot add take");
  if (!clip.ok()) {
    Error error = clip.error();
    if (error.file.empty()) error.file = path.toStdString();
    emit errorOccurred(title, QString::fromStdString(error.Format()));
    emit loadFinished(path, false);
    return;
  }
  if (clip->name.empty()) clip->name = QFileInfo(path).completeBaseName().toStdString();
  Take take{QFileInfo(path).absoluteFilePath(),
            std::make_shared<const Clip>(std::move(clip).value())};
  if (replace) {
    // A new project: nothing of the previous one (music, seed, downbeat, edits) carries over.
    document_->SetSettings(PipelineSettings{}, PipelineStage::kSegmentation);
    document_->ResetTakes(std::move(take));
  } else {
    // Undoable once a take is loaded (the first one starts a new history).
    if (!EditOperations::AddTake(*document_, take)) document_->AddTake(std::move(take));
  }
  RememberRecent(QFileInfo(path).absoluteFilePath());
  emit statusMessage(tr("Loaded %1").arg(QFileInfo(path).fileName()));
  emit loadFinished(path, true);
}

bool FileController::OpenSample() {
  loader_->Cancel();  // the sample replaces the session a pending take would have replaced
  Result<SampleDance> sample = GenerateSampleDance(SampleDanceSettings{});
  if (!sample.ok()) {
    emit errorOccurred(tr("Cannot create the sample dance"),
                       QString::fromStdString(sample.error().Format()));
    return false;
  }
  Clip clip = std::move(sample->clip);
  if (clip.name.empty()) clip.name = "sample dance";
  document_->ResetTakes(Take{QString(), std::make_shared<const Clip>(std::move(clip))});
  emit statusMessage(tr("Built-in sample dance"));
  return true;
}

void FileController::OpenRecent(const QString& path) {
  if (!QFileInfo::exists(path)) {
    QStringList files = RecentFiles();
    files.removeAll(path);
    QSettings().setValue(QLatin1String(kRecentKey), files);
    emit errorOccurred(tr("Cannot open recent file"),
                       tr("%1 no longer exists; it was removed from the recent files").arg(path));
    return;
  }
  OpenFile(path);
}

QStringList FileController::RecentFiles() {
  return QSettings().value(QLatin1String(kRecentKey)).toStringList();
}

void FileController::RememberRecent(const QString& path) {
  QStringList files = RecentFiles();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  QSettings().setValue(QLatin1String(kRecentKey), files);
}

void FileController::RebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList files = RecentFiles();
  for (int i = 0; i < files.size(); ++i) {
    const QString& path = files[i];
    QAction* action = recent_menu_->addAction(QStringLiteral("&%1  %2").arg(
        i + 1 < 10 ? QString::number(i + 1) : QStringLiteral("0"), QFileInfo(path).fileName()));
    action->setToolTip(path);
    action->setStatusTip(path);
    connect(action, &QAction::triggered, this, [this, path] { OpenRecent(path); });
  }
  if (files.isEmpty()) recent_menu_->addAction(tr("(none)"))->setEnabled(false);
  recent_menu_->addSeparator();
  connect(recent_menu_->addAction(tr("Clear Recent Files")), &QAction::triggered, this,
          [] { QSettings().remove(QLatin1String(kRecentKey)); });
}

}  // namespace choros::ui
