// Synthesis speed and memory (ALGORITHM.md sections 4-7), every figure as a ratio against a
// baseline measured in the same run:
//  - 100,000 output frames (the paper's scale): well under a second; ratio to writing them as BVH.
//  - 1,000,000 frames: peak memory growth under 3x the output matrix, time at most 2x writing the
//    same frames as BVH text with the io module's writer (FormatBvh).
//  - Interactive loop: after a one-pattern edit (exclude a pattern), rebuilding graph + walk +
//    assembly + stitching of a 3-minute dance stays under 50 ms (ratio to the 50 ms budget), with
//    the takes' SourceAnalysis kept from the previous run as the editor keeps it.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <string>

#include "core/io/bvh_writer.h"
#include "core/sample/sample_dance.h"
#include "core/synthesis/synthesize.h"

namespace choros {
namespace {

// Process CPU seconds: the shared build machine is loaded, and every stage here is single-threaded,
// so CPU time compares stages more fairly than wall time.
using Clock = std::clock_t;
Clock Now() { return std::clock(); }
double Seconds(Clock since) { return static_cast<double>(std::clock() - since) / CLOCKS_PER_SEC; }

// Linux: resets the peak RSS counter, then reads it (kB) from /proc/self/status.
void ResetPeakMemory() { std::ofstream("/proc/self/clear_refs") << "5"; }
double ReadKb(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(key.size()));
  }
  return 0.0;
}

const PatternSet& SamplePatterns() {
  static const PatternSet patterns = [] {
    SampleDanceSettings settings;
    settings.periods = 16;
    settings.variant_count = 6;
    const SampleDance dance = GenerateSampleDance(settings).value();
    std::vector<int> boundaries = dance.period_starts;
    boundaries.push_back(dance.dance_end_frame);
    return BuildPatternSet({dance.clip}, {boundaries}).value();
  }();
  return patterns;
}

SynthesisSettings Frames(int frames) {
  SynthesisSettings settings;
  settings.output_frames = frames;
  return settings;
}

void RunAgainstBvh(benchmark::State& state, int frames) {
  const PatternSet& patterns = SamplePatterns();
  double synth_s = 0.0, bvh_s = 0.0, peak_ratio = 0.0;
  for (auto _ : state) {
    const double rss_before_kb = ReadKb("VmRSS:");
    ResetPeakMemory();
    Clock start = Now();
    Result<Dance> dance = SynthesizeFromPatterns(patterns, Frames(frames), {});
    synth_s = Seconds(start);
    if (!dance.ok()) {
      state.SkipWithError(dance.error().message.c_str());
      return;
    }
    const double output_kb =
        static_cast<double>(dance->clip.values.size()) * sizeof(double) / 1024.0;
    peak_ratio = (ReadKb("VmHWM:") - rss_before_kb) / output_kb;
    start = Now();
    Result<std::string> text = FormatBvh(dance->clip);
    bvh_s = Seconds(start);
    benchmark::DoNotOptimize(text);
  }
  state.counters["synth_s"] = synth_s;
  state.counters["bvh_write_s"] = bvh_s;
  state.counters["synth_over_bvh"] = synth_s / bvh_s;   // target <= 2 (1M frames)
  state.counters["peak_mem_over_output"] = peak_ratio;  // target < 3 (includes the Dance result)
}

void BM_Synthesize100kFrames(benchmark::State& state) { RunAgainstBvh(state, 100000); }
BENCHMARK(BM_Synthesize100kFrames)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Synthesize1MFrames(benchmark::State& state) { RunAgainstBvh(state, 1000000); }
BENCHMARK(BM_Synthesize1MFrames)->Unit(benchmark::kMillisecond)->Iterations(1);

// One edit in the editor: a pattern excluded, everything after the pattern set recomputed.
void BM_InteractiveEdit3Minutes(benchmark::State& state) {
  const PatternSet& patterns = SamplePatterns();
  const int frames = static_cast<int>(180.0 * patterns.takes[0].frame_rate_hz);
  SynthesisSettings settings = Frames(frames);
  int excluded = 0;
  double worst_s = 0.0;
  // What the editor keeps between edits: the analysis of the takes (contacts, accelerations).
  const std::shared_ptr<const SourceAnalysis> sources =
      SynthesizeFromPatterns(patterns, settings, {}).value().sources;
  for (auto _ : state) {
    settings.edits.excluded_patterns = {excluded};
    excluded = (excluded + 1) % patterns.size();
    const Clock start = Now();
    Result<Dance> dance = SynthesizeFromPatterns(patterns, settings, {}, sources);
    worst_s = std::max(worst_s, Seconds(start));
    benchmark::DoNotOptimize(dance);
  }
  state.counters["worst_ms"] = worst_s * 1000.0;
  state.counters["worst_over_50ms_budget"] = worst_s / 0.050;  // target < 1
}
BENCHMARK(BM_InteractiveEdit3Minutes)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace
}  // namespace choros
