// Internal: the cached table of consecutive-segment distances D(b - L_i, b, b + L_j).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <vector>

#include "core/analysis/segmentation.h"
#include "core/base/result.h"
#include "core/base/task.h"

// CHOROS_CLONE_FOR_AVX2: the hot loops are cloned for AVX2+FMA with a runtime dispatch (ifunc), so
// the build keeps its baseline ISA. Sanitizer builds (tsan, fuzz) define CHOROS_NO_TARGET_CLONES:
// an ifunc resolver runs during relocation, before the sanitizer runtime is initialised, and its
// instrumented code crashes there.
#if defined(CHOROS_NO_TARGET_CLONES) || defined(__SANITIZE_THREAD__)
#define CHOROS_CLONE_FOR_AVX2
#else
#define CHOROS_CLONE_FOR_AVX2 __attribute__((target_clones("arch=haswell", "default")))
#endif

namespace choros::internal {

struct DistanceTableSpec {
  int min_length = 0;       // L_min >= 2
  int max_length = 0;       // L_max >= L_min
  int resample_length = 0;  // K >= 2 (resample distance only)
  SegmentDistance distance = SegmentDistance::kResample;
  int thread_count = 1;
};

// For every middle boundary b in [first_b, first_b + b_count) the R x R matrix (R = L_max - L_min +
// 1) D[i][j] = d(S[b - L_i, b), S[b, b + L_j)), L_i = L_min + i, stored row-major per b as float32;
// +infinity where a segment would leave [0, n).
struct DistanceTable {
  int frame_count = 0;
  int min_length = 0;
  int max_length = 0;
  int range = 0;  // R
  int first_b = 0;
  int b_count = 0;
  std::vector<float> values;  // b_count * R * R

  [[nodiscard]] const float* At(int b) const {
    return values.data() + static_cast<std::size_t>(b - first_b) * range * range;
  }
  [[nodiscard]] bool Has(int b) const { return b >= first_b && b < first_b + b_count; }
  [[nodiscard]] double Distance(int a, int b, int c) const {
    const int i = b - a - min_length, j = c - b - min_length;
    if (!Has(b) || i < 0 || j < 0 || i >= range || j >= range) {
      return std::numeric_limits<double>::infinity();
    }
    return At(b)[i * range + j];
  }
};

// best[j] = min_i u[i] + dist[i * range + j] (float distances, double sums), arg[j] = the first
// such i; returns false when every u[i] is infinite. Cloned for AVX2 with a runtime dispatch.
bool MinPlusRow(const double* u, const float* dist, int range, double* best, double* arg);

// `signal` is frames x channels. Reports progress on `ctx`; returns "cancelled" when cancelled.
Result<DistanceTable> BuildDistanceTable(const Eigen::MatrixXd& signal,
                                         const DistanceTableSpec& spec, const TaskContext& ctx);

}  // namespace choros::internal
