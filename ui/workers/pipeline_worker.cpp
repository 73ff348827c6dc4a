#include "ui/workers/pipeline_worker.h"

#include <QElapsedTimer>
#include <QMutexLocker>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace choros::ui {

PipelineWorker::PipelineWorker(QObject* parent, Runner runner)
    : QThread(parent), runner_(runner ? std::move(runner) : Runner(&RunPipeline)) {
  qRegisterMetaType<std::shared_ptr<const PipelineResult>>();
  qRegisterMetaType<choros::ui::PipelineStage>();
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
      while (!pending_ && !quit_) condition_.wait(&mutex_);
      if (quit_) return;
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
    Result<PipelineResult> result = runner_(input, task);

    bool stale = false;
    bool cancelled_by_user = false;
    {
      QMutexLocker lock(&mutex_);
      stale = pending_.has_value() || generation != pending_generation_;
      cancelled_by_user = user_cancel_.load();
      busy_ = pending_.has_value();
    }
    if (stale) continue;  // a newer request is waiting: drop this result unseen
    if (cancelled_by_user || (!result.ok() && IsCancelledError(result.error()))) {
      emit cancelled(generation);
    } else if (!result.ok()) {
      emit failed(generation, QString::fromStdString(result.error().Format()));
    } else {
      emit finished(generation,
                    std::make_shared<const PipelineResult>(std::move(result).value()));
    }
  }
}

}  // namespace choros::ui
