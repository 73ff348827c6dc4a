#include "ui/workers/project_loader.h"

#include <memory>
#include <optional>

#include "core/base/task.h"

namespace choros::ui {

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
