// Pin edits as the editor makes them: one drag after another on a 10-minute take, each position one
// PinEditSolver::Solve against the base at drag start, against the full search of the same
// positions measured in the same run. Target: the worst position within about 0.15 of a full
// search and the mean within about 0.05 (the quadratic tables' figures: 34 and 22.8 ms against a
// full search of about 0.44 s), in memory linear in the take (BM_PinEditsLongTake asserts it).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "bench/cpu_time.h"
#include "bench/synthetic_take.h"
#include "core/analysis/pin_edits.h"
#include "core/analysis/segmentation.h"

namespace choros {
namespace {

// The drags on the unpinned optimum's boundaries `b` from the base pins {b[60] + 2, b[240] - 4}
// (each drag one list of positions, the pins at each): a new pin dragged two frames at a time over
// +-1 period around boundary 150, the first pin dragged the same way around where it is, a new pin
// dragged over +-1 period around boundary 100 in four-frame steps, then the second pin removed.
std::vector<std::vector<std::vector<int>>> Drags(const std::vector<int>& b,
                                                 const std::vector<int>& base, int period) {
  std::vector<std::vector<std::vector<int>>> drags(4);
  for (int offset = -period; offset <= period; offset += 2) {
    drags[0].push_back({base[0], b[150] + offset, base[1]});
    drags[1].push_back({base[0] + offset, base[1]});
  }
  for (int offset = period; offset >= -period; offset -= 4) {
    drags[2].push_back({base[0], b[100] + offset, base[1]});
  }
  drags[3].push_back({base[0]});
  return drags;
}

// Arg 0: the chosen period count only; arg 1: the p-1/p/p+1 rule (three tables). Counters: CPU ms
// per position (mean, worst), the full search (SegmentationProblem::Solve) on every eighth
// position and the ratios of both to it, how the counts were answered (from the tables, by a
// walk, by the full search; moved: counts the edit moved off their middle penalty), whether every
// compared position has the full search's count and energy, the tables' memory and the build.
void BM_PinEditDragsTenMinutes(benchmark::State& state) {
  static const Result<SegmentationProblem> problem =
      SegmentationProblem::Build(bench::SegmentationDance(300).clip, {});
  if (!problem) {
    state.SkipWithError(problem.error().message.c_str());
    return;
  }
  static const Result<Segmentation> first = problem->Solve({});
  if (!first) {
    state.SkipWithError(first.error().message.c_str());
    return;
  }
  const std::vector<int>& b = first->boundaries;
  const std::vector<int> base = {b[60] + 2, b[240] - 4};
  const int period = static_cast<int>(std::lround(first->nominal_period_frames));
  const std::vector<std::vector<std::vector<int>>> drags = Drags(b, base, period);
  PinEditSettings settings;
  if (state.range(0) == 0) settings.periods = first->periods;
  double t0 = bench::ProcessCpuSeconds();
  Result<PinEditSolver> solver = PinEditSolver::Build(*problem, base, settings);
  const double build_s = bench::ProcessCpuSeconds() - t0;
  if (!solver) {
    state.SkipWithError(solver.error().message.c_str());
    return;
  }
  double total_s = 0.0, worst_s = 0.0, full_s = 0.0;
  int positions = 0, compared = 0;
  bool same = true;
  PinEditStats counted;
  for (auto _ : state) {
    for (const std::vector<std::vector<int>>& drag : drags) {
      for (const std::vector<int>& pins : drag) {
        PinEditStats stats;
        t0 = bench::ProcessCpuSeconds();
        Result<Segmentation> fast = solver->Solve(pins, {}, &stats);
        const double dt = bench::ProcessCpuSeconds() - t0;
        if (!fast) {
          state.SkipWithError(fast.error().message.c_str());
          return;
        }
        total_s += dt;
        worst_s = std::max(worst_s, dt);
        counted.local += stats.local;
        counted.walked += stats.walked;
        counted.full += stats.full;
        counted.moved += stats.moved;
        if (positions++ % 8 == 0) {
          t0 = bench::ProcessCpuSeconds();
          Result<Segmentation> full = problem->Solve(pins, settings.periods);
          full_s += bench::ProcessCpuSeconds() - t0;
          ++compared;
          same = same && full && full->periods == fast->periods &&
                 std::abs(full->energy - fast->energy) <= 1e-9 * (1.0 + full->energy);
        }
      }
    }
  }
  if (!same) state.SkipWithError("a pin edit differs from the full search");
  const double mean_s = total_s / std::max(1, positions);
  const double full_mean_s = full_s / std::max(1, compared);
  state.counters["positions"] = positions;
  state.counters["edit_ms"] = 1e3 * mean_s;
  state.counters["edit_worst_ms"] = 1e3 * worst_s;
  state.counters["full_search_ms"] = 1e3 * full_mean_s;
  state.counters["mean_ratio"] = mean_s / full_mean_s;
  state.counters["worst_ratio"] = worst_s / full_mean_s;
  state.counters["counts_local"] = counted.local;
  state.counters["counts_walked"] = counted.walked;
  state.counters["counts_full"] = counted.full;
  state.counters["counts_moved"] = counted.moved;
  state.counters["same_energy"] = same ? 1 : 0;
  state.counters["tables_MB"] = static_cast<double>(solver->table_bytes()) / (1024.0 * 1024.0);
  state.counters["build_cpu_s"] = build_s;
}
BENCHMARK(BM_PinEditDragsTenMinutes)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace choros
