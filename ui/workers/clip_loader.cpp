#include "ui/workers/clip_loader.h"

#include <QDir>
#include <QFileInfo>
#include <QThread>

#include "core/base/task.h"

#if CHOROS_HAVE_IO
#include "core/io/clip_io.h"
#endif

namespace choros::ui {

struct ClipLoader::Job {
  quint64 id = 0;
  Request request;
  std::atomic<bool> cancel{false};
  std::atomic<double> progress{0.0};
  std::optional<Result<Clip>> result;  // written by the thread, read after it finished
  QThread* thread = nullptr;
};

ClipLoader::ClipLoader(Handler handler, QObject* parent)
    : QObject(parent), handler_(std::move(handler)) {
  setObjectName(QStringLiteral("clipLoader"));
  progress_timer_.setInterval(50);
  connect(&progress_timer_, &QTimer::timeout, this, [this] {
    if (job_) emit progressChanged(job_->progress.load(), Label());
  });
}

ClipLoader::~ClipLoader() {
  queue_.clear();
  if (job_) stale_.push_back(std::move(job_));
  for (std::unique_ptr<Job>& job : stale_) {
    job->cancel.store(true);
    job->thread->wait();
    delete job->thread;
  }
}

QString ClipLoader::current_path() const { return job_ ? job_->request.path : QString(); }

double ClipLoader::progress() const { return job_ ? job_->progress.load() : 0.0; }

QString ClipLoader::Label() const {
  return job_ ? tr("Loading %1").arg(QFileInfo(job_->request.path).fileName()) : QString();
}

void ClipLoader::Load(const QString& path, bool replace) {
  if (replace) DropAll();
  queue_.push_back(Request{path, replace});
  if (!job_) StartNext();
}

void ClipLoader::Cancel() {
  const QString path =
      job_ ? job_->request.path : (queue_.empty() ? QString() : queue_.front().path);
  if (!busy()) return;
  DropAll();
  SetBusy(false);
  emit cancelled(path);
}

void ClipLoader::DropAll() {
  queue_.clear();
  if (job_) {
    // It stops at its next cancellation check; its result is dropped (the UI never waits for it).
    job_->cancel.store(true);
    stale_.push_back(std::move(job_));
  }
}

void ClipLoader::SetBusy(bool busy) {
  if (busy) {
    progress_timer_.start();
  } else {
    progress_timer_.stop();
  }
  if (busy == busy_shown_) return;
  busy_shown_ = busy;
  emit busyChanged(busy);
}

void ClipLoader::StartNext() {
  if (job_ || queue_.empty()) return;
  auto job = std::make_unique<Job>();
  job->id = ++next_id_;
  job->request = queue_.front();
  queue_.pop_front();
  Job* raw = job.get();
  const std::string path = QDir::toNativeSeparators(raw->request.path).toStdString();
  job->thread = QThread::create([raw, path] {
#if CHOROS_HAVE_IO
    LoadOptions options;
    options.task = TaskContext(&raw->cancel, [raw](double f) { raw->progress.store(f); });
    raw->result = LoadClip(path, options);
#else
    raw->result = Result<Clip>(MakeError("this editor was built without the file readers"));
#endif
  });
  const quint64 id = job->id;
  connect(
      job->thread, &QThread::finished, this, [this, id] { Finish(id); }, Qt::QueuedConnection);
  job_ = std::move(job);
  job_->thread->start();
  SetBusy(true);
  emit progressChanged(0.0, Label());
}

void ClipLoader::Finish(quint64 id) {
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
  Result<Clip> result = std::move(*job->result);
  if (!result.ok() && IsCancelledError(result.error())) {  // cancelled without Cancel(): no news
    StartNext();
    if (!job_) SetBusy(false);
    return;
  }
  if (!result.ok()) queue_.clear();
  // Idle before the handler runs: it may show a modal error (a nested event loop) or start the
  // next request itself.
  if (queue_.empty()) SetBusy(false);
  handler_(job->request, std::move(result));
  StartNext();
}

}  // namespace choros::ui
