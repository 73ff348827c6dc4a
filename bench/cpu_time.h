// CPU time for the benchmarks: the machine running them is shared, so targets are judged on CPU
// time rather than wall time.
#pragma once

#include <time.h>

namespace choros::bench {

inline double CpuSecondsOf(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Every thread of this process (the solvers' worker threads included).
inline double ProcessCpuSeconds() { return CpuSecondsOf(CLOCK_PROCESS_CPUTIME_ID); }

// The calling thread only (single-threaded work beside other benchmark threads).
inline double ThreadCpuSeconds() { return CpuSecondsOf(CLOCK_THREAD_CPUTIME_ID); }

}  // namespace choros::bench
