// BVH parsing speed: our parser against Assimp's BVH importer on the same generated file of at
// least 50 MB, measured in the same iterations. Target: at least 5x faster than Assimp.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <assimp/Importer.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "bench/cpu_time.h"
#include "core/base/file_util.h"
#include "core/io/bvh_reader.h"
#include "core/io/bvh_writer.h"

namespace choros {
namespace {

constexpr int kJoints = 60;     // root + 59 joints, 3 rotations each, 6 on the root
constexpr int kFrames = 26000;  // about 52 MB with 6 decimals
constexpr double kMinBytes = 50e6;

// A branching synthetic rig with smooth random motion, written once per process to the temp dir.
const std::string& GeneratedBvhPath() {
  static const std::string path = [] {
    const auto file = std::filesystem::temp_directory_path() / "choros_bench_bvh_52mb.bvh";
    Clip clip;
    clip.frame_rate_hz = 120.0;
    for (int j = 0; j < kJoints; ++j) {
      Joint joint;
      joint.name = j == 0 ? "Hips" : "joint_" + std::to_string(j);
      joint.parent = j == 0 ? -1 : (j - 1) / 3;  // a tree, not a chain
      joint.offset = Eigen::Vector3d(j == 0 ? 0.0 : 3.0 + j % 5, 10.0, -1.5 * (j % 3));
      if (j == 0) {
        joint.channels = {Channel::kXposition, Channel::kYposition, Channel::kZposition};
      }
      joint.channels.insert(joint.channels.end(),
                            {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation});
      clip.skeleton.joints.push_back(std::move(joint));
    }
    clip.skeleton.AssignChannelColumns();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> phase(0.0, 6.28), amplitude(5.0, 170.0);
    clip.values.resize(kFrames, clip.skeleton.channel_count());
    for (Eigen::Index c = 0; c < clip.values.cols(); ++c) {
      const double a = amplitude(rng), p = phase(rng);
      for (Eigen::Index f = 0; f < kFrames; ++f) {
        clip.values(f, c) =
            a *
            std::sin(0.01 * static_cast<double>(f) * (1.0 + 0.1 * static_cast<double>(c % 7)) + p);
      }
    }
    const Status s = WriteBvhFile(file.string(), clip);
    if (!s.ok()) return std::string();
    return file.string();
  }();
  return path;
}

double FileMegabytes(const std::string& path) {
  std::error_code ec;
  return static_cast<double>(std::filesystem::file_size(path, ec)) / 1e6;
}

bool AssimpImport(const std::string& path) {
  Assimp::Importer importer;
  // No post-processing at all (aiProcess_ValidateDataStructure off): only the BVH loader is timed.
  const aiScene* scene = importer.ReadFile(path, 0);
  return scene != nullptr && scene->mNumAnimations == 1;
}

void BM_BvhParseChoros(benchmark::State& state) {
  const std::string& path = GeneratedBvhPath();
  if (path.empty() || FileMegabytes(path) * 1e6 < kMinBytes) {
    state.SkipWithError("could not generate the benchmark file");
    return;
  }
  for (auto _ : state) {
    Result<BvhReadResult> r = ReadBvhFile(path);
    if (!r.ok()) {
      state.SkipWithError(r.error().Format().c_str());
      return;
    }
    benchmark::DoNotOptimize(r->clip.values.data());
  }
  state.counters["file_MB"] = FileMegabytes(path);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(FileMegabytes(path) * 1e6));
}
BENCHMARK(BM_BvhParseChoros)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

// Both parsers on the same file in every iteration; counters give both times and the ratio.
void BM_BvhSpeedupOverAssimp(benchmark::State& state) {
  const std::string& path = GeneratedBvhPath();
  if (path.empty()) {
    state.SkipWithError("could not generate the benchmark file");
    return;
  }
  double choros_s = 0.0, assimp_s = 0.0, choros_cpu_s = 0.0, assimp_cpu_s = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = bench::ThreadCpuSeconds();
    Result<BvhReadResult> ours = ReadBvhFile(path);
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = bench::ThreadCpuSeconds();
    const bool theirs = AssimpImport(path);
    const auto t2 = std::chrono::steady_clock::now();
    const double c2 = bench::ThreadCpuSeconds();
    choros_cpu_s += c1 - c0;
    assimp_cpu_s += c2 - c1;
    if (!ours.ok() || !theirs) {
      state.SkipWithError(ours.ok() ? "Assimp failed to import the file"
                                    : ours.error().Format().c_str());
      return;
    }
    choros_s += std::chrono::duration<double>(t1 - t0).count();
    assimp_s += std::chrono::duration<double>(t2 - t1).count();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["file_MB"] = FileMegabytes(path);
  state.counters["choros_s"] = choros_s / n;
  state.counters["assimp_s"] = assimp_s / n;
  state.counters["choros_cpu_s"] = choros_cpu_s / n;
  state.counters["assimp_cpu_s"] = assimp_cpu_s / n;
  state.counters["speedup_wall_x"] = assimp_s / choros_s;
  state.counters["speedup_cpu_x"] = assimp_cpu_s / choros_cpu_s;  // target >= 5
}
BENCHMARK(BM_BvhSpeedupOverAssimp)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

// Writing the same clip (format + atomic write), for reference.
void BM_BvhWrite(benchmark::State& state) {
  const std::string& path = GeneratedBvhPath();
  Result<BvhReadResult> clip = ReadBvhFile(path);
  if (!clip.ok()) {
    state.SkipWithError("could not read the benchmark file");
    return;
  }
  const std::string out = path + ".out.bvh";
  for (auto _ : state) {
    const Status s = WriteBvhFile(out, clip->clip);
    if (!s.ok()) state.SkipWithError(s.error().Format().c_str());
  }
  state.counters["file_MB"] = FileMegabytes(out);
  std::filesystem::remove(out);
}
BENCHMARK(BM_BvhWrite)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace
}  // namespace choros
