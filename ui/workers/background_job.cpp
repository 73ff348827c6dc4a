#include "ui/workers/background_job.h"

#include <QThread>
#include <atomic>

namespace choros::ui {

struct BackgroundJob::Job {
  quint64 id = 0;
  QString label;
  Deliver deliver;
  std::atomic<bool> cancel{false};
  std::atomic<double> progress{0.0};
  QThread* thread = nullptr;
};

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {
  progress_timer_.setInterval(50);
  connect(&progress_timer_, &QTimer::timeout, this, [this] {
    if (job_) emit progressChanged(job_->progress.load(), job_->label);
  });
}

BackgroundJob::~BackgroundJob() {
  if (job_) stale_.push_back(std::move(job_));
  for (std::unique_ptr<Job>& job : stale_) {
    job->cancel.store(true);
    job->thread->wait();
    delete job->thread;
  }
}

double BackgroundJob::progress() const { return job_ ? job_->progress.load() : 0.0; }

void BackgroundJob::Start(const QString& label, Work work, Deliver deliver) {
  Cancel();
  auto job = std::make_unique<Job>();
  job->id = ++next_id_;
  job->label = label;
  job->deliver = std::move(deliver);
  Job* raw = job.get();
  job->thread = QThread::create([raw, work = std::move(work)] {
    work(TaskContext(&raw->cancel, [raw](double f) { raw->progress.store(f); }));
  });
  const quint64 id = job->id;
  connect(
      job->thread, &QThread::finished, this, [this, id] { Finish(id); }, Qt::QueuedConnection);
  job_ = std::move(job);
  job_->thread->start();
  progress_timer_.start();
  emit progressChanged(0.0, label);
}

bool BackgroundJob::Cancel() {
  if (!job_) return false;
  // It stops at its next cancellation check; its result is dropped (the UI never waits for it).
  job_->cancel.store(true);
  stale_.push_back(std::move(job_));
  progress_timer_.stop();
  return true;
}

void BackgroundJob::Finish(quint64 id) {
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
  const std::unique_ptr<Job> job = std::move(job_);
  progress_timer_.stop();
  job->deliver();
}

}  // namespace choros::ui
