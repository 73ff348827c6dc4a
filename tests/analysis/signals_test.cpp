#include "core/analysis/signals.h"

#include <gtest/gtest.h>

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

TEST(SegmentationSignal, DropsTranslationDetrendsRootAndUnwraps) {
  testing::SyntheticDanceSettings s;
  s.periods = 4;
  s.noise_deg = 0.0;
  s.turn_deg_per_period = 90.0;
  const testing::SyntheticDance dance = testing::MakeSyntheticDance(s);
  Result<Eigen::MatrixXd> signal = PrepareSegmentationSignal(dance.clip);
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
  SignalSettings settings;
  settings.channel_weights.assign(static_cast<size_t>(dance.clip.channel_count()), 1.0);
  settings.channel_weights[6] = 4.0;  // first rotation of J0 -> signal column 3
  Result<Eigen::MatrixXd> plain = PrepareSegmentationSignal(dance.clip);
  Result<Eigen::MatrixXd> weighted = PrepareSegmentationSignal(dance.clip, settings);
  ASSERT_TRUE(plain.ok() && weighted.ok());
  EXPECT_NEAR((weighted->col(3) - 2.0 * plain->col(3)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((weighted->col(4) - plain->col(4)).norm(), 0.0, 1e-9);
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
