// Cancellation and progress for long pipeline stages. A stage polls Cancelled() at coarse intervals
// and reports progress as a fraction in [0, 1]; both are optional and thread-safe to read.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "core/base/result.h"

namespace choros {

class TaskContext {
 public:
  using ProgressFn = std::function<void(double fraction)>;

  TaskContext() = default;
  // `cancel` and `progress` are borrowed; they must outlive the stage that uses this context.
  TaskContext(const std::atomic<bool>* cancel, ProgressFn progress)
      : cancel_(cancel), progress_(std::move(progress)) {}

  [[nodiscard]] bool Cancelled() const {
    return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed);
  }
  void Report(double fraction) const {
    if (progress_) progress_(fraction);
  }
  // A sub-range [begin, end) of this task's progress, for stages that call other stages.
  [[nodiscard]] TaskContext Sub(double begin, double end) const;

 private:
  const std::atomic<bool>* cancel_ = nullptr;
  ProgressFn progress_;
};

// The error every stage returns when it observes cancellation.
Error CancelledError();
bool IsCancelledError(const Error& error);

}  // namespace choros
