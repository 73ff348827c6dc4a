#include "ui/workers/pipeline_worker.h"

#include <QDeadlineTimer>
#include <QElapsedTimer>
#include <QMutexLocker>

#include "core/project/segmentation_cache.h"

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace choros::ui {

PipelineWorker::PipelineWorker(QObject* parent, Runner runner)
    : QThread(parent),
      runner_(runner ? std::move(runner) : Runner(&RunPipeline)),
      segmentation_cache_(std::make_shared<SegmentationCache>()) {
  qRegisterMetaType<std::shared_ptr<const PipelineResult>>();
  qRegisterMetaType<choros::PipelineStage>();
}

PipelineWorker::~PipelineWorker() {
  {
    QMutexLocker lock(&mutex_);
    quit_ = true;
    interrupt_ = true;
    condition_.wakeOne();
  }
  wait();
}

quint64 PipelineWorker::Submit(PipelineInput input) {
  QMutexLocker lock(&mutex_);
  const quint64 generation = ++pending_generation_;
  latest_generation_ = generation;
  pending_ = std::move(input);
  user_cancel_ = false;
  interrupt_ = true;  // a running request is stale now
  if (!isRunning()) {
    start(QThread::LowPriority);
  } else {
    condition_.wakeOne();
  }
  return generation;
}

void PipelineWorker::Cancel() {
  QMutexLocker lock(&mutex_);
  pending_.reset();
  user_cancel_ = true;
  interrupt_ = true;
}

void PipelineWorker::ReleaseCaches() {
  QMutexLocker lock(&mutex_);
  release_caches_ = true;
  if (idle_running_) interrupt_ = true;
  if (isRunning()) condition_.wakeOne();
}

namespace {

// Idle work starts this long after the last result. During a boundary drag requests come every few
// tens of milliseconds; a rebase started between two of them would be cancelled half-way, and a
// table cancelled mid-update is stale (its period count runs the full search until rebuilt), so the
// drag would get slower, not faster. The drag's base stays the pins at drag start instead.
constexpr int kIdleWorkDelayMs = 250;

}  // namespace

bool PipelineWorker::WaitForRequest(QMutexLocker<QMutex>& lock) {
  for (;;) {
    if (quit_) return false;
    if (pending_) return true;
    if (release_caches_) {
      release_caches_ = false;
      lock.unlock();
      segmentation_cache_->Clear();
      lock.relock();
      continue;
    }
    if (segmentation_cache_->has_idle_work()) {
      if (!idle_after_.hasExpired()) {
        condition_.wait(&mutex_, idle_after_);
        continue;
      }
      // interrupt_ is reset under the mutex: a Submit or Cancel from now on cancels this step.
      interrupt_ = false;
      idle_running_ = true;
      lock.unlock();
      emit idleWorkStarted();
      const TaskContext idle(&interrupt_, nullptr);
      const Status status = segmentation_cache_->RunIdleStep(idle);
      const bool completed = status.ok();
      const bool more = segmentation_cache_->has_idle_work();
      emit idleWorkFinished(completed, more);
      lock.relock();
      idle_running_ = false;
      // A step cancelled by Cancel() alone (nothing pending) resumes on the next pass.
      continue;
    }
    condition_.wait(&mutex_);
  }
}

void PipelineWorker::run() {
#ifdef __linux__
  // QThread::LowPriority means nothing to Linux's default scheduler; a per-thread nice value does,
  // and the stages' own worker threads inherit it. The UI thread (and the GL driver's threads)
  // then win every contended core, so playback stays smooth while a long take is segmented.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
#endif
  for (;;) {
    PipelineInput input;
    quint64 generation = 0;
    {
      QMutexLocker lock(&mutex_);
      if (!WaitForRequest(lock)) return;
      input = std::move(*pending_);
      pending_.reset();
      generation = pending_generation_;
      interrupt_ = false;
      user_cancel_ = false;
      busy_ = true;
    }
    emit started(generation, input.first_stage);

    QElapsedTimer since_report;
    since_report.start();
    double last_fraction = -1.0;
    const TaskContext task(&interrupt_, [&](double fraction) {
      // Throttle: the UI needs a few updates a second, not one per inner loop iteration.
      if (fraction < 1.0 && since_report.elapsed() < 100 && fraction - last_fraction < 0.05) return;
      since_report.restart();
      last_fraction = fraction;
      emit progressed(generation, fraction);
    });
    if (!input.segmentation_cache) input.segmentation_cache = segmentation_cache_;
    Result<PipelineResult> result = runner_(input, task);

    bool stale = false;
    bool cancelled_by_user = false;
    {
      QMutexLocker lock(&mutex_);
      stale = pending_.has_value() || generation != pending_generation_;
      cancelled_by_user = user_cancel_.load();
      busy_ = pending_.has_value();
    }
    idle_after_ = QDeadlineTimer(kIdleWorkDelayMs);
    if (stale) continue;  // a newer request is waiting: drop this result unseen
    if (cancelled_by_user || (!result.ok() && IsCancelledError(result.error()))) {
      emit cancelled(generation);
    } else if (!result.ok()) {
      emit failed(generation, QString::fromStdString(result.error().Format()));
    } else {
      emit finished(generation, std::make_shared<const PipelineResult>(std::move(result).value()));
    }
  }
}

}  // namespace choros::ui
