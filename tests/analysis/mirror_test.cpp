#include "core/analysis/mirror.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/analysis/period.h"

namespace choros {
namespace {

TEST(MirrorNames, SideAndKeyOfEveryNamingScheme) {
  struct Case {
    const char* name;
    JointSide side;
    const char* key;
  };
  const Case cases[] = {
      {"LeftUpLeg", JointSide::kLeft, "upleg"},
      {"RightUpLeg", JointSide::kRight, "upleg"},
      {"mixamorig:LeftFoot", JointSide::kLeft, "foot"},
      {"mixamorig:RightFoot", JointSide::kRight, "foot"},
      {"LHipJoint", JointSide::kLeft, "hipjoint"},
      {"RFemur", JointSide::kRight, "femur"},
      {"lThigh", JointSide::kLeft, "thigh"},
      {"rShldr", JointSide::kRight, "shldr"},
      {"l_knee", JointSide::kLeft, "knee"},
      {"R.Arm", JointSide::kRight, "arm"},
      {"foot_l", JointSide::kLeft, "foot"},
      {"hand.R", JointSide::kRight, "hand"},
      {"Armature|leftEye", JointSide::kLeft, "eye"},
      {"Hips", JointSide::kCenter, "hips"},
      {"LowerBack", JointSide::kCenter, "lowerback"},
      {"Spine1", JointSide::kCenter, "spine1"},
      {"head", JointSide::kCenter, "head"},
      {"R", JointSide::kCenter, "r"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(SideOfJointName(c.name), c.side) << c.name;
    if (c.side != JointSide::kCenter) {
      EXPECT_EQ(MirrorKey(c.name), c.key) << c.name;
    }
  }
}

Joint MakeJoint(const std::string& name, int parent, const Eigen::Vector3d& offset,
                bool rotations) {
  Joint joint;
  joint.name = name;
  joint.parent = parent;
  joint.offset = offset;
  if (rotations) joint.channels = {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
  return joint;
}

TEST(MirrorNames, PairsSignalColumnsAndFindsTheLateralAxis) {
  Skeleton skeleton;
  skeleton.joints.push_back(MakeJoint("Hips", -1, Eigen::Vector3d::Zero(), true));
  skeleton.joints.push_back(MakeJoint("LeftUpLeg", 0, Eigen::Vector3d(0.1, -0.05, 0.0), true));
  skeleton.joints.push_back(MakeJoint("LeftFoot", 1, Eigen::Vector3d(0.0, -0.8, 0.0), true));
  skeleton.joints.push_back(
      MakeJoint("Tail", 0, Eigen::Vector3d(0.0, 0.0, -0.2), false));  // no rotations
  skeleton.joints.push_back(MakeJoint("RightUpLeg", 0, Eigen::Vector3d(-0.1, -0.05, 0.0), true));
  skeleton.joints.push_back(MakeJoint("RightFoot", 4, Eigen::Vector3d(0.0, -0.8, 0.0), true));
  skeleton.joints.push_back(
      MakeJoint("LeftEar", 0, Eigen::Vector3d(0.1, 1.5, 0.0), true));  // no partner
  skeleton.AssignChannelColumns();
  const MirrorChannels mirror = MirrorSignalChannels(skeleton, SignalRepresentation::kRotationLog);
  EXPECT_EQ(mirror.lateral_axis, 0);
  // Signal blocks: Hips 0-2, LeftUpLeg 3-5, LeftFoot 6-8, RightUpLeg 9-11, RightFoot 12-14, LeftEar
  // 15-17.
  EXPECT_EQ(mirror.left_columns, (std::vector<int>{3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(mirror.right_columns, (std::vector<int>{9, 10, 11, 12, 13, 14}));
  EXPECT_EQ(mirror.right_signs, (std::vector<double>{1, -1, -1, 1, -1, -1}));
  EXPECT_TRUE(MirrorSignalChannels(skeleton, SignalRepresentation::kEulerAngles).empty());
}

// Two legs (signal columns 0-2 left, 3-5 right, lateral axis x) and a pelvis (6-8) at 30 fps.
// Every channel has a P-periodic part (P = 40 frames) that dominates the autocorrelation, so the
// period estimate picks P. `mirrored`: the legs also carry a small 2P part and the right leg is the
// mirror image of the left one half a cycle later, R(t) = M L(t + P): a left-right cycle of 2P.
// Otherwise the legs differ by a P-periodic antisymmetric part and the small 2P part is the same on
// both sides: the motion repeats after P up to that symmetric part.
Eigen::MatrixXd LegSignal(bool mirrored) {
  const int n = 900, period = 40;
  const Eigen::Vector3d mirror(1.0, -1.0, -1.0);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.2);
  Eigen::MatrixXd s(n, 9);
  const auto wave = [&](double t, double frames, double phase) {
    return std::sin(2.0 * std::numbers::pi * t / frames + phase);
  };
  for (int t = 0; t < n; ++t) {
    for (int a = 0; a < 3; ++a) {
      const auto left = [&](double time) {
        return 10.0 * wave(time, period, 0.7 * a) + 3.0 * wave(time, 2.0 * period, 1.3 * a + 0.4);
      };
      if (mirrored) {
        s(t, a) = left(t);
        s(t, 3 + a) = mirror[a] * left(t + period);
      } else {
        const double asymmetric = 4.0 * wave(t, period, 2.0 + a);
        s(t, a) = left(t) + asymmetric;
        s(t, 3 + a) = mirror[a] * (left(t) - asymmetric);
      }
      s(t, 6 + a) = 8.0 * wave(t, period, 0.3 + a);
    }
    for (int c = 0; c < 9; ++c) s(t, c) += noise(rng);
  }
  return s;
}

MirrorChannels LegPairs() {
  MirrorChannels mirror;
  mirror.left_columns = {0, 1, 2};
  mirror.right_columns = {3, 4, 5};
  mirror.right_signs = {1.0, -1.0, -1.0};
  return mirror;
}

TEST(MirrorRule, MirroredHalvesGiveTheFullLeftRightCycle) {
  const Eigen::MatrixXd s = LegSignal(true);
  PeriodSettings no_rule;
  no_rule.mirror_rule = false;
  Result<Spectrum> without = EstimatePeriod(s, 30.0, no_rule, LegPairs());
  ASSERT_TRUE(without.ok()) << without.error().message;
  EXPECT_NEAR(without->nominal_period_frames, 40.0, 1.0)
      << "the half cycle correlates within the margin";
  EXPECT_FALSE(without->mirror.tested);

  Result<Spectrum> with = EstimatePeriod(s, 30.0, {}, LegPairs());
  ASSERT_TRUE(with.ok()) << with.error().message;
  ASSERT_TRUE(with->mirror.tested);
  EXPECT_TRUE(with->mirror.doubled);
  EXPECT_LT(with->mirror.antisymmetric_at_period, -0.8);
  EXPECT_GT(with->mirror.antisymmetric_at_double, 0.8);
  EXPECT_GT(with->mirror.symmetric_at_period, 0.8);
  EXPECT_NEAR(with->mirror.period_frames, 40.0, 1.0);
  EXPECT_NEAR(with->nominal_period_frames, 80.0, 1.5);
  EXPECT_EQ(with->peak_bin, 11);  // 900 / 80 = 11.25 cycles
  ASSERT_FALSE(with->alternatives.empty());
  EXPECT_EQ(with->alternatives.front().bin, 22)
      << "the half cycle is offered first";  // 900 / 40 = 22.5
  EXPECT_NEAR(with->alternatives.front().period_frames, 40.0, 1.0);

  // Without left/right pairs the rule cannot apply.
  Result<Spectrum> unpaired = EstimatePeriod(s, 30.0);
  ASSERT_TRUE(unpaired.ok());
  EXPECT_FALSE(unpaired->mirror.tested);
  EXPECT_NEAR(unpaired->nominal_period_frames, 40.0, 1.0);
}

TEST(MirrorRule, MotionThatRepeatsAfterPKeepsP) {
  Result<Spectrum> r = EstimatePeriod(LegSignal(false), 30.0, {}, LegPairs());
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(r->mirror.tested) << "2P has an autocorrelation peak too";
  EXPECT_FALSE(r->mirror.doubled);
  EXPECT_GT(r->mirror.antisymmetric_at_period, 0.8);
  EXPECT_NEAR(r->nominal_period_frames, 40.0, 1.0);
}

TEST(MirrorRule, RejectsInvalidInput) {
  PeriodSettings settings;
  settings.mirror_correlation = 0.0;
  EXPECT_EQ(settings.Validate().error().message,
            "the mirror correlation threshold must be above 0 and at most 1");
  settings.mirror_correlation = std::nan("");
  EXPECT_FALSE(settings.Validate().ok());
  MirrorChannels outside = LegPairs();
  outside.right_columns[2] = 9;
  Result<Spectrum> r = EstimatePeriod(LegSignal(true), 30.0, {}, outside);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "mirror channels: column 9 is outside the signal");
  MirrorChannels uneven = LegPairs();
  uneven.right_signs.pop_back();
  r = EstimatePeriod(LegSignal(true), 30.0, {}, uneven);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "mirror channels: the left, right and sign lists differ in size");
}

}  // namespace
}  // namespace choros
