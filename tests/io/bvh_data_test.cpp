// Every real BVH in the shared data set: loads, round-trips through the writer, and survives every
// prefix (at a stride). Skipped when the shared data is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/base/file_util.h"
#include "core/io/bvh_reader.h"
#include "core/io/bvh_writer.h"
#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"

namespace choros {
namespace {

std::string DataDir() { return std::string(CHOROS_SHARED_DIR) + "/data"; }

std::vector<std::string> RealBvhFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(DataDir())) {
    if (entry.is_regular_file() && FileExtension(entry.path().string()) == "bvh") {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

#define SKIP_WITHOUT_DATA() \
  if (!std::filesystem::is_directory(DataDir())) GTEST_SKIP() << "no shared data"

TEST(BvhRealData, EveryFileLoadsWithoutWarnings) {
  SKIP_WITHOUT_DATA();
  const std::vector<std::string> files = RealBvhFiles();
  ASSERT_EQ(files.size(), 16u);
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    const Result<BvhReadResult> read = ReadBvhFile(path);
    ASSERT_TRUE(read.ok()) << read.error().Format();
    EXPECT_TRUE(read->warnings.empty());
    EXPECT_TRUE(read->clip.Validate().ok());
    EXPECT_GT(read->clip.frame_count(), 0);
  }
}

TEST(BvhRealData, MatchesDocumentedCounts) {
  SKIP_WITHOUT_DATA();
  // Figures from /work/shared/data/SOURCES.md.
  struct Expected {
    const char* path;
    int joints;  // ROOT + JOINT
    int end_sites;
    int channels;
    int frames;
    double fps;
  };
  const Expected expected[] = {
      {"cmu-salsa-outworldz/60_01_scaled.bvh", 43, 14, 132, 2242, 120.005},
      {"cmu-cgspeed-jonathanalderson/05_02.bvh", 31, 7, 96, 1124, 120.0},
      {"cmu-cgspeed-jonathanalderson/02_01.bvh", 31, 7, 96, 343, 120.005},
      {"bandai-namco-motiondataset/dataset-1_run_normal_001.bvh", 22, 5, 132, 24, 30.0},
  };
  for (const Expected& e : expected) {
    SCOPED_TRACE(e.path);
    const Result<BvhReadResult> read = ReadBvhFile(DataDir() + "/" + e.path);
    ASSERT_TRUE(read.ok()) << read.error().Format();
    const Clip& clip = read->clip;
    EXPECT_EQ(clip.skeleton.animated_joint_count(), e.joints);
    EXPECT_EQ(clip.skeleton.joint_count() - clip.skeleton.animated_joint_count(), e.end_sites);
    EXPECT_EQ(clip.channel_count(), e.channels);
    EXPECT_EQ(clip.frame_count(), e.frames);
    EXPECT_NEAR(clip.frame_rate_hz, e.fps, 1e-3);
  }
}

TEST(BvhRealData, CgspeedRootUsesZyxAndMixedLineEndsParse) {
  SKIP_WITHOUT_DATA();
  const Result<BvhReadResult> read =
      ReadBvhFile(DataDir() + "/cmu-cgspeed-jonathanalderson/05_16.bvh");
  ASSERT_TRUE(read.ok()) << read.error().Format();
  EXPECT_EQ(read->clip.skeleton.joints[0].name, "Hips");
  EXPECT_EQ(read->clip.skeleton.RotationOrderLabel(0), "ZYX");
  EXPECT_NEAR(read->clip.frame_rate_hz, 1.0 / 0.0083333, 1e-9);
}

// Read -> write -> read keeps the hierarchy, the frame time and world joint positions.
TEST(BvhRealData, RoundTripKeepsHierarchyFrameTimeAndWorldPositions) {
  SKIP_WITHOUT_DATA();
  const std::string dir =
      (std::filesystem::temp_directory_path() / "choros_test_bvh_roundtrip").string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const std::string& path : RealBvhFiles()) {
    SCOPED_TRACE(path);
    const Result<Clip> original = LoadClip(path);
    ASSERT_TRUE(original.ok()) << original.error().Format();
    const std::string written = dir + "/" + std::filesystem::path(path).filename().string();
    const Status saved = SaveClip(written, *original);
    ASSERT_TRUE(saved.ok()) << saved.error().Format();
    const Result<Clip> again = LoadClip(written);
    ASSERT_TRUE(again.ok()) << again.error().Format();

    const Skeleton& a = original->skeleton;
    const Skeleton& b = again->skeleton;
    ASSERT_EQ(a.joint_count(), b.joint_count());
    for (int j = 0; j < a.joint_count(); ++j) {
      EXPECT_EQ(a.joints[static_cast<size_t>(j)].parent, b.joints[static_cast<size_t>(j)].parent);
      EXPECT_EQ(a.joints[static_cast<size_t>(j)].end_site,
                b.joints[static_cast<size_t>(j)].end_site);
      if (!a.joints[static_cast<size_t>(j)].end_site) {
        EXPECT_EQ(a.joints[static_cast<size_t>(j)].name, b.joints[static_cast<size_t>(j)].name);
      }
    }
    EXPECT_NEAR(again->frame_rate_hz, original->frame_rate_hz, 1e-7 * original->frame_rate_hz);
    ASSERT_EQ(again->frame_count(), original->frame_count());
    const Eigen::MatrixXd pa = WorldPositions(*original);
    const Eigen::MatrixXd pb = WorldPositions(*again);
    const double tolerance = 1e-4 * RestPoseExtent(a);
    EXPECT_LE((pa - pb).cwiseAbs().maxCoeff(), tolerance);
  }
  std::filesystem::remove_all(dir);
}

// Truncating a real file anywhere gives a clip or an error, never a crash (runs under asan too).
TEST(BvhRealData, EveryPrefixAtAStrideParsesOrFails) {
  SKIP_WITHOUT_DATA();
  for (const std::string& path : RealBvhFiles()) {
    SCOPED_TRACE(path);
    const Result<std::string> bytes = ReadFileBytes(path);
    ASSERT_TRUE(bytes.ok());
    const size_t stride = std::max<size_t>(1, bytes->size() / 120);
    int errors = 0;
    for (size_t n = 0; n < bytes->size(); n += stride) {
      // A copy of exactly n bytes, so asan sees any read past the end.
      const std::string prefix = bytes->substr(0, n);
      const Result<BvhReadResult> r = ParseBvh(prefix, "prefix.bvh");
      if (!r.ok()) {
        ++errors;
        EXPECT_FALSE(r.error().message.empty());
        EXPECT_GT(r.error().line, 0);
      }
    }
    EXPECT_GT(errors, 0);
  }
}

}  // namespace
}  // namespace choros
