// The Khronos glTF validator (npm gltf-validator, tests/interop/validator) must report zero errors
// and zero warnings for our exports; the only tolerated info is UNUSED_OBJECT (a mesh-less skin).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "core/io/clip_io.h"
#include "core/io/gltf_writer.h"
#include "core/sample/sample_dance.h"
#include "core/synthesis/synthesize.h"
#include "interop_util.h"
#include "test_clips.h"

namespace choros {
namespace {

void ExportAndValidate(const Clip& clip, const GltfWriteOptions& options, const std::string& name) {
  const std::string dir = testing::MakeUniqueTempDir("validator");
  for (const std::string extension : {".glb", ".gltf"}) {
    const std::string path = dir + "/" + name + extension;
    const Status written = WriteGltfFile(clip, path, options);
    ASSERT_TRUE(written.ok()) << written.error().Format();
    testing::ExpectGltfValidatorAccepts(path);
  }
  std::filesystem::remove_all(dir);
}

TEST(GltfValidator, AcceptsSyntheticClipWithMesh) {
  ExportAndValidate(testing::MakeTestClip(), {}, "synthetic");
}

TEST(GltfValidator, AcceptsSyntheticClipWithoutMeshAndWithPatterns) {
  GltfWriteOptions options;
  options.mesh = false;
  options.extra_animations = {
      {"pattern_0", {0, 12}}, {"pattern_1", {12, 24}}, {"pattern_2", {24, 40}}};
  ExportAndValidate(testing::MakeTestClip(), options, "patterns");
}

TEST(GltfValidator, AcceptsOneFrameClip) {
  ExportAndValidate(testing::MakeTestClip(1), {}, "one_frame");
}

TEST(GltfValidator, AcceptsEveryBvhInSharedData) {
  if (!testing::SharedDataAvailable())
    GTEST_SKIP() << "no shared data at " CHOROS_SHARED_DIR "/data";
  int files = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(testing::SharedDataPath(""))) {
    if (entry.path().extension() != ".bvh") continue;
    SCOPED_TRACE(entry.path().string());
    Result<Clip> clip = LoadClip(entry.path().string());
    ASSERT_TRUE(clip.ok()) << clip.error().Format();
    const std::string dir = testing::MakeUniqueTempDir("validator_bvh");
    const std::string path = dir + "/" + entry.path().stem().string() + ".glb";
    const Status written = WriteGltfFile(*clip, path, {});
    ASSERT_TRUE(written.ok()) << written.error().Format();
    testing::ExpectGltfValidatorAccepts(path);
    std::filesystem::remove_all(dir);
    ++files;
  }
  EXPECT_GE(files, 10);
}

TEST(GltfValidator, AcceptsFbxAndGltfImportsReexported) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  for (const char* file : {"cmu-fbx-isaacgymenvs/55_01_cmu.fbx", "khronos-fox-gltf/Fox.glb"}) {
    SCOPED_TRACE(file);
    Result<Clip> clip = LoadClip(testing::SharedDataPath(file));
    ASSERT_TRUE(clip.ok()) << clip.error().Format();
    ExportAndValidate(*clip, {}, "import");
  }
}

// The sample dance with every period as its own named animation.
TEST(GltfValidator, AcceptsSampleDanceWithPatternAnimations) {
  Result<SampleDance> dance = GenerateSampleDance({});
  ASSERT_TRUE(dance.ok()) << dance.error().Format();
  GltfWriteOptions options;
  for (size_t k = 0; k < dance->period_starts.size(); ++k) {
    const int end =
        k + 1 < dance->period_starts.size() ? dance->period_starts[k + 1] : dance->dance_end_frame;
    options.extra_animations.push_back(
        {"pattern_" + std::to_string(k), {dance->period_starts[k], end}});
  }
  ExportAndValidate(dance->clip, options, "sample");
}

// A synthesised dance, with the patterns of its take beside it, and through SaveClip (what
// `choros-cli synth -o OUT.glb` uses).
TEST(GltfValidator, AcceptsSynthesisedDance) {
  SampleDanceSettings sample_settings;
  sample_settings.periods = 8;
  Result<SampleDance> sample = GenerateSampleDance(sample_settings);
  ASSERT_TRUE(sample.ok()) << sample.error().Format();
  std::vector<int> boundaries = sample->period_starts;
  boundaries.push_back(sample->dance_end_frame);
  SynthesisSettings settings;
  settings.output_frames = 600;
  Result<Dance> dance = SynthesizeDance({sample->clip}, {boundaries}, settings, {});
  ASSERT_TRUE(dance.ok()) << dance.error().Format();
  ASSERT_EQ(dance->clip.frame_count(), 600);
  GltfWriteOptions options;
  for (const Pattern& p : dance->patterns.patterns) {
    options.extra_animations.push_back({"pattern_" + std::to_string(p.id), p.frames,
                                        &dance->patterns.takes[static_cast<size_t>(p.take)]});
  }
  ExportAndValidate(dance->clip, options, "synthesised");
  const std::string path = testing::MakeUniqueTempDir("validator_synth") + "/dance.glb";
  ASSERT_TRUE(SaveClip(path, dance->clip).ok());
  testing::ExpectGltfValidatorAccepts(path);
}

}  // namespace
}  // namespace choros
