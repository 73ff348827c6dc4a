// Retargeting speed: ten minutes of the sample dance (30 fps) retargeted onto a differently
// proportioned copy of its skeleton, against writing the same dance as BVH, in the same
// iterations. Target: retargeting costs less than the BVH write (ratio < 1).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "bench/cpu_time.h"
#include "core/io/bvh_writer.h"
#include "core/retarget/retarget.h"
#include "core/sample/sample_dance.h"
#include "tests/support/reproportioned.h"

namespace choros {
namespace {

const Clip& TenMinuteDance() {
  static const Clip clip = [] {
    SampleDanceSettings settings;
    settings.periods = 375;  // 375 x 1.6 s = 10 min
    Result<SampleDance> dance = GenerateSampleDance(settings);
    return dance.ok() ? dance->clip : Clip{};
  }();
  return clip;
}

double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

void BM_RetargetVersusBvhWrite(benchmark::State& state) {
  const Clip& dance = TenMinuteDance();
  if (dance.frame_count() == 0) {
    state.SkipWithError("could not generate the dance");
    return;
  }
  const Character character = testing::ReproportionedCharacter(dance.skeleton);
  Result<JointMap> map =
      AutoMapJoints(MakeRigView(dance.skeleton, "dance"), MakeRigView(character));
  if (!map.ok()) {
    state.SkipWithError(map.error().Format().c_str());
    return;
  }
  const std::string path =
      (std::filesystem::temp_directory_path() / "choros_bench_retarget.bvh").string();
  double retarget_s = 0.0;
  double write_s = 0.0;
  double retarget_cpu_s = 0.0;
  double write_cpu_s = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = bench::ThreadCpuSeconds();
    Result<RetargetResult> out = Retarget(dance, character, *map);
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = bench::ThreadCpuSeconds();
    const Status written = WriteBvhFile(path, dance);
    const auto t2 = std::chrono::steady_clock::now();
    const double c2 = bench::ThreadCpuSeconds();
    retarget_cpu_s += c1 - c0;
    write_cpu_s += c2 - c1;
    if (!out.ok() || !written.ok()) {
      state.SkipWithError(out.ok() ? written.error().Format().c_str()
                                   : out.error().Format().c_str());
      return;
    }
    benchmark::DoNotOptimize(out->clip.values.data());
    retarget_s += Seconds(t1 - t0);
    write_s += Seconds(t2 - t1);
  }
  std::filesystem::remove(path);
  const double n = static_cast<double>(state.iterations());
  state.counters["frames"] = dance.frame_count();
  state.counters["retarget_s"] = retarget_s / n;
  state.counters["bvh_write_s"] = write_s / n;
  state.counters["retarget_cpu_s"] = retarget_cpu_s / n;
  state.counters["bvh_write_cpu_s"] = write_cpu_s / n;
  state.counters["retarget_over_write_wall"] = retarget_s / write_s;
  state.counters["retarget_over_write_cpu"] = retarget_cpu_s / write_cpu_s;  // target < 1
}
BENCHMARK(BM_RetargetVersusBvhWrite)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

}  // namespace
}  // namespace choros
