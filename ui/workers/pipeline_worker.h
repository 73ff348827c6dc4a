// PipelineWorker: runs the recompute pipeline on its own thread (the Qt mandelbrot pattern).
//
// Submit() hands over a new request and returns at once. A request that arrives while another is
// running raises the restart flag: the running stage observes cancellation through its TaskContext,
// its result is dropped, and the newest request starts. Only the newest request ever reports
// finished/failed (each signal carries the request's generation so receivers can double-check).
// Cancel() aborts the current request (reported as cancelled). The destructor aborts and joins the
// thread, so a window can be closed in the middle of a long segmentation.
#pragma once

#include <QMutex>
#include <QThread>
#include <QWaitCondition>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include "ui/workers/pipeline.h"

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

 signals:
  void started(quint64 generation, choros::ui::PipelineStage first_stage);
  // fraction in [0, 1]; throttled to a few updates per second.
  void progressed(quint64 generation, double fraction);
  void finished(quint64 generation, std::shared_ptr<const choros::ui::PipelineResult> result);
  void failed(quint64 generation, const QString& message);
  void cancelled(quint64 generation);

 protected:
  void run() override;

 private:
  Runner runner_;
  QMutex mutex_;
  QWaitCondition condition_;
  std::optional<PipelineInput> pending_;  // guarded by mutex_
  quint64 pending_generation_ = 0;         // guarded by mutex_
  bool quit_ = false;                      // guarded by mutex_
  std::atomic<bool> interrupt_{false};     // restart or abort: read by the running stage
  std::atomic<bool> user_cancel_{false};
  std::atomic<bool> busy_{false};
  std::atomic<quint64> latest_generation_{0};
};

}  // namespace choros::ui

Q_DECLARE_METATYPE(std::shared_ptr<const choros::ui::PipelineResult>)
