// Straightforward reference implementations of the segmentation energy and search: every distance
// computed directly in double precision, a plain DP over all frames, one thread. Used by the tests
// (to check the optimised table and search) and by the benchmark (as the unoptimised baseline).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/analysis/segmentation.h"

namespace choros {

// d(S[a, b), S[b, c)) computed directly from `signal` (frames x channels). For kResample both
// segments are resampled linearly to `resample_length` samples (first and last frame included).
double ReferenceSegmentDistance(const Eigen::MatrixXd& signal, int a, int b, int c,
                                SegmentDistance distance, int resample_length);

struct ReferenceProblem {
  int periods = 0;
  int min_length = 0;
  int max_length = 0;
  int resample_length = 0;
  SegmentDistance distance = SegmentDistance::kResample;
  bool free_start = false;
  int lead_in = 0;                 // free start: b_0 in [lead_in, lead_in + max_length)
  int tail = 0;                    // free start: b_q in (n - tail - max_length, n - tail]
  std::vector<int> pinned_frames;  // sorted
};

struct ReferenceResult {
  bool feasible = false;
  std::vector<int> boundaries;
  double energy = 0.0;
};

// Plain DP: all distances tabulated directly, then V over every (k, b, length) without windows.
ReferenceResult ReferenceSegment(const Eigen::MatrixXd& signal, const ReferenceProblem& problem);

}  // namespace choros
