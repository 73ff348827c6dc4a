#include "core/base/fftw_lock.h"

namespace choros {

std::mutex& FftwPlannerMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace choros
