// Retargeting's output pinned: fingerprints of the values matrix (random projections, so a change
// of one value anywhere moves them) and the report, recorded from the implementation before its
// speed-up, for the synthetic sample onto re-proportioned and rest-rotated copies of its skeleton
// and for real takes onto the test characters and the other BVH skeletons. A faster Retarget must
// give the same clip to within rounding. Test characters from ../shared/data/characters:
// CesiumMan by Cesium, CC BY 4.0; KayKit Knight by Kay Lousberg, CC0.
#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>

#include "core/base/file_util.h"
#include "core/io/clip_io.h"
#include "core/retarget/retarget.h"
#include "core/sample/sample_dance.h"
#include "tests/support/reproportioned.h"
#include "tests/support/rest_rotated.h"
#include "tests/support/shared_data.h"

namespace choros {
namespace {

constexpr int kProjections = 4;

struct Fingerprint {
  int rows = 0;
  int cols = 0;
  std::array<double, kProjections> projection{};
  int locked_runs = 0;
  int unreachable_frames = 0;
  double scale = 0.0;
};

Fingerprint Print(const RetargetResult& result) {
  const Eigen::MatrixXd& values = result.clip.values;
  Fingerprint print;
  print.rows = static_cast<int>(values.rows());
  print.cols = static_cast<int>(values.cols());
  for (int k = 0; k < kProjections; ++k) {
    std::uint64_t state = 1000u + static_cast<std::uint64_t>(k);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < values.size(); ++i)
      sum += testing::SplitMixWeight(state) * values.data()[i];
    print.projection[static_cast<size_t>(k)] = sum;
  }
  print.locked_runs = result.report.locked_runs;
  print.unreachable_frames = result.report.unreachable_frames;
  print.scale = result.report.scale;
  return print;
}

// With CHOROS_RETARGET_DUMP_DIR set, each values matrix is also compared value by value with the
// file of its name there (raw doubles; written when absent), for finding what a change moved.
void CompareWithDump(const std::string& what, const Eigen::MatrixXd& values) {
  const char* dir = std::getenv("CHOROS_RETARGET_DUMP_DIR");
  if (dir == nullptr) return;
  std::string name = what;
  for (char& ch : name) {
    if (std::isalnum(static_cast<unsigned char>(ch)) == 0) ch = '_';
  }
  const std::string path = std::string(dir) + "/" + name + ".bin";
  const std::string_view bytes(reinterpret_cast<const char*>(values.data()),
                               sizeof(double) * static_cast<size_t>(values.size()));
  Result<std::string> old = ReadFileBytes(path);
  if (!old.ok()) {
    EXPECT_TRUE(WriteFileAtomically(path, bytes).ok()) << path;
    return;
  }
  ASSERT_EQ(old->size(), bytes.size()) << what;
  double worst = 0.0;
  Eigen::Index at = 0;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    double before = 0.0;
    std::memcpy(&before, old->data() + sizeof(double) * static_cast<size_t>(i), sizeof(double));
    const double d = std::abs(values.data()[i] - before);
    if (d > worst) {
      worst = d;
      at = i;
    }
  }
  std::printf("  largest difference from %s: %.3g at frame %d channel %d\n", path.c_str(), worst,
              static_cast<int>(at % values.rows()), static_cast<int>(at / values.rows()));
  EXPECT_LE(worst, 1e-9) << what;
}

void ExpectPinned(const std::string& what, const RetargetResult& result,
                  const Fingerprint& pinned) {
  CompareWithDump(what, result.clip.values);
  const Fingerprint print = Print(result);
  std::printf("{%d, %d, {%.17g, %.17g, %.17g, %.17g}, %d, %d, %.17g},  // %s\n", print.rows,
              print.cols, print.projection[0], print.projection[1], print.projection[2],
              print.projection[3], print.locked_runs, print.unreachable_frames, print.scale,
              what.c_str());
  EXPECT_EQ(print.rows, pinned.rows) << what;
  EXPECT_EQ(print.cols, pinned.cols) << what;
  for (int k = 0; k < kProjections; ++k) {
    EXPECT_NEAR(print.projection[static_cast<size_t>(k)], pinned.projection[static_cast<size_t>(k)],
                1e-9)
        << what << " projection " << k;
  }
  EXPECT_EQ(print.locked_runs, pinned.locked_runs) << what;
  EXPECT_EQ(print.unreachable_frames, pinned.unreachable_frames) << what;
  EXPECT_NEAR(print.scale, pinned.scale, 1e-12) << what;
}

RetargetResult RetargetOnto(const Clip& source, const Character& character) {
  Result<JointMap> map =
      AutoMapJoints(MakeRigView(source.skeleton, "source"), MakeRigView(character));
  EXPECT_TRUE(map.ok()) << map.error().Format();
  if (!map.ok()) return {};
  Result<RetargetResult> out = Retarget(source, character, *map);
  EXPECT_TRUE(out.ok()) << out.error().Format();
  return out.ok() ? *out : RetargetResult{};
}

TEST(RetargetPinned, SampleOntoReproportionedAndRestRotatedCopies) {
  SampleDanceSettings settings;
  settings.periods = 6;
  Result<SampleDance> dance = GenerateSampleDance(settings);
  ASSERT_TRUE(dance.ok());
  const Character reproportioned = testing::ReproportionedCharacter(dance->clip.skeleton);
  ExpectPinned("sample -> reproportioned", RetargetOnto(dance->clip, reproportioned),
               {287,
                66,
                {5843.6594951804263, -301.24875335178649, 3170.0480579175405, 2103.2965858651291},
                26,
                0,
                1.1499999999999997});
  ExpectPinned(
      "sample -> rest-rotated", RetargetOnto(dance->clip, testing::RestRotatedCopy(reproportioned)),
      {287,
       66,
       {-1587.2488570439923, -219.34467980062453, -1725.1686864404262, -7708.2920196375208},
       26,
       0,
       1.1499999999999997});
}

TEST(RetargetPinned, RealTakesOntoCharactersAndSkeletons) {
  struct Case {
    const char* source;
    const char* target;
    Fingerprint pinned;
  };
  const std::vector<Case> cases = {
      {"cmu-salsa-outworldz/61_01_scaled.bvh",
       "characters/CesiumMan.glb",
       {2242,
        60,
        {13066.297239995698, -4987.0562631819048, -29619.972079532716, -13796.959448193345},
        42,
        0,
        0.98411814951502197}},
      {"cmu-salsa-outworldz/61_01_scaled.bvh",
       "characters/KayKit_Knight.glb",
       {2242,
        129,
        {17054.714794255284, -22502.466289349672, 48266.540585818679, 7402.0772083392085},
        42,
        0,
        0.41429998973553234}},
      {"cmu-salsa-outworldz/61_01_scaled.bvh",
       "cmu-cgspeed-jonathanalderson/02_01.bvh",
       {2242,
        96,
        {14036.239395070006, -23122.170115780566, -14767.385626622845, -10801.99110099931},
        42,
        0,
        27.121684565364856}},
      {"cmu-salsa-outworldz/61_01_scaled.bvh",
       "bandai-namco-motiondataset/dataset-2_walk_normal_001.bvh",
       {2242,
        72,
        {-17156.345312965947, 6959.661006203989, -26226.743984195276, 7350.5300436453826},
        42,
        0,
        132.9351530283987}},
      {"bandai-namco-motiondataset/dataset-1_walk_normal_001.bvh",
       "characters/CesiumMan.glb",
       {195,
        60,
        {-2534.6326677886841, -2011.4167703152837, 3340.8835830508542, -608.86079497370633},
        13,
        46,
        0.0073976626917318378}},
      {"cmu-cgspeed-jonathanalderson/02_01.bvh",
       "characters/KayKit_Knight.glb",
       {343,
        129,
        {189.34245326937679, -5719.848206159304, 5117.8212626023151, 5671.3679108782771},
        4,
        0,
        0.015225534312980023}},
  };
  if (!std::filesystem::exists(testing::SharedDataPath(cases[0].source)))
    GTEST_SKIP() << "../shared/data absent";
  for (const Case& c : cases) {
    Result<Clip> source = LoadClip(testing::SharedDataPath(c.source));
    ASSERT_TRUE(source.ok()) << source.error().Format();
    Result<Character> character = LoadCharacter(testing::SharedDataPath(c.target));
    ASSERT_TRUE(character.ok()) << character.error().Format();
    ExpectPinned(std::string(c.source) + " -> " + c.target, RetargetOnto(*source, *character),
                 c.pinned);
  }
}

}  // namespace
}  // namespace choros
