#include "core/analysis/segmentation_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace choros {
namespace {

Eigen::MatrixXd Resample(const Eigen::MatrixXd& signal, int begin, int length, int samples) {
  Eigen::MatrixXd out(samples, signal.cols());
  for (int j = 0; j < samples; ++j) {
    const double pos = static_cast<double>(j) * (length - 1) / (samples - 1);
    int u = static_cast<int>(std::floor(pos));
    double f = pos - u;
    if (u >= length - 1) {
      u = length - 2;
      f = 1.0;
    }
    out.row(j) = (1.0 - f) * signal.row(begin + u) + f * signal.row(begin + u + 1);
  }
  return out;
}

}  // namespace

double ReferenceSegmentDistance(const Eigen::MatrixXd& signal, int a, int b, int c,
                                SegmentDistance distance, int resample_length) {
  if (distance == SegmentDistance::kLag) {
    const int len = std::min(b - a, c - b);
    double sum = 0.0;
    for (int j = 0; j < len; ++j) sum += (signal.row(a + j) - signal.row(b + j)).squaredNorm();
    return sum / len;
  }
  const Eigen::MatrixXd x = Resample(signal, a, b - a, resample_length);
  const Eigen::MatrixXd y = Resample(signal, b, c - b, resample_length);
  return (x - y).squaredNorm() / resample_length;
}

ReferenceResult ReferenceSegment(const Eigen::MatrixXd& signal, const ReferenceProblem& problem) {
  const int n = static_cast<int>(signal.rows());
  const int lmin = problem.min_length, lmax = problem.max_length, range = lmax - lmin + 1;
  const int q = problem.periods;
  const double inf = std::numeric_limits<double>::infinity();
  // dist[(b * R + i) * R + j] = d(S[b - L_i, b), S[b, b + L_j)).
  std::vector<double> dist(static_cast<size_t>(n + 1) * range * range, inf);
  for (int b = 0; b <= n; ++b) {
    for (int i = 0; i < range; ++i) {
      for (int j = 0; j < range; ++j) {
        const int a = b - lmin - i, c = b + lmin + j;
        if (a < 0 || c > n) continue;
        dist[(static_cast<size_t>(b) * range + i) * range + j] =
            ReferenceSegmentDistance(signal, a, b, c, problem.distance, problem.resample_length);
      }
    }
  }
  const auto contains_pin = [&](int a, int c) {
    for (int pin : problem.pinned_frames) {
      if (pin > a && pin < c) return true;
    }
    return false;
  };
  // Free start: b_0 in [lead_in, lead_in + lmax), b_q in (end - lmax, end], end = n - tail.
  const int start_lo = problem.free_start ? problem.lead_in : 0;
  const int end_hi = problem.free_start ? n - problem.tail : n;
  const int start_hi = problem.free_start ? start_lo + lmax - 1 : 0;
  const int end_lo = problem.free_start ? end_hi - lmax + 1 : n;
  // v[(b * R + j)] = best energy of segments 1..k with segment k = [b - L_j, b).
  std::vector<double> v(static_cast<size_t>(n + 1) * range, inf), next;
  std::vector<std::vector<int>> from(static_cast<size_t>(q + 1));
  for (int b = 0; b <= n; ++b) {
    for (int j = 0; j < range; ++j) {
      const int a = b - lmin - j;
      if (a < start_lo || a > start_hi || contains_pin(a, b)) continue;
      if (!problem.pinned_frames.empty() && a > problem.pinned_frames.front()) continue;
      v[static_cast<size_t>(b) * range + j] = 0.0;
    }
  }
  for (int k = 2; k <= q; ++k) {
    next.assign(v.size(), inf);
    from[static_cast<size_t>(k)].assign(v.size(), -1);
    for (int b = 0; b <= n; ++b) {
      for (int i = 0; i < range; ++i) {
        const double base = v[static_cast<size_t>(b) * range + i];
        if (base == inf) continue;
        for (int j = 0; j < range; ++j) {
          const int c = b + lmin + j;
          if (c > n || contains_pin(b, c)) continue;
          const double e = base + dist[(static_cast<size_t>(b) * range + i) * range + j];
          if (e < next[static_cast<size_t>(c) * range + j]) {
            next[static_cast<size_t>(c) * range + j] = e;
            from[static_cast<size_t>(k)][static_cast<size_t>(c) * range + j] = i;
          }
        }
      }
    }
    v.swap(next);
  }
  ReferenceResult result;
  double best = inf;
  int best_c = -1, best_j = -1;
  for (int c = std::max(0, end_lo); c <= end_hi; ++c) {
    if (!problem.pinned_frames.empty() && c < problem.pinned_frames.back()) continue;
    for (int j = 0; j < range; ++j) {
      if (v[static_cast<size_t>(c) * range + j] < best) {
        best = v[static_cast<size_t>(c) * range + j];
        best_c = c;
        best_j = j;
      }
    }
  }
  if (best_c < 0) return result;
  result.feasible = true;
  result.energy = best;
  result.boundaries.assign(static_cast<size_t>(q + 1), 0);
  int c = best_c, j = best_j;
  result.boundaries[static_cast<size_t>(q)] = c;
  for (int k = q; k >= 1; --k) {
    const int b = c - lmin - j;
    result.boundaries[static_cast<size_t>(k - 1)] = b;
    if (k >= 2) {
      j = from[static_cast<size_t>(k)][static_cast<size_t>(c) * range + j];
      c = b;
    }
  }
  return result;
}

}  // namespace choros
