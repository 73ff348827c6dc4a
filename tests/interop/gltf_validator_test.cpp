// The Khronos glTF validator (npm gltf-validator, tests/interop/validator) must report zero errors
// and zero warnings for our exports; the only tolerated info is UNUSED_OBJECT (a mesh-less skin).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "core/io/clip_io.h"
#include "core/io/gltf_writer.h"
#include "interop_util.h"
#include "test_clips.h"

namespace choros {
namespace {

// Runs the validator on `path`; adds a test failure naming every issue that is not acceptable.
void ExpectValidatorAccepts(const std::string& path) {
  const std::string node = testing::NodeExecutable();
  ASSERT_FALSE(node.empty()) << "node was not found at configure time: install Debian 'nodejs' and "
                                "re-run cmake";
  ASSERT_TRUE(testing::ValidatorInstalled())
      << "the glTF validator is not installed: run `npm ci --prefix tests/interop/validator`";
  const testing::ProcessRun run = testing::RunProcess(node, {testing::ValidatorScript(), path});
  ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 1) << "validator crashed: " << run.err;
  nlohmann::json report;
  try {
    report = nlohmann::json::parse(run.out);
  } catch (const std::exception& e) {
    FAIL() << "validator output is not JSON (" << e.what() << "): " << run.out << run.err;
  }
  const nlohmann::json& issues = report["issues"];
  EXPECT_EQ(issues["numErrors"], 0) << path << "\n" << issues.dump(1);
  EXPECT_EQ(issues["numWarnings"], 0) << path << "\n" << issues.dump(1);
  for (const nlohmann::json& message : issues["messages"]) {
    const int severity = message["severity"];  // 0 error, 1 warning, 2 info, 3 hint
    if (severity <= 2) {
      EXPECT_EQ(message["code"], "UNUSED_OBJECT") << path << ": " << message.dump();
    }
  }
  EXPECT_EQ(run.exit_code, 0) << run.out;
}

void ExportAndValidate(const Clip& clip, const GltfWriteOptions& options, const std::string& name) {
  const std::string dir = testing::MakeUniqueTempDir("validator");
  for (const std::string extension : {".glb", ".gltf"}) {
    const std::string path = dir + "/" + name + extension;
    const Status written = WriteGltfFile(clip, path, options);
    ASSERT_TRUE(written.ok()) << written.error().Format();
    ExpectValidatorAccepts(path);
  }
  std::filesystem::remove_all(dir);
}

TEST(GltfValidator, AcceptsSyntheticClipWithMesh) { ExportAndValidate(testing::MakeTestClip(), {}, "synthetic"); }

TEST(GltfValidator, AcceptsSyntheticClipWithoutMeshAndWithPatterns) {
  GltfWriteOptions options;
  options.mesh = false;
  options.extra_animations = {{"pattern_0", {0, 12}}, {"pattern_1", {12, 24}}, {"pattern_2", {24, 40}}};
  ExportAndValidate(testing::MakeTestClip(), options, "patterns");
}

TEST(GltfValidator, AcceptsOneFrameClip) { ExportAndValidate(testing::MakeTestClip(1), {}, "one_frame"); }

TEST(GltfValidator, AcceptsEveryBvhInSharedData) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data at " CHOROS_SHARED_DIR "/data";
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(testing::SharedDataPath(""))) {
    if (entry.path().extension() != ".bvh") continue;
    SCOPED_TRACE(entry.path().string());
    Result<Clip> clip = LoadClip(entry.path().string());
    ASSERT_TRUE(clip.ok()) << clip.error().Format();
    const std::string dir = testing::MakeUniqueTempDir("validator_bvh");
    const std::string path = dir + "/" + entry.path().stem().string() + ".glb";
    const Status written = WriteGltfFile(*clip, path, {});
    ASSERT_TRUE(written.ok()) << written.error().Format();
    ExpectValidatorAccepts(path);
    std::filesystem::remove_all(dir);
    ++files;
  }
  EXPECT_GE(files, 10);
}

}  // namespace
}  // namespace choros
