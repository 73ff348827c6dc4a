// Exact re-solves after pin edits (adding, moving, dragging or removing pinned boundaries) in
// milliseconds, for the editor.
//
// The search of SegmentationProblem::Solve is a shortest path over states (k, b_k, length of
// segment k). PinEditSolver keeps, for every period count it covers, the forward values F_k(b, i)
// (best energy of segments 1..k with segment k = [b - L_i, b)) and the backward values W_k(b, j)
// (best energy of the pairs after boundary k with segment k + 1 = [b, b + L_j)) of the optimum
// under a base pin set P, with one back pointer per state. For another pin set P' whose pins differ
// from P only inside [x, y], F under P' equals F under P at every b <= x and W under P' equals W
// under P at every b >= y (no path there can see the changed pins). A solve therefore recomputes F
// only from a checkpoint before x to a checkpoint after y and combines it with the stored W over
// L_max consecutive frames, which every admissible boundary set crosses:
//   E*(P') = min over b in the window, k, i, j of F'_k(b, i) + d(b - L_i, b, b + L_j) + W_k(b, j).
// That is the same minimum as the full search (not an approximation); its cost grows with y - x
// plus about two checkpoint spacings, not with the clip length. Values are kept only on
// checkpoint strips (L_max frames every `checkpoint_spacing` L_max frames) to bound memory; back
// pointers are kept for every state.
//
// Typical editor use (one solver per take, kept next to its SegmentationProblem): Build once per
// take after the table (or lazily on the first pin edit); Solve for every edit and every drag
// position (the base stays the pin set at drag start, so a drag never rebases); after a committed
// edit, Rebase on the new pins when idle so the next edit is local again. Solve and Rebase must not
// run at the same time (one worker thread). 10-minute take at 30 fps (18,039 frames, 300 periods,
// default spacing): tables 84 MB for one period count, 251 MB for three; Build 0.8 s / 2.6 s CPU,
// Rebase 0.3 s / 1.2 s, Solve for one edit 8 ms / 23 ms (bench/bench_segmentation.cpp).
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
  // SegmentationProblem::Solve(pins). A value: only that count (about a third of the memory), like
  // SegmentationProblem::Solve(pins, periods).
  std::optional<int> periods;
  // Forward/backward values are kept on strips of L_max frames every checkpoint_spacing * L_max
  // frames (>= 1; 1 keeps every frame). Larger: less memory, slower solves.
  int checkpoint_spacing = 4;

  [[nodiscard]] Status Validate() const;
};

class PinEditSolver {
 public:
  PinEditSolver(const PinEditSolver&) = delete;  // Rebase changes the tables in place
  PinEditSolver& operator=(const PinEditSolver&) = delete;
  PinEditSolver(PinEditSolver&&) noexcept = default;
  PinEditSolver& operator=(PinEditSolver&&) noexcept = default;
  ~PinEditSolver() = default;

  // Tables for `base_pins` (clip frames, any order). Costs about two full searches per period count
  // (progress reported, cancellable). Errors: invalid settings, a pin outside the clip, a period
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
                                           const TaskContext& ctx = {}) const;

  // Moves the base to `pins`, so later solves near them are fast; costs about one full search per
  // period count (less when the pins change near an end). Each period count's tables move on their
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
                                                    const TaskContext& ctx) const;
  SegmentationProblem problem_;
  PinEditSettings settings_;
  std::vector<int> periods_;
  std::vector<int> base_clip_pins_;              // pins of the last Rebase that completed
  std::vector<std::shared_ptr<Tables>> tables_;  // one per entry of periods_
};

}  // namespace choros
