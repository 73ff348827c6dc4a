// Seamless loops end to end: on the sample dance and on every real take in ../shared/data, the
// loop played twice (RepeatLoop) has no seam worse than the others, in the fidelity figures
// (core/synthesis/fidelity.h) the other seams are judged by.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/analysis/segmentation.h"
#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "core/sample/sample_dance.h"
#include "core/synthesis/fidelity.h"
#include "core/synthesis/loop.h"
#include "core/synthesis/synthesize.h"
#include "tests/synthesis/test_util.h"

namespace choros {
namespace {

namespace fs = std::filesystem;

struct TwiceFigures {
  FidelityReport fidelity;
  SeamQuality wrap;         // the loop's last frame into its first, played on
  double worst_jump = 0.0;  // of the other (cut) seams
  double worst_acceleration = 0.0;
};

// The loop played twice end to end, measured as a dance whose seams are the loop's seams (twice)
// and the wrap.
TwiceFigures MeasureTwice(const Dance& dance, int up_axis) {
  TwiceFigures out;
  const int n = dance.clip.frame_count();
  Result<Clip> twice = RepeatLoop(dance.clip, dance.loop, 2, up_axis);
  EXPECT_TRUE(twice.ok()) << (twice.ok() ? "" : twice.error().message);
  if (!twice.ok()) return out;
  std::vector<SourceSpan> entries = dance.entries;
  std::vector<int> seams = dance.seams;
  seams.push_back(n);
  for (const SourceSpan& e : dance.entries) {
    entries.push_back(e);
    entries.back().output_begin += n;
  }
  for (int seam : dance.seams) seams.push_back(seam + n);
  FidelitySettings settings;
  settings.up_axis = up_axis;
  out.fidelity = MeasureFidelity(dance.patterns.takes, entries, *twice, seams, settings);
  for (const SeamQuality& q : out.fidelity.seams) {
    if (q.frame == n) {
      out.wrap = q;
    } else if (q.cut) {
      out.worst_jump = std::max(out.worst_jump, q.pose_jump_ratio);
      out.worst_acceleration = std::max(out.worst_acceleration, q.peak_acceleration_ratio);
    }
  }
  return out;
}

void ExpectLoopShape(const Dance& dance, int asked_frames) {
  const std::vector<int>& walk = dance.walk.patterns;
  ASSERT_GE(walk.size(), 2u);
  EXPECT_TRUE(dance.looped);
  EXPECT_EQ(dance.clip.frame_count(), dance.walk.frames);
  EXPECT_EQ(walk.front(), walk.back());  // the first pattern's two halves
  // A length a closed walk has (brute force), within the window of the asked one: half a median
  // pattern, or out to the nearest closed length when none lies closer.
  const std::vector<char> closed =
      testing::ClosedLoopLengths(dance.graph, dance.patterns, walk.front(), 3 * asked_frames);
  int nearest = -1;
  for (int r = 1; r < static_cast<int>(closed.size()); ++r) {
    if (closed[static_cast<size_t>(r)] &&
        (nearest < 0 || std::abs(r - asked_frames) <= std::abs(nearest - asked_frames))) {
      nearest = r;
    }
  }
  std::vector<int> lengths;
  for (int p = 0; p < dance.patterns.size(); ++p) lengths.push_back(dance.patterns.FramesOf(p));
  std::sort(lengths.begin(), lengths.end());
  const int window = std::max(lengths[lengths.size() / 2] / 2, std::abs(nearest - asked_frames));
  const LoopLengthChoice& choice = dance.walk.loop_choice;
  if (choice.lengths_tried > 0) {  // else beyond the searched horizon: the walk rounds as it goes
    EXPECT_EQ(choice.nearest_frames, nearest);
    EXPECT_EQ(choice.window_frames, window);
  }
  ASSERT_LT(dance.clip.frame_count(), static_cast<int>(closed.size()));
  EXPECT_TRUE(closed[static_cast<size_t>(dance.clip.frame_count())]);
  EXPECT_LE(std::abs(dance.clip.frame_count() - asked_frames), window);
  EXPECT_GE(choice.chosen_patterns, choice.nearest_patterns);
  for (size_t i = 1; i < walk.size(); ++i) {
    EXPECT_TRUE(dance.graph.HasEdge(walk[i - 1], walk[i]));  // the last: the cycle's wrap edge
  }
  ASSERT_EQ(dance.entries.size(), walk.size());
  EXPECT_EQ(dance.entries.front().pattern, walk.front());
  EXPECT_EQ(dance.entries.back().pattern, walk.front());
  // The last entry stops where the first begins: across the wrap the recording plays on.
  EXPECT_EQ(dance.entries.back().source.end, dance.entries.front().source.begin);
  EXPECT_EQ(dance.entries.back().output_begin + dance.entries.back().output_frames,
            dance.clip.frame_count());
  EXPECT_EQ(dance.seams.size(), walk.size() - 1);
}

// A loop of the sample dance with `periods` periods (its true boundaries), lasting about
// `takes` times the take plus `extra` frames.
Result<Dance> SampleLoop(int periods, int takes, int extra, SynthesisSettings settings) {
  SampleDanceSettings sample;
  sample.periods = periods;
  Result<SampleDance> source = GenerateSampleDance(sample);
  if (!source.ok()) return source.error();
  std::vector<int> boundaries = source->period_starts;
  boundaries.push_back(source->dance_end_frame);
  settings.output_frames = takes * source->clip.frame_count() + extra;
  settings.walk.loop = true;
  return SynthesizeDance({source->clip}, {boundaries}, settings, {});
}

// Every BVH take under ../shared/data, sorted; empty when the data is absent.
std::vector<std::string> SharedTakes() {
  std::vector<std::string> takes;
  const fs::path root = fs::path(CHOROS_SHARED_DIR) / "data";
  if (!fs::exists(root)) return takes;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file() && entry.path().extension() == ".bvh") {
      takes.push_back(entry.path().string());
    }
  }
  std::sort(takes.begin(), takes.end());
  return takes;
}

// Calls `measure(name, clip, boundaries)` for every shared take the default segmentation cuts;
// returns how many.
template <typename Measure>
int ForEachSegmentedTake(const std::vector<std::string>& takes, Measure&& measure) {
  int count = 0;
  for (const std::string& path : takes) {
    Result<Clip> clip = LoadClip(path);
    EXPECT_TRUE(clip.ok()) << (clip.ok() ? "" : clip.error().message);
    if (!clip.ok()) continue;
    Result<Segmentation> segmentation = SegmentClip(*clip, SegmentationSettings{}, {});
    if (!segmentation.ok()) continue;
    const std::string name = fs::path(path).stem().string();
    SCOPED_TRACE(name);
    measure(name, *clip, segmentation->boundaries);
    ++count;
  }
  return count;
}

// Coverage of a 20 s loop and of a 20 s dance (no loop) of `clip` cut at `boundaries`, seed 1.
struct CoverageFigures {
  double loop = 0.0;
  double nearest = 0.0;  // the walk at the nearest closed length (the choice before coverage)
  double dance = 0.0;
  int loop_frames = 0;
  int patterns = 0;
  std::string reason;
};

CoverageFigures MeasureCoverage(const Clip& clip, const std::vector<int>& boundaries) {
  CoverageFigures out;
  SynthesisSettings settings;
  settings.output_frames = static_cast<int>(std::lround(20.0 * clip.frame_rate_hz));
  settings.walk.seed = 1;
  Result<Dance> dance = SynthesizeDance({clip}, {boundaries}, settings, {});
  EXPECT_TRUE(dance.ok()) << (dance.ok() ? "" : dance.error().message);
  settings.walk.loop = true;
  Result<Dance> loop = SynthesizeDance({clip}, {boundaries}, settings, {});
  EXPECT_TRUE(loop.ok()) << (loop.ok() ? "" : loop.error().message);
  if (!dance.ok() || !loop.ok()) return out;
  out.dance = dance->metrics.coverage;
  out.loop = loop->metrics.coverage;
  out.nearest =
      static_cast<double>(loop->walk.loop_choice.nearest_patterns) / loop->patterns.size();
  out.loop_frames = loop->clip.frame_count();
  out.patterns = loop->patterns.size();
  out.reason = loop->walk.loop_choice.Reason(loop->walk.frames);
  return out;
}

}  // namespace

TEST(LoopEndToEnd, SampleDanceLoopsWithTheWrapAsSmoothAsTheOtherSeams) {
  for (bool in_place : {false, true}) {
    SCOPED_TRACE(in_place ? "in place" : "travelling");
    SynthesisSettings settings;
    settings.walk.seed = 3;
    settings.assembly.in_place = in_place;
    Result<Dance> dance = SampleLoop(12, 3, 17, settings);
    ASSERT_TRUE(dance.ok()) << dance.error().message;
    ExpectLoopShape(*dance, 3 * dance->patterns.takes[0].frame_count() + 17);
    const double height = RestPoseExtent(dance->clip.skeleton);
    if (in_place) {
      EXPECT_LE(dance->loop.translation.norm(), 1e-9 * height);
    } else {
      EXPECT_GT(dance->loop.translation.norm(), 0.01 * height);  // the sample dance travels
    }
    const TwiceFigures twice = MeasureTwice(*dance, 1);
    ASSERT_GT(twice.fidelity.seams.size(), 2u);
    EXPECT_LE(twice.wrap.pose_jump_ratio, std::max(1.1, twice.worst_jump));
    EXPECT_LE(twice.wrap.peak_acceleration_ratio, std::max(1.1, twice.worst_acceleration));
  }
}

TEST(RepeatLoop, EveryRepetitionIsTheFirstMovedByTheDisplacement) {
  SynthesisSettings settings;
  Result<Dance> dance = SampleLoop(8, 2, 0, settings);
  ASSERT_TRUE(dance.ok()) << dance.error().message;
  const int n = dance->clip.frame_count();
  Result<Clip> thrice = RepeatLoop(dance->clip, dance->loop, 3, 1);
  ASSERT_TRUE(thrice.ok()) << thrice.error().message;
  ASSERT_EQ(thrice->frame_count(), 3 * n);
  const double tolerance = 1e-7 * RestPoseExtent(dance->clip.skeleton);
  for (int f = 0; f < n; f += 7) {
    const Eigen::Matrix3Xd once = WorldPositionsAt(dance->clip, f);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Matrix3Xd repeated = WorldPositionsAt(*thrice, i * n + f);
      for (Eigen::Index j = 0; j < once.cols(); ++j) {
        const Eigen::Vector3d expected = dance->loop.Apply(once.col(j), 1, i);
        ASSERT_LE((repeated.col(j) - expected).norm(), tolerance)
            << "repetition " << i << " frame " << f << " joint " << j;
      }
    }
  }
  EXPECT_EQ(RepeatLoop(dance->clip, dance->loop, 0, 1).error().message,
            "a loop is played at least once");
}

TEST(FidelityRealTakes, LoopWrapIsAsSmoothAsTheOtherSeams) {
  const std::vector<std::string> takes = SharedTakes();
  if (takes.empty()) GTEST_SKIP() << "shared data not available";
  std::printf(
      "| take | frames asked / loop | wrap jump | worst other jump | wrap accel | worst other "
      "accel | seam speed once / twice | seam accel once / twice | travel per loop (units) | "
      "turn per loop deg |\n");
  const int measured = ForEachSegmentedTake(takes, [](const std::string& name, const Clip& take,
                                                      const std::vector<int>& boundaries) {
    SynthesisSettings settings;
    settings.output_frames = static_cast<int>(std::lround(20.0 * take.frame_rate_hz));
    settings.walk.seed = 1;
    settings.walk.loop = true;
    Result<Dance> dance = SynthesizeDance({take}, {boundaries}, settings, {});
    ASSERT_TRUE(dance.ok()) << dance.error().message;
    ExpectLoopShape(*dance, settings.output_frames);
    const FidelityReport once =
        MeasureFidelity(dance->patterns.takes, dance->entries, dance->clip, dance->seams, {});
    const TwiceFigures twice = MeasureTwice(*dance, 1);
    std::printf(
        "| %s | %d / %d | %.2fx | %.2fx | %.2fx | %.2fx | %.2fx / %.2fx | %.2fx / %.2fx | "
        "%.1f | %.1f |\n",
        name.c_str(), settings.output_frames, dance->clip.frame_count(), twice.wrap.pose_jump_ratio,
        twice.worst_jump, twice.wrap.peak_acceleration_ratio, twice.worst_acceleration,
        once.seam_speed_ratio, twice.fidelity.seam_speed_ratio, once.seam_acceleration_ratio,
        twice.fidelity.seam_acceleration_ratio, dance->loop.translation.norm(),
        dance->loop.heading_deg);
    // The wrap plays the recording on: no rougher than the recording or than the dance's other
    // seams; the loop played twice is judged like the loop once.
    EXPECT_LE(twice.wrap.pose_jump_ratio, std::max(1.1, twice.worst_jump));
    EXPECT_LE(twice.wrap.peak_acceleration_ratio, std::max(1.1, twice.worst_acceleration));
    EXPECT_LE(twice.fidelity.seam_speed_ratio, once.seam_speed_ratio * 1.02 + 1e-9);
    EXPECT_LE(twice.fidelity.seam_acceleration_ratio, once.seam_acceleration_ratio * 1.02 + 1e-9);
    EXPECT_LE(twice.fidelity.knee_speed_ratio, once.knee_speed_ratio * 1.02 + 1e-9);
  });
  EXPECT_GT(measured, 10);
}

}  // namespace choros

namespace choros {

// A loop's length is chosen among the lengths near the asked one for the patterns its walk plays
// (LoopLengthChoice). On the built-in sample (16 patterns of 47-49 frames, segmented as
// choros-cli does) the nearest 20 s loop, 611 frames = thirteen 47-frame patterns, repeated one
// pattern (coverage 0.06). A 20 s dance without --loop plays 13 patterns, 8 of them distinct
// (0.5): the loop must come within 80 % of that.
TEST(LoopCoverage, SampleDanceLoopPlaysAsManyPatternsAsADanceOfItsLength) {
  Result<SampleDance> sample = GenerateSampleDance({});
  ASSERT_TRUE(sample.ok()) << sample.error().message;
  Result<Segmentation> segmentation = SegmentClip(sample->clip, SegmentationSettings{}, {});
  ASSERT_TRUE(segmentation.ok()) << segmentation.error().message;
  const CoverageFigures figures = MeasureCoverage(sample->clip, segmentation->boundaries);
  std::printf(
      "sample: %d patterns, 20 s loop %d frames, coverage %.3f (nearest length %.3f, "
      "dance %.3f): %s\n",
      figures.patterns, figures.loop_frames, figures.loop, figures.nearest, figures.dance,
      figures.reason.c_str());
  EXPECT_GE(figures.loop, 0.8 * figures.dance);
  EXPECT_GT(figures.loop, 2.0 * figures.nearest);
  EXPECT_LE(std::abs(figures.loop_frames - 600), 24);  // half a 48-frame pattern
}

// The same on every real take in ../shared/data: a 20 s loop plays at least 80 % of the patterns a
// 20 s dance does.
TEST(LoopCoverage, RealTakeLoopsPlayAsManyPatternsAsADanceOfTheirLength) {
  const std::vector<std::string> takes = SharedTakes();
  if (takes.empty()) GTEST_SKIP() << "shared data not available";
  std::printf(
      "| take | patterns | loop frames (asked 20 s) | coverage at the nearest length | loop "
      "coverage | dance coverage | why |\n");
  double worst_ratio = 1e9;
  const int measured = ForEachSegmentedTake(
      takes, [&](const std::string& name, const Clip& take, const std::vector<int>& boundaries) {
        const CoverageFigures figures = MeasureCoverage(take, boundaries);
        std::printf("| %s | %d | %d | %.3f | %.3f | %.3f | %s |\n", name.c_str(), figures.patterns,
                    figures.loop_frames, figures.nearest, figures.loop, figures.dance,
                    figures.reason.c_str());
        if (figures.dance > 0) worst_ratio = std::min(worst_ratio, figures.loop / figures.dance);
        // A loop is a dance of about the same length that must also close: it may lose a pattern or
        // two of a dozen to that, not more (at the nearest length 61_01 played 9 of 12, 0.75, and
        // dataset-1_walk_normal_001 3 of 6).
        EXPECT_GE(figures.loop, 0.8 * figures.dance);
        EXPECT_GE(figures.loop, figures.nearest);
      });
  std::printf("worst loop / dance coverage: %.3f\n", worst_ratio);
  EXPECT_GT(measured, 10);
}

TEST(LoopEndToEnd, WrittenLoopsCarryTheirRootMotionAsEnginesExpect) {
  SynthesisSettings settings;
  Result<Dance> dance = SampleLoop(8, 2, 0, settings);
  ASSERT_TRUE(dance.ok()) << dance.error().message;
  Result<Clip> hips_twice = RepeatLoop(dance->clip, dance->loop, 2, 1);
  ASSERT_TRUE(hips_twice.ok()) << hips_twice.error().message;
  const double height = RestPoseExtent(dance->clip.skeleton);
  const int n = dance->clip.frame_count();

  settings.root_motion = RootMotion::kRootBone;
  Result<WrittenDance> bone = DanceAsWritten(*dance, settings);
  ASSERT_TRUE(bone.ok()) << bone.error().message;
  Result<Clip> bone_twice = RepeatLoop(bone->clip, bone->loop, 2, 1);
  ASSERT_TRUE(bone_twice.ok()) << bone_twice.error().message;
  const Eigen::MatrixXd a = WorldPositions(*hips_twice), b = WorldPositions(*bone_twice);
  EXPECT_LE((a - b.rightCols(a.cols())).cwiseAbs().maxCoeff(), 1e-7 * height);

  settings.root_motion = RootMotion::kInPlace;
  Result<WrittenDance> in_place = DanceAsWritten(*dance, settings);
  ASSERT_TRUE(in_place.ok()) << in_place.error().message;
  EXPECT_EQ(in_place->loop.translation.norm(), 0.0);
  EXPECT_EQ(in_place->loop.heading_deg, dance->loop.heading_deg);
  Result<Clip> in_place_twice = RepeatLoop(in_place->clip, in_place->loop, 2, 1);
  ASSERT_TRUE(in_place_twice.ok()) << in_place_twice.error().message;
  const int hips = MotionRootJoint(in_place->clip);
  const Eigen::MatrixXd c = WorldPositions(*in_place_twice);
  for (int f = 0; f < 2 * n; ++f) {
    ASSERT_NEAR(c(f, 3 * hips), c(0, 3 * hips), 1e-9 * height) << "frame " << f;
    ASSERT_NEAR(c(f, 3 * hips + 2), c(0, 3 * hips + 2), 1e-9 * height) << "frame " << f;
  }
}

}  // namespace choros
