// Long takes: segmentation memory and time must grow linearly with the take (targets: a 60-minute
// take at 30 fps in under 15 s of CPU, and under 300 MB). Each run happens in a forked child, so
// that its CPU time and peak RSS are its own: CPU from wait4, memory as the child's peak RSS
// (VmHWM, reset at the start) above its RSS when the run starts (the clip and, for the search, the
// distance table are the parent's).
// Baseline in the same run: the single pass that keeps a back pointer for every (k, b_k, length)
// state, the search before the penalised certificate and checkpointed recovery.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

#include "bench/child_run.h"
#include "bench/cpu_time.h"

#include "core/analysis/pin_edits.h"
#include "core/analysis/segmentation.h"
#include "core/analysis/segmentation_internal.h"
#include "core/sample/sample_dance.h"

namespace choros {
namespace {

using bench::ChildRun;
using bench::InChild;

// `minutes` of the sample dance at 30 fps: 10-minute takes (375 periods of 1.6 s, no turn)
// generated with consecutive seeds, end to end.
const Clip& LongTake(int minutes) {
  static std::map<int, Clip> cache;
  auto it = cache.find(minutes);
  if (it != cache.end()) return it->second;
  Clip clip;
  for (int part = 0; part < minutes / 10; ++part) {
    SampleDanceSettings s;
    s.seed = static_cast<std::uint64_t>(part + 1);
    s.periods = 375;
    s.turn_deg_per_period = 0.0;
    Result<SampleDance> dance = GenerateSampleDance(s);
    if (!dance) std::abort();
    if (part == 0) {
      clip = dance->clip;
      continue;
    }
    const Eigen::Index rows = clip.values.rows();
    clip.values.conservativeResize(rows + dance->clip.values.rows(), Eigen::NoChange);
    clip.values.bottomRows(dance->clip.values.rows()) = dance->clip.values;
  }
  return cache.emplace(minutes, std::move(clip)).first->second;
}

// SegmentClip end to end (table, p-1/p/p+1 rule, search). Arg: minutes.
void BM_SegmentLongTake(benchmark::State& state) {
  const Clip& clip = LongTake(static_cast<int>(state.range(0)));
  ChildRun run;
  for (auto _ : state) {
    run = InChild([&] {
      Result<Segmentation> r = SegmentClip(clip, {});
      return r ? r->energy : -1.0;
    });
    if (!run.ok || run.answer < 0.0) state.SkipWithError("segmentation failed");
  }
  const double clip_mb =
      static_cast<double>(clip.values.size()) * sizeof(double) / (1024.0 * 1024.0);
  state.counters["frames"] = clip.frame_count();
  state.counters["cpu_s"] = run.cpu_s;
  state.counters["clip_MB"] = clip_mb;
  state.counters["added_MB"] = run.added_mb;  // the stage's own memory, the clip aside
  state.counters["with_clip_MB"] = run.added_mb + clip_mb;
}
BENCHMARK(BM_SegmentLongTake)->Arg(10)->Arg(30)->Arg(60)->Iterations(1)->Unit(benchmark::kSecond);

// The search alone on a built problem, every candidate q: the default search against the single
// pass with every back pointer (the baseline), each in its own child. Arg: minutes. Counters:
// CPU s and peak memory above the parent of both, their ratios, and whether they agree.
void BM_SearchLongTakeAgainstFullTable(benchmark::State& state) {
  const Clip& clip = LongTake(static_cast<int>(state.range(0)));
  Result<SegmentationProblem> problem = SegmentationProblem::Build(clip, {});
  if (!problem) {
    state.SkipWithError(problem.error().message.c_str());
    return;
  }
  const auto search = [&](const internal::SearchOptions& options) {
    double checksum = 0.0;
    for (int q : problem->candidate_periods()) {
      Result<internal::SearchResult> r = internal::FullSearch(problem->data(), q, {}, {}, options);
      if (!r || !r->feasible) return -1.0;
      checksum += r->energy;
      for (size_t k = 0; k < r->boundaries.size(); ++k)
        checksum += 1e-9 * static_cast<double>(k) * r->boundaries[k];
    }
    return checksum;
  };
  internal::SearchOptions full_table;
  full_table.penalised = false;
  full_table.memory_budget_bytes = std::numeric_limits<std::size_t>::max();
  ChildRun fast, baseline;
  for (auto _ : state) {
    fast = InChild([&] { return search({}); });
    baseline = InChild([&] { return search(full_table); });
    if (!fast.ok || !baseline.ok) state.SkipWithError("search failed");
  }
  state.counters["frames"] = clip.frame_count();
  state.counters["table_MB"] = static_cast<double>(problem->table_bytes()) / (1024.0 * 1024.0);
  state.counters["search_cpu_s"] = fast.cpu_s;
  state.counters["baseline_cpu_s"] = baseline.cpu_s;
  state.counters["speedup"] = fast.cpu_s > 0.0 ? baseline.cpu_s / fast.cpu_s : 0.0;
  state.counters["search_MB"] = fast.added_mb;
  state.counters["baseline_MB"] = baseline.added_mb;
  state.counters["memory_ratio"] = fast.added_mb > 0.0 ? baseline.added_mb / fast.added_mb : 0.0;
  state.counters["same_result"] = fast.answer == baseline.answer ? 1 : 0;
}
BENCHMARK(BM_SearchLongTakeAgainstFullTable)
    ->Arg(10)
    ->Arg(30)
    ->Arg(60)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

struct Figures {
  double frames = 0.0, tables_mb = 0.0, build_mb = 0.0, build_s = 0.0, edit_ms = 0.0;
};

// Pin edits on long takes: PinEditSolver's memory must grow linearly with the take and a re-solve
// after an edit stay in milliseconds. The 10-minute take is the baseline measured in the same run;
// the longer takes report their figures as ratios against it (linear: the frame ratio).
//
// Per take (the sample dance at 30 fps, LongTake above; the p-1/p/p+1 rule, three tables): the
// solver is built on one pin at a quarter of the take, then each edit adds a pin near the middle
// dragged over +-1 period, as the editor does during a drag (the base stays). Counters: the
// tables' bytes and the build's peak memory (in a forked child), the build's CPU, CPU ms per edit
// (mean and worst; and the mean over edits answered from the tables alone), the share of edits
// and of period counts answered from the tables, the full search on the same edits and its ratio,
// whether both give the same energies, and a rebase after the edit.
void BM_PinEditsLongTake(benchmark::State& state) {
  static std::map<int, Figures> measured;  // the baseline (10 minutes) for the ratios
  const int minutes = static_cast<int>(state.range(0));
  const Clip& clip = LongTake(minutes);
  Result<SegmentationProblem> problem = SegmentationProblem::Build(clip, {});
  if (!problem) {
    state.SkipWithError(problem.error().message.c_str());
    return;
  }
  Result<Segmentation> first = problem->Solve({});
  if (!first) {
    state.SkipWithError(first.error().message.c_str());
    return;
  }
  const std::vector<int>& b = first->boundaries;
  const std::vector<int> base = {b[b.size() / 4] + 2};
  const int middle = b[b.size() / 2];
  std::vector<std::vector<int>> edits;
  for (int offset = -60; offset <= 60; offset += 8) edits.push_back({base[0], middle + offset});

  const bench::ChildRun child = bench::InChild([&] {
    Result<PinEditSolver> built = PinEditSolver::Build(*problem, base);
    return built ? static_cast<double>(built->table_bytes()) : -1.0;
  });
  double t0 = bench::ProcessCpuSeconds();
  Result<PinEditSolver> solver = PinEditSolver::Build(*problem, base);
  const double build_s = bench::ProcessCpuSeconds() - t0;
  if (!solver || !child.ok) {
    state.SkipWithError(solver ? "the build failed in the child" : solver.error().message.c_str());
    return;
  }
  double total_s = 0.0, worst_s = 0.0, local_s = 0.0;
  int solves = 0, local_solves = 0;
  PinEditStats counted;
  size_t i = 0;
  for (auto _ : state) {
    PinEditStats stats;
    t0 = bench::ProcessCpuSeconds();
    Result<Segmentation> r = solver->Solve(edits[i], {}, &stats);
    const double dt = bench::ProcessCpuSeconds() - t0;
    if (!r) state.SkipWithError(r.error().message.c_str());
    benchmark::DoNotOptimize(r);
    total_s += dt;
    worst_s = std::max(worst_s, dt);
    if (stats.full == 0 && stats.walked == 0) {
      local_s += dt;
      ++local_solves;
    }
    counted.local += stats.local;
    counted.walked += stats.walked;
    counted.full += stats.full;
    ++solves;
    i = (i + 1) % edits.size();
  }
  // The full search on a few of the same edits (baseline of the speed-up); both must agree.
  double full_s = 0.0;
  int full_count = 0;
  bool same = true;
  for (size_t e = 0; e<edits.size(); e += minutes> 10 ? edits.size() : 5) {
    t0 = bench::ProcessCpuSeconds();
    Result<Segmentation> full = problem->Solve(edits[e]);
    full_s += bench::ProcessCpuSeconds() - t0;
    ++full_count;
    Result<Segmentation> fast = solver->Solve(edits[e]);
    same = same && full && fast && full->periods == fast->periods &&
           std::abs(full->energy - fast->energy) <= 1e-9 * (1.0 + full->energy);
  }
  t0 = bench::ProcessCpuSeconds();
  const Status rebased = solver->Rebase(edits[0]);
  const double rebase_s = bench::ProcessCpuSeconds() - t0;
  if (!rebased.ok()) state.SkipWithError(rebased.error().message.c_str());

  Figures f;
  f.frames = clip.frame_count();
  f.tables_mb = static_cast<double>(solver->table_bytes()) / (1024.0 * 1024.0);
  f.build_mb = child.added_mb;
  f.build_s = build_s;
  f.edit_ms = 1e3 * total_s / std::max(1, solves);
  state.counters["frames"] = f.frames;
  state.counters["tables_MB"] = f.tables_mb;
  state.counters["build_peak_MB"] = f.build_mb;
  state.counters["build_cpu_s"] = build_s;
  state.counters["edit_ms"] = f.edit_ms;
  state.counters["edit_worst_ms"] = 1e3 * worst_s;
  // Edits whose every period count came from the tables (the others ran a walk or a full search).
  state.counters["edit_from_tables_ms"] = 1e3 * local_s / std::max(1, local_solves);
  state.counters["edits_from_tables"] = static_cast<double>(local_solves) / std::max(1, solves);
  state.counters["from_tables"] = static_cast<double>(counted.local) /
                                  std::max(1, counted.local + counted.walked + counted.full);
  state.counters["walked"] = static_cast<double>(counted.walked) /
                             std::max(1, counted.local + counted.walked + counted.full);
  state.counters["full_search_ms"] = 1e3 * full_s / std::max(1, full_count);
  state.counters["speedup"] = f.edit_ms > 0.0 ? 1e3 * full_s / full_count / f.edit_ms : 0.0;
  state.counters["same_energy"] = same ? 1 : 0;
  state.counters["rebase_cpu_s"] = rebase_s;
  if (minutes == 10) {
    measured[10] = f;
  } else if (measured.count(10) != 0) {
    const Figures& at10 = measured[10];
    state.counters["frames_ratio"] = f.frames / at10.frames;
    state.counters["tables_ratio"] = f.tables_mb / at10.tables_mb;
    state.counters["build_peak_ratio"] = at10.build_mb > 0.0 ? f.build_mb / at10.build_mb : 0.0;
    state.counters["build_cpu_ratio"] = f.build_s / at10.build_s;
    state.counters["edit_ratio"] = f.edit_ms / at10.edit_ms;
    // Linear memory: the tables may not grow more than 5 % faster than the frames.
    if (f.tables_mb / at10.tables_mb > 1.05 * f.frames / at10.frames)
      state.SkipWithError("the pin-edit tables grow faster than the take");
  }
}
BENCHMARK(BM_PinEditsLongTake)
    ->Arg(10)
    ->Arg(60)
    ->Iterations(48)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace choros
