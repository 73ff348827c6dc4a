// FFTW's planner is not thread-safe (only fftw_execute is). Every module that creates or destroys
// FFTW plans holds this one process-wide mutex while doing so, so the editor's worker threads and
// the segmentation's table workers can plan concurrently.
#pragma once

#include <mutex>

namespace choros {

std::mutex& FftwPlannerMutex();

}  // namespace choros
