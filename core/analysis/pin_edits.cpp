#include "core/analysis/pin_edits.h"

#include <algorithm>
#include <atomic>
#include <barrier>
#include <cstdint>
#include <iterator>
#include <limits>
#include <new>
#include <optional>
#include <string>

#include "core/analysis/segmentation_internal.h"
#include "core/analysis/worker_team.h"

namespace choros {

using internal::SearchResult;
using Data = SegmentationProblem::Data;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// best[j] = min_l dist[j * range + l] + w[l] (float distances, double sums), arg[j] = the first
// such l; false when every w[l] is infinite. The backward counterpart of internal::MinPlusRow.
CHOROS_CLONE_FOR_AVX2 bool MinPlusColumn(const double* w, const float* dist, int range,
                                         double* best, std::uint8_t* arg) {
  bool any = false;
  for (int l = 0; l < range; ++l) any = any || w[l] != kInf;
  if (!any) return false;
  for (int j = 0; j < range; ++j) {
    const float* row = dist + static_cast<size_t>(j) * range;
    double m = kInf;
    int at = 0;
    for (int l = 0; l < range; ++l) {
      const double v = w[l] + static_cast<double>(row[l]);
      if (v < m) {
        m = v;
        at = l;
      }
    }
    best[j] = m;
    arg[j] = static_cast<std::uint8_t>(at);
  }
  return true;
}

// Runs body(step, part, parts) for step in [0, count) on up to `threads` workers and between(step)
// on one of them after each step; stops (returning false) when between returns false. An exception
// of body or between (std::bad_alloc) stops the steps and is rethrown here.
template <typename Body, typename Between>
bool RunSteps(int count, int threads, Body body, Between between) {
  if (count <= 0) return true;
  if (threads <= 1) {
    for (int s = 0; s < count; ++s) {
      body(s, 0, 1);
      if (!between(s)) return false;
    }
    return true;
  }
  std::atomic<bool> stop{false};
  internal::FirstError error;  // of a step: every worker still arrives, then all stop
  int step = 0;
  auto completion = [&]() noexcept {
    try {
      if (error.failed() || !between(step)) stop.store(true);
    } catch (...) {
      error.Capture();
      stop.store(true);
    }
    ++step;
  };
  std::optional<std::barrier<decltype(completion)>> sync;
  internal::RunTeam(
      threads, [&](int team) { sync.emplace(team, completion); },
      [&](int id, int team) {
        for (int s = 0; s < count; ++s) {
          if (stop.load()) return;
          try {
            body(s, id, team);
          } catch (...) {
            error.Capture();
          }
          sync->arrive_and_wait();
        }
      });
  error.Rethrow();
  return !stop.load();
}

// Frames whose values one side keeps: rank[b] = kept frames before b (size n + 2).
struct KeptFrames {
  std::vector<int> rank;
  [[nodiscard]] bool Kept(int b) const {
    return rank[static_cast<size_t>(b) + 1] > rank[static_cast<size_t>(b)];
  }
  [[nodiscard]] int Count(int lo, int hi) const {
    return lo > hi ? 0 : rank[static_cast<size_t>(hi) + 1] - rank[static_cast<size_t>(lo)];
  }
};

KeptFrames MakeKept(int n, int spacing, int lmax, bool forward) {
  std::vector<char> kept(static_cast<size_t>(n + 1), 0);
  for (int t = forward ? spacing : 0; t <= n; t += spacing) {
    // Forward strips (t - L_max, t], backward strips [t, t + L_max).
    const int lo = forward ? std::max(0, t - lmax + 1) : t;
    const int hi = forward ? t : std::min(n, t + lmax - 1);
    for (int b = lo; b <= hi; ++b) kept[static_cast<size_t>(b)] = 1;
  }
  KeptFrames out;
  out.rank.assign(static_cast<size_t>(n + 2), 0);
  for (int b = 0; b <= n; ++b)
    out.rank[static_cast<size_t>(b) + 1] =
        out.rank[static_cast<size_t>(b)] + kept[static_cast<size_t>(b)];
  return out;
}

// A pin set in analysis frames, as the searches use it.
struct PinContext {
  std::vector<int> next_pin;  // smallest pin > a (n + 1 when none)
  internal::Ends ends;        // narrowed by the first and last pin
  int n = 0;
  int last_max = 0;  // internal::LastSegmentMaxLength
  [[nodiscard]] bool Valid(int a, int c) const {
    return c <= next_pin[static_cast<size_t>(a)] && (c != n || c - a <= last_max);
  }
};

PinContext MakePinContext(const Data& d, const std::vector<int>& pins) {
  const int n = d.frame_count;
  PinContext pc;
  pc.n = n;
  pc.last_max = internal::LastSegmentMaxLength(d);
  pc.ends = internal::EndRanges(d);
  if (!pins.empty()) {
    pc.ends.start_hi = std::min(pc.ends.start_hi, pins.front());
    pc.ends.end_lo = std::max(pc.ends.end_lo, pins.back());
  }
  pc.next_pin.assign(static_cast<size_t>(n + 1), n + 1);
  size_t p = pins.size();
  for (int a = n; a >= 0; --a) {
    while (p > 0 && pins[p - 1] > a) --p;
    pc.next_pin[static_cast<size_t>(a)] = p < pins.size() ? pins[p] : n + 1;
  }
  return pc;
}

}  // namespace

// Forward and backward DP values of one period count under the base pins (see pin_edits.h).
struct PinEditSolver::Tables {
  int q = 0;
  bool windows_ok = false;           // every layer window non-empty
  std::vector<int> lo, hi;           // b_k window without pins, k = 0..q
  std::vector<size_t> offset;        // first state of layer k in back_f / back_w
  std::vector<std::uint8_t> back_f;  // F_k(c, j): length index of segment k - 1 (k >= 2)
  std::vector<std::uint8_t> back_w;  // W_k(a, j): length index of segment k + 2 (k <= q - 2)
  std::vector<std::vector<double>> f_values, w_values;  // per layer: kept frames x R
  SearchResult base;                                    // optimum under the base pins
  std::vector<int> base_pins;                           // analysis frames, sorted
  bool stale = true;  // values unusable (never built, or an update was interrupted)

  [[nodiscard]] std::uint8_t* BackF(int k, int c, int range) {
    return back_f.data() + offset[static_cast<size_t>(k)] +
           static_cast<size_t>(c - lo[static_cast<size_t>(k)]) * range;
  }
  [[nodiscard]] std::uint8_t* BackW(int k, int a, int range) {
    return back_w.data() + offset[static_cast<size_t>(k)] +
           static_cast<size_t>(a - lo[static_cast<size_t>(k)]) * range;
  }
  [[nodiscard]] const std::uint8_t* BackF(int k, int c, int range) const {
    return const_cast<Tables*>(this)->BackF(k, c, range);
  }
  [[nodiscard]] const std::uint8_t* BackW(int k, int a, int range) const {
    return const_cast<Tables*>(this)->BackW(k, a, range);
  }
  [[nodiscard]] std::size_t Bytes() const {
    std::size_t bytes = back_f.size() + back_w.size();
    for (const auto& v : f_values) bytes += v.size() * sizeof(double);
    for (const auto& v : w_values) bytes += v.size() * sizeof(double);
    return bytes;
  }
};

namespace {

using Tables = PinEditSolver::Tables;

struct Layout {
  const Data* d;
  int range;
  KeptFrames kept_f, kept_w;
  int spacing;  // frames between checkpoints
};

const double* KeptValue(const std::vector<double>& values, const KeptFrames& kept, int layer_lo,
                        int b, int range) {
  return values.data() + static_cast<size_t>(kept.rank[static_cast<size_t>(b)] -
                                             kept.rank[static_cast<size_t>(layer_lo)]) *
                             range;
}

void InitTables(const Layout& layout, int q, Tables& t) {
  const Data& d = *layout.d;
  const int lmin = d.min_length, lmax = d.max_length, range = layout.range;
  const internal::Ends e = internal::EndRanges(d);
  t.q = q;
  t.lo.assign(static_cast<size_t>(q + 1), 0);
  t.hi.assign(static_cast<size_t>(q + 1), -1);
  t.offset.assign(static_cast<size_t>(q + 2), 0);
  t.windows_ok = true;
  for (int k = 0; k <= q; ++k) {
    const long long l =
        std::max<long long>(e.start_lo + 1LL * k * lmin, e.end_lo - 1LL * (q - k) * lmax);
    const long long h =
        std::min<long long>(e.start_hi + 1LL * k * lmax, e.end_hi - 1LL * (q - k) * lmin);
    if (l > h) {
      t.windows_ok = false;
      t.lo[static_cast<size_t>(k)] = 0;
      t.hi[static_cast<size_t>(k)] = -1;
    } else {
      t.lo[static_cast<size_t>(k)] = static_cast<int>(l);
      t.hi[static_cast<size_t>(k)] = static_cast<int>(h);
    }
    const size_t width =
        static_cast<size_t>(t.hi[static_cast<size_t>(k)] - t.lo[static_cast<size_t>(k)] + 1);
    t.offset[static_cast<size_t>(k) + 1] = t.offset[static_cast<size_t>(k)] + width * range;
  }
  t.back_f.assign(t.offset.back(), 0);
  t.back_w.assign(t.offset.back(), 0);
  t.f_values.assign(static_cast<size_t>(q + 1), {});
  t.w_values.assign(static_cast<size_t>(q + 1), {});
  for (int k = 0; k <= q; ++k) {
    const int lo = t.lo[static_cast<size_t>(k)], hi = t.hi[static_cast<size_t>(k)];
    t.f_values[static_cast<size_t>(k)].assign(
        static_cast<size_t>(layout.kept_f.Count(lo, hi)) * range, kInf);
    t.w_values[static_cast<size_t>(k)].assign(
        static_cast<size_t>(layout.kept_w.Count(lo, hi)) * range, kInf);
  }
}

// What a forward pass does with each finished layer, and where its back pointers go.
struct ForwardSink {
  virtual ~ForwardSink() = default;
  virtual std::uint8_t* Back(int k, int c) = 0;
  // Layer k's values at frames [c_lo, c_hi], row-major by frame; runs on one thread.
  virtual void Layer(int k, int c_lo, int c_hi, const double* values) noexcept = 0;
};

// Forward values F_k for k = 1..q at frames (from, to] under `pc`. Layer k - 1 values at frames <=
// from are read from the kept strips (from is 0 or a forward checkpoint <= the first changed pin).
Status ForwardPass(const Layout& layout, const Tables& t, const PinContext& pc, int from, int to,
                   int threads, const TaskContext& ctx, ForwardSink& sink) {
  const Data& d = *layout.d;
  const int lmin = d.min_length, lmax = d.max_length, range = layout.range, q = t.q;
  std::vector<double> prev, cur;
  int prev_lo = 0, cur_lo = 0, cur_hi = -1;
  const auto region = [&](int k, int& lo, int& hi) {
    lo = std::max(from + 1, t.lo[static_cast<size_t>(k)]);
    hi = std::min(to, t.hi[static_cast<size_t>(k)]);
  };
  const auto prepare = [&](int k) {
    prev.swap(cur);
    prev_lo = cur_lo;
    region(k, cur_lo, cur_hi);
    cur.assign(static_cast<size_t>(std::max(0, cur_hi - cur_lo + 1)) * range, kInf);
  };
  prepare(1);
  auto body = [&](int step, int part, int parts) {
    const int k = step + 1;
    if (cur_hi < cur_lo) return;
    if (k == 1) {
      if (part != 0) return;
      for (int c = cur_lo; c <= cur_hi; ++c) {
        for (int j = 0; j < range; ++j) {
          const int a = c - lmin - j;
          if (a >= pc.ends.start_lo && a <= pc.ends.start_hi && a >= t.lo[0] && a <= t.hi[0] &&
              pc.Valid(a, c)) {
            cur[static_cast<size_t>(c - cur_lo) * range + j] = 0.0;
          }
        }
      }
      return;
    }
    const int b_lo = std::max(cur_lo - lmax, t.lo[static_cast<size_t>(k - 1)]);
    const int b_hi = std::min(cur_hi - lmin, t.hi[static_cast<size_t>(k - 1)]);
    if (b_hi < b_lo) return;
    const int span = b_hi - b_lo + 1;
    const int my_lo = b_lo + static_cast<int>(1LL * span * part / parts);
    const int my_hi = b_lo + static_cast<int>(1LL * span * (part + 1) / parts);
    std::vector<double> best(static_cast<size_t>(range)), arg(static_cast<size_t>(range));
    const int layer_lo = t.lo[static_cast<size_t>(k - 1)];
    for (int b = my_lo; b < my_hi; ++b) {
      if (!d.table.Has(b)) continue;
      const double* u = b > from ? prev.data() + static_cast<size_t>(b - prev_lo) * range
                                 : KeptValue(t.f_values[static_cast<size_t>(k - 1)], layout.kept_f,
                                             layer_lo, b, range);
      if (!internal::MinPlusRow(u, d.table.At(b), range, best.data(), arg.data())) continue;
      for (int j = 0; j < range; ++j) {
        const int c = b + lmin + j;
        if (c < cur_lo || c > cur_hi || !pc.Valid(b, c)) continue;
        cur[static_cast<size_t>(c - cur_lo) * range + j] = best[static_cast<size_t>(j)];
        sink.Back(k, c)[j] = static_cast<std::uint8_t>(arg[static_cast<size_t>(j)]);
      }
    }
  };
  bool cancelled = false;
  auto between = [&](int step) {  // may throw std::bad_alloc (prepare): RunSteps rethrows it
    const int k = step + 1;
    sink.Layer(k, cur_lo, cur_hi, cur.data());
    if (k % 8 == 0) {
      ctx.Report(static_cast<double>(k) / q);
      if (ctx.Cancelled()) {
        cancelled = true;
        return false;
      }
    }
    if (k < q) prepare(k + 1);
    return true;
  };
  RunSteps(q, threads, body, between);
  if (cancelled) return CancelledError();
  return Status::Ok();
}

// Backward values W_k for k = q - 1 down to 1 at frames [0, until) under `pc`, stored in `t`;
// layer k + 1 values at frames >= until come from the kept strips (until is a backward checkpoint
// >= the last changed pin, or n + 1).
Status BackwardPass(const Layout& layout, Tables& t, const PinContext& pc, int until, int threads,
                    const TaskContext& ctx) {
  const Data& d = *layout.d;
  const int lmin = d.min_length, lmax = d.max_length, range = layout.range, q = t.q;
  std::vector<double> prev, cur;
  int prev_lo = 0, cur_lo = 0, cur_hi = -1;
  const auto prepare = [&](int k) {
    prev.swap(cur);
    prev_lo = cur_lo;
    cur_lo = t.lo[static_cast<size_t>(k)];
    cur_hi = std::min(until - 1, t.hi[static_cast<size_t>(k)]);
    cur.assign(static_cast<size_t>(std::max(0, cur_hi - cur_lo + 1)) * range, kInf);
  };
  const int layers = q - 1;  // k = q - 1 .. 1
  if (layers <= 0) return Status::Ok();
  prepare(q - 1);
  auto body = [&](int step, int part, int parts) {
    const int k = q - 1 - step;
    if (cur_hi < cur_lo) return;
    if (k == q - 1) {
      if (part != 0) return;
      for (int a = cur_lo; a <= cur_hi; ++a) {
        for (int j = 0; j < range; ++j) {
          const int c = a + lmin + j;
          if (c >= pc.ends.end_lo && c <= pc.ends.end_hi && c >= t.lo[static_cast<size_t>(q)] &&
              c <= t.hi[static_cast<size_t>(q)] && pc.Valid(a, c)) {
            cur[static_cast<size_t>(a - cur_lo) * range + j] = 0.0;
          }
        }
      }
      return;
    }
    const int c_lo = std::max(cur_lo + lmin, t.lo[static_cast<size_t>(k + 1)]);
    const int c_hi = std::min(cur_hi + lmax, t.hi[static_cast<size_t>(k + 1)]);
    if (c_hi < c_lo) return;
    const int span = c_hi - c_lo + 1;
    const int my_lo = c_lo + static_cast<int>(1LL * span * part / parts);
    const int my_hi = c_lo + static_cast<int>(1LL * span * (part + 1) / parts);
    std::vector<double> best(static_cast<size_t>(range));
    std::vector<std::uint8_t> arg(static_cast<size_t>(range));
    const int layer_lo = t.lo[static_cast<size_t>(k + 1)];
    for (int c = my_lo; c < my_hi; ++c) {
      if (!d.table.Has(c)) continue;
      const double* w = c < until ? prev.data() + static_cast<size_t>(c - prev_lo) * range
                                  : KeptValue(t.w_values[static_cast<size_t>(k + 1)], layout.kept_w,
                                              layer_lo, c, range);
      if (!MinPlusColumn(w, d.table.At(c), range, best.data(), arg.data())) continue;
      for (int j = 0; j < range; ++j) {
        const int a = c - lmin - j;
        if (a < cur_lo || a > cur_hi || !pc.Valid(a, c)) continue;
        cur[static_cast<size_t>(a - cur_lo) * range + j] = best[static_cast<size_t>(j)];
        t.BackW(k, a, range)[j] = arg[static_cast<size_t>(j)];
      }
    }
  };
  bool cancelled = false;
  auto between = [&](int step) {  // may throw std::bad_alloc (prepare): RunSteps rethrows it
    const int k = q - 1 - step;
    // Keep the strips of this layer.
    const int layer_lo = t.lo[static_cast<size_t>(k)];
    for (int a = cur_lo; a <= cur_hi; ++a) {
      if (!layout.kept_w.Kept(a)) continue;
      std::copy_n(cur.data() + static_cast<size_t>(a - cur_lo) * range, range,
                  t.w_values[static_cast<size_t>(k)].data() +
                      static_cast<size_t>(layout.kept_w.rank[static_cast<size_t>(a)] -
                                          layout.kept_w.rank[static_cast<size_t>(layer_lo)]) *
                          range);
    }
    if (step % 8 == 7) {
      ctx.Report(static_cast<double>(step + 1) / layers);
      if (ctx.Cancelled()) {
        cancelled = true;
        return false;
      }
    }
    if (k > 1) prepare(k - 1);
    return true;
  };
  RunSteps(layers, threads, body, between);
  if (cancelled) return CancelledError();
  return Status::Ok();
}

// Rebuild and query sinks -------------------------------------------------------------------------

// Writes back pointers and kept strips into the tables; finds the optimum at the last layer.
struct StoreSink final : ForwardSink {
  const Layout& layout;
  Tables& t;
  const PinContext& pc;
  double best = kInf;
  int best_c = -1, best_j = -1;
  StoreSink(const Layout& l, Tables& tables, const PinContext& p) : layout(l), t(tables), pc(p) {}
  std::uint8_t* Back(int k, int c) override { return t.BackF(k, c, layout.range); }
  void Layer(int k, int c_lo, int c_hi, const double* values) noexcept override {
    const int range = layout.range;
    const int layer_lo = t.lo[static_cast<size_t>(k)];
    for (int c = c_lo; c <= c_hi; ++c) {
      const double* row = values + static_cast<size_t>(c - c_lo) * range;
      if (layout.kept_f.Kept(c)) {
        std::copy_n(row, range,
                    t.f_values[static_cast<size_t>(k)].data() +
                        static_cast<size_t>(layout.kept_f.rank[static_cast<size_t>(c)] -
                                            layout.kept_f.rank[static_cast<size_t>(layer_lo)]) *
                            range);
      }
      if (k == t.q && c >= pc.ends.end_lo && c <= pc.ends.end_hi) {
        for (int j = 0; j < range; ++j) {
          if (row[j] < best) {
            best = row[j];
            best_c = c;
            best_j = j;
          }
        }
      }
    }
  }
};

// Keeps the region's back pointers; combines with the stored W over the window, or takes the
// optimum at the last layer when there is no window.
struct QuerySink final : ForwardSink {
  const Layout& layout;
  const Tables& t;
  const PinContext& pc;
  int from, to;
  int window_lo;  // -1: terminal mode
  std::vector<size_t> offset;
  std::vector<int> region_lo;
  std::vector<std::uint8_t> back;
  std::vector<double> best_row, arg_row;
  double best = kInf;
  int best_k = -1, best_c = -1, best_i = -1, best_j = -1;

  QuerySink(const Layout& l, const Tables& tables, const PinContext& p, int f, int e, int window)
      : layout(l), t(tables), pc(p), from(f), to(e), window_lo(window) {
    const int q = t.q;
    offset.assign(static_cast<size_t>(q + 2), 0);
    region_lo.assign(static_cast<size_t>(q + 1), 0);
    for (int k = 0; k <= q; ++k) {
      const int lo = std::max(from + 1, t.lo[static_cast<size_t>(k)]);
      const int hi = std::min(to, t.hi[static_cast<size_t>(k)]);
      region_lo[static_cast<size_t>(k)] = lo;
      offset[static_cast<size_t>(k) + 1] =
          offset[static_cast<size_t>(k)] + static_cast<size_t>(std::max(0, hi - lo + 1)) * l.range;
    }
    back.assign(offset.back(), 0);
    best_row.resize(static_cast<size_t>(l.range));
    arg_row.resize(static_cast<size_t>(l.range));
  }
  std::uint8_t* Back(int k, int c) override {
    return back.data() + offset[static_cast<size_t>(k)] +
           static_cast<size_t>(c - region_lo[static_cast<size_t>(k)]) * layout.range;
  }
  void Layer(int k, int c_lo, int c_hi, const double* values) noexcept override {
    const int range = layout.range;
    const Data& d = *layout.d;
    if (window_lo < 0) {
      if (k != t.q) return;
      for (int c = std::max(c_lo, pc.ends.end_lo); c <= std::min(c_hi, pc.ends.end_hi); ++c) {
        const double* row = values + static_cast<size_t>(c - c_lo) * range;
        for (int j = 0; j < range; ++j) {
          if (row[j] < best) {
            best = row[j];
            best_k = k;
            best_c = c;
            best_i = j;
          }
        }
      }
      return;
    }
    if (k < 1 || k > t.q - 1) return;
    const int layer_lo = t.lo[static_cast<size_t>(k)];
    const int lo = std::max(c_lo, window_lo), hi = std::min(c_hi, window_lo + d.max_length - 1);
    for (int z = lo; z <= hi; ++z) {
      if (!d.table.Has(z)) continue;
      const double* u = values + static_cast<size_t>(z - c_lo) * range;
      if (!internal::MinPlusRow(u, d.table.At(z), range, best_row.data(), arg_row.data())) continue;
      const double* w =
          KeptValue(t.w_values[static_cast<size_t>(k)], layout.kept_w, layer_lo, z, range);
      for (int j = 0; j < range; ++j) {
        const double v = best_row[static_cast<size_t>(j)] + w[j];
        if (v < best) {
          best = v;
          best_k = k;
          best_c = z;
          best_i = static_cast<int>(arg_row[static_cast<size_t>(j)]);
          best_j = j;
        }
      }
    }
  }
};

// Boundaries from segment k = [c - L_j, c) back to b_0, through `back_at(k, c)` pointers.
template <typename BackAt>
void TraceBack(int lmin, int k, int c, int j, std::vector<int>& boundaries, BackAt back_at) {
  boundaries[static_cast<size_t>(k)] = c;
  for (;;) {
    const int b = c - lmin - j;
    boundaries[static_cast<size_t>(k - 1)] = b;
    if (k == 1) return;
    j = back_at(k, c)[j];
    c = b;
    --k;
  }
}

// Boundaries from segment k + 1 = [a, a + L_j) on to b_q, through the stored W back pointers.
void TraceForward(int lmin, int range, int k, int a, int j, const Tables& t,
                  std::vector<int>& boundaries) {
  boundaries[static_cast<size_t>(k)] = a;
  for (;;) {
    const int c = a + lmin + j;
    boundaries[static_cast<size_t>(k + 1)] = c;
    if (k + 1 == t.q) return;
    j = t.BackW(k, a, range)[j];
    a = c;
    ++k;
  }
}

// Largest forward checkpoint <= limit (0 = start from scratch).
int ForwardCheckpoint(int limit, int spacing) {
  return limit < spacing ? 0 : limit / spacing * spacing;
}

Status Rebuild(const Layout& layout, Tables& t, const PinContext& pc, int x, int y,
               const TaskContext& ctx) {
  const Data& d = *layout.d;
  const int n = d.frame_count;
  const internal::Ends e = internal::EndRanges(d);
  t.base = {};
  if (!t.windows_ok) return Status::Ok();
  // Forward from a checkpoint before x (and before every end state, so the optimum is seen).
  const int from = ForwardCheckpoint(std::min(x, e.end_lo - 1), layout.spacing);
  StoreSink store(layout, t, pc);
  if (Status s = ForwardPass(layout, t, pc, from, n, d.thread_count, ctx.Sub(0.0, 0.5), store); !s)
    return s;
  // Backward from a checkpoint after y.
  int until = n + 1;
  if (y <= n) {
    const int t_after = (y + layout.spacing - 1) / layout.spacing * layout.spacing;
    if (t_after <= n) until = t_after;
  }
  if (Status s = BackwardPass(layout, t, pc, until, d.thread_count, ctx.Sub(0.5, 1.0)); !s)
    return s;
  if (store.best_c >= 0) {
    t.base.feasible = true;
    t.base.energy = store.best;
    t.base.boundaries.assign(static_cast<size_t>(t.q + 1), 0);
    TraceBack(d.min_length, t.q, store.best_c, store.best_j, t.base.boundaries,
              [&](int k, int c) { return t.BackF(k, c, layout.range); });
  }
  return Status::Ok();
}

Result<SearchResult> Query(const Layout& layout, const Tables& t, const PinContext& pc, int x,
                           int y, const TaskContext& ctx) {
  const Data& d = *layout.d;
  const int n = d.frame_count, lmax = d.max_length;
  SearchResult result;
  if (!t.windows_ok || pc.ends.start_lo > pc.ends.start_hi || pc.ends.end_lo > pc.ends.end_hi)
    return result;
  const internal::Ends e = internal::EndRanges(d);
  const int from = ForwardCheckpoint(std::min(x, e.end_lo - 1), layout.spacing);
  // Window: a backward strip [z, z + L_max) after y, strictly inside (start_hi, end_lo), so every
  // admissible boundary set has an inner boundary there.
  const int first = std::max({y, e.start_hi + 1, from + 1});
  const int z = (first + layout.spacing - 1) / layout.spacing * layout.spacing;
  const int window = z + lmax - 1 <= e.end_lo - 1 ? z : -1;
  const int to = window >= 0 ? window + lmax - 1 : n;
  const int threads = to - from > 2000 ? d.thread_count : 1;
  QuerySink sink(layout, t, pc, from, to, window);
  if (Status s = ForwardPass(layout, t, pc, from, to, threads, ctx, sink); !s) return s.error();
  if (sink.best_c < 0 || sink.best == kInf) return result;
  result.feasible = true;
  result.energy = sink.best;
  result.boundaries.assign(static_cast<size_t>(t.q + 1), 0);
  const auto back_at = [&](int k, int c) -> const std::uint8_t* {
    return c > from ? sink.Back(k, c) : t.BackF(k, c, layout.range);
  };
  TraceBack(d.min_length, sink.best_k, sink.best_c, sink.best_i, result.boundaries, back_at);
  if (window >= 0)
    TraceForward(d.min_length, layout.range, sink.best_k, sink.best_c, sink.best_j, t,
                 result.boundaries);
  return result;
}

Layout MakeLayout(const Data& d, int spacing_periods) {
  Layout layout;
  layout.d = &d;
  layout.range = d.max_length - d.min_length + 1;
  layout.spacing = std::max(1, spacing_periods) * d.max_length;
  layout.kept_f = MakeKept(d.frame_count, layout.spacing, d.max_length, true);
  layout.kept_w = MakeKept(d.frame_count, layout.spacing, d.max_length, false);
  return layout;
}

// Frames where two sorted pin sets differ: [x, y], or x > y when they are equal.
void ChangedSpan(const std::vector<int>& a, const std::vector<int>& b, int& x, int& y) {
  std::vector<int> diff;
  std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(diff));
  if (diff.empty()) {
    x = 1;
    y = 0;
  } else {
    x = diff.front();
    y = diff.back();
  }
}

}  // namespace

Status PinEditSettings::Validate() const {
  if (periods && *periods < 2)
    return MakeError("the period count must be at least 2, got " + std::to_string(*periods));
  if (checkpoint_spacing < 1) {
    return MakeError("the checkpoint spacing must be at least 1 period, got " +
                     std::to_string(checkpoint_spacing));
  }
  return Status::Ok();
}

Result<PinEditSolver> PinEditSolver::Build(const SegmentationProblem& problem,
                                           const std::vector<int>& base_pins,
                                           const PinEditSettings& settings,
                                           const TaskContext& ctx) {
  if (Status s = settings.Validate(); !s) return s.error();
  const Data& d = *problem.data_;
  // Out of memory (the tables, or a worker thread's row buffers) is an answer, not a crash.
  try {
    Result<std::vector<int>> candidates = internal::SolveCandidates(d, settings.periods);
    if (!candidates) return candidates.error();
    std::vector<int> clip_pins;
    Result<std::vector<int>> pins = internal::AnalysisPins(d, base_pins, clip_pins);
    if (!pins) return pins.error();
    PinEditSolver solver;
    solver.problem_ = problem;
    solver.settings_ = settings;
    solver.periods_ = *candidates;
    const Layout layout = MakeLayout(d, settings.checkpoint_spacing);
    for (int q : solver.periods_) {
      auto tables = std::make_shared<Tables>();
      InitTables(layout, q, *tables);
      solver.tables_.push_back(std::move(tables));
    }
    if (Status s = solver.Rebase(base_pins, ctx); !s) return s.error();
    return solver;
  } catch (const std::bad_alloc&) {
    return internal::OutOfMemoryError(d.clip_frame_count);
  }
}

Status PinEditSolver::Rebase(const std::vector<int>& pins_clip, const TaskContext& ctx) {
  const Data& d = *problem_.data_;
  // Out of memory leaves the table being rebuilt stale (Solve stays exact through the full search).
  try {
    return RebaseUnchecked(pins_clip, ctx);
  } catch (const std::bad_alloc&) {
    return internal::OutOfMemoryError(d.clip_frame_count);
  }
}

Status PinEditSolver::RebaseUnchecked(const std::vector<int>& pins_clip, const TaskContext& ctx) {
  const Data& d = *problem_.data_;
  std::vector<int> clip_pins;
  Result<std::vector<int>> pins = internal::AnalysisPins(d, pins_clip, clip_pins);
  if (!pins) return pins.error();
  const Layout layout = MakeLayout(d, settings_.checkpoint_spacing);
  const PinContext pc = MakePinContext(d, *pins);
  for (size_t i = 0; i < tables_.size(); ++i) {
    Tables& t = *tables_[i];
    int x = 0, y = d.frame_count + 1;  // everything when stale
    if (!t.stale) ChangedSpan(t.base_pins, *pins, x, y);
    if (x > y) continue;
    if (ctx.Cancelled()) return CancelledError();  // between tables: nothing is left half-done
    const TaskContext sub = ctx.Sub(static_cast<double>(i) / tables_.size(),
                                    static_cast<double>(i + 1) / tables_.size());
    t.stale = true;
    if (Status s = Rebuild(layout, t, pc, x, y, sub); !s) return s;
    t.base_pins = *pins;
    t.stale = false;
  }
  base_clip_pins_ = clip_pins;
  ctx.Report(1.0);
  return Status::Ok();
}

Result<Segmentation> PinEditSolver::Solve(const std::vector<int>& pinned_frames,
                                          const TaskContext& ctx) const {
  try {
    return SolveUnchecked(pinned_frames, ctx);
  } catch (const std::bad_alloc&) {
    return internal::OutOfMemoryError(problem_.data_->clip_frame_count);
  }
}

Result<Segmentation> PinEditSolver::SolveUnchecked(const std::vector<int>& pinned_frames,
                                                   const TaskContext& ctx) const {
  const Data& d = *problem_.data_;
  std::vector<int> clip_pins;
  Result<std::vector<int>> pins = internal::AnalysisPins(d, pinned_frames, clip_pins);
  if (!pins) return pins.error();
  if (Status s = internal::CheckPins(d, periods_, clip_pins); !s) return s.error();
  const PinRule rule = internal::RuleOf(d, periods_);
  const Layout layout = MakeLayout(d, settings_.checkpoint_spacing);
  const PinContext pc = MakePinContext(d, *pins);
  std::vector<SearchResult> results;
  for (size_t i = 0; i < tables_.size(); ++i) {
    const Tables& t = *tables_[i];
    if (!PinsFeasible(rule, *pins, t.q)) {
      results.emplace_back();  // the rule's verdict: no search
      continue;
    }
    const TaskContext sub = ctx.Sub(static_cast<double>(i) / tables_.size(),
                                    static_cast<double>(i + 1) / tables_.size());
    int x = 0, y = 0;
    if (!t.stale) ChangedSpan(t.base_pins, *pins, x, y);
    Result<SearchResult> r = t.stale ? internal::FullSearch(d, t.q, *pins, sub)
                             : x > y ? Result<SearchResult>(t.base)
                                     : Query(layout, t, pc, x, y, sub);
    if (!r) return r.error();
    results.push_back(std::move(r).value());
  }
  return internal::FinishSolve(d, periods_, std::move(results), *pins, clip_pins);
}

const SegmentationProblem& PinEditSolver::problem() const { return problem_; }
const std::vector<int>& PinEditSolver::base_pins() const { return base_clip_pins_; }
bool PinEditSolver::stale() const {
  const Data& d = *problem_.data_;
  std::vector<int> clip_pins;
  Result<std::vector<int>> pins = internal::AnalysisPins(d, base_clip_pins_, clip_pins);
  for (const auto& t : tables_) {
    if (t->stale || !pins || t->base_pins != *pins) return true;
  }
  return false;
}
const std::vector<int>& PinEditSolver::periods() const { return periods_; }
std::size_t PinEditSolver::table_bytes() const {
  std::size_t bytes = 0;
  for (const auto& t : tables_) bytes += t->Bytes();
  return bytes;
}

}  // namespace choros
