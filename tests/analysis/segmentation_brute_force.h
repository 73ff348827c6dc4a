// Exhaustive enumeration of admissible boundary sets: the exact minimum of the segmentation energy
// over a problem's distance table, for the tests on small clips.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "core/analysis/segmentation.h"

namespace choros::testing {

// Every admissible boundary set, enumerated: the exact minimum of E over the problem's table.
struct BruteForce {
  const SegmentationProblem& problem;
  int q;
  std::vector<int> pins;
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> current;

  void Run() {
    const int start_lo = problem.free_start() ? problem.lead_in() : 0;
    const int start_hi = problem.free_start() ? start_lo + problem.max_length() - 1 : 0;
    for (int b0 = start_lo; b0 <= start_hi; ++b0) {
      current = {b0};
      Recurse();
    }
  }
  void Recurse() {
    const int n = problem.frame_count();
    if (static_cast<int>(current.size()) == q + 1) {
      const int end = current.back();
      const int last = n - (problem.free_start() ? problem.tail() : 0);
      const bool end_ok =
          problem.free_start() ? end > last - problem.max_length() && end <= last : end == n;
      if (!end_ok) return;
      for (int pin : pins) {
        if (std::find(current.begin(), current.end(), pin) == current.end()) return;
      }
      double e = 0.0;
      for (int k = 1; k < q; ++k) e += problem.Distance(current[k - 1], current[k], current[k + 1]);
      best = std::min(best, e);
      return;
    }
    for (int len = problem.min_length(); len <= problem.max_length(); ++len) {
      const int next = current.back() + len;
      if (next > n) break;
      current.push_back(next);
      Recurse();
      current.pop_back();
    }
  }
};

}  // namespace choros::testing
