// BackgroundJob: one cancellable piece of work at a time on its own worker thread, the job pattern
// of the take and project loaders (ClipLoader, ProjectLoader): an atomic cancel flag and a progress
// fraction handed to the work as a TaskContext, progress the UI polls twenty times a second,
// superseded or cancelled jobs left to finish in the background and dropped (the UI never waits
// for them, except on destruction).
//
// The result reaches the UI thread through the job's `deliver`, called after the work returned;
// a cancelled or superseded job never calls it. When `deliver` runs the job is already over
// (running() is false), so it may start the next job itself or open a modal dialog.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>
#include <vector>

#include "core/base/task.h"

namespace choros::ui {

class BackgroundJob : public QObject {
  Q_OBJECT

 public:
  using Work = std::function<void(const TaskContext& task)>;  // runs on the worker thread
  using Deliver = std::function<void()>;                      // runs on the UI thread

  explicit BackgroundJob(QObject* parent = nullptr);
  // Cancels every job and waits for their threads.
  ~BackgroundJob() override;

  // Runs `work` on a new thread, superseding (cancelling) a running job; `label` names it in
  // progressChanged. Emits progressChanged(0, label).
  void Start(const QString& label, Work work, Deliver deliver);
  // Cancels the running job (its deliver is never called); false when none was running.
  bool Cancel();
  [[nodiscard]] bool running() const { return job_ != nullptr; }
  // The running job's latest progress in [0, 1] (0 when idle).
  [[nodiscard]] double progress() const;

 signals:
  // At the start of a job and twenty times a second while it runs.
  void progressChanged(double fraction, const QString& label);

 private:
  struct Job;
  void Finish(quint64 id);

  std::unique_ptr<Job> job_;                 // the running job
  std::vector<std::unique_ptr<Job>> stale_;  // cancelled or superseded, finishing in the background
  quint64 next_id_ = 0;
  QTimer progress_timer_;
};

}  // namespace choros::ui
