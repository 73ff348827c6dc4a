#include "core/analysis/signals.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/motion/rotation.h"
#include "tests/analysis/synthetic_dance.h"

namespace choros {
namespace {

const std::vector<EulerAxes> kOrders = {EulerAxes{0, 1, 2}, EulerAxes{0, 2, 1}, EulerAxes{1, 0, 2},
                                        EulerAxes{1, 2, 0}, EulerAxes{2, 0, 1}, EulerAxes{2, 1, 0}};

TEST(SegmentationSignal, FlippedTripleIsTheSameRotationForEveryOrder) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-170.0, 170.0);
  for (const EulerAxes& axes : kOrders) {
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::Vector3d e(angle(rng), angle(rng) * 0.5, angle(rng));
      const Eigen::Vector3d flipped(e[0] + 180.0, 180.0 - e[1], e[2] + 180.0);
      EXPECT_LT((EulerToMatrix(axes, e) - EulerToMatrix(axes, flipped)).norm(), 1e-9);
    }
  }
}

TEST(SegmentationSignal, RepairsEulerFlipsAndWraps) {
  const int n = 60;
  Eigen::VectorXd a(n), b(n), c(n);
  for (int t = 0; t < n; ++t) {
    a[t] = 150.0 + 2.0 * t;  // crosses 180
    b[t] = 30.0 * std::sin(t * 0.2);
    c[t] = -20.0 + t;
  }
  const Eigen::VectorXd a0 = a, b0 = b, c0 = c;
  for (int t = 20; t < 35; ++t) {  // a run of frames stored as the equivalent flipped triple
    a[t] = a[t] + 180.0;
    b[t] = 180.0 - b[t];
    c[t] = c[t] + 180.0;
  }
  for (int t = 0; t < n; ++t) {
    a[t] = std::remainder(a[t], 360.0);
    b[t] = std::remainder(b[t], 360.0);
    c[t] = std::remainder(c[t], 360.0);
  }
  EXPECT_EQ(RepairEulerFlips(a, b, c), 2);
  for (int t = 0; t < n; ++t) {
    EXPECT_NEAR(a[t], a0[t], 1e-9) << t;
    EXPECT_NEAR(b[t], b0[t], 1e-9) << t;
    EXPECT_NEAR(c[t], c0[t], 1e-9) << t;
  }
}

SignalSettings EulerSettings() {
  SignalSettings settings;
  settings.representation = SignalRepresentation::kEulerAngles;
  settings.periodicity_weights = false;
  return settings;
}

TEST(SegmentationSignal, DropsTranslationDetrendsRootAndUnwraps) {
  testing::SyntheticDanceSettings s;
  s.periods = 4;
  s.noise_deg = 0.0;
  s.turn_deg_per_period = 90.0;
  const testing::SyntheticDance dance = testing::MakeSyntheticDance(s);
  Result<Eigen::MatrixXd> signal = PrepareSegmentationSignal(dance.clip, EulerSettings());
  ASSERT_TRUE(signal.ok()) << signal.error().message;
  EXPECT_EQ(signal->cols(), dance.clip.channel_count() - 3);
  EXPECT_EQ(signal->rows(), dance.clip.frame_count());
  // Root yaw (signal column 1) turned by 360 degrees over the take: detrended it stays bounded.
  EXPECT_LT(signal->col(1).cwiseAbs().maxCoeff(), 60.0);
  EXPECT_NEAR(signal->col(1).mean(), 0.0, 1e-9);
  // No frame-to-frame jump anywhere.
  for (int t = 1; t < signal->rows(); ++t) {
    EXPECT_LT((signal->row(t) - signal->row(t - 1)).cwiseAbs().maxCoeff(), 30.0) << t;
  }
}

TEST(SegmentationSignal, WeightsScaleSquaredDistances) {
  testing::SyntheticDanceSettings s;
  s.periods = 3;
  const testing::SyntheticDance dance = testing::MakeSyntheticDance(s);
  SignalSettings settings = EulerSettings();
  settings.channel_weights.assign(static_cast<size_t>(dance.clip.channel_count()), 1.0);
  settings.channel_weights[6] = 4.0;  // first rotation of J0 (Zrotation) -> signal column 3
  Result<Eigen::MatrixXd> plain = PrepareSegmentationSignal(dance.clip, EulerSettings());
  Result<Eigen::MatrixXd> weighted = PrepareSegmentationSignal(dance.clip, settings);
  ASSERT_TRUE(plain.ok() && weighted.ok());
  EXPECT_NEAR((weighted->col(3) - 2.0 * plain->col(3)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((weighted->col(4) - plain->col(4)).norm(), 0.0, 1e-9);
  // Rotation log: the weight of J0's Z channel scales J0's z log component (signal column 3 + 2).
  SignalSettings log_plain;
  log_plain.periodicity_weights = false;
  SignalSettings log_weighted = log_plain;
  log_weighted.channel_weights = settings.channel_weights;
  plain = PrepareSegmentationSignal(dance.clip, log_plain);
  weighted = PrepareSegmentationSignal(dance.clip, log_weighted);
  ASSERT_TRUE(plain.ok() && weighted.ok());
  EXPECT_NEAR((weighted->col(5) - 2.0 * plain->col(5)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((weighted->col(3) - plain->col(3)).norm(), 0.0, 1e-9);
}

// One joint rotating about a fixed tilted axis by a(t) degrees, written with the given channel
// order.
Clip AxisMotionClip(const std::vector<Channel>& order, const std::vector<double>& angle_deg,
                    const Eigen::Vector3d& axis, double root_spin_deg_per_frame) {
  Clip clip;
  Joint root;
  root.name = "Hips";
  root.channels = {Channel::kXposition, Channel::kYposition, Channel::kZposition,
                   Channel::kZrotation, Channel::kYrotation, Channel::kXrotation};
  Joint arm;
  arm.name = "Arm";
  arm.parent = 0;
  arm.offset = Eigen::Vector3d(0, 10, 0);
  arm.channels = order;
  clip.skeleton.joints = {root, arm};
  clip.skeleton.AssignChannelColumns();
  const int n = static_cast<int>(angle_deg.size());
  clip.values = Eigen::MatrixXd::Zero(n, clip.skeleton.channel_count());
  clip.frame_rate_hz = 30.0;
  EulerAxes arm_axes{}, root_axes{2, 1, 0};
  for (int i = 0; i < 3; ++i)
    arm_axes[static_cast<size_t>(i)] = ChannelAxis(order[static_cast<size_t>(i)]);
  Eigen::Vector3d near_arm = Eigen::Vector3d::Zero(), near_root = Eigen::Vector3d::Zero();
  for (int t = 0; t < n; ++t) {
    const Eigen::Matrix3d arm_rotation =
        Eigen::AngleAxisd(angle_deg[static_cast<size_t>(t)] * std::numbers::pi / 180.0,
                          axis.normalized())
            .toRotationMatrix();
    near_arm = MatrixToEuler(arm_axes, arm_rotation, near_arm);
    clip.values.block<1, 3>(t, 6) = near_arm.transpose();
    // Root: a spin about Y on top of a forward lean swaying by 10 +- 5 degrees.
    const Eigen::Matrix3d root_rotation = AxisRotation(1, root_spin_deg_per_frame * t) *
                                          AxisRotation(0, 10.0 + 5.0 * std::sin(0.1 * t));
    near_root = MatrixToEuler(root_axes, root_rotation, near_root);
    clip.values.block<1, 3>(t, 3) = near_root.transpose();
  }
  return clip;
}

TEST(SegmentationSignal, RotationLogIsIndependentOfChannelOrderAndHeading) {
  std::vector<double> angle;
  for (int t = 0; t < 240; ++t) angle.push_back(80.0 * std::sin(2.0 * std::numbers::pi * t / 40.0));
  const Eigen::Vector3d axis(0.3, 0.8, 0.5);
  const Clip zxy = AxisMotionClip({Channel::kZrotation, Channel::kXrotation, Channel::kYrotation},
                                  angle, axis, 0.0);
  const Clip xyz = AxisMotionClip({Channel::kXrotation, Channel::kYrotation, Channel::kZrotation},
                                  angle, axis, 7.0);
  SignalSettings settings;
  settings.periodicity_weights = false;
  Result<Eigen::MatrixXd> a = PrepareSegmentationSignal(zxy, settings);
  Result<Eigen::MatrixXd> b = PrepareSegmentationSignal(xyz, settings);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->cols(), 6);
  // The arm: the same rotation whatever the Euler order; log map = axis * (angle - mean angle).
  EXPECT_LT((a->middleCols(3, 3) - b->middleCols(3, 3)).cwiseAbs().maxCoeff(), 1e-6);
  for (int t = 0; t < 240; t += 7) {
    EXPECT_NEAR(a->row(t).segment(3, 3).norm(), std::abs(angle[static_cast<size_t>(t)]), 1e-6) << t;
  }
  // The root: the 7 degrees per frame spin (4.7 turns) is removed, the swaying lean is kept.
  EXPECT_LT((a->leftCols(3) - b->leftCols(3)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT(b->leftCols(3).cwiseAbs().maxCoeff(), 4.0);
}

TEST(SegmentationSignal, LogMapIsContinuousThroughHalfTurns) {
  // The arm swings 200 degrees either side of a mean that is itself far from the rest pose, so the
  // rotation from the mean passes through 180 degrees.
  std::vector<double> angle;
  for (int t = 0; t < 240; ++t)
    angle.push_back(90.0 + 200.0 * std::sin(2.0 * std::numbers::pi * t / 120.0));
  const Clip clip = AxisMotionClip({Channel::kZrotation, Channel::kXrotation, Channel::kYrotation},
                                   angle, Eigen::Vector3d(0, 0, 1), 0.0);
  SignalSettings settings;
  settings.periodicity_weights = false;
  Result<Eigen::MatrixXd> signal = PrepareSegmentationSignal(clip, settings);
  ASSERT_TRUE(signal.ok());
  double largest = 0.0;
  for (int t = 1; t < signal->rows(); ++t) {
    EXPECT_LT((signal->row(t) - signal->row(t - 1)).norm(), 15.0) << t;
    largest = std::max(largest, signal->row(t).norm());
  }
  EXPECT_GT(largest, 190.0);
}

TEST(SegmentationSignal, QuaternionLogAndBodyRoots) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(2.0, Eigen::Vector3d(0, 0.6, 0.8)));
  EXPECT_NEAR((QuaternionLog(q) - 2.0 * Eigen::Vector3d(0, 0.6, 0.8)).norm(), 0.0, 1e-12);
  Eigen::Quaterniond negated = q;
  negated.coeffs() = -negated.coeffs();  // the same rotation
  EXPECT_NEAR((QuaternionLog(negated) - QuaternionLog(q)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(QuaternionLog(Eigen::Quaterniond::Identity()).norm(), 0.0, 1e-15);

  // A static rig root (Bandai Namco style) hands the heading to its first animated child.
  std::vector<double> angle(60, 0.0);
  for (int t = 0; t < 60; ++t) angle[static_cast<size_t>(t)] = 3.0 * t;
  Clip clip = AxisMotionClip({Channel::kZrotation, Channel::kXrotation, Channel::kYrotation}, angle,
                             Eigen::Vector3d(0, 1, 0), 0.0);
  EXPECT_EQ(BodyRootJoints(clip), std::vector<int>({0}));
  clip.values.middleCols(3, 3).setZero();
  EXPECT_EQ(BodyRootJoints(clip), std::vector<int>({1}));
  // ...so its spin about the up axis leaves the signal.
  SignalSettings settings;
  settings.periodicity_weights = false;
  Result<Eigen::MatrixXd> signal = PrepareSegmentationSignal(clip, settings);
  ASSERT_TRUE(signal.ok());
  EXPECT_LT(signal->cwiseAbs().maxCoeff(), 1e-6);
  settings.detrend_root_orientation = false;
  signal = PrepareSegmentationSignal(clip, settings);
  ASSERT_TRUE(signal.ok());
  EXPECT_GT(signal->cwiseAbs().maxCoeff(), 45.0);
}

TEST(SegmentationSignal, PeriodicityWeightsFadeUnrepeatedJoints) {
  testing::SyntheticDanceSettings s;
  s.periods = 10;
  s.noise_deg = 0.5;
  testing::SyntheticDance dance = testing::MakeSyntheticDance(s);
  // J5 moves at random (a random walk on each of its channels).
  const int joint = dance.clip.skeleton.FindJoint("J5");
  ASSERT_GE(joint, 0);
  std::mt19937 rng(11);
  std::normal_distribution<double> step(0.0, 3.0);
  for (int c = 0; c < 3; ++c) {
    double walk = 0.0;
    for (int t = 0; t < dance.clip.frame_count(); ++t) {
      walk += step(rng);
      dance.clip.values(
          t, dance.clip.skeleton.joints[static_cast<size_t>(joint)].first_channel + c) = walk;
    }
  }
  SignalSettings settings;
  settings.periodicity_weights = false;
  Result<Eigen::MatrixXd> plain = PrepareSegmentationSignal(dance.clip, settings);
  ASSERT_TRUE(plain.ok());
  settings.periodicity_weights = true;
  const std::vector<double> scores = JointPeriodicity(dance.clip, *plain, settings);
  for (int j = 1; j < dance.clip.skeleton.joint_count(); ++j) {
    if (dance.clip.skeleton.joints[static_cast<size_t>(j)].end_site) {
      EXPECT_EQ(scores[static_cast<size_t>(j)], 0.0);
    } else if (j == joint) {
      EXPECT_LT(scores[static_cast<size_t>(j)], 0.4) << "random walk";
    } else {
      EXPECT_GT(scores[static_cast<size_t>(j)], 0.8)
          << dance.clip.skeleton.joints[static_cast<size_t>(j)].name;
    }
  }
  Result<Eigen::MatrixXd> weighted = PrepareSegmentationSignal(dance.clip, settings);
  ASSERT_TRUE(weighted.ok());
  EXPECT_EQ(weighted->cols(), plain->cols());
}

TEST(SegmentationSignal, RejectsBadWeightsAndClipsWithoutRotations) {
  testing::SyntheticDanceSettings s;
  s.periods = 3;
  const testing::SyntheticDance dance = testing::MakeSyntheticDance(s);
  SignalSettings settings;
  settings.channel_weights = {1.0, 2.0};
  Result<Eigen::MatrixXd> r = PrepareSegmentationSignal(dance.clip, settings);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "channel weights: expected 42 values (one per channel), got 2");
  settings.channel_weights.assign(42, 1.0);
  settings.channel_weights[5] = -1.0;
  r = PrepareSegmentationSignal(dance.clip, settings);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "channel weights: weight of channel 5 must be finite and >= 0");
  settings.channel_weights.clear();
  settings.up_axis = 3;
  r = PrepareSegmentationSignal(dance.clip, settings);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "up axis must be 0 (X), 1 (Y) or 2 (Z), got 3");
  settings.up_axis = 1;
  settings.periodic_min_period_s = 5.0;
  r = PrepareSegmentationSignal(dance.clip, settings);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "periodicity band: the min period must be > 0 s and shorter than the max period");

  Clip positions;
  Joint root;
  root.name = "root";
  root.channels = {Channel::kXposition};
  positions.skeleton.joints.push_back(root);
  positions.skeleton.AssignChannelColumns();
  positions.values = Eigen::MatrixXd::Zero(10, 1);
  r = PrepareSegmentationSignal(positions);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "the clip has no rotation channels to segment");
}

}  // namespace
}  // namespace choros

namespace choros {
namespace {

// A 30 Hz signal: still for `still_s`, then a 1 Hz sine for `move_s`, then still again.
Eigen::MatrixXd StillMoveStill(double still_s, double move_s, double tail_s,
                               double amplitude = 20.0) {
  const double rate = 30.0;
  const int lead = static_cast<int>(still_s * rate), move = static_cast<int>(move_s * rate);
  const int n = lead + move + static_cast<int>(tail_s * rate);
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, 2);
  for (int t = lead; t < n; ++t) {
    const double u = std::min(t, lead + move) - lead;
    x(t, 0) = amplitude * std::sin(2.0 * std::numbers::pi * u / rate);
    x(t, 1) = amplitude * std::cos(2.0 * std::numbers::pi * u / rate) - amplitude;
  }
  return x;
}

TEST(MotionSpan, FindsTheDanceBetweenStandingStretches) {
  const Eigen::MatrixXd x = StillMoveStill(3.0, 10.0, 2.0);
  const MotionSpan span = FindMotionSpan(x, 30.0, 0.3);
  // The 0.5 s mean starts rising 0.25 s (8 frames) before the motion does.
  EXPECT_GE(span.begin, 90 - 8);
  EXPECT_LE(span.begin, 90);
  EXPECT_GE(span.end, 390);
  EXPECT_LE(span.end, 390 + 8);
}

TEST(MotionSpan, IgnoresAShortBurstInTheLeadIn) {
  Eigen::MatrixXd x = StillMoveStill(3.0, 10.0, 0.0);
  // A capture glitch: frames 3-5 jump far away and back (the CMU salsa takes open like this).
  for (int t = 3; t < 6; ++t) x.row(t).setConstant(200.0);
  const MotionSpan span = FindMotionSpan(x, 30.0, 0.3);
  EXPECT_GE(span.begin, 90 - 8);
  EXPECT_LE(span.begin, 90);
  EXPECT_EQ(span.end, x.rows());
}

TEST(MotionSpan, WholeClipWhenNothingQualifiesOrWhenOff) {
  const Eigen::MatrixXd moving = StillMoveStill(0.0, 6.0, 0.0);
  MotionSpan span = FindMotionSpan(moving, 30.0, 0.3);
  EXPECT_EQ(span.begin, 0);
  EXPECT_EQ(span.end, moving.rows());
  const Eigen::MatrixXd still = Eigen::MatrixXd::Zero(100, 3);  // motionless: no speed at all
  span = FindMotionSpan(still, 30.0, 0.3);
  EXPECT_EQ(span.begin, 0);
  EXPECT_EQ(span.end, 100);
  const Eigen::MatrixXd lead = StillMoveStill(3.0, 10.0, 2.0);
  span = FindMotionSpan(lead, 30.0, 0.0);  // off
  EXPECT_EQ(span.begin, 0);
  EXPECT_EQ(span.end, lead.rows());
  // Moving for less than the required run anywhere: no dance found, the whole clip.
  const Eigen::MatrixXd brief = StillMoveStill(3.0, 0.5, 3.0);
  span = FindMotionSpan(brief, 30.0, 0.3, 1.0);
  EXPECT_EQ(span.begin, 0);
  EXPECT_EQ(span.end, brief.rows());
  span = FindMotionSpan(Eigen::MatrixXd::Zero(1, 2), 30.0, 0.3);
  EXPECT_EQ(span.end, 1);
  span = FindMotionSpan(lead, 0.0, 0.3);  // no rate: the whole clip
  EXPECT_EQ(span.end, lead.rows());
}

}  // namespace
}  // namespace choros
