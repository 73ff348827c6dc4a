// The editor's segmentation cache and staged pipeline (core/project): a pin edit on a ready
// pin-edit solver against the full solve of the same take, how soon a cancelled idle step stops
// against the whole step, and a pipeline run after a pin edit against the first run. Each
// baseline is measured in the same run and the figure reported is the ratio.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "core/project/segmentation_cache.h"
#include "core/project/staged_pipeline.h"
#include "tests/support/generated_take.h"

namespace choros {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void RunIdleWorkToEnd(SegmentationCache& cache) {
  for (int step = 0; step < 20 && cache.has_idle_work(); ++step) (void)cache.RunIdleStep();
}

// A 4-minute take: pin edits (a drag of one pin) on a ready solver; the ratio is the median edit
// over the full solve (SegmentClip) of the same take. Target: below 0.1.
void BM_PinEditOnReadySolver(benchmark::State& state) {
  const Result<std::shared_ptr<const Clip>> sample = testing::GenerateSampleTake(150);
  if (!sample) return state.SkipWithError(sample.error().message.c_str());
  const std::shared_ptr<const Clip> take = *sample;
  SegmentationSettings settings;
  const Clock::time_point full_start = Clock::now();
  Result<Segmentation> full = SegmentClip(*take, settings);
  const double full_s = SecondsSince(full_start);
  if (!full) return state.SkipWithError(full.error().message.c_str());
  SegmentationCache cache;
  if (!cache.Segment(take, settings)) return state.SkipWithError("cache segment failed");
  RunIdleWorkToEnd(cache);
  if (!cache.solver_ready(take.get())) return state.SkipWithError("no solver");
  const int anchor = full->boundaries[75];
  int offset = -20;
  std::vector<double> edit_s;
  for (auto _ : state) {
    settings.pinned_frames = {anchor + offset};
    offset = offset >= 20 ? -20 : offset + 5;
    const Clock::time_point start = Clock::now();
    Result<Segmentation> got = cache.Segment(take, settings);
    edit_s.push_back(SecondsSince(start));
    if (!got) return state.SkipWithError(got.error().message.c_str());
    benchmark::DoNotOptimize(got->energy);
  }
  std::sort(edit_s.begin(), edit_s.end());
  state.counters["frames"] = take->frame_count();
  state.counters["full_solve_ms"] = 1e3 * full_s;
  state.counters["edit_over_full_median"] = edit_s[edit_s.size() / 2] / full_s;
  state.counters["edit_over_full_worst"] = edit_s.back() / full_s;
  state.counters["tables_MB"] = static_cast<double>(cache.solver_bytes()) / (1024.0 * 1024.0);
}
BENCHMARK(BM_PinEditOnReadySolver)->Unit(benchmark::kMillisecond)->Iterations(9)->UseRealTime();

// A 6.7-minute take: the solver build cancelled a fifth of the way in (as a new request does);
// the ratio is the time from the cancel to the step's return over the whole build. Target: well
// below 0.5 (a cancel honoured only at the end would give 0.8).
void BM_CancelledSolverBuildStops(benchmark::State& state) {
  const Result<std::shared_ptr<const Clip>> sample = testing::GenerateSampleTake(250);
  if (!sample) return state.SkipWithError(sample.error().message.c_str());
  const std::shared_ptr<const Clip> take = *sample;
  SegmentationSettings settings;
  SegmentationCache reference;
  if (!reference.Segment(take, settings)) return state.SkipWithError("segment failed");
  const Clock::time_point build_start = Clock::now();
  RunIdleWorkToEnd(reference);
  const double build_s = SecondsSince(build_start);
  std::vector<double> latency_s;
  for (auto _ : state) {
    state.PauseTiming();
    SegmentationCache cache;
    if (!cache.Segment(take, settings)) return state.SkipWithError("segment failed");
    state.ResumeTiming();
    std::atomic<bool> cancel{false};
    Status status = Status::Ok();
    std::thread step([&] { status = cache.RunIdleStep(TaskContext(&cancel, nullptr)); });
    std::this_thread::sleep_for(std::chrono::duration<double>(build_s / 5.0));
    const Clock::time_point cancelled_at = Clock::now();
    cancel = true;
    step.join();
    latency_s.push_back(SecondsSince(cancelled_at));
    if (status.ok()) return state.SkipWithError("the build ended before the cancel");
  }
  std::sort(latency_s.begin(), latency_s.end());
  state.counters["build_ms"] = 1e3 * build_s;
  state.counters["stop_over_build_median"] = latency_s[latency_s.size() / 2] / build_s;
  state.counters["stop_over_build_worst"] = latency_s.back() / build_s;
}
BENCHMARK(BM_CancelledSolverBuildStops)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

// The editor's recompute of a 3-minute take: the first run (segmentation and synthesis) against
// runs after a pin edit once the cache's solver is ready (both include the synthesis, which is not
// cached). The ratio is the median edit run over the first run. Target: below 1/3.
void BM_PipelinePinEditAgainstFirstRun(benchmark::State& state) {
  const Result<std::shared_ptr<const Clip>> sample = testing::GenerateSampleTake(60, 30.0, 1, 3.0);
  if (!sample) return state.SkipWithError(sample.error().message.c_str());
  const std::shared_ptr<const Clip> take = *sample;
  PipelineInput input;
  input.takes = {take};
  input.pinned_boundaries = {{}};
  input.segmentation_cache = std::make_shared<SegmentationCache>();
  const Clock::time_point first_start = Clock::now();
  Result<PipelineResult> first = RunPipeline(input);
  const double first_s = SecondsSince(first_start);
  if (!first) return state.SkipWithError(first.error().message.c_str());
  const std::vector<int> b = first->boundaries[0];
  RunIdleWorkToEnd(*input.segmentation_cache);
  input.previous = std::make_shared<const PipelineResult>(std::move(first).value());
  int offset = 6;
  std::vector<double> edit_s;
  for (auto _ : state) {
    input.pinned_boundaries = {{b[40] + offset}};
    offset = offset >= 12 ? 6 : offset + 1;
    const Clock::time_point start = Clock::now();
    Result<PipelineResult> edited = RunPipeline(input);
    edit_s.push_back(SecondsSince(start));
    if (!edited) return state.SkipWithError(edited.error().message.c_str());
    benchmark::DoNotOptimize(edited->dance);
    state.PauseTiming();
    RunIdleWorkToEnd(*input.segmentation_cache);  // the rebase the editor does when idle
    state.ResumeTiming();
  }
  std::sort(edit_s.begin(), edit_s.end());
  state.counters["first_run_ms"] = 1e3 * first_s;
  state.counters["edit_over_first_median"] = edit_s[edit_s.size() / 2] / first_s;
  state.counters["edit_over_first_worst"] = edit_s.back() / first_s;
}
BENCHMARK(BM_PipelinePinEditAgainstFirstRun)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->UseRealTime();

}  // namespace
}  // namespace choros
