#include "ui/workers/project_loader.h"

#include <QFileInfo>
#include <algorithm>
#include <memory>
#include <optional>

#include "core/base/task.h"
#include "core/io/clip_io.h"
#include "ui/workers/character_loader.h"

namespace choros::ui {

Result<LoadedProject> LoadProjectForEditor(const Project& project, const TaskContext& task) {
  if (project.takes.empty()) return MakeError("the project has no takes");
  // One progress range over all takes, each take's share its file's size.
  std::vector<double> weights;
  double total = 0.0;
  for (const ProjectTake& take : project.takes) {
    weights.push_back(static_cast<double>(
        std::max<qint64>(1, QFileInfo(QString::fromStdString(take.path)).size())));
    total += weights.back();
  }
  LoadedProject loaded;
  double done = 0.0;
  for (size_t t = 0; t < project.takes.size(); ++t) {
    const ProjectTake& take = project.takes[t];
    if (task.Cancelled()) return CancelledError();
    LoadOptions options;
    options.animation = take.animation;
    options.task = task.Sub(done / total, (done + weights[t]) / total);
    Result<Clip> clip = LoadClip(take.path, options);
    if (!clip.ok()) {
      Error error = clip.error();
      if (IsCancelledError(error)) return error;
      if (error.file.empty()) error.file = take.path;
      return error;
    }
    done += weights[t];
    task.Report(done / total);
    if (clip->name.empty()) {
      clip->name = QFileInfo(QString::fromStdString(take.path)).completeBaseName().toStdString();
    }
    loaded.takes.push_back(Take{QFileInfo(QString::fromStdString(take.path)).absoluteFilePath(),
                                std::make_shared<const Clip>(std::move(clip).value())});
    loaded.pinned_boundaries.push_back(take.edits.pinned_boundaries);
    loaded.manual_boundaries.push_back(take.edits.manual_boundaries.value_or(std::vector<int>()));
  }
  loaded.settings.segmentation = project.segmentation;
  loaded.settings.synthesis = project.synthesis;
  loaded.settings.music = project.music;
  if (project.character) {
    Result<LoadedCharacter> character =
        ReadCharacter(QString::fromStdString(project.character->path), task.Sub(1.0, 1.0));
    if (!character.ok() && IsCancelledError(character.error())) return character.error();
    if (character.ok()) {
      loaded.character = std::make_shared<const LoadedCharacter>(std::move(*character));
      if (project.character->joint_map) {
        loaded.character_map = std::make_shared<const JointMap>(*project.character->joint_map);
      }
    } else {
      loaded.character_note =
          "the character could not be read and is left out: " + character.error().Format();
    }
  }
  return loaded;
}

ProjectLoader::ProjectLoader(QObject* parent) : QObject(parent) {
  setObjectName(QStringLiteral("projectLoader"));
  connect(&job_, &BackgroundJob::progressChanged, this, &ProjectLoader::progressChanged);
}

double ProjectLoader::progress() const { return job_.progress(); }

void ProjectLoader::Load(Project project, const QString& name, Done done) {
  name_ = name;
  // Written by the worker, read after the thread finished.
  auto result = std::make_shared<std::optional<Result<LoadedProject>>>();
  auto loading = std::make_shared<Project>(std::move(project));
  SetBusy(true);
  job_.Start(
      tr("Loading %1").arg(name),
      [result, loading](const TaskContext& task) {
        *result = LoadProjectForEditor(*loading, task);
      },
      [this, result, done = std::move(done)] {
        // Idle before `done` runs: it may show a modal dialog (a nested event loop) or start the
        // next load itself (the recovery file of the project just opened).
        SetBusy(false);
        Result<LoadedProject> loaded = std::move(**result);
        if (!loaded.ok() && IsCancelledError(loaded.error())) return;  // cancelled without Cancel()
        done(std::move(loaded));
      });
}

void ProjectLoader::Cancel() {
  const QString name = name_;
  if (!job_.Cancel()) return;
  SetBusy(false);
  emit cancelled(name);
}

void ProjectLoader::SetBusy(bool busy) {
  if (busy == busy_shown_) return;
  busy_shown_ = busy;
  emit busyChanged(busy);
}

}  // namespace choros::ui
