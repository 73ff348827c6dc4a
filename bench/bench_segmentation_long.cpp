// Long takes: segmentation memory and time must grow linearly with the take (targets: a 60-minute
// take at 30 fps in under 15 s of CPU, and under 300 MB). Each run happens in a forked child, so
// that its CPU time and peak RSS are its own: CPU from wait4, memory as the child's peak RSS
// (VmHWM, reset at the start) above its RSS when the run starts (the clip and, for the search, the
// distance table are the parent's).
// Baseline in the same run: the single pass that keeps a back pointer for every (k, b_k, length)
// state, the search before the penalised certificate and checkpointed recovery.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <limits>
#include <map>

#include "bench/child_run.h"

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

}  // namespace
}  // namespace choros
