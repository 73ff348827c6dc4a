// The exact search of SegmentationProblem::Solve (ALGORITHM.md section 3) in memory linear in the
// clip's length.
//
// The layered DP over (k, b_k, length of segment k) holds about p x (0.2 n) x R states, so a table
// of back pointers for all of them grows with the square of the clip (and so does its time). Two
// parts keep it linear:
//  1. A penalised search without the period count: minimise E + lambda * (number of segments) over
//     states (b, length) only, O(n R^2) per lambda. A minimiser with exactly q segments is a
//     minimiser of E among all q-segment paths (for any other q-path E' + lambda q >= E + lambda
//     q), so when the walk along the lower convex hull of E(q) meets q it is the exact optimum,
//     certified. It does not when E(q) lies above the hull there (or on one of its edges).
//  2. Otherwise the layered DP, keeping V only at checkpoint layers and recomputing the back
//     pointers of one chunk of layers at a time during the backtrack (recursively when a chunk
//     still does not fit the memory budget). The recomputed layers are the same operations in the
//     same order as the forward pass, so the path is the one a full table of back pointers gives.
#include <algorithm>
#include <atomic>
#include <barrier>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <new>
#include <optional>

#include "core/analysis/segmentation_internal.h"
#include "core/analysis/worker_team.h"

namespace choros::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint8_t kStart = 255;  // penalised search: the segment is the first one (R <= 255)

// What every search of one problem shares: the end ranges narrowed by the pins and the rule that a
// segment [a, c) holds no pin inside and, at the clip end, at most LastSegmentMaxLength frames.
struct Constraints {
  int n = 0, lmin = 0, lmax = 0, range = 0, last_max = 0;
  Ends ends{};
  std::vector<int> next_pin;  // smallest pin > a (n + 1 when none)

  Constraints(const SegmentationProblem::Data& d, const std::vector<int>& pins)
      : n(d.frame_count),
        lmin(d.min_length),
        lmax(d.max_length),
        range(lmax - lmin + 1),
        last_max(LastSegmentMaxLength(d)),
        ends(EndRanges(d)),
        next_pin(static_cast<size_t>(n + 1), n + 1) {
    if (!pins.empty()) {
      ends.start_hi = std::min(ends.start_hi, pins.front());
      ends.end_lo = std::max(ends.end_lo, pins.back());
    }
    size_t p = pins.size();
    for (int a = n; a >= 0; --a) {
      while (p > 0 && pins[p - 1] > a) --p;
      next_pin[static_cast<size_t>(a)] = p < pins.size() ? pins[p] : n + 1;
    }
  }
  [[nodiscard]] bool EndsPossible() const {
    return ends.start_lo <= ends.start_hi && ends.end_lo <= ends.end_hi;
  }
  [[nodiscard]] bool Valid(int a, int c) const {
    return c <= next_pin[static_cast<size_t>(a)] && (c != n || c - a <= last_max);
  }
};

// ---------------------------------------------------------------------------------------------
// Part 1: the penalised search.

struct PenalisedPath {
  int count = 0;  // segments
  double energy = 0.0;
  std::vector<int> boundaries;
};

double PathEnergy(const SegmentationProblem::Data& d, const std::vector<int>& b) {
  double energy = 0.0;
  for (size_t k = 1; k + 1 < b.size(); ++k) energy += d.table.Distance(b[k - 1], b[k], b[k + 1]);
  return energy;
}

// Minimises E + lambda * count over every admissible path (any count). Buffers are reused across
// calls. Returns false when no path exists; "cancelled" as an error.
class PenalisedSearch {
 public:
  PenalisedSearch(const SegmentationProblem::Data& d, const Constraints& c)
      : d_(d),
        c_(c),
        value_(static_cast<size_t>(c.n + 1) * c.range),
        back_(value_.size()),
        best_(static_cast<size_t>(c.range)),
        arg_(static_cast<size_t>(c.range)) {}

  Result<bool> Run(double lambda, const TaskContext& ctx, PenalisedPath& out) {
    const int n = c_.n, lmin = c_.lmin, range = c_.range;
    if (ctx.Cancelled()) return CancelledError();
    std::fill(value_.begin(), value_.end(), kInf);
    // First segments [a, a + L_j) with a in the start range.
    for (int a = c_.ends.start_lo; a <= c_.ends.start_hi; ++a) {
      for (int j = 0; j < range; ++j) {
        const int c = a + lmin + j;
        if (c > n || !c_.Valid(a, c)) continue;
        value_[Index(c, j)] = lambda;
        back_[Index(c, j)] = kStart;
      }
    }
    // States (b, i) are final once every b' < b is done: transitions only go forward.
    for (int b = c_.ends.start_lo + lmin; b <= n; ++b) {
      if ((b & 1023) == 0 && ctx.Cancelled()) return CancelledError();
      if (!d_.table.Has(b)) continue;
      const double* u = value_.data() + Index(b, 0);
      if (!MinPlusRow(u, d_.table.At(b), range, best_.data(), arg_.data())) continue;
      for (int j = 0; j < range; ++j) {
        const int c = b + lmin + j;
        if (c > n || !c_.Valid(b, c)) continue;
        const double v = best_[static_cast<size_t>(j)] + lambda;
        if (v < value_[Index(c, j)]) {
          value_[Index(c, j)] = v;
          back_[Index(c, j)] = static_cast<std::uint8_t>(arg_[static_cast<size_t>(j)]);
        }
      }
    }
    double best = kInf;
    int best_c = -1, best_j = -1;
    for (int c = c_.ends.end_lo; c <= c_.ends.end_hi; ++c) {
      for (int j = 0; j < range; ++j) {
        if (value_[Index(c, j)] < best) {
          best = value_[Index(c, j)];
          best_c = c;
          best_j = j;
        }
      }
    }
    if (best_c < 0) return false;
    out.boundaries.clear();
    int c = best_c, j = best_j;
    for (;;) {
      out.boundaries.push_back(c);
      const int b = c - lmin - j;
      const std::uint8_t i = back_[Index(c, j)];
      if (i == kStart) {
        out.boundaries.push_back(b);
        break;
      }
      c = b;
      j = i;
    }
    std::reverse(out.boundaries.begin(), out.boundaries.end());
    out.count = static_cast<int>(out.boundaries.size()) - 1;
    out.energy = PathEnergy(d_, out.boundaries);
    return true;
  }

  // g(c, j) = the least E + mu * (segments after it) of a way from segment [c - L_j, c) to an end
  // (0 at an end itself): with mu (q - k) subtracted, a lower bound on the energy that the
  // remaining pairs of any q-segment path add after state (k, c, j), consistent along transitions.
  Result<bool> Backward(double mu, const TaskContext& ctx, std::vector<double>& g) const {
    const int n = c_.n, lmin = c_.lmin, range = c_.range;
    g.assign(static_cast<size_t>(n + 1) * range, kInf);
    std::vector<double> w(static_cast<size_t>(range));
    for (int c = n; c >= 0; --c) {
      if ((c & 1023) == 0 && ctx.Cancelled()) return CancelledError();
      const bool end = c >= c_.ends.end_lo && c <= c_.ends.end_hi;
      bool any = false;
      for (int j = 0; j < range; ++j) {
        const int next = c + lmin + j;
        const bool ok = next <= n && c_.Valid(c, next) && g[Index(next, j)] < kInf;
        w[static_cast<size_t>(j)] = ok ? mu + g[Index(next, j)] : kInf;
        any = any || ok;
      }
      if (!end && (!any || !d_.table.Has(c))) continue;
      const float* dist = d_.table.Has(c) ? d_.table.At(c) : nullptr;
      for (int i = 0; i < range; ++i) {
        double best = end ? 0.0 : kInf;
        if (any && dist != nullptr) {
          const float* row = dist + static_cast<size_t>(i) * range;
          for (int j = 0; j < range; ++j)
            best = std::min(best, w[static_cast<size_t>(j)] + static_cast<double>(row[j]));
        }
        g[Index(c, i)] = best;
      }
    }
    return true;
  }

 private:
  [[nodiscard]] size_t Index(int c, int j) const { return static_cast<size_t>(c) * c_.range + j; }

  const SegmentationProblem::Data& d_;
  const Constraints& c_;
  std::vector<double>
      value_;  // (c, j): best E + lambda * count of a path whose last segment is [c - L_j, c)
  std::vector<std::uint8_t> back_;  // length index of the previous segment, kStart for a first one
  std::vector<double> best_, arg_;
};

// Walks the lower convex hull of E(count) towards q by the chord between the nearest known hull
// points on either side: the certified optimum, kInfeasible when q is outside the achievable
// counts, kUncertified when q is not a hull vertex (or an end of the achievable counts).
struct PenalisedOutcome {
  enum Kind { kCertified, kInfeasible, kUncertified } kind = kUncertified;
  PenalisedPath path;
  // Uncertified between two hull points: the chord's slope mu, its value at q (a lower bound on
  // the q optimum), a typical pair energy, and g of PenalisedSearch::Backward for mu.
  bool bounded = false;
  double mu = 0.0, lower = 0.0, typical_pair = 0.0;
  std::vector<double> tail_bound;
};

Result<PenalisedOutcome> PenalisedOptimum(const SegmentationProblem::Data& d, const Constraints& c,
                                          int q, const TaskContext& ctx) {
  PenalisedOutcome outcome;
  PenalisedSearch search(d, c);
  // A penalty beyond every possible energy makes the fewest (or, negated, the most) segments win.
  float largest = 0.0f;
  for (const float v : d.table.values) {
    if (std::isfinite(v)) largest = std::max(largest, v);
  }
  const double extreme =
      (static_cast<double>(largest) + 1.0) * 4.0 * (c.n / std::max(1, c.lmin) + 2);
  PenalisedPath low, high;
  for (const bool fewest : {true, false}) {
    PenalisedPath& path = fewest ? low : high;
    Result<bool> found = search.Run(fewest ? extreme : -extreme, ctx, path);
    if (!found) return found.error();
    if (!*found || (fewest ? path.count > q : path.count < q)) {
      outcome.kind = PenalisedOutcome::kInfeasible;
      return outcome;
    }
    // q is the fewest or the most segments possible: the extreme penalty fixes the count but
    // minimises the energy within it only to the rounding of the penalty, so the layered search
    // decides (its windows are narrow there).
    if (path.count == q) return outcome;
  }
  for (int iteration = 0; iteration < 64; ++iteration) {
    ctx.Report(0.5 * (iteration + 1) / (iteration + 2));  // the number of steps is not known
    const double lambda = (low.energy - high.energy) / (high.count - low.count);
    const double line = low.energy + lambda * low.count;
    PenalisedPath path;
    Result<bool> found = search.Run(lambda, ctx, path);
    if (!found) return found.error();
    if (!*found) return outcome;
    if (path.count == q) {
      outcome.kind = PenalisedOutcome::kCertified;
      outcome.path = std::move(path);
      return outcome;
    }
    const double value = path.energy + lambda * path.count;
    const double slack =
        1e-12 * (std::abs(line) + std::abs(low.energy) + std::abs(high.energy) + 1.0);
    PenalisedPath& replaced = path.count < q ? low : high;
    if (value >= line - slack ||
        (path.count == replaced.count && path.energy >= replaced.energy - slack)) {
      // q lies on a hull edge or above the hull: no certificate, but bounds for the layered search.
      outcome.bounded = true;
      outcome.mu = lambda;
      outcome.lower =
          low.energy + (high.energy - low.energy) * (q - low.count) / (high.count - low.count);
      outcome.typical_pair = std::abs(high.energy) / std::max(1, high.count - 1);
      Result<bool> done = search.Backward(lambda, ctx, outcome.tail_bound);
      if (!done) return done.error();
      return outcome;
    }
    replaced = std::move(path);
  }
  return outcome;
}

// ---------------------------------------------------------------------------------------------
// Part 2: the layered search with checkpoints.

struct State {
  int c = 0;  // b_k
  int j = 0;  // length index of segment k
};

class LayeredSearch {
 public:
  LayeredSearch(const SegmentationProblem::Data& d, const Constraints& c, int q,
                std::size_t budget_bytes)
      : d_(d),
        c_(c),
        q_(q),
        budget_(budget_bytes),
        lo_(static_cast<size_t>(q + 1)),
        hi_(static_cast<size_t>(q + 1)) {}

  // Prunes state (k, c, j) with value v when v + g(c, j) - mu (q - k) > limit (see
  // PenalisedSearch::Backward): exact for every path of energy <= limit. nullptr: no pruning.
  void SetBound(const std::vector<double>* g, double mu, double limit) {
    bound_ = g;
    mu_ = mu;
    limit_ = limit;
    tolerance_ = 1e-9 * (std::abs(limit) + std::abs(mu) * q_ + 1.0);
  }

  // Windows of b_k; false when some window is empty.
  bool Plan() {
    for (int k = 0; k <= q_; ++k) {
      const long long l = std::max<long long>(c_.ends.start_lo + 1LL * k * c_.lmin,
                                              c_.ends.end_lo - 1LL * (q_ - k) * c_.lmax);
      const long long h = std::min<long long>(c_.ends.start_hi + 1LL * k * c_.lmax,
                                              c_.ends.end_hi - 1LL * (q_ - k) * c_.lmin);
      if (l > h) return false;
      lo_[static_cast<size_t>(k)] = static_cast<int>(l);
      hi_[static_cast<size_t>(k)] = static_cast<int>(h);
      max_states_ = std::max(max_states_, States(k));
    }
    // Default budget: enough for 16 layers of V (linear in the clip), at least the fixed default.
    if (budget_ == 0)
      budget_ = std::max(kDefaultSearchBudgetBytes, 16 * max_states_ * sizeof(double));
    seen_lo_.assign(static_cast<size_t>(q_ + 1), std::numeric_limits<int>::max());
    seen_hi_.assign(static_cast<size_t>(q_ + 1), std::numeric_limits<int>::min());
    return true;
  }

  Result<SearchResult> Run(const TaskContext& ctx) {
    SearchResult result;
    std::vector<double> first(States(1), kInf);
    seen_lo_[1] = std::numeric_limits<int>::max();
    seen_hi_[1] = std::numeric_limits<int>::min();
    for (int c = lo_[1]; c <= hi_[1]; ++c) {
      for (int j = 0; j < c_.range; ++j) {
        const int a = c - c_.lmin - j;
        if (a < lo_[0] || a > hi_[0] || !c_.Valid(a, c) || Pruned(1, c, j, 0.0)) continue;
        first[static_cast<size_t>(c - lo_[1]) * c_.range + j] = 0.0;
        seen_lo_[1] = std::min(seen_lo_[1], c);
        seen_hi_[1] = std::max(seen_hi_[1], c);
      }
    }
    boundaries_.assign(static_cast<size_t>(q_ + 1), 0);
    ctx_ = &ctx;
    State end{};
    bool feasible = false;
    if (!Trace(1, first, q_, budget_, &end, &feasible)) return CancelledError();
    if (!feasible) return result;
    result.feasible = true;
    result.boundaries = std::move(boundaries_);
    result.energy = PathEnergy(d_, result.boundaries);
    return result;
  }

 private:
  [[nodiscard]] size_t States(int k) const {
    return static_cast<size_t>(hi_[static_cast<size_t>(k)] - lo_[static_cast<size_t>(k)] + 1) *
           c_.range;
  }
  [[nodiscard]] size_t Index(int k, const State& s) const {
    return static_cast<size_t>(s.c - lo_[static_cast<size_t>(k)]) * c_.range + s.j;
  }
  [[nodiscard]] bool Pruned(int k, int c, int j, double value) const {
    return bound_ != nullptr &&
           value + (*bound_)[static_cast<size_t>(c) * c_.range + j] - mu_ * (q_ - k) >
               limit_ + tolerance_;
  }

  // Layers k0 + 1 .. k1 from V_k0 (`v`, replaced by V_k1). `back(k)` gives where layer k's back
  // pointers go (nullptr: not kept), `done(k, V_k)` sees every finished layer. Neither may
  // allocate: they run in the barrier's completion step. Only rows c in [seen_lo_[k], seen_hi_[k]]
  // of a layer hold values (the rest may be stale): the finite states' range, the same whenever a
  // layer is recomputed. False when cancelled.
  bool Forward(int k0, int k1, std::vector<double>& v,
               const std::function<std::uint8_t*(int)>& back,
               const std::function<void(int, const std::vector<double>&)>& done, bool report) {
    if (k1 <= k0) return true;
    const int lmin = c_.lmin, range = c_.range;
    const int threads = std::max(1, std::min(d_.thread_count, 2 * (k1 - k0)));
    v.reserve(max_states_);
    std::vector<double> cur;
    cur.reserve(max_states_);
    // Fresh +infinity in the rows of layer k that layer k - 1's finite rows can reach.
    const auto fill = [&](int k) noexcept {
      const int c_lo = lo_[static_cast<size_t>(k)];
      const int from = std::max(c_lo, seen_lo_[static_cast<size_t>(k - 1)] + lmin);
      const int to =
          std::min(hi_[static_cast<size_t>(k)], seen_hi_[static_cast<size_t>(k - 1)] + c_.lmax);
      cur.resize(States(k));  // within the reserved capacity
      if (from <= to) {
        std::fill(cur.begin() + static_cast<std::ptrdiff_t>(from - c_lo) * range,
                  cur.begin() + static_cast<std::ptrdiff_t>(to - c_lo + 1) * range, kInf);
      }
    };
    fill(k0 + 1);
    std::vector<std::vector<double>> best(static_cast<size_t>(threads),
                                          std::vector<double>(static_cast<size_t>(range)));
    std::vector<std::vector<double>> arg(best);
    std::vector<int> worker_lo(static_cast<size_t>(threads)),
        worker_hi(static_cast<size_t>(threads));
    std::uint8_t* back_k = back ? back(k0 + 1) : nullptr;
    std::atomic<bool> cancelled{false};
    int layer = k0 + 1;
    int team = threads;  // the workers that started (RunTeam)
    auto advance = [&]() noexcept {
      int seen_lo = std::numeric_limits<int>::max(), seen_hi = std::numeric_limits<int>::min();
      for (int t = 0; t < team; ++t) {
        seen_lo = std::min(seen_lo, worker_lo[static_cast<size_t>(t)]);
        seen_hi = std::max(seen_hi, worker_hi[static_cast<size_t>(t)]);
      }
      seen_lo_[static_cast<size_t>(layer)] = seen_lo;
      seen_hi_[static_cast<size_t>(layer)] = seen_hi;
      if (done) done(layer, cur);
      v.swap(cur);
      if (layer % 8 == 0) {
        if (report) ctx_->Report(static_cast<double>(layer) / q_);
        if (ctx_->Cancelled()) cancelled.store(true);
      }
      ++layer;
      if (layer <= k1 && !cancelled.load()) {
        fill(layer);
        back_k = back ? back(layer) : nullptr;
      }
    };
    std::optional<std::barrier<decltype(advance)>> sync;
    auto worker = [&](int id, int) {
      double* best_j = best[static_cast<size_t>(id)].data();
      double* arg_j = arg[static_cast<size_t>(id)].data();
      for (int k = k0 + 1; k <= k1; ++k) {
        if (cancelled.load()) {
          sync->arrive_and_drop();
          return;
        }
        const int b_lo = lo_[static_cast<size_t>(k - 1)];
        const int from = std::max(b_lo, seen_lo_[static_cast<size_t>(k - 1)]);
        const int to =
            std::min(hi_[static_cast<size_t>(k - 1)], seen_hi_[static_cast<size_t>(k - 1)]);
        const int c_lo = lo_[static_cast<size_t>(k)], c_hi = hi_[static_cast<size_t>(k)];
        const int span = std::max(0, to - from + 1);
        const int my_lo = from + static_cast<int>(1LL * span * id / team);
        const int my_hi = from + static_cast<int>(1LL * span * (id + 1) / team);
        int seen_lo = std::numeric_limits<int>::max(), seen_hi = std::numeric_limits<int>::min();
        for (int b = my_lo; b < my_hi; ++b) {
          if (!d_.table.Has(b)) continue;
          const double* u = v.data() + static_cast<size_t>(b - b_lo) * range;
          if (!MinPlusRow(u, d_.table.At(b), range, best_j, arg_j)) continue;
          for (int j = 0; j < range; ++j) {
            const int c = b + lmin + j;
            if (c < c_lo || c > c_hi || !c_.Valid(b, c) || best_j[j] == kInf ||
                Pruned(k, c, j, best_j[j]))
              continue;
            const size_t index = static_cast<size_t>(c - c_lo) * range + j;
            cur[index] = best_j[j];
            if (back_k != nullptr) back_k[index] = static_cast<std::uint8_t>(arg_j[j]);
            seen_lo = std::min(seen_lo, c);
            seen_hi = std::max(seen_hi, c);
          }
        }
        worker_lo[static_cast<size_t>(id)] = seen_lo;
        worker_hi[static_cast<size_t>(id)] = seen_hi;
        sync->arrive_and_wait();
      }
    };
    // The layers' values do not depend on how their rows are split, so a smaller team (a thread
    // that could not start) gives the same answer.
    RunTeam(
        threads,
        [&](int started) {
          team = started;
          sync.emplace(started, advance);
        },
        worker);
    return !cancelled.load();
  }

  // Finds the path through layers k0..k1 given V_k0 (`v0`). With `end` set on entry (`*found`
  // true) the path ends in that state at k1; else the best state of the last layer is chosen
  // (k1 = q) and `*found` says whether any is finite. Writes boundaries_[k0 - 1 .. k1] and leaves
  // the state at k0 in `*end`. Uses at most about `budget` bytes besides V_k0. False when
  // cancelled.
  bool Trace(int k0, const std::vector<double>& v0, int k1, std::size_t budget, State* end,
             bool* found) {
    size_t back_bytes = 0;
    for (int k = k0 + 1; k <= k1; ++k) back_bytes += States(k);
    const size_t layer_bytes = max_states_ * sizeof(double);
    if (back_bytes <= budget || k1 - k0 <= 1) {
      // Direct: back pointers for every layer of the range.
      std::vector<std::uint8_t> back(back_bytes);
      std::vector<size_t> offset(static_cast<size_t>(k1 - k0 + 1), 0);
      for (int k = k0 + 1; k < k1; ++k) {
        offset[static_cast<size_t>(k - k0)] = offset[static_cast<size_t>(k - k0 - 1)] + States(k);
      }
      std::vector<double> v = v0;
      if (!Forward(
              k0, k1, v,
              [&](int k) { return back.data() + offset[static_cast<size_t>(k - k0 - 1)]; }, {},
              !*found)) {
        return false;
      }
      State s = *end;
      if (!*found && !PickEnd(k1, v, &s)) return true;
      *found = true;
      for (int k = k1; k > k0; --k) {
        boundaries_[static_cast<size_t>(k)] = s.c;
        const std::uint8_t i = back[offset[static_cast<size_t>(k - k0 - 1)] + Index(k, s)];
        s = State{s.c - c_.lmin - s.j, i};
      }
      Finish(k0, s, end);
      return true;
    }
    // Checkpoints: half the budget for V at checkpoint layers, half for the chunks between them.
    const size_t half = budget / 2;
    const size_t wanted = back_bytes / std::max<size_t>(1, half);  // chunks of about `half` bytes
    const size_t affordable = std::max<size_t>(1, half / std::max<size_t>(1, layer_bytes));
    const int count =
        static_cast<int>(std::min<size_t>({wanted, affordable, static_cast<size_t>(k1 - k0 - 1)}));
    std::vector<int> at;  // checkpoint layers, strictly inside (k0, k1)
    for (int t = 1; t <= std::max(1, count); ++t) {
      const int k = k0 + static_cast<int>(1LL * (k1 - k0) * t / (std::max(1, count) + 1));
      if (k > k0 && k < k1 && (at.empty() || k > at.back())) at.push_back(k);
    }
    std::vector<std::vector<double>> saved(at.size());
    for (size_t t = 0; t < at.size(); ++t) saved[t].resize(States(at[t]));
    std::vector<double> v = v0;
    size_t next = 0;
    if (!Forward(
            k0, k1, v, {},
            [&](int k, const std::vector<double>& layer) {
              if (next < at.size() && k == at[next])
                std::copy(layer.begin(), layer.end(), saved[next++].begin());
            },
            !*found)) {
      return false;
    }
    State s = *end;
    if (!*found && !PickEnd(k1, v, &s)) return true;
    *found = true;
    v = {};
    // Backtrack chunk by chunk from the last, each from its checkpoint.
    for (size_t t = at.size(); t-- > 0;) {
      const int from = at[t], to = t + 1 < at.size() ? at[t + 1] : k1;
      if (!Trace(from, saved[t], to, half, &s, found)) return false;
      saved[t] = {};
    }
    if (!Trace(k0, v0, at.front(), half, &s, found)) return false;
    *end = s;
    return true;
  }

  bool PickEnd(int k, const std::vector<double>& v, State* s) const {
    double best = kInf;
    const int from = std::max(lo_[static_cast<size_t>(k)], seen_lo_[static_cast<size_t>(k)]);
    const int to = std::min(hi_[static_cast<size_t>(k)], seen_hi_[static_cast<size_t>(k)]);
    for (int c = from; c <= to; ++c) {
      for (int j = 0; j < c_.range; ++j) {
        const double value = v[static_cast<size_t>(c - lo_[static_cast<size_t>(k)]) * c_.range + j];
        if (value < best) {
          best = value;
          *s = State{c, j};
        }
      }
    }
    return best < kInf;
  }

  // The state reached at layer k0; at layer 1 it also fixes b_0.
  void Finish(int k0, const State& s, State* end) {
    boundaries_[static_cast<size_t>(k0)] = s.c;
    if (k0 == 1) boundaries_[0] = s.c - c_.lmin - s.j;
    *end = s;
  }

  const SegmentationProblem::Data& d_;
  const Constraints& c_;
  int q_;
  std::size_t budget_;
  std::vector<int> lo_, hi_;
  size_t max_states_ = 0;
  std::vector<int> boundaries_;
  const TaskContext* ctx_ = nullptr;
  std::vector<int> seen_lo_, seen_hi_;  // per layer: the rows with finite values
  const std::vector<double>* bound_ = nullptr;
  double mu_ = 0.0, limit_ = kInf, tolerance_ = 0.0;
};

}  // namespace

Result<SearchResult> FullSearch(const SegmentationProblem::Data& d, int q,
                                const std::vector<int>& pins, const TaskContext& ctx,
                                const SearchOptions& options) {
  if (ctx.Cancelled()) return CancelledError();
  try {
    SearchResult result;
    const Constraints constraints(d, pins);
    if (!constraints.EndsPossible()) return result;
    LayeredSearch layered(d, constraints, q, options.memory_budget_bytes);
    if (!layered.Plan()) return result;
    std::optional<PenalisedOutcome> bound_holder;
    const PenalisedOutcome* outcome_bound = nullptr;
    if (options.penalised) {
      Result<PenalisedOutcome> outcome = PenalisedOptimum(d, constraints, q, ctx);
      if (!outcome) return outcome.error();
      if (outcome->kind == PenalisedOutcome::kInfeasible) return result;
      if (outcome->kind == PenalisedOutcome::kCertified) {
        result.feasible = true;
        result.certified_by_penalty = true;
        result.boundaries = std::move(outcome->path.boundaries);
        result.energy = outcome->path.energy;
        return result;
      }
      bound_holder = std::move(outcome).value();
      outcome_bound = &*bound_holder;
    }
    if (options.penalised && outcome_bound != nullptr && outcome_bound->bounded) {
      // Layered search pruned by the bound, for limits a few typical pairs above the chord, each
      // exact when it finds a path within its limit.
      const double slacks[] = {1e-7 * (std::abs(outcome_bound->lower) + 1.0),  // q on a hull edge
                               2.0 * outcome_bound->typical_pair + 1.0,
                               64.0 * outcome_bound->typical_pair + 1.0};
      for (int attempt = 0; attempt < 3; ++attempt) {
        const double limit = outcome_bound->lower + slacks[attempt];
        layered.SetBound(&outcome_bound->tail_bound, outcome_bound->mu, limit);
        Result<SearchResult> r = layered.Run(ctx);
        if (!r) return r.error();
        if (r->feasible && r->energy <= limit) return r;
      }
      layered.SetBound(nullptr, 0.0, kInf);
    }
    return layered.Run(ctx);
  } catch (const std::bad_alloc&) {
    return OutOfMemoryError(d.clip_frame_count);
  }
}

}  // namespace choros::internal
