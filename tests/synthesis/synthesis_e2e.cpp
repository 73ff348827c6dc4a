// End to end: sample dance and real CMU salsa takes through segmentation, graph, walk, assembly
// and stitching. Smoothness is judged with a forward kinematics written here, independent of
// core/motion/kinematics.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <set>

#include "core/analysis/segmentation.h"
#include "core/io/clip_io.h"
#include "core/sample/sample_dance.h"
#include "core/synthesis/synthesize.h"

namespace choros {
namespace {

// World joint positions (3 x joints) with the root position subtracted.
Eigen::Matrix3Xd RootRelativePositions(const Skeleton& skeleton, const Eigen::RowVectorXd& frame) {
  const size_t n = skeleton.joints.size();
  std::vector<Eigen::Matrix3d> world(n);
  Eigen::Matrix3Xd positions(3, static_cast<Eigen::Index>(n));
  for (size_t j = 0; j < n; ++j) {
    const Joint& joint = skeleton.joints[j];
    Eigen::Matrix3d local = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = joint.offset;
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      const double v = frame[joint.first_channel + static_cast<Eigen::Index>(c)];
      const int axis = static_cast<int>(joint.channels[c]) % 3;
      if (IsPosition(joint.channels[c])) translation[axis] = v;
      if (IsRotation(joint.channels[c])) {
        local = local *
                Eigen::AngleAxisd(v * M_PI / 180.0, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
      }
    }
    if (joint.parent < 0) {
      world[j] = local;
      positions.col(static_cast<Eigen::Index>(j)) = translation;
    } else {
      const size_t p = static_cast<size_t>(joint.parent);
      world[j] = world[p] * local;
      positions.col(static_cast<Eigen::Index>(j)) =
          positions.col(static_cast<Eigen::Index>(p)) + world[p] * translation;
    }
  }
  Eigen::Vector3d root = Eigen::Vector3d::Zero();
  if (n > 0)
    root =
        world.empty() ? root : Eigen::Vector3d(positions(0, 0), positions(1, 0), positions(2, 0));
  positions.colwise() -= root;
  return positions;
}

struct Roughness {
  std::vector<double> speed;         // per transition f-1 -> f (index f-1)
  std::vector<double> acceleration;  // per frame f (index f-1), second difference
  std::vector<double> root_step;     // horizontal root displacement per transition
};

Roughness Measure(const Clip& clip) {
  Roughness r;
  std::vector<Eigen::Matrix3Xd> pose;
  for (int f = 0; f < clip.frame_count(); ++f) {
    pose.push_back(RootRelativePositions(clip.skeleton, clip.values.row(f)));
  }
  const Joint& root = clip.skeleton.joints[0];
  int x = -1, z = -1;
  for (size_t c = 0; c < root.channels.size(); ++c) {
    if (root.channels[c] == Channel::kXposition) x = root.first_channel + static_cast<int>(c);
    if (root.channels[c] == Channel::kZposition) z = root.first_channel + static_cast<int>(c);
  }
  for (int f = 1; f < clip.frame_count(); ++f) {
    r.speed.push_back((pose[f] - pose[f - 1]).norm());
    if (f + 1 < clip.frame_count()) {
      r.acceleration.push_back((pose[f + 1] - 2.0 * pose[f] + pose[f - 1]).norm());
    }
    r.root_step.push_back(std::hypot(clip.values(f, x) - clip.values(f - 1, x),
                                     clip.values(f, z) - clip.values(f - 1, z)));
  }
  return r;
}

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

// Checks every seam of the dance against the sources' 99.5th percentiles.
void ExpectSeamsAsSmoothAsSource(const Dance& dance, const std::vector<Clip>& takes) {
  std::vector<double> speed, acceleration, root_step;
  for (const Clip& take : takes) {
    const Roughness r = Measure(take);
    speed.insert(speed.end(), r.speed.begin(), r.speed.end());
    acceleration.insert(acceleration.end(), r.acceleration.begin(), r.acceleration.end());
    root_step.insert(root_step.end(), r.root_step.begin(), r.root_step.end());
  }
  const double speed_limit = Percentile(speed, 0.995);
  const double acceleration_limit = Percentile(acceleration, 0.995);
  const double root_limit = *std::max_element(root_step.begin(), root_step.end());
  const Roughness out = Measure(dance.clip);
  ASSERT_FALSE(dance.seams.empty());
  for (int seam : dance.seams) {
    EXPECT_LE(out.speed[seam - 1], speed_limit) << "seam at frame " << seam;
    EXPECT_LE(out.acceleration[seam - 1], acceleration_limit) << "seam at frame " << seam;
    if (seam < dance.clip.frame_count() - 1) {
      EXPECT_LE(out.acceleration[seam], acceleration_limit) << "seam at frame " << seam;
    }
  }
  for (size_t f = 0; f < out.root_step.size(); ++f) {
    ASSERT_LE(out.root_step[f], root_limit * 1.05) << "root jumps at frame " << f + 1;
  }
}

}  // namespace

TEST(SynthesisEndToEnd, SampleDanceWithTrueBoundaries) {
  SampleDanceSettings sample;
  sample.periods = 12;
  Result<SampleDance> source = GenerateSampleDance(sample);
  ASSERT_TRUE(source.ok()) << source.error().message;
  std::vector<int> boundaries = source->period_starts;
  boundaries.push_back(source->dance_end_frame);
  SynthesisSettings settings;
  settings.output_frames = 20 * source->clip.frame_count() + 17;
  settings.walk.seed = 3;
  Result<Dance> dance = SynthesizeDance({source->clip}, {boundaries}, settings, {});
  ASSERT_TRUE(dance.ok()) << dance.error().message;
  EXPECT_EQ(dance->clip.frame_count(), settings.output_frames);
  EXPECT_TRUE(dance->graph.strongly_connected);
  EXPECT_DOUBLE_EQ(dance->metrics.coverage, 1.0);
  EXPECT_EQ(std::set<int>(dance->walk.patterns.begin(), dance->walk.patterns.end()).size(), 12u);
  EXPECT_GE(dance->metrics.novelty, 0.3);
  EXPECT_LE(dance->metrics.seam_smoothness, 1.0);
  ExpectSeamsAsSmoothAsSource(*dance, {source->clip});
}

TEST(SynthesisEndToEnd, SampleDanceThroughSegmentation) {
  SampleDanceSettings sample;
  sample.periods = 10;
  sample.seed = 7;
  Result<SampleDance> source = GenerateSampleDance(sample);
  ASSERT_TRUE(source.ok());
  Result<Segmentation> segments = SegmentClip(source->clip, {}, {});
  ASSERT_TRUE(segments.ok()) << segments.error().message;
  SynthesisSettings settings;
  settings.output_frames = 3000;
  settings.walk.start_pattern = 2;
  Result<Dance> dance = SynthesizeDance({source->clip}, {segments->boundaries}, settings, {});
  ASSERT_TRUE(dance.ok()) << dance.error().message;
  EXPECT_EQ(dance->walk.patterns.front(), 2);
  EXPECT_DOUBLE_EQ(dance->metrics.coverage, 1.0);
  EXPECT_GE(dance->metrics.novelty, 0.3);
  ExpectSeamsAsSmoothAsSource(*dance, {source->clip});
}

// Two CMU salsa takes segmented with `segmentation`, a two-minute dance from them, its seams
// against the takes' own roughness.
void ExpectSmoothSalsaDance(const SegmentationSettings& segmentation) {
  const std::string folder = std::string(CHOROS_SHARED_DIR) + "/data/cmu-salsa-outworldz/";
  std::vector<Clip> takes;
  std::vector<std::vector<int>> boundaries;
  for (const char* name : {"60_01_scaled.bvh", "60_04_scaled.bvh"}) {
    Result<Clip> loaded = LoadClip(folder + name);
    ASSERT_TRUE(loaded.ok()) << loaded.error().Format();
    // The takes open with a capture glitch: the first 4 frames move 20x faster than the median
    // pose speed. Cut 10 frames (1/12 s) so seams are compared with the real dance.
    Result<Clip> clip = loaded->Slice({10, loaded->frame_count()});
    Result<Segmentation> segments = SegmentClip(*clip, segmentation, {});
    ASSERT_TRUE(segments.ok()) << segments.error().message;
    boundaries.push_back(segments->boundaries);
    takes.push_back(std::move(clip).value());
  }
  SynthesisSettings settings;
  settings.output_frames = 120 * 120;  // two minutes
  // With k_min = 1 most salsa patterns keep only their recorded successor (cost ~0) and the walk
  // has no choice (novelty ~0.13); two successors each give it room.
  settings.graph.min_out_degree = 2;
  Result<Dance> dance = SynthesizeDance(takes, boundaries, settings, {});
  ASSERT_TRUE(dance.ok()) << dance.error().message;
  EXPECT_EQ(dance->clip.frame_count(), settings.output_frames);
  EXPECT_DOUBLE_EQ(dance->metrics.coverage, 1.0);
  EXPECT_GE(dance->metrics.novelty, 0.3);
  ExpectSeamsAsSmoothAsSource(*dance, takes);
}

TEST(SynthesisEndToEnd, RealSalsaTakes) {
  if (!std::filesystem::is_directory(std::string(CHOROS_SHARED_DIR) + "/data")) {
    GTEST_SKIP() << "shared data not available";
  }
  SegmentationSettings segmentation;
  segmentation.period_s = 1.45;  // half a basic step (4 beats), see SOURCES.md
  ExpectSmoothSalsaDance(segmentation);
}

// Step anchoring with free start: the periods start at like foot states, none is standing still,
// and the seams stay as smooth as the takes (highest seam speed 0.83 of the takes' 99.5th
// percentile here; without free start two seams reach 1.07 and 1.39, which is why step anchoring
// is off by default).
TEST(SynthesisEndToEnd, RealSalsaTakesWithFreeStartAndStepAnchoring) {
  if (!std::filesystem::is_directory(std::string(CHOROS_SHARED_DIR) + "/data")) {
    GTEST_SKIP() << "shared data not available";
  }
  SegmentationSettings segmentation;
  segmentation.period_s = 1.45;
  segmentation.free_start = true;
  segmentation.step_weight = 0.15;
  ExpectSmoothSalsaDance(segmentation);
}

TEST(SynthesisEndToEnd, RefusesTakesWithAnotherSkeleton) {
  if (!std::filesystem::is_directory(std::string(CHOROS_SHARED_DIR) + "/data")) {
    GTEST_SKIP() << "shared data not available";
  }
  Result<SampleDance> sample = GenerateSampleDance({});
  ASSERT_TRUE(sample.ok());
  Result<Clip> salsa =
      LoadClip(std::string(CHOROS_SHARED_DIR) + "/data/cmu-salsa-outworldz/60_10_scaled.bvh");
  ASSERT_TRUE(salsa.ok());
  SynthesisSettings settings;
  settings.output_frames = 100;
  Result<Dance> dance =
      SynthesizeDance({sample->clip, *salsa}, {{0, 48, 96}, {0, 100, 200}}, settings, {});
  ASSERT_FALSE(dance.ok());
  EXPECT_EQ(dance.error().message.rfind("take 1 ('", 0), 0u) << dance.error().message;
  EXPECT_NE(dance.error().message.find("has another skeleton than take 0: joint count differs"),
            std::string::npos)
      << dance.error().message;
}

TEST(SynthesisPipeline, ClearErrors) {
  Result<SampleDance> sample = GenerateSampleDance({});
  ASSERT_TRUE(sample.ok());
  const Clip& clip = sample->clip;
  SynthesisSettings settings;
  settings.output_frames = 500;
  EXPECT_EQ(SynthesizeDance({clip}, {{0, 60}}, settings, {}).error().message,
            "need at least 2 patterns to synthesize a dance, got 1");
  std::vector<int> b = sample->period_starts;
  b.push_back(sample->dance_end_frame);
  settings.edits.excluded_patterns.resize(b.size() - 1);
  for (size_t i = 0; i + 1 < b.size(); ++i)
    settings.edits.excluded_patterns[i] = static_cast<int>(i);
  EXPECT_EQ(SynthesizeDance({clip}, {b}, settings, {}).error().message,
            "all 16 patterns are excluded; include at least 2");
  settings.edits = {};
  settings.walk.start_pattern = 16;
  EXPECT_EQ(SynthesizeDance({clip}, {b}, settings, {}).error().message,
            "start pattern 16 does not exist (patterns are 0-15)");
  settings.walk.start_pattern.reset();
  settings.output_frames = 0;
  EXPECT_EQ(SynthesizeDance({clip}, {b}, settings, {}).error().message,
            "the output must have at least 1 frame");
}

}  // namespace choros
