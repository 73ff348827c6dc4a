#include "ui/workers/project_loader.h"

#include <QThread>

#include "core/base/task.h"

namespace choros::ui {

struct ProjectLoader::Job {
  quint64 id = 0;
  Project project;
  QString name;
  Done done;
  std::atomic<bool> cancel{false};
  std::atomic<double> progress{0.0};
  std::optional<Result<LoadedProject>> result;  // written by the thread, read after it finished
  QThread* thread = nullptr;
};

ProjectLoader::ProjectLoader(QObject* parent) : QObject(parent) {
  setObjectName(QStringLiteral("projectLoader"));
  progress_timer_.setInterval(50);
  connect(&progress_timer_, &QTimer::timeout, this, [this] {
    if (job_) emit progressChanged(job_->progress.load(), Label());
  });
}

ProjectLoader::~ProjectLoader() {
  if (job_) stale_.push_back(std::move(job_));
  for (std::unique_ptr<Job>& job : stale_) {
    job->cancel.store(true);
    job->thread->wait();
    delete job->thread;
  }
}

QString ProjectLoader::current_name() const { return job_ ? job_->name : QString(); }

double ProjectLoader::progress() const { return job_ ? job_->progress.load() : 0.0; }

QString ProjectLoader::Label() const { return job_ ? tr("Loading %1").arg(job_->name) : QString(); }

void ProjectLoader::Load(Project project, const QString& name, Done done) {
  Drop();
  auto job = std::make_unique<Job>();
  job->id = ++next_id_;
  job->project = std::move(project);
  job->name = name;
  job->done = std::move(done);
  Job* raw = job.get();
  job->thread = QThread::create([raw] {
    const TaskContext task(&raw->cancel, [raw](double f) { raw->progress.store(f); });
    raw->result = LoadProjectForEditor(raw->project, task);
  });
  const quint64 id = job->id;
  connect(
      job->thread, &QThread::finished, this, [this, id] { Finish(id); }, Qt::QueuedConnection);
  job_ = std::move(job);
  job_->thread->start();
  SetBusy(true);
  emit progressChanged(0.0, Label());
}

void ProjectLoader::Cancel() {
  if (!job_) return;
  const QString name = job_->name;
  Drop();
  SetBusy(false);
  emit cancelled(name);
}

void ProjectLoader::Drop() {
  if (!job_) return;
  // It stops at its next cancellation check; its result is dropped (the UI never waits for it).
  job_->cancel.store(true);
  stale_.push_back(std::move(job_));
}

void ProjectLoader::SetBusy(bool busy) {
  if (busy) {
    progress_timer_.start();
  } else {
    progress_timer_.stop();
  }
  if (busy == busy_shown_) return;
  busy_shown_ = busy;
  emit busyChanged(busy);
}

void ProjectLoader::Finish(quint64 id) {
  for (auto it = stale_.begin(); it != stale_.end(); ++it) {
    if ((*it)->id != id) continue;
    (*it)->thread->wait();
    delete (*it)->thread;
    stale_.erase(it);
    return;
  }
  if (!job_ || job_->id != id) return;
  job_->thread->wait();
  delete job_->thread;
  std::unique_ptr<Job> job = std::move(job_);
  // Idle before `done` runs: it may show a modal dialog (a nested event loop) or start the next
  // load itself (the recovery file of the project just opened).
  SetBusy(false);
  Result<LoadedProject> result = std::move(*job->result);
  if (!result.ok() && IsCancelledError(result.error())) return;  // cancelled without Cancel()
  job->done(std::move(result));
}

}  // namespace choros::ui
