#include "core/base/task.h"

namespace choros {

TaskContext TaskContext::Sub(double begin, double end) const {
  if (!progress_) return TaskContext(cancel_, nullptr);
  ProgressFn parent = progress_;
  return TaskContext(cancel_,
                     [parent, begin, end](double f) { parent(begin + (end - begin) * f); });
}

Error CancelledError() { return MakeError("cancelled"); }

bool IsCancelledError(const Error& error) {
  return error.message == "cancelled" && error.file.empty();
}

}  // namespace choros
