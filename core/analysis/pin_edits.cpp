#include "core/analysis/pin_edits.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <new>
#include <optional>
#include <string>

#include "core/analysis/segmentation_internal.h"

namespace choros {

using internal::SearchResult;
using Data = SegmentationProblem::Data;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint8_t kTerminal = 255;  // back pointer: a first (F) or last (W) segment; R <= 255

// A pin set in analysis frames, as the searches use it.
struct PinContext {
  std::vector<int> next_pin;  // smallest pin > a (n + 1 when none)
  internal::Ends ends;        // narrowed by the first and last pin
  int n = 0;
  int last_max = 0;  // internal::LastSegmentMaxLength
  [[nodiscard]] bool Valid(int a, int c) const {
    return c <= next_pin[static_cast<size_t>(a)] && (c != n || c - a <= last_max);
  }
  [[nodiscard]] bool Start(int a) const { return a >= ends.start_lo && a <= ends.start_hi; }
  [[nodiscard]] bool End(int c) const { return c >= ends.end_lo && c <= ends.end_hi; }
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

// One row per frame of R values and R back pointers: F(c, j) (segment [c - L_j, c) the last so
// far) or W(a, j) (segment [a, a + L_j) the first of the rest).
struct Rows {
  int first = 0;  // frame of row 0
  int range = 0;
  std::vector<double> values;
  std::vector<std::uint8_t> back;
  void Reset(int from, int to, int r) {  // rows [from, to], every value +infinity
    first = from;
    range = r;
    const size_t size = static_cast<size_t>(std::max(0, to - from + 1)) * r;
    values.assign(size, kInf);
    back.assign(size, kTerminal);
  }
  [[nodiscard]] double* Value(int frame) {
    return values.data() + static_cast<size_t>(frame - first) * range;
  }
  [[nodiscard]] const double* Value(int frame) const {
    return values.data() + static_cast<size_t>(frame - first) * range;
  }
  [[nodiscard]] std::uint8_t* Back(int frame) {
    return back.data() + static_cast<size_t>(frame - first) * range;
  }
  [[nodiscard]] const std::uint8_t* Back(int frame) const {
    return back.data() + static_cast<size_t>(frame - first) * range;
  }
};

// One penalty's F or W as the tables keep it: every back pointer, but values only at checkpoints
// (F: the L_max rows up to each multiple of the spacing, W: the L_max rows from each multiple),
// which is all a query needs to recompute the values it reads (at most a spacing's rows away)
// exactly as the full pass computed them. Rows 0..n.
struct StoredRows {
  int spacing = 0;
  int range = 0;
  std::vector<std::uint8_t> back;  // (n + 1) x R
  std::vector<Rows> blocks;        // blocks[k - 1]: checkpoint k x spacing, values only
  [[nodiscard]] const std::uint8_t* Back(int frame) const {
    return back.data() + static_cast<size_t>(frame) * range;
  }
  [[nodiscard]] std::size_t Bytes() const {
    std::size_t bytes = back.size();
    for (const Rows& b : blocks) bytes += b.values.size() * sizeof(double);
    return bytes;
  }
};

// The stored form of complete rows 0..n (moved out of `full`); `forward`: F's checkpoints, else
// W's.
StoredRows Store(Rows&& full, int n, int spacing, int block, bool forward) {
  StoredRows s;
  s.spacing = spacing;
  s.range = full.range;
  for (int k = 1; k * spacing <= n; ++k) {
    const int c = k * spacing;
    const int lo = forward ? c - block + 1 : c, hi = forward ? c : std::min(n, c + block - 1);
    Rows r;
    r.first = lo;
    r.range = full.range;
    r.values.assign(full.Value(lo), full.Value(hi) + full.range);
    s.blocks.push_back(std::move(r));
  }
  s.back = std::move(full.back);
  full = {};
  return s;
}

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

// Penalised forward values F(c, j) = lambda + min(0 when c - L_j starts a path, min_i F(b, i) +
// d(b - L_i, b, c)) with b = c - L_j, for rows c in (from, to] of `out`; rows <= from come from
// `before` (unchanged there, see pin_edits.h). False when cancelled.
bool ForwardRows(const Data& d, const PinContext& pc, double lambda, int from, int to,
                 const Rows* before, Rows& out, const TaskContext& ctx) {
  const int lmin = d.min_length, lmax = d.max_length, range = lmax - lmin + 1;
  std::vector<double> best(static_cast<size_t>(range)), arg(static_cast<size_t>(range));
  const int b_first = std::max(0, from + 1 - lmax), b_last = to - lmin;
  for (int b = b_first; b <= b_last; ++b) {
    if ((b & 255) == 0) {
      ctx.Report(static_cast<double>(b - b_first) / (b_last - b_first + 1));
      if (ctx.Cancelled()) return false;
    }
    const double* u = b > from ? out.Value(b) : before->Value(b);
    if (!d.table.Has(b) || !internal::MinPlusRow(u, d.table.At(b), range, best.data(), arg.data()))
      std::fill(best.begin(), best.end(), kInf);
    const bool start = pc.Start(b);
    for (int j = 0; j < range; ++j) {
      const int c = b + lmin + j;
      if (c <= from) continue;
      if (c > to) break;
      if (!pc.Valid(b, c)) continue;
      const double via = best[static_cast<size_t>(j)];
      const bool first = start && !(via < 0.0);
      const double v = first ? 0.0 : via;
      if (v == kInf) continue;
      out.Value(c)[j] = v + lambda;
      out.Back(c)[j] = first ? kTerminal : static_cast<std::uint8_t>(arg[static_cast<size_t>(j)]);
    }
  }
  return true;
}

// Penalised backward values W(a, j) = lambda + min(0 when a + L_j ends a path, min_l d(a, c,
// c + L_l) + W(c, l)) with c = a + L_j, for rows a in [lo, until) of `out`; rows >= until come from
// `after` (nullptr when until > n). False when cancelled.
bool BackwardRows(const Data& d, const PinContext& pc, double lambda, int lo, int until,
                  const Rows* after, Rows& out, const TaskContext& ctx) {
  const int n = d.frame_count, lmin = d.min_length, lmax = d.max_length, range = lmax - lmin + 1;
  std::vector<double> best(static_cast<size_t>(range));
  std::vector<std::uint8_t> arg(static_cast<size_t>(range));
  const int c_first = std::min(n, until - 1 + lmax), c_last = lo + lmin;
  for (int c = c_first; c >= c_last; --c) {
    if ((c & 255) == 0) {
      ctx.Report(static_cast<double>(c_first - c) / (c_first - c_last + 1));
      if (ctx.Cancelled()) return false;
    }
    const double* w = c >= until ? after->Value(c) : out.Value(c);
    if (!d.table.Has(c) || !MinPlusColumn(w, d.table.At(c), range, best.data(), arg.data()))
      std::fill(best.begin(), best.end(), kInf);
    const bool end = pc.End(c);
    for (int j = 0; j < range; ++j) {
      const int a = c - lmin - j;
      if (a >= until) continue;
      if (a < lo) break;
      if (!pc.Valid(a, c)) continue;
      const double via = best[static_cast<size_t>(j)];
      const bool last = end && !(via < 0.0);
      const double v = last ? 0.0 : via;
      if (v == kInf) continue;
      out.Value(a)[j] = v + lambda;
      out.Back(a)[j] = last ? kTerminal : arg[static_cast<size_t>(j)];
    }
  }
  return true;
}

// Boundaries b_0..b_k of the path whose segment k is [c - L_j, c), through the F back pointers.
template <typename BackAt>
std::vector<int> TraceBack(int lmin, int c, int j, BackAt back_at) {
  std::vector<int> out{c};
  for (;;) {
    const int b = c - lmin - j;
    out.push_back(b);
    const std::uint8_t i = back_at(c)[j];
    if (i == kTerminal) break;
    c = b;
    j = i;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

// Appends the boundaries after a, the path going on with segment [a, a + L_j), through W.
void TraceForward(int lmin, int a, int j, const StoredRows& w, std::vector<int>& boundaries) {
  for (;;) {
    const int c = a + lmin + j;
    boundaries.push_back(c);
    const std::uint8_t l = w.Back(a)[j];
    if (l == kTerminal) return;
    a = c;
    j = l;
  }
}

// The best end state of complete F rows: a path, empty when none.
std::vector<int> BestPath(const Data& d, const PinContext& pc, const Rows& f) {
  const int range = f.range;
  double best = kInf;
  int best_c = -1, best_j = -1;
  for (int c = pc.ends.end_lo; c <= pc.ends.end_hi; ++c) {
    for (int j = 0; j < range; ++j) {
      if (f.Value(c)[j] < best) {
        best = f.Value(c)[j];
        best_c = c;
        best_j = j;
      }
    }
  }
  if (best_c < 0) return {};
  return TraceBack(d.min_length, best_c, best_j, [&](int c) { return f.Back(c); });
}

double PathEnergy(const Data& d, const std::vector<int>& b) {
  double energy = 0.0;
  for (size_t k = 1; k + 1 < b.size(); ++k) energy += d.table.Distance(b[k - 1], b[k], b[k + 1]);
  return energy;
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

// Checkpoints of the stored values every kCheckpointPeriods x L_max frames: a quarter of the rows'
// values kept, a query recomputes at most that many rows of F and of W.
constexpr int kCheckpointPeriods = 4;
// Penalties kept per period count, as fractions of the interval where the count wins under the base
// pins: the middle first, then near either end, which edits that shift the neighbouring hull
// edges towards the middle of the interval still leave inside it.
constexpr double kPenaltyFractions[] = {0.5, 0.1, 0.9};

// F and W for one penalty under the base pins.
struct Layer {
  double lambda = 0.0;
  StoredRows f, w;
};

}  // namespace

// The penalised values of one period count under the base pins (see pin_edits.h).
struct PinEditSolver::Tables {
  int q = 0;
  // layers[0]: the middle of the interval where q wins under the base pins (or, when no penalty
  // certifies q, the last chord of the hull walk); the others nearer its ends. Empty: no chord.
  std::vector<Layer> layers;
  double extreme = 0.0;        // a penalty that makes the fewest segments win (its negation: most)
  SearchResult base;           // optimum under the base pins
  std::vector<int> base_pins;  // analysis frames, sorted
  bool stale = true;           // unusable (never built, or an update was interrupted)

  [[nodiscard]] std::size_t Bytes() const {
    std::size_t bytes = 0;
    for (const Layer& l : layers) bytes += l.f.Bytes() + l.w.Bytes();
    return bytes;
  }
};

namespace {

using Tables = PinEditSolver::Tables;

struct PenalisedPath {
  int count = -1;  // segments; -1: no path
  double energy = 0.0;
  std::vector<int> boundaries;
};

// Complete F rows for lambda under `pc` and the best path. Error "cancelled".
Result<PenalisedPath> FullForward(const Data& d, const PinContext& pc, double lambda, Rows& f,
                                  const TaskContext& ctx) {
  const int range = d.max_length - d.min_length + 1;
  f.Reset(0, d.frame_count, range);
  if (!ForwardRows(d, pc, lambda, -1, d.frame_count, nullptr, f, ctx)) return CancelledError();
  PenalisedPath path;
  path.boundaries = BestPath(d, pc, f);
  if (path.boundaries.empty()) return path;
  path.count = static_cast<int>(path.boundaries.size()) - 1;
  path.energy = PathEnergy(d, path.boundaries);
  return path;
}

// The penalty beyond every possible energy that RebuildTables starts its walk from.
double ExtremePenalty(const Data& d) {
  float largest = 0.0f;
  for (const float v : d.table.values) {
    if (std::isfinite(v)) largest = std::max(largest, v);
  }
  return (static_cast<double>(largest) + 1.0) * 4.0 *
         (d.frame_count / std::max(1, d.min_length) + 2);
}

// Rebuilds t for `pins` (analysis frames): the interval of penalties whose penalised optimum has q
// segments (each then the exact q-optimum, certified), found by walking the lower convex hull of
// E(count) as internal::FullSearch does, and the tables of the penalties kPenaltyFractions of the
// way along it. When no penalty certifies q (q is not a hull vertex, or the fewest or most segments
// possible), the base optimum comes from the full search and the tables keep the last chord's
// penalty, which later pin sets may certify.
Status RebuildTables(const Data& d, const std::vector<int>& pins, Tables& t,
                     const TaskContext& ctx) {
  const PinContext pc = MakePinContext(d, pins);
  const int n = d.frame_count;
  const int range = d.max_length - d.min_length + 1;
  const int spacing = kCheckpointPeriods * d.max_length;
  t.base = {};
  t.layers.clear();
  t.extreme = ExtremePenalty(d);
  const double extreme = t.extreme;
  std::optional<double> lambda;
  bool certified = false;
  PenalisedPath low, high, path;
  // Progress: the walk's passes (their number is not known) to 0.6, the kept penalties' passes to
  // 0.8, a full search to 1.
  int passes = 0;
  const auto pass = [&]() {
    ++passes;
    return ctx.Sub(0.6 * (passes - 1) / passes, 0.6 * passes / (passes + 1));
  };
  Rows scratch;
  Result<PenalisedPath> r = FullForward(d, pc, extreme, scratch, pass());
  if (!r) return r.error();
  low = std::move(r).value();
  r = FullForward(d, pc, -extreme, scratch, pass());
  if (!r) return r.error();
  high = std::move(r).value();
  const bool inside = low.count >= 0 && low.count < t.q && high.count > t.q;
  for (int iteration = 0; inside && iteration < 64; ++iteration) {
    const double chord = (low.energy - high.energy) / (high.count - low.count);
    lambda = chord;
    r = FullForward(d, pc, chord, scratch, pass());
    if (!r) return r.error();
    path = std::move(r).value();
    if (path.count == t.q) {
      certified = true;
      break;
    }
    const double line = low.energy + chord * low.count;
    const double value = path.energy + chord * path.count;
    const double slack =
        1e-12 * (std::abs(line) + std::abs(low.energy) + std::abs(high.energy) + 1.0);
    PenalisedPath& replaced = path.count < t.q ? low : high;
    if (path.count < 0 || value >= line - slack ||
        (path.count == replaced.count && path.energy >= replaced.energy - slack)) {
      break;  // q on a hull edge or above the hull
    }
    replaced = std::move(path);
  }
  std::vector<double> kept;  // penalties whose tables are kept, layers[0] first
  if (certified) {
    // q wins for every lambda between the slopes of the hull edges on either side of it. Walk each
    // side to the hull vertex next to q, then keep penalties along that interval: its middle keeps
    // q winning under the largest changes of the pins, the others catch edits that move an edge
    // of the interval past the middle.
    const auto slope = [&](const PenalisedPath& a, const PenalisedPath& c) {
      return (a.energy - c.energy) / (c.count - a.count);
    };
    for (PenalisedPath* side : {&low, &high}) {
      for (int iteration = 0; iteration < 32; ++iteration) {
        const bool left = side == &low;
        const double at = left ? slope(*side, path) : slope(path, *side);
        r = FullForward(d, pc, at, scratch, pass());
        if (!r) return r.error();
        PenalisedPath next = std::move(r).value();
        const double line = path.energy + at * path.count;
        const double slack = 1e-12 * (std::abs(line) + 1.0);
        const bool between = left ? next.count > side->count && next.count < t.q
                                  : next.count < side->count && next.count > t.q;
        if (!between || next.energy + at * next.count >= line - slack) break;
        *side = std::move(next);
      }
    }
    const double lower = slope(path, high), upper = slope(low, path);
    for (const double fraction : kPenaltyFractions)
      kept.push_back(lower + fraction * (upper - lower));
  }
  if (lambda) kept.push_back(*lambda);  // the chord: used only when no other penalty is kept
  for (size_t i = 0; i < kept.size(); ++i) {
    const bool chord = i + 1 == kept.size();
    if (chord && !t.layers.empty()) break;
    const TaskContext sub = ctx.Sub(0.6 + 0.2 * i / kept.size(), 0.6 + 0.2 * (i + 1) / kept.size());
    r = FullForward(d, pc, kept[i], scratch, sub.Sub(0.0, 0.5));
    if (!r) return r.error();
    // A penalty of the interval that does not give q (a tie at its end, rounding) certifies
    // nothing.
    if (certified && r->count != t.q) continue;
    if (certified && t.layers.empty()) path = std::move(r).value();  // the base optimum
    Layer layer;
    layer.lambda = kept[i];
    Rows w;
    w.Reset(0, n, range);
    if (!BackwardRows(d, pc, kept[i], 0, n + 1, nullptr, w, sub.Sub(0.5, 1.0)))
      return CancelledError();
    layer.f = Store(std::move(scratch), n, spacing, d.max_length, true);
    layer.w = Store(std::move(w), n, spacing, d.max_length, false);
    t.layers.push_back(std::move(layer));
  }
  if (certified) {
    t.base.feasible = true;
    t.base.boundaries = std::move(path.boundaries);
    t.base.energy = path.energy;
  } else {
    Result<SearchResult> full = internal::FullSearch(d, t.q, pins, ctx.Sub(0.8, 1.0));
    if (!full) return full.error();
    t.base = std::move(full).value();
  }
  ctx.Report(1.0);
  return Status::Ok();
}

// The penalised optimum for `layer`'s penalty under the pins of `pc`, which differ from the tables'
// base only in [x, y]: F recomputed from the last checkpoint at or before x to a window of L_max
// frames after y that every admissible path crosses at an inner boundary, joined there with W
// (recomputed in the window from the next checkpoint after it); with no room for the window, F to
// the clip end. Its boundaries (the exact optimum for its own number of segments, whichever that
// is), nullopt when there is none or the query was cancelled.
std::optional<std::vector<int>> Query(const Data& d, const Layer& layer, const PinContext& pc,
                                      int x, int y, const TaskContext& ctx, bool& cancelled) {
  const int n = d.frame_count, lmin = d.min_length, lmax = d.max_length, range = lmax - lmin + 1;
  if (pc.ends.start_lo > pc.ends.start_hi || pc.ends.end_lo > pc.ends.end_hi) return std::nullopt;
  const int z = std::max({y, pc.ends.start_hi + 1, x + 1});
  const bool window = z + lmax - 1 <= pc.ends.end_lo - 1;
  const int to = window ? z + lmax - 1 : n;
  // Without the window every end row is recomputed, so F starts before the first of them too.
  const int s = layer.f.spacing;
  const int limit = window ? x : std::min(x, pc.ends.end_lo - 1);
  const int checkpoint = limit >= s ? limit / s : 0;
  const int from = checkpoint > 0 ? checkpoint * s : -1;
  Rows f;
  f.Reset(from + 1, to, range);
  const Rows* before =
      checkpoint > 0 ? &layer.f.blocks[static_cast<size_t>(checkpoint - 1)] : nullptr;
  if (!ForwardRows(d, pc, layer.lambda, from, to, before, f, ctx)) {
    cancelled = true;
    return std::nullopt;
  }
  const auto back_at = [&](int c) { return c > from ? f.Back(c) : layer.f.Back(c); };
  std::vector<int> boundaries;
  if (!window) {
    double best = kInf;
    int best_c = -1, best_j = -1;
    for (int c = pc.ends.end_lo; c <= pc.ends.end_hi; ++c) {
      const double* row = f.Value(c);
      for (int j = 0; j < range; ++j) {
        if (row[j] < best) {
          best = row[j];
          best_c = c;
          best_j = j;
        }
      }
    }
    if (best_c < 0) return std::nullopt;
    return TraceBack(lmin, best_c, best_j, back_at);
  }
  // W of the window's rows [z, to] (the base's, as every row >= y), from the first checkpoint
  // after them or, past the last one, from the clip end.
  const int next = to / s + 1;
  const bool stored = next * s <= n;
  const int until = stored ? next * s : n + 1;
  Rows w;
  w.Reset(z, until - 1, range);
  const Rows* after = stored ? &layer.w.blocks[static_cast<size_t>(next - 1)] : nullptr;
  if (!BackwardRows(d, pc, layer.lambda, z, until, after, w, ctx)) {
    cancelled = true;
    return std::nullopt;
  }
  std::vector<double> best_row(static_cast<size_t>(range)), arg_row(static_cast<size_t>(range));
  double best = kInf;
  int best_b = -1, best_i = -1, best_j = -1;
  for (int b = z; b <= to; ++b) {
    if (!d.table.Has(b)) continue;
    if (!internal::MinPlusRow(f.Value(b), d.table.At(b), range, best_row.data(), arg_row.data()))
      continue;
    const double* wb = w.Value(b);
    for (int j = 0; j < range; ++j) {
      const double v = best_row[static_cast<size_t>(j)] + wb[j];
      if (v < best) {
        best = v;
        best_b = b;
        best_i = static_cast<int>(arg_row[static_cast<size_t>(j)]);
        best_j = j;
      }
    }
  }
  if (best_b < 0) return std::nullopt;
  boundaries = TraceBack(lmin, best_b, best_i, back_at);
  TraceForward(lmin, best_b, best_j, layer.w, boundaries);
  return boundaries;
}

// Passes a walk may take before the full search decides.
constexpr int kMaxWalkPasses = 8;

// The hull walk of internal::FullSearch for q under the pins of `pc`, over the whole take, started
// from the optima in `found` with the nearest counts on either side of q (probed where there is
// none, from the penalties `lambdas` of q's tables). Every pass's optimum is appended to `found`.
// True when one has q segments (the exact q-optimum); false when q is on a hull edge, above the
// hull or at an end of the possible counts, or after kMaxWalkPasses passes. Error "cancelled".
Result<bool> Walk(const Data& d, const PinContext& pc, int q, double extreme,
                  std::vector<double> lambdas, std::vector<PenalisedPath>& found, Rows& scratch,
                  const TaskContext& ctx) {
  std::sort(lambdas.begin(), lambdas.end());
  std::optional<PenalisedPath> low, high;
  for (const PenalisedPath& p : found) {
    if (p.count < q &&
        (!low || p.count > low->count || (p.count == low->count && p.energy < low->energy)))
      low = p;
    if (p.count > q &&
        (!high || p.count < high->count || (p.count == high->count && p.energy < high->energy)))
      high = p;
  }
  int passes = 0;
  const auto run = [&](double lambda) {
    ++passes;
    return FullForward(d, pc, lambda, scratch,
                       ctx.Sub(static_cast<double>(passes - 1) / kMaxWalkPasses,
                               static_cast<double>(passes) / kMaxWalkPasses));
  };
  // A missing side is probed first beyond the table's penalties (by their spread, then twice it):
  // the hull points there are near q, so the chords close in within a pass or two. Then the extreme
  // penalty, which fixes the fewest (most) segments but minimises the energy among them only to its
  // rounding: a bracket, never an answer.
  for (const bool fewest : {true, false}) {
    std::optional<PenalisedPath>& side = fewest ? low : high;
    for (int probe = 0; !side && probe < 3 && passes < kMaxWalkPasses; ++probe) {
      const bool last = probe == 2 || lambdas.size() < 2;
      const double spread =
          lambdas.empty() ? 0.0 : (lambdas.back() - lambdas.front()) * (1 << probe);
      const double lambda = last ? (fewest ? extreme : -extreme)
                                 : (fewest ? lambdas.back() + spread : lambdas.front() - spread);
      Result<PenalisedPath> r = run(lambda);
      if (!r) return r.error();
      if (r->count < 0) return false;
      if (fewest ? r->count < q : r->count > q) {
        if (!last) found.push_back(*r);
        side = std::move(r).value();
      } else if (last) {
        return false;  // q is the fewest (most) segments possible, or beyond
      } else if (r->count == q) {
        found.push_back(*r);
        return true;
      }
      if (last) break;
    }
    if (!side) return false;
  }
  while (passes < kMaxWalkPasses) {
    const double lambda = (low->energy - high->energy) / (high->count - low->count);
    const double line = low->energy + lambda * low->count;
    Result<PenalisedPath> r = run(lambda);
    if (!r) return r.error();
    if (r->count < 0) return false;
    found.push_back(*r);
    if (r->count == q) return true;
    const double value = r->energy + lambda * r->count;
    const double slack =
        1e-12 * (std::abs(line) + std::abs(low->energy) + std::abs(high->energy) + 1.0);
    std::optional<PenalisedPath>& replaced = r->count < q ? low : high;
    if (value >= line - slack ||
        (r->count == replaced->count && r->energy >= replaced->energy - slack)) {
      return false;  // q on a hull edge or above the hull
    }
    replaced = std::move(r).value();
  }
  return false;
}

}  // namespace

Status PinEditSettings::Validate() const {
  if (periods && *periods < 2)
    return MakeError("the period count must be at least 2, got " + std::to_string(*periods));
  return Status::Ok();
}

Result<PinEditSolver> PinEditSolver::Build(const SegmentationProblem& problem,
                                           const std::vector<int>& base_pins,
                                           const PinEditSettings& settings,
                                           const TaskContext& ctx) {
  if (Status s = settings.Validate(); !s) return s.error();
  const Data& d = *problem.data_;
  // Out of memory (the tables) is an answer, not a crash.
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
    for (int q : solver.periods_) {
      auto tables = std::make_shared<Tables>();
      tables->q = q;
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
  for (size_t i = 0; i < tables_.size(); ++i) {
    Tables& t = *tables_[i];
    int x = 0, y = d.frame_count + 1;
    if (!t.stale) ChangedSpan(t.base_pins, *pins, x, y);
    if (x > y) continue;
    if (ctx.Cancelled()) return CancelledError();  // between tables: nothing is left half-done
    const TaskContext sub = ctx.Sub(static_cast<double>(i) / tables_.size(),
                                    static_cast<double>(i + 1) / tables_.size());
    // Rebuilt, not moved: the walk re-centres lambda for the new pins.
    t.stale = true;
    if (Status s = RebuildTables(d, *pins, t, sub); !s) return s;
    t.base_pins = *pins;
    t.stale = false;
  }
  base_clip_pins_ = clip_pins;
  ctx.Report(1.0);
  return Status::Ok();
}

Result<Segmentation> PinEditSolver::Solve(const std::vector<int>& pinned_frames,
                                          const TaskContext& ctx, PinEditStats* stats) const {
  try {
    return SolveUnchecked(pinned_frames, ctx, stats);
  } catch (const std::bad_alloc&) {
    return internal::OutOfMemoryError(problem_.data_->clip_frame_count);
  }
}

Result<Segmentation> PinEditSolver::SolveUnchecked(const std::vector<int>& pinned_frames,
                                                   const TaskContext& ctx,
                                                   PinEditStats* stats) const {
  PinEditStats counted;
  const Data& d = *problem_.data_;
  std::vector<int> clip_pins;
  Result<std::vector<int>> pins = internal::AnalysisPins(d, pinned_frames, clip_pins);
  if (!pins) return pins.error();
  if (Status s = internal::CheckPins(d, periods_, clip_pins); !s) return s.error();
  const PinRule rule = internal::RuleOf(d, periods_);
  const PinContext pc = MakePinContext(d, *pins);
  // Every penalised optimum found under the new pins, whatever its count: the one with q segments
  // is the exact q-optimum, so a count that its own middle penalty no longer certifies may be
  // answered by another penalty of its tables, by a neighbouring count's tables, or by a few
  // passes over the take that start from the hull points found so far.
  std::vector<PenalisedPath> found;
  const auto add = [&](std::vector<int> boundaries) -> const PenalisedPath& {
    PenalisedPath path;
    path.count = static_cast<int>(boundaries.size()) - 1;
    path.energy = PathEnergy(d, boundaries);
    path.boundaries = std::move(boundaries);
    found.push_back(std::move(path));
    return found.back();
  };
  const auto has_count = [&](int q) {
    return std::any_of(found.begin(), found.end(),
                       [&](const PenalisedPath& p) { return p.count == q; });
  };
  std::vector<char> unchanged(tables_.size(), 0), needed(tables_.size(), 0);
  std::vector<int> span_x(tables_.size(), 0), span_y(tables_.size(), 0);
  std::vector<int> middle_count(tables_.size(), -1);
  for (size_t i = 0; i < tables_.size(); ++i) {
    const Tables& t = *tables_[i];
    needed[i] = PinsFeasible(rule, *pins, t.q) ? 1 : 0;
    if (t.stale) continue;
    ChangedSpan(t.base_pins, *pins, span_x[i], span_y[i]);
    unchanged[i] = span_x[i] > span_y[i] ? 1 : 0;
    if (unchanged[i] || t.layers.empty()) continue;
    bool cancelled = false;
    std::optional<std::vector<int>> path =
        Query(d, t.layers[0], pc, span_x[i], span_y[i], ctx, cancelled);
    if (cancelled) return CancelledError();
    if (path) middle_count[i] = add(std::move(*path)).count;
  }
  // Counts their middle penalty missed: the table's other penalties on the side the count moved to
  // (a larger penalty when the optimum had more segments than q), nearest first.
  for (size_t i = 0; i < tables_.size(); ++i) {
    const Tables& t = *tables_[i];
    if (!needed[i] || unchanged[i] || middle_count[i] < 0 || has_count(t.q)) continue;
    ++counted.moved;
    const bool more = middle_count[i] > t.q;
    std::vector<const Layer*> side;
    for (size_t l = 1; l < t.layers.size(); ++l) {
      if ((t.layers[l].lambda > t.layers[0].lambda) == more) side.push_back(&t.layers[l]);
    }
    std::sort(side.begin(), side.end(), [&](const Layer* a, const Layer* b) {
      return std::abs(a->lambda - t.layers[0].lambda) < std::abs(b->lambda - t.layers[0].lambda);
    });
    for (const Layer* layer : side) {
      bool cancelled = false;
      std::optional<std::vector<int>> path =
          Query(d, *layer, pc, span_x[i], span_y[i], ctx, cancelled);
      if (cancelled) return CancelledError();
      if (!path) break;
      const int count = add(std::move(*path)).count;
      if (count == t.q || (count > t.q) != more) break;  // found, or past q
    }
  }
  std::vector<SearchResult> results;
  Rows scratch;
  for (size_t i = 0; i < tables_.size(); ++i) {
    const Tables& t = *tables_[i];
    if (!needed[i]) {
      results.emplace_back();  // the rule's verdict: no search
      continue;
    }
    if (unchanged[i]) {
      results.push_back(t.base);
      ++counted.local;
      continue;
    }
    const TaskContext sub = ctx.Sub(static_cast<double>(i) / tables_.size(),
                                    static_cast<double>(i + 1) / tables_.size());
    const auto certified = [&]() -> const PenalisedPath* {
      for (const PenalisedPath& p : found) {
        if (p.count == t.q) return &p;
      }
      return nullptr;
    };
    const PenalisedPath* answer = certified();
    if (answer != nullptr) {
      ++counted.local;
    } else if (!t.stale) {
      // The hull walk of the full search, over the whole take under the new pins, but from the
      // nearest hull points on either side of q that the tables gave (a pass with the extreme
      // penalty where they gave none, as after a base no penalty certified): usually one pass.
      std::vector<double> lambdas;
      for (const Layer& layer : t.layers) lambdas.push_back(layer.lambda);
      Result<bool> walked = Walk(d, pc, t.q, t.extreme, std::move(lambdas), found, scratch, sub);
      if (!walked) return walked.error();
      if (*walked) {
        answer = certified();
        ++counted.walked;
      }
    }
    if (answer != nullptr) {
      SearchResult r;
      r.feasible = true;
      r.certified_by_penalty = true;
      r.boundaries = answer->boundaries;
      results.push_back(std::move(r));
      continue;
    }
    Result<SearchResult> r = internal::FullSearch(d, t.q, *pins, sub);
    if (!r) return r.error();
    results.push_back(std::move(r).value());
    ++counted.full;
  }
  if (stats != nullptr) *stats = counted;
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
