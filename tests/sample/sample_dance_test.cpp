// Settings validation, determinism, period bookkeeping and the rig of the sample dance.
#include "core/sample/sample_dance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "tests/sample/sample_test_util.h"

namespace choros {
namespace {

using testing::Clean;
using testing::Generate;

std::string ValidationError(void (*edit)(SampleDanceSettings&)) {
  SampleDanceSettings settings;
  edit(settings);
  const Status status = settings.Validate();
  if (status.ok()) return "ok";
  const Result<SampleDance> dance = GenerateSampleDance(settings);
  EXPECT_FALSE(dance.ok());
  if (!dance.ok()) {
    EXPECT_EQ(dance.error().message, status.error().message);
  }
  return status.error().message;
}

TEST(SampleDanceSettings, DefaultsAreValid) { EXPECT_TRUE(SampleDanceSettings{}.Validate().ok()); }

TEST(SampleDanceSettings, RejectsEveryOutOfRangeValueWithItsName) {
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.periods = 0; }),
            "periods must be between 1 and 1000");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.periods = 1001; }),
            "periods must be between 1 and 1000");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.frame_rate_hz = 0; }),
            "frame rate must be between 1 and 1000 frames per second");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.frame_rate_hz = std::nan(""); }),
            "frame rate must be between 1 and 1000 frames per second");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.variant_count = 0; }),
            "variant count must be between 1 and 6");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.variant_count = 7; }),
            "variant count must be between 1 and 6");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.period_s = 0.4; }),
            "period length must be between 0.5 and 10 seconds");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.period_s = INFINITY; }),
            "period length must be between 0.5 and 10 seconds");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.period_jitter = -0.01; }),
            "period jitter must be between 0 and 0.1");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.period_jitter = 0.11; }),
            "period jitter must be between 0 and 0.1");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.noise_deg = -1; }),
            "noise must be between 0 and 10 degrees");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.noise_deg = std::nan(""); }),
            "noise must be between 0 and 10 degrees");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.lead_in_s = -0.5; }),
            "lead-in must be between 0 and 60 seconds");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) { s.turn_deg_per_period = 91; }),
            "turn per period must be between -90 and 90 degrees");
  EXPECT_EQ(ValidationError([](SampleDanceSettings& s) {
              s.frame_rate_hz = 5;
              s.period_s = 1.6;
            }),
            "a period must last at least 8 frames: raise the period length or the frame rate");
}

TEST(SampleDance, SameSeedGivesIdenticalBytes) {
  const SampleDance a = Generate({});
  const SampleDance b = Generate({});
  ASSERT_EQ(a.clip.values.size(), b.clip.values.size());
  EXPECT_EQ(std::memcmp(a.clip.values.data(), b.clip.values.data(),
                        sizeof(double) * static_cast<size_t>(a.clip.values.size())),
            0);
  EXPECT_EQ(a.period_starts, b.period_starts);
  EXPECT_EQ(a.figure_of_period, b.figure_of_period);
}

TEST(SampleDance, DifferentSeedGivesADifferentDance) {
  SampleDanceSettings other;
  other.seed = 2;
  const SampleDance a = Generate({});
  const SampleDance b = Generate(other);
  const bool same_layout =
      a.period_starts == b.period_starts && a.figure_of_period == b.figure_of_period;
  const bool same_values =
      a.clip.values.rows() == b.clip.values.rows() && a.clip.values == b.clip.values;
  EXPECT_FALSE(same_layout && same_values);
  EXPECT_FALSE(same_values);
}

TEST(SampleDance, PeriodStartsAreStrictlyIncreasingWithinTheJitter) {
  SampleDanceSettings settings;
  settings.period_jitter = 0.08;
  settings.lead_in_s = 1.0;
  settings.periods = 40;
  const SampleDance dance = Generate(settings);
  ASSERT_EQ(dance.period_starts.size(), 40u);
  ASSERT_EQ(dance.figure_of_period.size(), 40u);
  EXPECT_EQ(dance.period_starts.front(), 30);
  EXPECT_EQ(dance.dance_end_frame, dance.clip.frame_count());
  const double nominal = settings.period_s * settings.frame_rate_hz;
  std::set<int> lengths;
  for (size_t k = 0; k < dance.period_starts.size(); ++k) {
    const int length = testing::PeriodEnd(dance, k) - dance.period_starts[k];
    EXPECT_GE(length, std::floor(nominal * (1 - settings.period_jitter))) << k;
    EXPECT_LE(length, std::ceil(nominal * (1 + settings.period_jitter))) << k;
    lengths.insert(length);
  }
  EXPECT_GE(lengths.size(), 3u) << "the lengths should actually vary";
}

TEST(SampleDance, ZeroJitterGivesEqualPeriods) {
  SampleDanceSettings settings = Clean();
  settings.period_jitter = 0;
  const SampleDance dance = Generate(settings);
  for (size_t k = 0; k < dance.period_starts.size(); ++k) {
    EXPECT_EQ(dance.period_starts[k], 48 * static_cast<int>(k));
  }
  EXPECT_EQ(dance.dance_end_frame, 16 * 48);
}

TEST(SampleDance, UsesEveryVariantAndOnlyThose) {
  for (int variants = 1; variants <= 6; ++variants) {
    SampleDanceSettings settings;
    settings.variant_count = variants;
    const SampleDance dance = Generate(settings);
    const std::set<int> used(dance.figure_of_period.begin(), dance.figure_of_period.end());
    EXPECT_EQ(static_cast<int>(used.size()), variants);
    EXPECT_EQ(*used.begin(), 0);
    EXPECT_EQ(*used.rbegin(), variants - 1);
  }
}

TEST(SampleDance, FigureNamesAreKnown) {
  EXPECT_STREQ(SampleFigureName(0), "basic");
  EXPECT_STREQ(SampleFigureName(5), "spin");
  EXPECT_STREQ(SampleFigureName(6), "");
  EXPECT_STREQ(SampleFigureName(-1), "");
}

TEST(SampleDance, SkeletonIsAHumanSizedBvhRig) {
  const SampleDance dance = Generate({});
  const Skeleton& skeleton = dance.clip.skeleton;
  ASSERT_TRUE(dance.clip.Validate().ok());
  for (const char* name :
       {"Hips",      "Spine",       "Spine1",      "Neck",          "Head",        "LeftShoulder",
        "LeftArm",   "LeftForeArm", "LeftHand",    "RightShoulder", "RightArm",    "RightForeArm",
        "RightHand", "LeftUpLeg",   "LeftLeg",     "LeftFoot",      "LeftToeBase", "RightUpLeg",
        "RightLeg",  "RightFoot",   "RightToeBase"}) {
    EXPECT_GE(skeleton.FindJoint(name), 0) << name;
  }
  EXPECT_EQ(skeleton.animated_joint_count(), 21);
  EXPECT_EQ(skeleton.joint_count() - skeleton.animated_joint_count(), 5);
  EXPECT_EQ(skeleton.joints[0].name, "Hips");
  EXPECT_EQ(skeleton.joints[0].channels.size(), 6u);
  for (const Joint& joint : skeleton.joints) {
    if (joint.parent >= 0) {
      EXPECT_EQ(joint.channels.size(), joint.end_site ? 0u : 3u) << joint.name;
    }
  }
  // Standing height: top of the head above the toes in the rest pose.
  Clip rest = dance.clip.Slice({0, 1});
  rest.values.setZero();
  const Eigen::Matrix3Xd p = WorldPositionsAt(rest, 0);
  const double height = p.row(1).maxCoeff() - p.row(1).minCoeff();
  EXPECT_NEAR(height + 1.5, 170.0, 5.0);
}

TEST(SampleDance, MixedRotationOrdersChangeChannelsButNotTheMotion) {
  SampleDanceSettings settings = Clean();
  settings.periods = 6;
  settings.variant_count = 6;
  const SampleDance plain = Generate(settings);
  settings.mixed_rotation_orders = true;
  const SampleDance mixed = Generate(settings);
  std::set<std::string> orders;
  for (int j = 0; j < mixed.clip.skeleton.joint_count(); ++j) {
    if (!mixed.clip.skeleton.joints[static_cast<size_t>(j)].end_site) {
      orders.insert(mixed.clip.skeleton.RotationOrderLabel(j));
    }
  }
  EXPECT_EQ(orders.size(), 6u);
  EXPECT_EQ(mixed.clip.skeleton.RotationOrderLabel(0), "ZXY");
  const Eigen::MatrixXd a = WorldPositions(plain.clip);
  const Eigen::MatrixXd b = WorldPositions(mixed.clip);
  ASSERT_EQ(a.rows(), b.rows());
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(SampleDance, AllValuesAreFiniteForManySettings) {
  for (const double fps : {24.0, 30.0, 120.0}) {
    for (const bool mixed : {false, true}) {
      SampleDanceSettings settings;
      settings.frame_rate_hz = fps;
      settings.mixed_rotation_orders = mixed;
      settings.variant_count = 6;
      settings.periods = 8;
      settings.turn_deg_per_period = -30;
      const SampleDance dance = Generate(settings);
      EXPECT_TRUE(dance.clip.values.allFinite());
      EXPECT_TRUE(dance.clip.Validate().ok());
      EXPECT_DOUBLE_EQ(dance.clip.frame_rate_hz, fps);
    }
  }
}

TEST(SampleDance, NoiseHasTheRequestedSpread) {
  SampleDanceSettings settings = Clean();
  const SampleDance clean = Generate(settings);
  settings.noise_deg = 0.5;
  const SampleDance noisy = Generate(settings);
  ASSERT_EQ(clean.clip.values.rows(), noisy.clip.values.rows());
  const Skeleton& skeleton = clean.clip.skeleton;
  const int yaw = skeleton.ChannelColumn(0, Channel::kYrotation);
  double sum = 0, sum_sq = 0;
  int n = 0;
  for (const Joint& joint : skeleton.joints) {
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      const int column = joint.first_channel + static_cast<int>(c);
      if (column == yaw) continue;
      const bool rotation = IsRotation(joint.channels[c]);
      for (int f = 0; f < clean.clip.frame_count(); ++f) {
        const double d = noisy.clip.values(f, column) - clean.clip.values(f, column);
        if (!rotation) {
          ASSERT_EQ(d, 0.0) << "positions carry no noise";
          continue;
        }
        sum += d;
        sum_sq += d * d;
        ++n;
      }
    }
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.5, 0.02);
}

TEST(SampleDance, LeadInStandsStillInTheFirstPose) {
  SampleDanceSettings settings = Clean();
  settings.lead_in_s = 0.5;
  const SampleDance dance = Generate(settings);
  ASSERT_EQ(dance.period_starts.front(), 15);
  for (int f = 0; f < 15; ++f) {
    EXPECT_EQ(dance.clip.values.row(f), dance.clip.values.row(15)) << f;
  }
}

}  // namespace
}  // namespace choros
