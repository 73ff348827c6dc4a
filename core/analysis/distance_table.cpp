#include "core/analysis/distance_table.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <tuple>

#include "core/analysis/worker_team.h"

namespace choros::internal {
namespace {

// One term w * G[lag][b + offset] of a quadratic form of the centred signal, G[lag][u] = x_u .
// x_{u+lag}.
struct StencilTerm {
  int lag;
  int offset;
  double weight;
};

// Linear resampling of a segment of `length` frames to K samples over normalised time (first and
// last frame included): sample j = (1 - f_j) x_{s + u_j} + f_j x_{s + u_j + 1}.
struct ResampleTap {
  int frame;
  double fraction;
};

std::vector<ResampleTap> ResampleTaps(int length, int samples) {
  std::vector<ResampleTap> taps(static_cast<size_t>(samples));
  for (int j = 0; j < samples; ++j) {
    const double pos = static_cast<double>(j) * (length - 1) / (samples - 1);
    int u = static_cast<int>(std::floor(pos));
    double f = pos - u;
    if (u >= length - 1) {
      u = length - 2;
      f = 1.0;
    }
    taps[static_cast<size_t>(j)] = {u, f};
  }
  return taps;
}

void Merge(std::vector<StencilTerm>& terms) {
  std::sort(terms.begin(), terms.end(), [](const StencilTerm& a, const StencilTerm& b) {
    return std::tie(a.lag, a.offset) < std::tie(b.lag, b.offset);
  });
  size_t out = 0;
  for (size_t k = 0; k < terms.size(); ++k) {
    if (out > 0 && terms[out - 1].lag == terms[k].lag && terms[out - 1].offset == terms[k].offset) {
      terms[out - 1].weight += terms[k].weight;
    } else {
      terms[out++] = terms[k];
    }
  }
  terms.resize(out);
}

// acc[t] += w * g[t] for t in [0, count): the hot loop, kept free of aliasing for the vectoriser.
// Cloned for AVX2+FMA with a runtime dispatch (ifunc), so the build keeps its baseline ISA.
CHOROS_CLONE_FOR_AVX2 void Axpy(double* __restrict acc, const double* __restrict g, double w,
                                int count) {
  for (int t = 0; t < count; ++t) acc[t] += w * g[t];
}

// Runs body(item, worker) for item in [0, count) on up to `threads` workers (worker in
// [0, threads)); stops early when cancelled. A body's exception (std::bad_alloc) stops the others
// and is rethrown here.
template <typename Body>
bool ParallelFor(int count, int threads, const TaskContext& ctx, Body body) {
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::atomic<bool> cancelled{false};
  auto worker = [&](int id, int) {
    const bool reporter = id == 0;
    for (;;) {
      if (cancelled.load(std::memory_order_relaxed)) return;
      const int item = next.fetch_add(1);
      if (item >= count) return;
      if (ctx.Cancelled()) {
        cancelled.store(true);
        return;
      }
      try {
        body(item, id);
      } catch (...) {
        cancelled.store(true);
        throw;
      }
      const int finished = done.fetch_add(1) + 1;
      if (reporter) ctx.Report(static_cast<double>(finished) / count);
    }
  };
  RunTeam(
      threads, [](int) {}, worker);
  return !cancelled.load() && !ctx.Cancelled();
}

}  // namespace

CHOROS_CLONE_FOR_AVX2 bool MinPlusRow(const double* u, const float* dist, int range, double* best,
                                      double* arg) {
  bool any = false;
  for (int j = 0; j < range; ++j) {
    best[j] = std::numeric_limits<double>::infinity();
    arg[j] = 0.0;
  }
  for (int i = 0; i < range; ++i) {
    const double ui = u[i];
    if (ui == std::numeric_limits<double>::infinity()) continue;
    any = true;
    const float* row = dist + static_cast<size_t>(i) * range;
    const double index = i;
    // Branch-free compare and blend (arg kept as double so every lane has the same width).
    for (int j = 0; j < range; ++j) {
      const double v = ui + static_cast<double>(row[j]);
      const bool better = v < best[j];
      best[j] = better ? v : best[j];
      arg[j] = better ? index : arg[j];
    }
  }
  return any;
}

Result<DistanceTable> BuildDistanceTable(const Eigen::MatrixXd& signal,
                                         const DistanceTableSpec& spec, const TaskContext& ctx) {
  const int n = static_cast<int>(signal.rows());
  const int m = static_cast<int>(signal.cols());
  const int lmin = spec.min_length, lmax = spec.max_length, range = lmax - lmin + 1;
  const int threads = std::max(1, spec.thread_count);
  DistanceTable table;
  table.frame_count = n;
  table.min_length = lmin;
  table.max_length = lmax;
  table.range = range;
  table.first_b = lmin;
  table.b_count = std::max(0, n - 2 * lmin + 1);
  table.values.assign(static_cast<size_t>(table.b_count) * range * range,
                      std::numeric_limits<float>::infinity());
  if (table.b_count == 0) return table;

  // Centred signal: distances are unchanged, the Gram terms stay small (less cancellation).
  const Eigen::RowVectorXd mean = signal.colwise().mean();
  const int block = 256;
  const int block_count = (table.b_count + block - 1) / block;

  if (spec.distance == SegmentDistance::kLag) {
    const Eigen::MatrixXd x = signal.rowwise() - mean;
    const int max_lag = lmax;
    // Banded frame Gram matrix, lag-major: gram[lag * n + u] = x_u . x_{u+lag} (0 past the end).
    std::vector<double> gram(static_cast<size_t>(max_lag + 1) * n, 0.0);
    const TaskContext gram_ctx = ctx.Sub(0.0, 0.2);
    if (!ParallelFor(max_lag + 1, threads, gram_ctx, [&](int lag, int) {
          double* row = gram.data() + static_cast<size_t>(lag) * n;
          const int count = n - lag;
          for (int c = 0; c < m; ++c) {
            const double* col = x.col(c).data();
            for (int u = 0; u < count; ++u) row[u] += col[u] * col[u + lag];
          }
        })) {
      return CancelledError();
    }
    const auto gram_row = [&](int lag) { return gram.data() + static_cast<size_t>(lag) * n; };
    const TaskContext table_ctx = ctx.Sub(0.2, 1.0);
    // e_l(t) = ||x_t - x_{t+l}||^2, prefix sums per lag l = L_i; D = (P[a + L] - P[a]) / L.
    std::vector<double> prefix(static_cast<size_t>(range) * (n + 1), 0.0);
    for (int i = 0; i < range; ++i) {
      const int lag = lmin + i;
      double* p = prefix.data() + static_cast<size_t>(i) * (n + 1);
      const double* g0 = gram_row(0);
      const double* gl = gram_row(lag);
      for (int t = 0; t < n; ++t) {
        const double e = t + lag < n ? std::max(0.0, g0[t] + g0[t + lag] - 2.0 * gl[t]) : 0.0;
        p[t + 1] = p[t] + e;
      }
    }
    if (!ParallelFor(block_count, threads, table_ctx, [&](int blk, int) {
          const int b_begin = table.first_b + blk * block;
          const int b_end = std::min(table.first_b + table.b_count, b_begin + block);
          for (int b = b_begin; b < b_end; ++b) {
            float* out =
                table.values.data() + static_cast<size_t>(b - table.first_b) * range * range;
            for (int i = 0; i < range; ++i) {
              const int l1 = lmin + i, a = b - l1;
              if (a < 0) continue;
              const double* p = prefix.data() + static_cast<size_t>(i) * (n + 1);
              for (int j = 0; j < range; ++j) {
                const int l2 = lmin + j;
                if (b + l2 > n) continue;
                const int len = std::min(l1, l2);
                out[i * range + j] = static_cast<float>((p[a + len] - p[a]) / len);
              }
            }
          }
        })) {
      return CancelledError();
    }
    return table;
  }

  // Resample distance: D = (|x~|^2 + |y~|^2 - 2 x~.y~) / K with every term a stencil over the Gram
  // band.
  const int samples = spec.resample_length;
  std::vector<std::vector<ResampleTap>> taps(static_cast<size_t>(range));
  for (int i = 0; i < range; ++i) taps[static_cast<size_t>(i)] = ResampleTaps(lmin + i, samples);
  // Stencils of norms[i][s] = |resampled x[s, s + L_i)|^2 over the Gram lags 0 and 1.
  std::vector<std::vector<StencilTerm>> norm_terms(static_cast<size_t>(range));
  for (int i = 0; i < range; ++i) {
    std::vector<StencilTerm>& terms = norm_terms[static_cast<size_t>(i)];
    for (const ResampleTap& tap : taps[static_cast<size_t>(i)]) {
      const double f = tap.fraction;
      terms.push_back({0, tap.frame, (1 - f) * (1 - f)});
      terms.push_back({1, tap.frame, 2 * f * (1 - f)});
      terms.push_back({0, tap.frame + 1, f * f});
    }
    Merge(terms);
  }
  // Cross stencils per (i, j): x~ from [b - L_i, b), y~ from [b, b + L_j); offsets relative to b.
  std::vector<std::vector<StencilTerm>> cross(static_cast<size_t>(range) * range);
  for (int i = 0; i < range; ++i) {
    for (int j = 0; j < range; ++j) {
      std::vector<StencilTerm>& terms = cross[static_cast<size_t>(i) * range + j];
      const int li = lmin + i;
      for (int s = 0; s < samples; ++s) {
        const ResampleTap& tx = taps[static_cast<size_t>(i)][static_cast<size_t>(s)];
        const ResampleTap& ty = taps[static_cast<size_t>(j)][static_cast<size_t>(s)];
        for (int e1 = 0; e1 < 2; ++e1) {
          for (int e2 = 0; e2 < 2; ++e2) {
            const double w =
                (e1 ? tx.fraction : 1 - tx.fraction) * (e2 ? ty.fraction : 1 - ty.fraction);
            if (w == 0.0) continue;
            const int u = -li + tx.frame + e1;  // relative to b
            const int v = ty.frame + e2;
            terms.push_back({v - u, u, w});
          }
        }
      }
      Merge(terms);
    }
  }
  // Per block of middle boundaries [b0, b1): the Gram band of the centred frames its stencils read,
  // G[lag][u] = x_u . x_{u+lag} for u in [u0, u1) = [b0 - L_max, b1 + L_max) (0 past the clip end),
  // and the norms of segments starting in [u0, b1). The same sums in the same order as over the
  // whole clip at once, in memory independent of the clip's length.
  const int max_lag = 2 * lmax;
  const int band_width = block + 2 * lmax;
  const int frames_read = band_width + max_lag;
  const int norm_width = block + lmax;
  struct Scratch {
    std::vector<double> x, gram, norms, acc;
  };
  std::vector<Scratch> scratch(static_cast<size_t>(threads));
  for (Scratch& sc : scratch) {
    sc.x.resize(static_cast<size_t>(frames_read) * m);
    sc.gram.resize(static_cast<size_t>(max_lag + 1) * band_width);
    sc.norms.resize(static_cast<size_t>(range) * norm_width);
    sc.acc.resize(static_cast<size_t>(block));
  }
  const double inv_samples = 1.0 / samples;
  if (!ParallelFor(block_count, threads, ctx, [&](int blk, int id) {
        Scratch& sc = scratch[static_cast<size_t>(id)];
        const int b_begin = table.first_b + blk * block;
        const int b_end = std::min(table.first_b + table.b_count, b_begin + block);
        const int u0 = std::max(0, b_begin - lmax), u1 = std::min(n, b_end + lmax);
        const int width = u1 - u0;
        const int rows = std::min(n, u1 + max_lag) - u0;
        for (int c = 0; c < m; ++c) {
          double* col = sc.x.data() + static_cast<size_t>(c) * rows;
          for (int u = 0; u < rows; ++u) col[u] = signal(u0 + u, c) - mean(c);
        }
        std::fill(sc.gram.begin(), sc.gram.end(), 0.0);
        for (int lag = 0; lag <= max_lag; ++lag) {
          double* row = sc.gram.data() + static_cast<size_t>(lag) * width;
          const int count = std::min(u1, n - lag) - u0;
          for (int c = 0; c < m; ++c) {
            const double* col = sc.x.data() + static_cast<size_t>(c) * rows;
            for (int u = 0; u < count; ++u) row[u] += col[u] * col[u + lag];
          }
        }
        const auto gram_at = [&](int lag, int u) {
          return sc.gram.data() + static_cast<size_t>(lag) * width + (u - u0);
        };
        // norms[i][s - u0] for s in [u0, min(b_end, n - L_i + 1)).
        const int nw = b_end - u0;
        std::fill(sc.norms.begin(), sc.norms.end(), 0.0);
        for (int i = 0; i < range; ++i) {
          const int count = std::min(b_end, n - (lmin + i) + 1) - u0;
          if (count <= 0) continue;
          double* out = sc.norms.data() + static_cast<size_t>(i) * nw;
          for (const StencilTerm& term : norm_terms[static_cast<size_t>(i)]) {
            Axpy(out, gram_at(term.lag, u0 + term.offset), term.weight, count);
          }
        }
        for (int i = 0; i < range; ++i) {
          const int li = lmin + i;
          const double* left_norm = sc.norms.data() + static_cast<size_t>(i) * nw;
          for (int j = 0; j < range; ++j) {
            const int lj = lmin + j;
            // b valid when b - L_i >= 0 and b + L_j <= n.
            const int lo = std::max(b_begin, li), hi = std::min(b_end, n - lj + 1);
            if (lo >= hi) continue;
            const int count = hi - lo;
            std::fill(sc.acc.begin(), sc.acc.begin() + count, 0.0);
            for (const StencilTerm& term : cross[static_cast<size_t>(i) * range + j]) {
              Axpy(sc.acc.data(), gram_at(term.lag, lo + term.offset), term.weight, count);
            }
            const double* right_norm = sc.norms.data() + static_cast<size_t>(j) * nw;
            for (int b = lo; b < hi; ++b) {
              const double d = (left_norm[b - li - u0] + right_norm[b - u0] -
                                2.0 * sc.acc[static_cast<size_t>(b - lo)]) *
                               inv_samples;
              table.values[(static_cast<size_t>(b - table.first_b) * range + i) * range + j] =
                  static_cast<float>(std::max(0.0, d));
            }
          }
        }
      })) {
    return CancelledError();
  }
  return table;
}

}  // namespace choros::internal
