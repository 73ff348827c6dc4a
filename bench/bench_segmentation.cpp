// Segmentation speed targets (issue: 10 minutes of 30 fps motion, ~60 channels, segmented in < 2 s
// with < 500 MB peak memory; re-solving after a pin edit with the cached table < 100 ms), and the
// speed ratio against the straightforward reference DP measured in the same run.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <map>

#include "core/analysis/segmentation.h"
#include "core/analysis/segmentation_reference.h"
#include "tests/analysis/synthetic_dance.h"

namespace choros {
namespace {

// 60 rotation channels (root + 19 joints), 2 s periods, 4 figure variants.
const testing::SyntheticDance& Dance(int periods) {
  static std::map<int, testing::SyntheticDance> cache;
  auto it = cache.find(periods);
  if (it == cache.end()) {
    testing::SyntheticDanceSettings s;
    s.seed = 42;
    s.periods = periods;
    s.period_s = 2.0;
    s.joint_count = 19;
    s.noise_deg = 1.0;
    s.period_jitter = 0.05;
    it = cache.emplace(periods, testing::MakeSyntheticDance(s)).first;
  }
  return it->second;
}

double PeakRssMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

void BM_SegmentTenMinutes(benchmark::State& state) {
  const Clip& clip = Dance(300).clip;  // 300 x 2 s = 10 min at 30 fps
  Segmentation last;
  for (auto _ : state) {
    Result<Segmentation> r = SegmentClip(clip, {});
    if (!r) state.SkipWithError(r.error().message.c_str());
    else last = std::move(r).value();
    benchmark::DoNotOptimize(last.energy);
  }
  state.counters["frames"] = clip.frame_count();
  state.counters["channels"] = static_cast<double>(SegmentationColumns(clip.skeleton).size());
  state.counters["periods"] = last.periods;
  state.counters["peak_rss_MB"] = PeakRssMegabytes();
}
BENCHMARK(BM_SegmentTenMinutes)->Unit(benchmark::kMillisecond)->Iterations(3)->MeasureProcessCPUTime()->UseRealTime();

void BM_BuildTableTenMinutes(benchmark::State& state) {
  const Clip& clip = Dance(300).clip;
  std::size_t bytes = 0;
  for (auto _ : state) {
    Result<SegmentationProblem> p = SegmentationProblem::Build(clip, {});
    if (!p) state.SkipWithError(p.error().message.c_str());
    else bytes = p->table_bytes();
  }
  state.counters["table_MB"] = static_cast<double>(bytes) / (1024.0 * 1024.0);
  state.counters["peak_rss_MB"] = PeakRssMegabytes();
}
BENCHMARK(BM_BuildTableTenMinutes)->Unit(benchmark::kMillisecond)->Iterations(3)->MeasureProcessCPUTime()->UseRealTime();

// A pin edit keeps P^ and delta: only the search re-runs. Arg 0: the chosen p only (what the editor
// does after a pin drag); arg 1: the full p-1/p/p+1 rule (three searches).
void BM_ResolveAfterPinEditTenMinutes(benchmark::State& state) {
  const testing::SyntheticDance& dance = Dance(300);
  static Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, {});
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

// Same energy, same clip (1 minute: the reference is far too slow for 10): the straightforward DP
// (every distance resampled directly in double, a plain DP over all frames, one thread) against
// SegmentClip. Counters: both times in seconds and their ratio.
void BM_SpeedupOverReferenceOneMinute(benchmark::State& state) {
  const Clip& clip = Dance(30).clip;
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
