// Segmentation of real captures in /work/shared/data: consistency checks (period lengths spread,
// where each period starts in the step cycle), with the figures printed for the record next to
// the earlier baseline (Euler-angle signal, plain FFT maximum over 0.8-12 s) of the same run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/analysis/segmentation.h"
#include "core/io/clip_io.h"
#include "tests/analysis/real_take_metrics.h"

namespace choros {
namespace {

using testing::MeasureSegmentation;
using testing::SegmentationFigures;

std::string SharedData() { return std::string(CHOROS_SHARED_DIR) + "/data/"; }

std::vector<std::string> AllBvhFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(SharedData())) {
    if (entry.path().extension() == ".bvh") {
      files.push_back(std::filesystem::relative(entry.path(), SharedData()).string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

SegmentationSettings BaselineSettings() {
  SegmentationSettings s;
  s.free_start = true;
  s.lead_in_speed = 0.0;  // free start trimmed only within the L_max windows then
  s.signal.representation = SignalRepresentation::kEulerAngles;
  s.signal.periodicity_weights = false;
  s.period.confirm_with_autocorrelation = false;
  s.period.min_period_s = 0.8;
  s.period.max_period_s = 12.0;
  return s;
}

SegmentationSettings CurrentSettings() {
  SegmentationSettings s;
  s.free_start = true;  // cgspeed frame 0 is a T-pose; takes start and end off-phase
  return s;
}

std::string Row(const Result<Segmentation>& s, const Clip& clip) {
  char text[256];
  if (!s.ok()) {
    std::snprintf(text, sizeof text, "error: %s", s.error().message.c_str());
    return text;
  }
  const SegmentationFigures f = MeasureSegmentation(clip, *s);
  std::snprintf(text, sizeof text,
                "p %2d  P^ %5.3f  mean %5.3f  cv %5.3f  pose %4.2f  feet %4.2f  phase %4.2f  "
                "trimmed %4.2f/%4.2f s  %s",
                f.periods, f.nominal_period_s, f.mean_length_s, f.length_cv, f.pose_ratio,
                f.feet_ratio, f.phase_concentration, s->lead_in_frames / clip.frame_rate_hz,
                s->tail_frames / clip.frame_rate_hz, f.lower_foot.c_str());
  return text;
}

struct Expectation {
  std::string file;
  double min_period_s, max_period_s;  // where P^ must fall
  double max_length_cv;
  // Walks: every period starts at the same point of the step cycle. KNOWN LIMITATION on the salsa
  // takes: P^ is now the half basic and the lengths are regular, but the boundaries do not yet sit
  // at one point of the step cycle (feet ratio ~0.7-1.0), so only P^ and the spread are asserted.
  bool step_phase_consistent;
};

TEST(RealTakes, SegmentationsAreConsistent) {
  if (!std::filesystem::exists(SharedData())) GTEST_SKIP() << "no shared data";
  const std::vector<Expectation> takes = {
      {"bandai-namco-motiondataset/dataset-2_walk_normal_001.bvh", 1.0, 1.2, 0.05, true},
      {"bandai-namco-motiondataset/dataset-1_walk_normal_001.bvh", 1.0, 1.2, 0.05, true},
      {"bandai-namco-motiondataset/dataset-1_walk_happy_001.bvh", 0.95, 1.15, 0.05, true},
      {"cmu-cgspeed-jonathanalderson/02_01.bvh", 1.0, 1.2, 0.05, true},
      // Salsa: the autocorrelation of the feet peaks at ~0.5 s (step), ~1.47 s (half basic) and
      // ~2.93 s (basic); the Euler baseline gave no segmentation or ~0.87 s here.
      {"cmu-salsa-outworldz/60_04_scaled.bvh", 1.3, 1.6, 0.15, false},
      {"cmu-salsa-outworldz/61_01_scaled.bvh", 1.3, 1.6, 0.15, false},
      {"cmu-salsa-outworldz/61_04_scaled.bvh", 1.3, 1.6, 0.15, false},
  };
  for (const Expectation& take : takes) {
    Result<Clip> clip = LoadClip(SharedData() + take.file);
    ASSERT_TRUE(clip.ok()) << clip.error().Format();
    Result<Segmentation> s = SegmentClip(*clip, CurrentSettings());
    ASSERT_TRUE(s.ok()) << take.file << ": " << s.error().message;
    const SegmentationFigures f = MeasureSegmentation(*clip, *s);
    EXPECT_GE(f.periods, 2) << take.file;
    for (size_t k = 0; k + 1 < s->boundaries.size(); ++k) {
      const int length = s->boundaries[k + 1] - s->boundaries[k];
      EXPECT_GE(length, s->min_length) << take.file;
      EXPECT_LE(length, s->max_length) << take.file;
    }
    EXPECT_GE(f.nominal_period_s, take.min_period_s) << take.file;
    EXPECT_LE(f.nominal_period_s, take.max_period_s) << take.file;
    EXPECT_LE(f.length_cv, take.max_length_cv) << take.file;
    if (take.step_phase_consistent) {
      EXPECT_LT(f.pose_ratio, 0.3) << take.file;
      EXPECT_LT(f.feet_ratio, 0.3) << take.file;
      EXPECT_GT(f.phase_concentration, 0.95) << take.file;
    }
    if (take.file.find("salsa") != std::string::npos) {
      // The dancers stand, then warm up, for 0.7-1.6 s: free start leaves it out of the periods.
      EXPECT_GE(s->lead_in_frames / clip->frame_rate_hz, 0.5) << take.file;
      EXPECT_GE(s->boundaries.front(), s->lead_in_frames) << take.file;
    }
  }
}

// Sum over the rotation channels of |change| from frame `f` to `f + 1`, in degrees.
double RotationChange(const Clip& clip, int f) {
  double sum = 0.0;
  for (int j = 0; j < clip.skeleton.joint_count(); ++j) {
    for (Channel c : {Channel::kXrotation, Channel::kYrotation, Channel::kZrotation}) {
      const int column = clip.skeleton.ChannelColumn(j, c);
      if (column >= 0) sum += std::abs(clip.values(f + 1, column) - clip.values(f, column));
    }
  }
  return sum;
}

// Some converters (cgspeed's CMU set) put a T-pose in frame 0, followed by a jump to the dance.
// Wherever the shared data has one, no period may contain it.
TEST(RealTakes, AFirstFrameTPoseIsLeftOutOfThePeriods) {
  if (!std::filesystem::exists(SharedData())) GTEST_SKIP() << "no shared data";
  int takes_with_a_t_pose = 0;
  for (const std::string& file : AllBvhFiles()) {
    Result<Clip> clip = LoadClip(SharedData() + file);
    ASSERT_TRUE(clip.ok()) << clip.error().Format();
    if (clip->frame_count() < 3) continue;
    std::vector<double> changes;
    for (int f = 1; f + 1 < clip->frame_count(); ++f) changes.push_back(RotationChange(*clip, f));
    std::nth_element(changes.begin(), changes.begin() + changes.size() / 2, changes.end());
    const double median = changes[changes.size() / 2];
    // cgspeed's T-pose frames jump 22-35 times the median change; every other take's first
    // change is under 10 times it.
    if (RotationChange(*clip, 0) < 15.0 * std::max(median, 1e-3)) continue;
    ++takes_with_a_t_pose;
    Result<Segmentation> s = SegmentClip(*clip, CurrentSettings());
    ASSERT_TRUE(s.ok()) << file << ": " << s.error().message;
    EXPECT_GE(s->boundaries.front(), 1) << file << ": frame 0 is a T-pose";
  }
  EXPECT_GE(takes_with_a_t_pose, 4)
      << "the cgspeed takes 05_02, 05_16, 05_17 and 06_04 start with one";
}

// Every BVH of the shared data, before (Euler signal, plain FFT maximum), after without the free
// start lead-in trim (lead_in_speed 0) and after, for the record;
// asserts only that neither run crashes and that errors are the documented ones.
TEST(RealTakes, FiguresBeforeAndAfter) {
  if (!std::filesystem::exists(SharedData())) GTEST_SKIP() << "no shared data";
  for (const std::string& file : AllBvhFiles()) {
    Result<Clip> clip = LoadClip(SharedData() + file);
    ASSERT_TRUE(clip.ok()) << clip.error().Format();
    const Result<Segmentation> before = SegmentClip(*clip, BaselineSettings());
    const Result<Segmentation> after = SegmentClip(*clip, CurrentSettings());
    SegmentationSettings untrimmed_settings = CurrentSettings();
    untrimmed_settings.lead_in_speed = 0.0;  // free start within the L_max windows only
    const Result<Segmentation> untrimmed = SegmentClip(*clip, untrimmed_settings);
    std::printf("%-44s before %s\n%-44s untrim %s\n%-44s after  %s\n", file.c_str(),
                Row(before, *clip).c_str(), "", Row(untrimmed, *clip).c_str(), "",
                Row(after, *clip).c_str());
    for (const Result<Segmentation>* r : {&before, &untrimmed, &after}) {
      if (r->ok()) continue;
      const std::string& message = r->error().message;
      EXPECT_TRUE(message.rfind("the clip is too short", 0) == 0 ||
                  message.rfind("infeasible bounds", 0) == 0 ||
                  message.rfind("no period between", 0) == 0)
          << file << ": " << message;
    }
  }
}

// Every period within the reported bounds on a real 120 fps take whose frame count is no multiple
// of the decimation factor, over period counts, tolerances and free start.
TEST(RealTakes, EveryPeriodRespectsTheReportedBounds) {
  if (!std::filesystem::exists(SharedData())) GTEST_SKIP() << "no shared data at " << SharedData();
  Result<Clip> clip = LoadClip(SharedData() + "cmu-salsa-outworldz/61_01_scaled.bvh");
  ASSERT_TRUE(clip.ok()) << clip.error().Format();
  ASSERT_NE(clip->frame_count() % 4, 0);
  int checked = 0;
  for (int periods = 6; periods <= 14; ++periods) {
    for (double tolerance : {0.1, 0.2, 0.3}) {
      for (bool free_start : {false, true}) {
        SegmentationSettings settings;
        settings.periods = periods;
        settings.tolerance = tolerance;
        settings.free_start = free_start;
        Result<Segmentation> s = SegmentClip(*clip, settings);
        if (!s) continue;
        ++checked;
        for (size_t k = 0; k + 1 < s->boundaries.size(); ++k) {
          const int length = s->boundaries[k + 1] - s->boundaries[k];
          EXPECT_GE(length, s->min_length) << "p " << periods << ", tolerance " << tolerance
                                           << ", free start " << free_start << ", period " << k;
          EXPECT_LE(length, s->max_length) << "p " << periods << ", tolerance " << tolerance
                                           << ", free start " << free_start << ", period " << k;
        }
      }
    }
  }
  EXPECT_GE(checked, 40);
}

}  // namespace
}  // namespace choros
