// Segmentation speed targets (issue: 10 minutes of 30 fps motion, ~60 channels, segmented in < 2 s
// with < 500 MB peak memory; re-solving after a pin edit with the cached table < 100 ms), and the
// speed ratio against the straightforward reference DP measured in the same run.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>

#include "bench/cpu_time.h"
#include "bench/synthetic_take.h"
#include "core/analysis/pin_edits.h"
#include "core/analysis/segmentation.h"
#include "core/analysis/segmentation_reference.h"
#include "core/sample/sample_dance.h"

namespace choros {
namespace {

double PeakRssMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

void BM_SegmentTenMinutes(benchmark::State& state) {
  const Clip& clip = bench::SegmentationDance(300).clip;  // 300 x 2 s = 10 min at 30 fps
  Segmentation last;
  for (auto _ : state) {
    Result<Segmentation> r = SegmentClip(clip, {});
    if (!r)
      state.SkipWithError(r.error().message.c_str());
    else
      last = std::move(r).value();
    benchmark::DoNotOptimize(last.energy);
  }
  state.counters["frames"] = clip.frame_count();
  state.counters["channels"] = static_cast<double>(SegmentationColumns(clip.skeleton).size());
  state.counters["periods"] = last.periods;
  state.counters["peak_rss_MB"] = PeakRssMegabytes();
}
BENCHMARK(BM_SegmentTenMinutes)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_BuildTableTenMinutes(benchmark::State& state) {
  const Clip& clip = bench::SegmentationDance(300).clip;
  std::size_t bytes = 0;
  for (auto _ : state) {
    Result<SegmentationProblem> p = SegmentationProblem::Build(clip, {});
    if (!p)
      state.SkipWithError(p.error().message.c_str());
    else
      bytes = p->table_bytes();
  }
  state.counters["table_MB"] = static_cast<double>(bytes) / (1024.0 * 1024.0);
  state.counters["peak_rss_MB"] = PeakRssMegabytes();
}
BENCHMARK(BM_BuildTableTenMinutes)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Step anchoring (SegmentationSettings::step_weight, off by default) costs the foot heights
// (forward kinematics of every frame) and one pass over the table. Ten minutes of the built-in
// sample dance (which has feet; the synthetic dance above has none), built with the term and,
// as the baseline in the same run, without it: counter step_cost = with / without.
void BM_BuildTableTenMinutesStepAnchored(benchmark::State& state) {
  static const Result<SampleDance> dance = [] {
    SampleDanceSettings s;
    s.periods = 375;  // x 1.6 s = 10 min at 30 fps
    return GenerateSampleDance(s);
  }();
  if (!dance) {
    state.SkipWithError(dance.error().message.c_str());
    return;
  }
  SegmentationSettings off, on;
  on.step_weight = 0.15;
  double with_s = 0.0, without_s = 0.0;
  bool first_anchored = false;  // alternates, so neither order pays the first allocations alone
  for (auto _ : state) {
    first_anchored = !first_anchored;
    for (const bool anchored : {first_anchored, !first_anchored}) {
      const double begin = bench::ProcessCpuSeconds();
      Result<SegmentationProblem> p = SegmentationProblem::Build(dance->clip, anchored ? on : off);
      if (!p) state.SkipWithError(p.error().message.c_str());
      (anchored ? with_s : without_s) += bench::ProcessCpuSeconds() - begin;
    }
  }
  state.counters["frames"] = dance->clip.frame_count();
  state.counters["step_cost"] = without_s > 0.0 ? with_s / without_s : 0.0;
}
BENCHMARK(BM_BuildTableTenMinutesStepAnchored)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(4)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The 10-minute problem (distance table built once, shared by the pin benchmarks).
Result<SegmentationProblem>& TenMinuteProblem() {
  static Result<SegmentationProblem> problem =
      SegmentationProblem::Build(bench::SegmentationDance(300).clip, {});
  return problem;
}

// A pin edit keeps P^ and delta: only the search re-runs. Full search (SegmentationProblem::Solve,
// the baseline of BM_PinEditTenMinutes). Arg 0: the chosen p only; arg 1: the full p-1/p/p+1 rule
// (three searches).
void BM_ResolveAfterPinEditTenMinutes(benchmark::State& state) {
  Result<SegmentationProblem>& problem = TenMinuteProblem();
  if (!problem) {
    state.SkipWithError(problem.error().message.c_str());
    return;
  }
  static const Result<Segmentation> first = problem->Solve({});
  const int p = first->periods;
  int pin = first->boundaries[150] + 3;
  for (auto _ : state) {
    Result<Segmentation> r = state.range(0) == 0 ? problem->Solve({pin}, p) : problem->Solve({pin});
    if (!r) state.SkipWithError(r.error().message.c_str());
    benchmark::DoNotOptimize(r);
    pin ^= 1;  // alternate between two pin positions
  }
  state.counters["peak_rss_MB"] = PeakRssMegabytes();
}
BENCHMARK(BM_ResolveAfterPinEditTenMinutes)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Pin edits through PinEditSolver on the same problem, against the full search measured in the same
// run on the same edits. The base has two pins (boundaries 60 and 240, moved a few frames); each
// solve is one editor edit against that base: a new pin dragged over +-1 period around boundary
// 150, the first pin dragged over +-1 period, the second pin removed. Arg 0: the chosen p only; arg
// 1: the p-1/p/p+1 rule re-run (three tables). Counters: CPU ms per pin-edit solve (mean and
// worst), the full search per edit, their ratio, the one-off build and a rebase after a committed
// edit, the tables' memory and the process's peak RSS.
void BM_PinEditTenMinutes(benchmark::State& state) {
  Result<SegmentationProblem>& problem = TenMinuteProblem();
  if (!problem) {
    state.SkipWithError(problem.error().message.c_str());
    return;
  }
  static const Result<Segmentation> first = problem->Solve({});
  const bool rule = state.range(0) == 1;
  const std::vector<int>& b = first->boundaries;
  const std::vector<int> base = {b[60] + 2, b[240] - 4};
  std::vector<std::vector<int>> edits;
  for (int offset = -60; offset <= 60; offset += 8) {
    edits.push_back({base[0], b[150] + offset, base[1]});  // a new pin, dragged
    edits.push_back({base[0] + offset, base[1]});          // the first pin, dragged
  }
  edits.push_back({base[0]});  // the second pin removed
  PinEditSettings settings;
  if (!rule) settings.periods = first->periods;
  const std::optional<int> periods = settings.periods;
  double t0 = bench::ProcessCpuSeconds();
  Result<PinEditSolver> solver = PinEditSolver::Build(*problem, base, settings);
  const double build_s = bench::ProcessCpuSeconds() - t0;
  if (!solver) {
    state.SkipWithError(solver.error().message.c_str());
    return;
  }
  // Baseline in this run: the full search on a third of the edits; both must agree.
  double full_s = 0.0;
  int full_count = 0;
  bool same = true;
  for (size_t i = 0; i < edits.size(); i += 3) {
    t0 = bench::ProcessCpuSeconds();
    Result<Segmentation> full = problem->Solve(edits[i], periods);
    full_s += bench::ProcessCpuSeconds() - t0;
    ++full_count;
    Result<Segmentation> fast = solver->Solve(edits[i]);
    same = same && full.ok() && fast.ok() &&
           std::abs(full->energy - fast->energy) <= 1e-9 * (1.0 + full->energy) &&
           full->periods == fast->periods;
  }
  double worst_s = 0.0, total_s = 0.0;
  size_t i = 0;
  int solves = 0;
  for (auto _ : state) {
    t0 = bench::ProcessCpuSeconds();
    Result<Segmentation> r = solver->Solve(edits[i]);
    const double dt = bench::ProcessCpuSeconds() - t0;
    if (!r) state.SkipWithError(r.error().message.c_str());
    benchmark::DoNotOptimize(r);
    worst_s = std::max(worst_s, dt);
    total_s += dt;
    ++solves;
    i = (i + 1) % edits.size();
  }
  // A committed edit: the tables move to the new pins (in the editor, after the answer is shown).
  t0 = bench::ProcessCpuSeconds();
  const Status rebased = solver->Rebase(edits[0]);
  const double rebase_s = bench::ProcessCpuSeconds() - t0;
  if (!rebased.ok()) state.SkipWithError(rebased.error().message.c_str());
  const double mean_s = total_s / std::max(1, solves);
  state.counters["pin_edit_ms"] = 1e3 * mean_s;
  state.counters["pin_edit_worst_ms"] = 1e3 * worst_s;
  state.counters["full_search_ms"] = 1e3 * full_s / full_count;
  state.counters["speedup"] = (full_s / full_count) / mean_s;
  state.counters["same_energy"] = same ? 1 : 0;
  state.counters["build_s"] = build_s;
  state.counters["rebase_s"] = rebase_s;
  state.counters["tables_MB"] = static_cast<double>(solver->table_bytes()) / (1024.0 * 1024.0);
  state.counters["peak_rss_MB"] = PeakRssMegabytes();
}
BENCHMARK(BM_PinEditTenMinutes)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(62)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Same energy, same clip (1 minute: the reference is far too slow for 10): the straightforward DP
// (every distance resampled directly in double, a plain DP over all frames, one thread) against
// SegmentClip. Counters: both times in seconds and their ratio.
void BM_SpeedupOverReferenceOneMinute(benchmark::State& state) {
  const Clip& clip = bench::SegmentationDance(30).clip;
  double reference_s = 0.0, optimised_s = 0.0;
  bool same = true;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    Result<Segmentation> fast = SegmentClip(clip, {});
    const auto t1 = std::chrono::steady_clock::now();
    if (!fast) {
      state.SkipWithError(fast.error().message.c_str());
      return;
    }
    // The reference solves the same problems: the same P^, bounds, K and q candidates.
    Result<Eigen::MatrixXd> signal = PrepareSegmentationSignal(clip);
    Result<Spectrum> spectrum = EstimatePeriod(*signal, clip.frame_rate_hz, {});
    ReferenceResult best;
    for (int q : fast->candidate_periods_tried) {
      ReferenceProblem problem;
      problem.periods = q;
      problem.min_length = fast->min_length;
      problem.max_length = fast->max_length;
      problem.resample_length = fast->resample_length;
      ReferenceResult r = ReferenceSegment(*signal, problem);
      if (q == fast->periods) best = r;
    }
    const auto t2 = std::chrono::steady_clock::now();
    same = best.boundaries == fast->boundaries;
    optimised_s = std::chrono::duration<double>(t1 - t0).count();
    reference_s = std::chrono::duration<double>(t2 - t1).count();
    benchmark::DoNotOptimize(spectrum);
  }
  state.counters["reference_s"] = reference_s;
  state.counters["optimised_s"] = optimised_s;
  state.counters["speedup"] = reference_s / optimised_s;
  state.counters["same_boundaries"] = same ? 1 : 0;
}
BENCHMARK(BM_SpeedupOverReferenceOneMinute)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace choros
