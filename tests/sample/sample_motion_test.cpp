// The sample dance moves like a dancer: planted feet, a circular line of dance, repeated figures,
// continuous angles and a root yaw wrapped as files store it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/motion/rotation.h"
#include "tests/sample/sample_test_util.h"

namespace choros {
namespace {

using testing::At;
using testing::Clean;
using testing::Generate;
using testing::Joint;

constexpr double kAnkleOnGroundCm = 8.0;

TEST(SampleDanceFeet, PlantedFeetDoNotSlideAndNeverGoThroughTheGround) {
  SampleDanceSettings settings = Clean();
  settings.variant_count = 6;
  settings.periods = 18;
  const SampleDance dance = Generate(settings);
  const Eigen::MatrixXd world = WorldPositions(dance.clip);
  for (const char* side : {"Left", "Right"}) {
    const int ankle = Joint(dance, std::string(side) + "Foot");
    const int toe = Joint(dance, std::string(side) + "ToeBase");
    const int tip = Joint(dance, std::string(side) + "ToeBase_end");
    int planted_pairs = 0;
    double worst_slide_cm = 0;
    for (int f = 0; f < dance.clip.frame_count(); ++f) {
      EXPECT_GE(At(world, f, toe).y(), 0.0) << side << " frame " << f;
      EXPECT_GE(At(world, f, tip).y(), 0.0) << side << " frame " << f;
      EXPECT_GE(At(world, f, ankle).y(), kAnkleOnGroundCm - 0.05) << side << " frame " << f;
      if (f == 0) continue;
      const bool on_ground = At(world, f, ankle).y() < kAnkleOnGroundCm + 0.1 &&
                             At(world, f - 1, ankle).y() < kAnkleOnGroundCm + 0.1;
      if (!on_ground) continue;
      ++planted_pairs;
      for (const int j : {ankle, toe, tip}) {
        Eigen::Vector3d d = At(world, f, j) - At(world, f - 1, j);
        worst_slide_cm = std::max(worst_slide_cm, d.norm());
      }
      // Flat on the ground while planted.
      EXPECT_NEAR(At(world, f, toe).y(), 1.5, 0.1) << side << " frame " << f;
    }
    EXPECT_GT(planted_pairs, dance.clip.frame_count() / 3) << side;
    EXPECT_LT(worst_slide_cm, 0.2) << side;
  }
}

TEST(SampleDanceFeet, FeetAlternateAndLiftClearOfTheGround) {
  const SampleDance dance = Generate(Clean());
  const Eigen::MatrixXd world = WorldPositions(dance.clip);
  const int left = Joint(dance, "LeftFoot");
  const int right = Joint(dance, "RightFoot");
  for (size_t k = 0; k < dance.period_starts.size(); ++k) {
    double left_max = 0, right_max = 0;
    int both_up = 0;
    for (int f = dance.period_starts[k]; f < testing::PeriodEnd(dance, k); ++f) {
      left_max = std::max(left_max, At(world, f, left).y());
      right_max = std::max(right_max, At(world, f, right).y());
      if (At(world, f, left).y() > 9 && At(world, f, right).y() > 9) ++both_up;
    }
    EXPECT_GT(left_max, kAnkleOnGroundCm + 4) << k;
    EXPECT_GT(right_max, kAnkleOnGroundCm + 8) << k;
    EXPECT_EQ(both_up, 0) << "no jumps in period " << k;
  }
}

double RootYawDeg(const SampleDance& dance, int frame) {
  return dance.clip.values(frame, dance.clip.skeleton.ChannelColumn(0, Channel::kYrotation));
}

TEST(SampleDancePath, TravelsCounterClockwiseAlongACircle) {
  const SampleDanceSettings settings = Clean();
  const SampleDance dance = Generate(settings);
  const double expected_radius_cm = 60.0 / (settings.turn_deg_per_period * std::numbers::pi / 180);
  std::vector<double> radii;
  std::vector<double> angles;
  for (const int start : dance.period_starts) {
    const double x = dance.clip.values(start, 0);
    const double z = dance.clip.values(start, 2);
    radii.push_back(std::hypot(x, z));
    angles.push_back(std::atan2(-z, x) * 180 / std::numbers::pi);  // counter-clockwise from above
  }
  const double mean =
      std::accumulate(radii.begin(), radii.end(), 0.0) / static_cast<double>(radii.size());
  EXPECT_NEAR(mean, expected_radius_cm, 0.05 * expected_radius_cm);
  for (const double r : radii) EXPECT_NEAR(r, mean, 0.01 * mean);
  for (size_t k = 1; k < angles.size(); ++k) {
    EXPECT_NEAR(NearestAlias(angles[k] - angles[k - 1], 0), 12.0, 1.0) << k;
  }
  // Over the whole dance the root stays near the circle (the hips sway a few cm).
  for (int f = 0; f < dance.clip.frame_count(); ++f) {
    EXPECT_NEAR(std::hypot(dance.clip.values(f, 0), dance.clip.values(f, 2)), expected_radius_cm,
                15.0);
  }
}

TEST(SampleDancePath, HeadingFollowsTheTangent) {
  for (const double turn : {12.0, -20.0, 0.0}) {
    SampleDanceSettings settings = Clean();
    settings.turn_deg_per_period = turn;
    const SampleDance dance = Generate(settings);
    for (size_t k = 0; k + 1 < dance.period_starts.size(); ++k) {
      const int a = dance.period_starts[k];
      const int b = dance.period_starts[k + 1];
      EXPECT_NEAR(NearestAlias(RootYawDeg(dance, b) - RootYawDeg(dance, a), 0), turn, 0.5) << k;
      // The chord between two period starts points along the mean heading.
      const double chord_deg = std::atan2(dance.clip.values(b, 0) - dance.clip.values(a, 0),
                                          dance.clip.values(b, 2) - dance.clip.values(a, 2)) *
                               180 / std::numbers::pi;
      const double mean_heading = RootYawDeg(dance, a) + 0.5 * turn;
      EXPECT_NEAR(NearestAlias(chord_deg - mean_heading, 0), 0, 2.0)
          << "turn " << turn << " period " << k;
    }
  }
}

TEST(SampleDancePath, RootYawWrapsAsFilesStoreIt) {
  const SampleDance dance = Generate({});  // 16 periods x 12 degrees passes 180
  int wraps = 0;
  for (int f = 0; f < dance.clip.frame_count(); ++f) {
    const double yaw = RootYawDeg(dance, f);
    EXPECT_GT(yaw, -180.0);
    EXPECT_LE(yaw, 180.0);
    if (f > 0 && std::abs(yaw - RootYawDeg(dance, f - 1)) > 300) ++wraps;
  }
  EXPECT_GE(wraps, 1);

  SampleDanceSettings straight = Clean();
  straight.turn_deg_per_period = 0;
  straight.variant_count = 2;
  const SampleDance line = Generate(straight);
  for (int f = 1; f < line.clip.frame_count(); ++f) {
    EXPECT_LT(std::abs(RootYawDeg(line, f) - RootYawDeg(line, f - 1)), 10.0) << f;
  }
}

TEST(SampleDanceMotion, JointAnglesAreContinuous) {
  for (const bool mixed : {false, true}) {
    SampleDanceSettings settings = Clean();
    settings.variant_count = 6;
    settings.periods = 14;
    settings.mixed_rotation_orders = mixed;
    const SampleDance dance = Generate(settings);
    const Skeleton& skeleton = dance.clip.skeleton;
    for (int j = 1; j < skeleton.joint_count(); ++j) {
      const struct Joint& joint = skeleton.joints[static_cast<size_t>(j)];
      for (size_t c = 0; c < joint.channels.size(); ++c) {
        const Eigen::Index column = joint.first_channel + static_cast<Eigen::Index>(c);
        double worst = 0;
        for (int f = 1; f < dance.clip.frame_count(); ++f) {
          worst = std::max(
              worst, std::abs(dance.clip.values(f, column) - dance.clip.values(f - 1, column)));
        }
        EXPECT_LT(worst, 25.0) << joint.name << " channel " << c << (mixed ? " mixed" : "");
      }
    }
  }
}

TEST(SampleDanceMotion, JointsMoveAtHumanSpeedsAcrossPeriodBoundaries) {
  SampleDanceSettings settings = Clean();
  settings.variant_count = 6;
  settings.periods = 20;
  const SampleDance dance = Generate(settings);
  const Eigen::MatrixXd world = WorldPositions(dance.clip);
  const int joints = dance.clip.skeleton.joint_count();
  double worst_cm_per_frame = 0;
  for (int f = 1; f < dance.clip.frame_count(); ++f) {
    for (int j = 0; j < joints; ++j) {
      worst_cm_per_frame =
          std::max(worst_cm_per_frame, (At(world, f, j) - At(world, f - 1, j)).norm());
    }
  }
  // The fastest parts are the toes and hands in the spin (6-7 m/s, a quick pirouette).
  EXPECT_LT(worst_cm_per_frame * settings.frame_rate_hz, 800.0);
  EXPECT_GT(worst_cm_per_frame * settings.frame_rate_hz, 100.0);  // it does move
}

// Joint-angle RMS (all rotation channels except the root's) between two periods, each resampled
// to `samples` points.
double PeriodRms(const SampleDance& dance, size_t a, size_t b, int samples = 40) {
  const Skeleton& skeleton = dance.clip.skeleton;
  double sum = 0;
  int n = 0;
  for (int s = 0; s < samples; ++s) {
    const double t = static_cast<double>(s) / samples;
    const int fa = dance.period_starts[a] +
                   static_cast<int>(t * (testing::PeriodEnd(dance, a) - dance.period_starts[a]));
    const int fb = dance.period_starts[b] +
                   static_cast<int>(t * (testing::PeriodEnd(dance, b) - dance.period_starts[b]));
    for (int c = skeleton.joints[1].first_channel; c < dance.clip.channel_count(); ++c) {
      const double d = dance.clip.values(fa, c) - dance.clip.values(fb, c);
      sum += d * d;
      ++n;
    }
  }
  return std::sqrt(sum / n);
}

TEST(SampleDanceMotion, SameFiguresRepeatAndVariantsDiffer) {
  SampleDanceSettings settings;  // default noise and jitter
  settings.variant_count = 6;
  settings.periods = 30;
  const SampleDance dance = Generate(settings);
  double worst_same = 0;
  double least_different = 1e9;
  for (size_t a = 0; a < dance.period_starts.size(); ++a) {
    for (size_t b = a + 1; b < dance.period_starts.size(); ++b) {
      const double rms = PeriodRms(dance, a, b);
      if (dance.figure_of_period[a] == dance.figure_of_period[b]) {
        worst_same = std::max(worst_same, rms);
      } else {
        least_different = std::min(least_different, rms);
      }
    }
  }
  EXPECT_LT(worst_same, 1.0);
  EXPECT_GT(least_different, 2.0);
  EXPECT_GT(least_different, 2.5 * worst_same) << worst_same;
}

TEST(SampleDanceMotion, EveryPeriodStartsInTheSamePose) {
  SampleDanceSettings settings = Clean();
  settings.variant_count = 6;
  const SampleDance dance = Generate(settings);
  const Skeleton& skeleton = dance.clip.skeleton;
  const int first_joint_column = skeleton.joints[1].first_channel;
  for (const int start : dance.period_starts) {
    double worst = 0;
    for (int c = first_joint_column; c < dance.clip.channel_count(); ++c) {
      worst = std::max(worst, std::abs(dance.clip.values(start, c) -
                                       dance.clip.values(dance.period_starts[0], c)));
    }
    EXPECT_LT(worst, 1e-6) << start;
  }
}

}  // namespace
}  // namespace choros
