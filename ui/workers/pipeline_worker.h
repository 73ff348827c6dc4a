// PipelineWorker: runs the recompute pipeline on its own thread (the Qt mandelbrot pattern).
//
// Submit() hands over a new request and returns at once. A request that arrives while another is
// running raises the restart flag: the running stage observes cancellation through its TaskContext,
// its result is dropped, and the newest request starts. Only the newest request ever reports
// finished/failed (each signal carries the request's generation so receivers can double-check).
// Cancel() aborts the current request (reported as cancelled). The destructor aborts and joins the
// thread, so a window can be closed in the middle of a long segmentation.
//
// The worker owns the editor's SegmentationCache and hands it to every request that brings none
// (PipelineInput::segmentation_cache), so only this thread ever touches it. Once a result is
// delivered and no request waits for 250 ms (so a drag's stream of requests is not interleaved
// with rebases), the thread does the cache's idle work (building or rebasing a take's pin-edit
// solver) in cancellable steps; a new request, Cancel() or shutdown cancels the step at once, so
// idle work never delays a result by more than one cancellation check.
#pragma once

#include <QDeadlineTimer>
#include <QMutex>
#include <QThread>
#include <QWaitCondition>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include "core/project/staged_pipeline.h"

namespace choros::ui {

class PipelineWorker : public QThread {
  Q_OBJECT

 public:
  using Runner = std::function<Result<PipelineResult>(const PipelineInput&, const TaskContext&)>;

  // `runner` defaults to RunPipeline; tests inject slow or scripted runners.
  explicit PipelineWorker(QObject* parent = nullptr, Runner runner = {});
  ~PipelineWorker() override;

  // Schedules `input`; returns its generation (strictly increasing).
  quint64 Submit(PipelineInput input);
  // Aborts the running request, if any; it reports cancelled().
  void Cancel();
  [[nodiscard]] bool busy() const { return busy_.load(); }
  [[nodiscard]] quint64 latest_generation() const { return latest_generation_.load(); }
  // Frees every cached segmentation (e.g. when the document has no take left), on the worker
  // thread as soon as it is free; running idle work is cancelled, a running request is not.
  void ReleaseCaches();

 signals:
  void started(quint64 generation, choros::PipelineStage first_stage);
  // fraction in [0, 1]; throttled to a few updates per second.
  void progressed(quint64 generation, double fraction);
  void finished(quint64 generation, std::shared_ptr<const choros::PipelineResult> result);
  void failed(quint64 generation, const QString& message);
  void cancelled(quint64 generation);
  // Idle work: a step (solver build or rebase) starts; it ended, `completed` false when a request
  // or Cancel() interrupted it, `more` when further steps remain.
  void idleWorkStarted();
  void idleWorkFinished(bool completed, bool more);

 protected:
  void run() override;

 private:
  // With mutex_ held: true once a request is pending or quit_ is set. Runs idle work (unlocking
  // around each step) while there is some and nothing else to do.
  bool WaitForRequest(QMutexLocker<QMutex>& lock);

  Runner runner_;
  QMutex mutex_;
  QWaitCondition condition_;
  std::optional<PipelineInput> pending_;                   // guarded by mutex_
  quint64 pending_generation_ = 0;                         // guarded by mutex_
  bool quit_ = false;                                      // guarded by mutex_
  bool release_caches_ = false;                            // guarded by mutex_
  bool idle_running_ = false;                              // guarded by mutex_
  std::shared_ptr<SegmentationCache> segmentation_cache_;  // used on the worker thread only
  QDeadlineTimer idle_after_{0};        // idle work waits for this (worker thread only)
  std::atomic<bool> interrupt_{false};  // restart or abort: read by the running stage
  std::atomic<bool> user_cancel_{false};
  std::atomic<bool> busy_{false};
  std::atomic<quint64> latest_generation_{0};
};

}  // namespace choros::ui

Q_DECLARE_METATYPE(std::shared_ptr<const choros::PipelineResult>)
