// Progress and cancellation of LoadClip through LoadOptions::task: BVH (progress by bytes, a cancel
// check every 4096 rows) and an Assimp format (a GLB written by core's glTF writer, and the CMU FBX
// of the shared data when it is there). Errors of a load with a task equal those without one.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/base/task.h"
#include "core/io/clip_io.h"
#include "tests/io/chain_clip.h"
#include "tests/support/tiny_bvh.h"

namespace choros {
namespace {

namespace fs = std::filesystem;

fs::path TestDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("choros_test_load_progress_" + name);
  fs::create_directories(dir);
  return dir;
}

// Records every progress report; cancels once a report reaches `cancel_at` (never when > 1).
struct Recorder {
  std::atomic<bool> cancel{false};
  std::vector<double> reports;
  double cancel_at = 2.0;
  TaskContext Task() {
    return TaskContext(&cancel, [this](double f) {
      reports.push_back(f);
      if (f >= cancel_at) cancel.store(true);
    });
  }
};

void ExpectMonotonicToOne(const std::vector<double>& reports, size_t at_least) {
  ASSERT_GE(reports.size(), at_least);
  for (size_t i = 0; i < reports.size(); ++i) {
    EXPECT_GE(reports[i], 0.0) << i;
    EXPECT_LE(reports[i], 1.0) << i;
    if (i > 0) {
      EXPECT_GE(reports[i], reports[i - 1]) << "report " << i << " went backwards";
    }
  }
  EXPECT_EQ(reports.back(), 1.0);
}

void ExpectCancelled(const Result<Clip>& clip) {
  ASSERT_FALSE(clip.ok());
  EXPECT_EQ(clip.error().message, "cancelled");
  EXPECT_TRUE(IsCancelledError(clip.error())) << clip.error().Format();
}

class BvhLoadProgress : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // 20 joints, 63 channels, 40000 rows: ~10 reports at one per 4096 rows.
    path_ = (TestDir("bvh") / "long.bvh").string();
    ASSERT_TRUE(SaveClip(path_, testing::MakeChainClip(20, 40000, 30.0)).ok());
  }
  static std::string path_;
};
std::string BvhLoadProgress::path_;

TEST_F(BvhLoadProgress, ReportsMonotonicProgressEndingAtOne) {
  Recorder recorder;
  LoadOptions options;
  options.task = recorder.Task();
  Result<Clip> clip = LoadClip(path_, options);
  ASSERT_TRUE(clip.ok()) << clip.error().Format();
  EXPECT_EQ(clip->frame_count(), 40000);
  ExpectMonotonicToOne(recorder.reports, 9);
  // By bytes: the report at row 4096 of 40000 lies near 4096 / 40000 (the hierarchy is small).
  EXPECT_NEAR(recorder.reports.front(), 4096.0 / 40000.0, 0.01);
  // The same clip as without a task.
  Result<Clip> plain = LoadClip(path_);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->values, clip->values);
}

TEST_F(BvhLoadProgress, CancelMidwayReturnsCancelled) {
  Recorder recorder;
  recorder.cancel_at = 0.4;
  LoadOptions options;
  options.task = recorder.Task();
  ExpectCancelled(LoadClip(path_, options));
  // It stopped at the next check after the cancel: no report after the one that cancelled.
  ASSERT_FALSE(recorder.reports.empty());
  EXPECT_GE(recorder.reports.back(), 0.4);
  EXPECT_LT(recorder.reports.back(), 0.6);
  EXPECT_EQ(std::count_if(recorder.reports.begin(), recorder.reports.end(),
                          [](double f) { return f >= 0.4; }),
            1);
}

TEST_F(BvhLoadProgress, CancelledBeforeStartReadsNothing) {
  Recorder recorder;
  recorder.cancel.store(true);
  LoadOptions options;
  options.task = recorder.Task();
  ExpectCancelled(LoadClip(path_, options));
  EXPECT_TRUE(recorder.reports.empty());
}

TEST(BvhLoadProgressErrors, ErrorsWithATaskAreTheSameAsWithout) {
  const fs::path dir = TestDir("errors");
  const std::string bad = (dir / "bad.bvh").string();
  testing::TinyBvh bvh;
  bvh.root_channels = "Xposition Yposition Zposition";
  bvh.chain.clear();
  bvh.end_site = {0, 1, 0};
  bvh.frame_time = "0.033";
  bvh.frames = {"0 0 0", "0 zero 0"};  // line 15
  testing::WriteTinyBvh(bad, bvh);
  for (const std::string& path : {bad, (dir / "missing.bvh").string(), (dir / "x.xyz").string()}) {
    Recorder recorder;
    LoadOptions options;
    options.task = recorder.Task();
    const Result<Clip> with_task = LoadClip(path, options);
    const Result<Clip> without = LoadClip(path);
    ASSERT_FALSE(with_task.ok()) << path;
    ASSERT_FALSE(without.ok()) << path;
    EXPECT_EQ(with_task.error().Format(), without.error().Format());
    EXPECT_FALSE(IsCancelledError(with_task.error()));
  }
  EXPECT_EQ(LoadClip(bad).error().Format(), bad + ":15:3: expected a number, found 'zero'");
}

// Assimp: a GLB of the chain clip (core's glTF writer), read back through Assimp. The import
// (Assimp's read) is reported as the first kImportEnd of the progress (assimp_reader.h).
constexpr double kImportEnd = 0.4;

class AssimpLoadProgress : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    path_ = (TestDir("assimp") / "chain.glb").string();
    SaveOptions save;
    save.mesh = false;
    ASSERT_TRUE(SaveClip(path_, testing::MakeChainClip(8, 1200, 30.0), save).ok());
  }
  static std::string path_;
};
std::string AssimpLoadProgress::path_;

TEST_F(AssimpLoadProgress, ReportsMonotonicProgressEndingAtOne) {
  Recorder recorder;
  LoadOptions options;
  options.task = recorder.Task();
  Result<Clip> clip = LoadClip(path_, options);
  ASSERT_TRUE(clip.ok()) << clip.error().Format();
  EXPECT_EQ(clip->frame_count(), 1200);
  ExpectMonotonicToOne(recorder.reports, 4);
  // Assimp's progress handler reported the end of its read (0.4 of the whole), then the frames.
  EXPECT_NE(std::find(recorder.reports.begin(), recorder.reports.end(), kImportEnd),
            recorder.reports.end());
  EXPECT_TRUE(std::any_of(recorder.reports.begin(), recorder.reports.end(),
                          [](double f) { return f > kImportEnd && f < 1.0; }));
  Result<Clip> plain = LoadClip(path_);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->values, clip->values);
}

TEST_F(AssimpLoadProgress, CancelThroughAssimpsProgressHandlerReturnsCancelled) {
  // Cancelled from inside Assimp's callback at the end of its read: the handler answers false
  // and the import returns "cancelled" before any frame is evaluated.
  Recorder recorder;
  recorder.cancel_at = kImportEnd;
  LoadOptions options;
  options.task = recorder.Task();
  ExpectCancelled(LoadClip(path_, options));
  ASSERT_FALSE(recorder.reports.empty());
  EXPECT_EQ(recorder.reports.back(), kImportEnd);
}

TEST_F(AssimpLoadProgress, CancelDuringTheFramesReturnsCancelled) {
  Recorder recorder;
  recorder.cancel_at = 0.6;
  LoadOptions options;
  options.task = recorder.Task();
  ExpectCancelled(LoadClip(path_, options));
  ASSERT_FALSE(recorder.reports.empty());
  EXPECT_GE(recorder.reports.back(), 0.6);
  EXPECT_LT(recorder.reports.back(), 1.0);
}

TEST_F(AssimpLoadProgress, CancelledBeforeStartReturnsCancelled) {
  Recorder recorder;
  recorder.cancel.store(true);
  LoadOptions options;
  options.task = recorder.Task();
  ExpectCancelled(LoadClip(path_, options));
}

TEST(AssimpLoadProgressErrors, ErrorsWithATaskAreTheSameAsWithout) {
  const fs::path dir = TestDir("assimp_errors");
  const std::string garbage = (dir / "garbage.fbx").string();
  {
    std::ofstream out(garbage);
    out << "this is not an FBX file\n";
  }
  for (const std::string& path : {garbage, (dir / "missing.fbx").string()}) {
    Recorder recorder;
    LoadOptions options;
    options.task = recorder.Task();
    const Result<Clip> with_task = LoadClip(path, options);
    const Result<Clip> without = LoadClip(path);
    ASSERT_FALSE(with_task.ok()) << path;
    ASSERT_FALSE(without.ok()) << path;
    EXPECT_EQ(with_task.error().Format(), without.error().Format());
  }
}

// The real thing: a 1.1 MB CMU FBX (Isaac Gym AMP motions) from the shared data.
TEST(AssimpLoadProgressFbx, CmuFbxReportsProgressAndCancels) {
  const std::string fbx =
      std::string(CHOROS_SHARED_DIR) + "/data/cmu-fbx-isaacgymenvs/55_01_cmu.fbx";
  if (!fs::exists(fbx)) GTEST_SKIP() << fbx << " is not available";
  Recorder recorder;
  LoadOptions options;
  options.task = recorder.Task();
  Result<Clip> clip = LoadClip(fbx, options);
  ASSERT_TRUE(clip.ok()) << clip.error().Format();
  ExpectMonotonicToOne(recorder.reports, 3);
  Result<Clip> plain = LoadClip(fbx);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->values, clip->values);

  for (const double at : {kImportEnd, 0.7}) {
    Recorder cancelling;
    cancelling.cancel_at = at;
    LoadOptions cancel_options;
    cancel_options.task = cancelling.Task();
    ExpectCancelled(LoadClip(fbx, cancel_options));
    EXPECT_LT(cancelling.reports.back(), 1.0);
  }
}

}  // namespace
}  // namespace choros
