// Exact re-solves after pin edits (adding, moving, dragging or removing pinned boundaries) in
// milliseconds, for the editor, in memory linear in the take's length.
//
// The layered search of SegmentationProblem::Solve has states (k, b_k, length of segment k): about
// p x 0.2 n x R of them, so any table over them grows with the square of the take. PinEditSolver
// drops k the way the penalised search of segmentation_search.cpp does: for a penalty lambda per
// segment it keeps, for every frame b and length index j, the forward value F(b, j) (least E +
// lambda x segments of a path from a start whose last segment is [b - L_j, b)) and the backward
// value W(b, j) (the same for the rest of a path that goes on with [b, b + L_j)), each with one
// back pointer. A path minimising E + lambda x segments
// that has exactly q segments minimises E among all q-segment paths, so when the penalised
// optimum has q segments it is the exact answer, certified. Build finds, per period count q, a
// lambda that certifies q under the base pins by walking the lower convex hull of E(count) (as
// internal::FullSearch does).
//
// For another pin set P' whose pins differ from the base only inside [x, y], F under P' equals the
// stored F at every b <= x and W under P' equals the stored W at every b >= y (no path there sees
// the changed pins). A solve recomputes F only from x to a window of L_max frames after y, which
// every admissible boundary set crosses at an inner boundary, and joins it with the stored W:
//   min over b in the window, i, j of F'(b, i) + d(b - L_i, b, b + L_j) + W(b, j),
// the penalised optimum under P' in time proportional to y - x + L_max. The tables keep every back
// pointer but the values only at checkpoints every 4 L_max frames (L_max rows each), from which a
// solve recomputes the rows it reads: (n + 1) x R x about 6 bytes per penalty.
//
// When the optimum has q segments it is the answer. An edit can move q off the penalty (the hull
// edges next to q move past it), so each count keeps three penalties: the middle of the interval
// where q wins under the base pins, and near either end of it. A solve tries the middle one, then
// the others on the side the count moved to; an optimum with q segments from any count's tables
// answers q. When none has, the hull walk of the full search runs over the whole take under P',
// started from the nearest counts those optima gave on either side of q (a side they did not give
// is probed beyond q's penalties; one or two passes of O(n R^2), a few percent of the full search
// on a 10-minute take), and when q is not a hull vertex under P' (or the walk takes more than 8
// passes) the full search for that count decides (exact, slower). PinEditStats counts each way.
//
// Typical editor use (one solver per take, kept next to its SegmentationProblem): Build once per
// take after the table (or lazily on the first pin edit); Solve for every edit and every drag
// position (the base stays the pin set at drag start, so a drag never rebases); after a committed
// edit, Rebase on the new pins when idle so the next edit is local again. Solve and Rebase must not
// run at the same time (one worker thread). Figures: bench/bench_pin_edits.cpp and the README.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "core/analysis/segmentation.h"
#include "core/base/result.h"
#include "core/base/task.h"

namespace choros {

struct PinEditSettings {
  // nullopt: every candidate period count of the problem, and Solve re-runs the p-1/p/p+1 rule like
  // SegmentationProblem::Solve(pins). A value: only that count (a third of the memory), like
  // SegmentationProblem::Solve(pins, periods).
  std::optional<int> periods;

  [[nodiscard]] Status Validate() const;
};

// How a Solve answered, per period count searched.
struct PinEditStats {
  int local = 0;   // from the tables (a certified penalised optimum, or the unchanged base)
  int walked = 0;  // by penalised passes over the take, started from the tables' optima
  int full = 0;    // by the full search (no certificate for these pins, or a stale table)
  int moved = 0;   // counts the edit moved off their middle penalty (answered by any of the three)
};

class PinEditSolver {
 public:
  PinEditSolver(const PinEditSolver&) = delete;  // Rebase changes the tables in place
  PinEditSolver& operator=(const PinEditSolver&) = delete;
  PinEditSolver(PinEditSolver&&) noexcept = default;
  PinEditSolver& operator=(PinEditSolver&&) noexcept = default;
  ~PinEditSolver() = default;

  // Tables for `base_pins` (clip frames, any order). Costs a few penalised passes (O(n R^2) each)
  // per period count, plus a full search for a count no penalty certifies (progress reported,
  // cancellable). Errors: invalid settings, a pin outside the clip, a period
  // override that does not fit, "cancelled", out of memory (SegmentationProblem's message, also
  // when a worker thread's allocation fails). Infeasible base pins are allowed (they just give no
  // base optimum).
  static Result<PinEditSolver> Build(const SegmentationProblem& problem,
                                     const std::vector<int>& base_pins,
                                     const PinEditSettings& settings = {},
                                     const TaskContext& ctx = {});

  // Exactly the result of problem().Solve(pins, settings.periods) (same energy; the same boundaries
  // unless several boundary sets tie). Thread-safe against other Solve calls, not against Rebase.
  // Errors: as SegmentationProblem::Solve.
  [[nodiscard]] Result<Segmentation> Solve(const std::vector<int>& pins,
                                           const TaskContext& ctx = {},
                                           PinEditStats* stats = nullptr) const;

  // Moves the base to `pins`, so later solves near them are fast (and lambda is re-centred for
  // them); costs a Build's work for every period count, none when the pins are the base's. Each
  // period count's tables move on their
  // own: a cancellation between them leaves every table consistent (some on the old base), one
  // during a table's update marks that table stale, and Solve then runs the full search for that
  // period count until a later Rebase rebuilds it; running out of memory does the same (and is
  // the error returned).
  Status Rebase(const std::vector<int>& pins, const TaskContext& ctx = {});

  [[nodiscard]] const SegmentationProblem& problem() const;
  [[nodiscard]] const std::vector<int>& base_pins() const;  // clip frames, sorted
  [[nodiscard]] bool stale() const;  // some table is stale or on an older base than base_pins()
  [[nodiscard]] const std::vector<int>& periods() const;  // period counts covered
  [[nodiscard]] std::size_t table_bytes() const;          // memory held by the DP tables

  struct Tables;  // implementation detail (pin_edits.cpp)

 private:
  PinEditSolver() = default;
  Status RebaseUnchecked(const std::vector<int>& pins, const TaskContext& ctx);
  [[nodiscard]] Result<Segmentation> SolveUnchecked(const std::vector<int>& pins,
                                                    const TaskContext& ctx,
                                                    PinEditStats* stats) const;
  SegmentationProblem problem_;
  PinEditSettings settings_;
  std::vector<int> periods_;
  std::vector<int> base_clip_pins_;              // pins of the last Rebase that completed
  std::vector<std::shared_ptr<Tables>> tables_;  // one per entry of periods_
};

}  // namespace choros
