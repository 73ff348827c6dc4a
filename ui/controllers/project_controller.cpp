#include "ui/controllers/project_controller.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStandardPaths>
#include <QUndoStack>

#include "core/io/clip_io.h"
#include "core/project/staged_pipeline.h"
#include "ui/document/document.h"
#include "ui/document/project_mapping.h"
#include "ui/views/task_status_widget.h"
#include "ui/workers/project_loader.h"

namespace choros::ui {
namespace {

constexpr int kDefaultAutosaveMs = 60 * 1000;

QString ProjectFilter() { return ProjectController::tr("Choros project (*.choros)"); }

// A file name made of the clip's name, safe on every file system.
QString SafeFileName(const std::string& name) {
  QString safe = QString::fromStdString(name).trimmed();
  for (QChar& c : safe) {
    if (!c.isLetterOrNumber() && c != QLatin1Char('-') && c != QLatin1Char('_')) {
      c = QLatin1Char('_');
    }
  }
  return safe.isEmpty() ? QStringLiteral("take") : safe;
}

}  // namespace

ProjectController::ProjectController(Document* document, QWidget* dialog_parent, QObject* parent)
    : QObject(parent), document_(document), dialog_parent_(dialog_parent) {
  recovery_dir_ = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                  QStringLiteral("/recovery");

  new_ = new QAction(this);
  new_->setShortcut(QKeySequence::New);
  connect(new_, &QAction::triggered, this, &ProjectController::NewProject);

  open_ = new QAction(this);
  open_->setShortcut(QKeySequence(Qt::ControlModifier | Qt::AltModifier | Qt::Key_O));
  connect(open_, &QAction::triggered, this, [this] {
    if (!MaybeSave()) return;
    QString path;
    if (RunChooser(false, &path)) OpenProject(path);
  });

  save_ = new QAction(this);
  save_->setShortcut(QKeySequence::Save);
  connect(save_, &QAction::triggered, this, &ProjectController::Save);

  save_as_ = new QAction(this);
  save_as_->setShortcut(QKeySequence(Qt::ControlModifier | Qt::ShiftModifier | Qt::Key_S));
  connect(save_as_, &QAction::triggered, this, [this] {
    QString path;
    if (RunChooser(true, &path)) SaveAs(path);
  });
  Retranslate();
  auto update = [this] {
    const bool has_takes = !document_->takes().empty();
    save_->setEnabled(has_takes);
    save_as_->setEnabled(has_takes);
  };
  connect(document_, &Document::takesChanged, this, update);
  update();
  // File > Open of a take (or the sample) starts a new session: no project file any more, so Save
  // asks where to write instead of overwriting the project that was open.
  connect(document_, &Document::takesChanged, this, [this] {
    if (applying_ || document_->takes().size() != 1 || document_->undo_stack()->count() != 0) {
      return;
    }
    restored_unsaved_ = false;
    if (!project_path_.isEmpty()) SetProjectPath(QString());
  });

  loader_ = new ProjectLoader(this);
  connect(loader_, &ProjectLoader::cancelled, this, [this](const QString& name) {
    emit statusMessage(tr("Loading %1 cancelled").arg(name));
  });
  // A take that enters the document while a project loads (File > Open of a take, the sample)
  // was asked for later: it wins, the project load is void.
  connect(document_, &Document::takesChanged, this, [this] {
    if (!applying_ && loader_->busy()) loader_->Cancel();
  });

  connect(&autosave_timer_, &QTimer::timeout, this, &ProjectController::Autosave);
  SetAutosaveInterval(kDefaultAutosaveMs);
}

void ProjectController::SetAutosaveInterval(int interval_ms) {
  autosave_timer_.start(std::max(100, interval_ms));
}

bool ProjectController::dirty() const {
  return restored_unsaved_ || !document_->undo_stack()->isClean();
}

QString ProjectController::AutosaveFile() const {
  return QString::fromStdString(
      AutosavePath(project_path_.toStdString(), recovery_dir_.toStdString()));
}

bool ProjectController::RunChooser(bool save, QString* path) {
  if (hooks_.choose_project_path) {
    *path = hooks_.choose_project_path(save);
  } else if (save) {
    *path = QFileDialog::getSaveFileName(dialog_parent_, tr("Save Project"), project_path_,
                                         ProjectFilter());
    if (!path->isEmpty() && QFileInfo(*path).suffix().isEmpty()) *path += QStringLiteral(".choros");
  } else {
    *path = QFileDialog::getOpenFileName(dialog_parent_, tr("Open Project"), QString(),
                                         ProjectFilter());
  }
  return !path->isEmpty();
}

bool ProjectController::MaybeSave() {
  if (!dirty() || document_->takes().empty()) return true;
  SaveChoice choice = SaveChoice::kCancel;
  if (hooks_.ask_save_changes) {
    choice = hooks_.ask_save_changes();
  } else {
    const auto button = QMessageBox::question(
        dialog_parent_, tr("Unsaved Changes"), tr("Save the changes to the project first?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    choice = button == QMessageBox::Save      ? SaveChoice::kSave
             : button == QMessageBox::Discard ? SaveChoice::kDiscard
                                              : SaveChoice::kCancel;
  }
  if (choice == SaveChoice::kCancel) return false;
  if (choice == SaveChoice::kSave) return Save();
  RemoveRecoveryFile();
  return true;
}

bool ProjectController::loading() const { return loader_->busy(); }

void ProjectController::CancelLoading() { loader_->Cancel(); }

void ProjectController::Retranslate() {
  new_->setText(tr("&New Project"));
  open_->setText(tr("Open &Project…"));
  save_->setText(tr("&Save Project"));
  save_as_->setText(tr("Save Project &As…"));
  const std::pair<QAction*, QString> tips[] = {
      {new_, tr("Close the takes and start an empty project")},
      {open_, tr("Open a .choros project: takes, settings, edits and pins")},
      {save_, save_->text().remove(QLatin1Char('&'))},
      {save_as_, save_as_->text().remove(QLatin1Char('&'))},
  };
  for (const auto& [action, tip] : tips) {
    action->setToolTip(
        QStringLiteral("%1 (%2)").arg(tip, action->shortcut().toString(QKeySequence::NativeText)));
  }
}

QWidget* ProjectController::CreateStatusWidget(QWidget* parent) {
  auto* widget = new TaskStatusWidget(
      loader_, [] { return tr("Stop opening the project; the document stays as it was"); }, parent);
  widget->setObjectName(QStringLiteral("projectLoadStatus"));
  // Hidden while idle, like the take loader's widget.
  widget->setVisible(loader_->busy());
  connect(loader_, &ProjectLoader::busyChanged, widget, &QWidget::setVisible);
  return widget;
}

bool ProjectController::NewProject() {
  if (!MaybeSave()) return false;
  loader_->Cancel();  // a project still loading would replace the new one
  emit sessionReplaced();
  document_->ClearTakes();
  document_->SetSettings(PipelineSettings{}, PipelineStage::kSegmentation);
  document_->SetCharacterMap(nullptr);
  document_->SetCharacter(nullptr);
  document_->undo_stack()->clear();
  restored_unsaved_ = false;
  SetProjectPath(QString());
  emit statusMessage(tr("New project"));
  return true;
}

void ProjectController::SetProjectPath(const QString& path) {
  project_path_ = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
  autosaved_index_ = -1;
  emit projectPathChanged(project_path_);
}

Result<Project> ProjectController::MakeProject(const QString& project_path) {
  Project project = DocumentToProject(*document_);
  const QDir dir = QFileInfo(project_path).absoluteDir();
  for (size_t t = 0; t < project.takes.size(); ++t) {
    if (!project.takes[t].path.empty()) continue;
    // A generated take (the sample) has no file: write it beside the project, once.
    const Clip& clip = *document_->takes()[t].clip;
    const QString path = dir.filePath(SafeFileName(clip.name) + QStringLiteral(".bvh"));
    if (!QFileInfo::exists(path)) {
      if (Status status = SaveClip(path.toStdString(), clip); !status.ok()) return status.error();
    }
    project.takes[t].path = path.toStdString();
  }
  return project;
}

bool ProjectController::Save() {
  if (project_path_.isEmpty()) {
    QString path;
    return RunChooser(true, &path) && SaveAs(path);
  }
  return SaveAs(project_path_);
}

bool ProjectController::SaveAs(const QString& path) {
  const QString title = tr("Cannot save the project");
  if (document_->takes().empty()) {
    emit errorOccurred(title, tr("There is nothing to save: open a take first."));
    return false;
  }
  Result<Project> project = MakeProject(path);
  Status status =
      project.ok() ? SaveProject(path.toStdString(), *project) : Status(project.error());
  if (!status.ok()) {
    emit errorOccurred(title, QString::fromStdString(status.error().Format()));
    return false;
  }
  RemoveRecoveryFile();  // the old project's (or the unsaved session's)
  SetProjectPath(path);
  RemoveRecoveryFile();
  document_->undo_stack()->setClean();
  restored_unsaved_ = false;
  emit statusMessage(tr("Saved %1").arg(QFileInfo(path).fileName()));
  return true;
}

bool ProjectController::Autosave() {
  if (!dirty() || document_->takes().empty()) return false;
  const int index = document_->undo_stack()->index();
  if (index == autosaved_index_ && !restored_unsaved_) return false;
  const QString file = AutosaveFile();
  QDir().mkpath(QFileInfo(file).absolutePath());
  Result<Project> project = MakeProject(file);
  Status status =
      project.ok() ? SaveProject(file.toStdString(), *project) : Status(project.error());
  if (!status.ok()) {
    emit statusMessage(
        tr("Autosave failed: %1").arg(QString::fromStdString(status.error().Format())));
    return false;
  }
  autosaved_index_ = index;
  return true;
}

void ProjectController::RemoveRecoveryFile() {
  const QString file = AutosaveFile();
  if (QFileInfo::exists(file)) QFile::remove(file);
  autosaved_index_ = -1;
}

bool ProjectController::OfferRecovery() {
  if (loader_->busy()) return false;  // the project being opened offers its own once it is open
  const QString file = AutosaveFile();
  const QFileInfo recovery(file);
  if (!recovery.exists()) return false;
  if (!project_path_.isEmpty() &&
      recovery.lastModified() <= QFileInfo(project_path_).lastModified()) {
    return false;
  }
  const bool restore =
      hooks_.ask_restore
          ? hooks_.ask_restore(file)
          : QMessageBox::question(dialog_parent_, tr("Restore Unsaved Changes?"),
                                  tr("Choros found changes that were not saved (autosaved %1). "
                                     "Restore them?")
                                      .arg(recovery.lastModified().toString(Qt::TextDate))) ==
                QMessageBox::Yes;
  if (!restore) {
    QFile::remove(file);
    return false;
  }
  const QString title = tr("Cannot restore the unsaved changes");
  Result<Project> project = LoadProject(file.toStdString());
  if (!project.ok()) {
    emit errorOccurred(title, QString::fromStdString(project.error().Format()));
    return false;
  }
  std::optional<Prepared> prepared = Prepare(*project, file, title);
  if (!prepared) return false;
  StartLoad(
      std::move(*prepared), file, title,
      [this] {
        restored_unsaved_ = true;
        const QString restored = tr("Restored unsaved changes");
        emit statusMessage(apply_note_.isEmpty() ? restored
                                                 : tr("%1; %2").arg(restored, apply_note_));
      },
      /*offer_recovery=*/false);
  return true;
}

bool ProjectController::OpenProject(const QString& path) {
  const QString title = tr("Cannot open the project");
  loader_->Cancel();  // a new Open replaces a project still loading, whatever becomes of it
  Result<Project> project = LoadProject(path.toStdString());
  if (!project.ok()) {
    emit errorOccurred(title, QString::fromStdString(project.error().Format()));
    return false;
  }
  std::optional<Prepared> prepared = Prepare(*project, path, title);
  if (!prepared) return false;
  StartLoad(
      std::move(*prepared), path, title,
      [this, path] {
        SetProjectPath(path);
        const QString opened = tr("Opened %1").arg(QFileInfo(path).fileName());
        emit statusMessage(apply_note_.isEmpty() ? opened : tr("%1; %2").arg(opened, apply_note_));
      },
      /*offer_recovery=*/true);
  return true;
}

std::optional<ProjectController::Prepared> ProjectController::Prepare(
    const Project& project_in, const QString& file_for_errors, const QString& title) {
  Prepared prepared;
  Project& project = prepared.project;
  project = project_in;
  prepared.relocated = !MissingTakes(project).empty();
  for (const int index : MissingTakes(project)) {
    ProjectTake& take = project.takes[static_cast<size_t>(index)];
    const QString missing = QString::fromStdString(take.path);
    QString found;
    if (hooks_.locate_take) {
      found = hooks_.locate_take(missing);
    } else {
      found = QFileDialog::getOpenFileName(dialog_parent_,
                                           tr("Where is %1?").arg(QFileInfo(missing).fileName()),
                                           QFileInfo(file_for_errors).absolutePath());
    }
    if (found.isEmpty()) {
      emit errorOccurred(title, tr("%1: take '%2' was not found.").arg(file_for_errors, missing));
      return std::nullopt;
    }
    take.path = QFileInfo(found).absoluteFilePath().toStdString();
  }
  if (project.music && !project.music->path.empty() &&
      !QFileInfo::exists(QString::fromStdString(project.music->path))) {
    const QString missing = QString::fromStdString(project.music->path);
    QString found;
    if (hooks_.locate_music) {
      found = hooks_.locate_music(missing);
    } else {
      found = QFileDialog::getOpenFileName(
          dialog_parent_, tr("Where is the music %1?").arg(QFileInfo(missing).fileName()),
          QFileInfo(file_for_errors).absolutePath());
    }
    if (found.isEmpty()) {
      project.music.reset();
      prepared.dropped_music = missing;
    } else {
      project.music->path = QFileInfo(found).absoluteFilePath().toStdString();
    }
    prepared.relocated = true;
  }
  if (MissingCharacter(project)) {
    // Not asked for: the character only shows the dance; the project opens without it.
    prepared.dropped_character =
        QString::fromStdString(MissingCharacterMessage(file_for_errors.toStdString(), project));
    project.character.reset();
    prepared.relocated = true;
  }
  return prepared;
}

void ProjectController::StartLoad(Prepared prepared, const QString& path, const QString& title,
                                  std::function<void()> applied, bool offer_recovery) {
  // A pending take load is void from now on: the project replaces the session it would have.
  emit sessionReplaced();
  const bool relocated = prepared.relocated;
  const QString dropped_music = prepared.dropped_music;
  const QString dropped_character = prepared.dropped_character;
  loader_->Load(
      std::move(prepared.project), QFileInfo(path).fileName(),
      [this, path, title, relocated, dropped_music, dropped_character, offer_recovery,
       applied = std::move(applied)](Result<LoadedProject> loaded) {
        if (!loaded.ok()) {
          emit errorOccurred(title, QString::fromStdString(loaded.error().Format()));
          emit loadFinished(path, false);
          return;
        }
        const QString unread_character = QString::fromStdString(loaded->character_note);
        applying_ = true;
        ApplyToDocument(std::move(loaded).value(), *document_);
        applying_ = false;
        // The new places (or the music or character left out) are saved with the next
        // Save.
        restored_unsaved_ = relocated || !unread_character.isEmpty();
        QStringList notes;
        if (!dropped_music.isEmpty()) {
          notes << tr("the music %1 was not found and is left out").arg(dropped_music);
        }
        if (!dropped_character.isEmpty()) notes << dropped_character;
        if (!unread_character.isEmpty()) notes << unread_character;
        apply_note_ = notes.join(QStringLiteral("; "));
        if (!dropped_character.isEmpty() || !unread_character.isEmpty()) {
          emit characterLeftOut(dropped_character.isEmpty() ? unread_character : dropped_character);
        }
        applied();
        emit loadFinished(path, true);
        // An opened project's recovery file, when newer (not after a restore: its file
        // stays until the next save and would be offered again).
        if (offer_recovery) OfferRecovery();
      });
}

}  // namespace choros::ui
