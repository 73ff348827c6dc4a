// Synthesis from many takes: N copies of the sample take (766 frames, its 16 true periods as the
// boundaries) into a 20 s dance, each run in a forked child for its own CPU time and peak memory.
// The patterns grow with N, so whatever is quadratic in the pattern count shows as a per-take cost
// that grows with N: BM_SynthesisScalingWithTakes reports 400 against 50 copies in the same run
// (linear: both ratios 8). Identical copies are one group each in the motion graph's k-d tree;
// the "noisy" runs add independent capture noise to every copy, so every pattern is its own point
// and the 400 near-copies of a pattern are found one by one.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "bench/child_run.h"
#include "core/sample/sample_dance.h"
#include "core/synthesis/synthesize.h"

namespace choros {
namespace {

using bench::ChildRun;
using bench::InChild;

struct SampleTake {
  Clip clip;
  std::vector<int> boundaries;
};

const SampleTake& Take() {
  static const SampleTake take = [] {
    Result<SampleDance> dance = GenerateSampleDance({});
    if (!dance) std::abort();
    SampleTake t{dance->clip, dance->period_starts};
    t.boundaries.push_back(dance->dance_end_frame);
    return t;
  }();
  return take;
}

// SynthesizeDance on `copies` copies of the take in a child; the child's answer is the dance's
// frame count plus its graph's edge count (a checksum that the run did the work). With
// `noise_deg` > 0 every copy gets its own Gaussian noise of that deviation on every channel.
ChildRun SynthesizeCopies(int copies, double noise_deg = 0.0) {
  std::vector<Clip> takes(static_cast<size_t>(copies), Take().clip);
  if (noise_deg > 0.0) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, noise_deg);
    for (Clip& take : takes) {
      for (Eigen::Index i = 0; i < take.values.size(); ++i) take.values(i) += noise(rng);
    }
  }
  const std::vector<std::vector<int>> boundaries(static_cast<size_t>(copies), Take().boundaries);
  SynthesisSettings settings;
  settings.output_frames = 600;
  return InChild([&] {
    Result<Dance> dance = SynthesizeDance(takes, boundaries, settings, {});
    return dance ? static_cast<double>(dance->clip.frame_count() + dance->graph.edges.size())
                 : -1.0;
  });
}

void Report(benchmark::State& state, const char* name, const ChildRun& run, int copies) {
  state.counters[std::string(name) + "_cpu_s"] = run.cpu_s;
  state.counters[std::string(name) + "_MB"] = run.added_mb;
  state.counters[std::string(name) + "_takes"] = copies;
}

// One size. Arg: copies of the take.
void BM_SynthesizeManyTakes(benchmark::State& state) {
  const int copies = static_cast<int>(state.range(0));
  ChildRun run;
  for (auto _ : state) {
    run = SynthesizeCopies(copies);
    if (!run.ok || run.answer < 0.0) state.SkipWithError("synthesis failed");
  }
  Report(state, "run", run, copies);
  state.counters["cpu_ms_per_take"] = 1e3 * run.cpu_s / copies;
  state.counters["MB_per_take"] = run.added_mb / copies;
}
BENCHMARK(BM_SynthesizeManyTakes)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// 400 against 50 copies (with `noise_deg` of noise) in the same run: CPU and memory ratios (8 when
// linear in the takes).
void ReportScaling(benchmark::State& state, double noise_deg) {
  ChildRun small, large;
  for (auto _ : state) {
    small = SynthesizeCopies(50, noise_deg);
    large = SynthesizeCopies(400, noise_deg);
    if (!small.ok || !large.ok || small.answer < 0.0 || large.answer < 0.0) {
      state.SkipWithError("synthesis failed");
    }
  }
  Report(state, "t50", small, 50);
  Report(state, "t400", large, 400);
  state.counters["cpu_ratio"] = small.cpu_s > 0.0 ? large.cpu_s / small.cpu_s : 0.0;
  state.counters["memory_ratio"] = small.added_mb > 0.0 ? large.added_mb / small.added_mb : 0.0;
}

void BM_SynthesisScalingWithTakes(benchmark::State& state) { ReportScaling(state, 0.0); }
BENCHMARK(BM_SynthesisScalingWithTakes)->Iterations(1)->Unit(benchmark::kSecond);

// The same with 0.3 degrees (and units) of noise on every copy: no two patterns alike.
void BM_SynthesisScalingWithNoisyTakes(benchmark::State& state) { ReportScaling(state, 0.3); }
BENCHMARK(BM_SynthesisScalingWithNoisyTakes)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace choros
