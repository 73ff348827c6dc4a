// SegmentationCache: the editor's per-take segmentation state between recomputes, so a pin edit
// re-solves in milliseconds instead of rebuilding the distance table.
//
// One entry per take (keyed by the take's shared_ptr<const Clip>, which the entry holds): the
// settings other than the pins, the SegmentationProblem built from them, the last pins with their
// result, and a PinEditSolver once background work has built it. Segment() answers
//   - from the last result when the pins did not change,
//   - with PinEditSolver::Solve when the solver is ready (7-25 ms on a 10-minute take),
//   - else with SegmentationProblem::Solve (the search only),
//   - else (new take, or a setting other than the pins changed) by building the problem again.
// Every path returns exactly what SegmentClip(*take, settings) returns (same boundaries, energy,
// candidates; energies are always recomputed from the boundaries by the same code).
//
// RunIdleStep() is the background half: it builds a take's solver on its latest pins or rebases
// the solver onto them, cancellable at any point (a cancelled Build leaves no solver, a cancelled
// Rebase leaves a solver that is still exact; either is retried by a later step).
//
// Threading: not thread-safe. The editor keeps one cache per PipelineWorker and touches it only on
// the worker thread, which runs one job at a time, so Solve and Rebase never overlap.
// Memory: Retain() drops the entries of takes that are gone; solvers beyond `max_solver_bytes` are
// dropped least recently edited first (their take keeps the problem and is fast again after its
// next pin edit).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/analysis/pin_edits.h"
#include "core/analysis/segmentation.h"
#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"

namespace choros {

// True when `a` and `b` build the same SegmentationProblem: every field equal except
// pinned_frames (compared with the settings' operator==, nested settings included).
bool SameProblemSettings(const SegmentationSettings& a, const SegmentationSettings& b);

class SegmentationCache {
 public:
  struct Options {
    // Solver memory kept over all takes (a 10-minute take at 30 fps needs ~250 MB for the
    // p-1/p/p+1 rule). The most recently edited take always keeps its solver.
    std::size_t max_solver_bytes = std::size_t{1} << 30;
    // Build solvers in the background at all (false: every pin edit runs the full search).
    bool build_solvers = true;
  };

  // How each Segment() call was answered, and what background work completed (for tests and
  // diagnostics).
  struct Counters {
    int problem_builds = 0;   // distance table built (new take or changed settings)
    int problem_solves = 0;   // SegmentationProblem::Solve on a cached problem
    int solver_solves = 0;    // PinEditSolver::Solve
    int reused_results = 0;   // same pins as the last call: the last result returned
    int solver_builds = 0;    // completed PinEditSolver::Build
    int rebases = 0;          // completed PinEditSolver::Rebase
    int cancelled_steps = 0;  // idle steps that observed cancellation
    int failed_steps = 0;     // idle steps that failed for another reason (not retried)
  };

  SegmentationCache();
  explicit SegmentationCache(Options options);

  // Exactly SegmentClip(*take, settings, task); settings.pinned_frames are the pins. Progress as
  // SegmentClip's (building the problem 0..0.9, search 0.9..1). Errors: SegmentClip's (cancelled
  // included). A failed or cancelled build caches nothing; a failed solve keeps the problem.
  // `take` must not be null.
  Result<Segmentation> Segment(const std::shared_ptr<const Clip>& take,
                               const SegmentationSettings& settings, const TaskContext& task = {});

  // Forgets every take that is not in `takes` (their problems and solvers are freed).
  void Retain(const std::vector<std::shared_ptr<const Clip>>& takes);
  void Clear();

  // Whether RunIdleStep has something to do.
  [[nodiscard]] bool has_idle_work() const;
  // Builds the solver of the most recently edited take that lacks one, or rebases a solver onto
  // its take's latest pins. Ok when the step completed or failed for good (that take then stays on
  // the full search until its pins or settings change); CancelledError when `task` was cancelled.
  Status RunIdleStep(const TaskContext& task = {});

  [[nodiscard]] bool has_entry(const Clip* take) const;
  // The take's solver exists and is based on its latest pins (the next edit is local).
  [[nodiscard]] bool solver_ready(const Clip* take) const;
  [[nodiscard]] std::size_t entry_count() const { return entries_.size(); }
  [[nodiscard]] std::size_t solver_bytes() const;  // tables of every solver held
  [[nodiscard]] const Counters& counters() const { return counters_; }

 private:
  struct Entry {
    std::shared_ptr<const Clip> take;
    SegmentationSettings settings;  // pinned_frames cleared
    SegmentationProblem problem;
    std::optional<PinEditSolver> solver;
    std::vector<int> last_pins;  // as given to the last successful Segment
    std::optional<Segmentation> last_result;
    std::uint64_t last_edit = 0;  // edit clock when the pins last changed (or the entry was made)
    bool wants_solver = true;     // false after a failed build or an eviction, until the next edit
    bool rebase_failed = false;   // Rebase onto last_pins failed for good
  };

  Entry* Find(const Clip* take);
  const Entry* Find(const Clip* take) const;
  [[nodiscard]] bool NeedsIdleWork(const Entry& entry) const;
  void EvictSolvers(const Entry& keep);

  Options options_;
  std::vector<Entry> entries_;
  std::uint64_t edit_clock_ = 0;
  Counters counters_;
};

}  // namespace choros
