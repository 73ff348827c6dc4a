// Seamless loops end to end: on the sample dance and on every real take in ../shared/data, the
// loop played twice (RepeatLoop) has no seam worse than the others, in the fidelity figures
// (core/synthesis/fidelity.h) the other seams are judged by.
#include <gtest/gtest.h>

#include <algorithm>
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
  // The asked length when a closed walk lasts it, else the nearest (brute force).
  const std::vector<char> closed =
      testing::ClosedLoopLengths(dance.graph, dance.patterns, walk.front(), 3 * asked_frames);
  int nearest = -1;
  for (int r = 1; r < static_cast<int>(closed.size()); ++r) {
    if (closed[static_cast<size_t>(r)] &&
        (nearest < 0 || std::abs(r - asked_frames) <= std::abs(nearest - asked_frames))) {
      nearest = r;
    }
  }
  EXPECT_EQ(dance.clip.frame_count(), nearest);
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
  std::vector<std::string> takes;
  const fs::path root = fs::path(CHOROS_SHARED_DIR) / "data";
  if (!fs::exists(root)) GTEST_SKIP() << "shared data not available";
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file() && entry.path().extension() == ".bvh") {
      takes.push_back(entry.path().string());
    }
  }
  std::sort(takes.begin(), takes.end());
  std::printf(
      "| take | frames asked / loop | wrap jump | worst other jump | wrap accel | worst other "
      "accel | seam speed once / twice | seam accel once / twice | travel per loop (units) | "
      "turn per loop deg |\n");
  int measured = 0;
  for (const std::string& path : takes) {
    Result<Clip> clip = LoadClip(path);
    ASSERT_TRUE(clip.ok()) << clip.error().message;
    Result<Segmentation> segmentation = SegmentClip(*clip, SegmentationSettings{}, {});
    if (!segmentation.ok()) continue;
    const std::string name = fs::path(path).stem().string();
    SCOPED_TRACE(name);
    SynthesisSettings settings;
    settings.output_frames = static_cast<int>(std::lround(20.0 * clip->frame_rate_hz));
    settings.walk.seed = 1;
    settings.walk.loop = true;
    Result<Dance> dance = SynthesizeDance({*clip}, {segmentation->boundaries}, settings, {});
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
    ++measured;
    // The wrap plays the recording on: no rougher than the recording or than the dance's other
    // seams; the loop played twice is judged like the loop once.
    EXPECT_LE(twice.wrap.pose_jump_ratio, std::max(1.1, twice.worst_jump));
    EXPECT_LE(twice.wrap.peak_acceleration_ratio, std::max(1.1, twice.worst_acceleration));
    EXPECT_LE(twice.fidelity.seam_speed_ratio, once.seam_speed_ratio * 1.02 + 1e-9);
    EXPECT_LE(twice.fidelity.seam_acceleration_ratio, once.seam_acceleration_ratio * 1.02 + 1e-9);
    EXPECT_LE(twice.fidelity.knee_speed_ratio, once.knee_speed_ratio * 1.02 + 1e-9);
  }
  EXPECT_GT(measured, 10);
}

}  // namespace choros

namespace choros {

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
