#include "core/synthesis/stitching.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/motion/rotation.h"
#include "tests/synthesis/test_util.h"

namespace choros {

TEST(SmoothFftSize, HasOnlySmallPrimeFactors) {
  EXPECT_EQ(SmoothFftSize(1), 1);
  EXPECT_EQ(SmoothFftSize(7), 8);
  EXPECT_EQ(SmoothFftSize(11), 12);
  EXPECT_EQ(SmoothFftSize(97), 100);
  EXPECT_EQ(SmoothFftSize(300), 300);
  EXPECT_EQ(SmoothFftSize(1000003), 1012500);
}

TEST(LowPassSeries, PreservesConstantsAndRampsExactly) {
  Eigen::VectorXd constant = Eigen::VectorXd::Constant(97, 12.5);
  LowPassSeries(constant, 30.0, 3.0, false);
  EXPECT_LT((constant.array() - 12.5).abs().maxCoeff(), 1e-12);
  Eigen::VectorXd ramp = Eigen::VectorXd::LinSpaced(211, -40.0, 75.0);
  const Eigen::VectorXd original = ramp;
  LowPassSeries(ramp, 30.0, 3.0, false);
  EXPECT_LT((ramp - original).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(LowPassSeries, KeepsSinusoidBelowCutoffAndRemovesOneAbove) {
  const int n = 300;  // 10 s at 30 fps, a smooth size: no padding
  Eigen::VectorXd low(n), high(n);
  // Half-sample phase: first and last samples are equal, so the removed ramp is a constant.
  for (int i = 0; i < n; ++i) {
    low[i] = 5.0 * std::cos(2.0 * M_PI * 2.0 * (i + 0.5) / 30.0);    // 2 Hz
    high[i] = 5.0 * std::cos(2.0 * M_PI * 10.0 * (i + 0.5) / 30.0);  // 10 Hz
  }
  const Eigen::VectorXd low_original = low;
  LowPassSeries(low, 30.0, 6.0, false);
  LowPassSeries(high, 30.0, 6.0, false);
  EXPECT_LT((low - low_original).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(high.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(LowPassSeries, SmoothsAStep) {
  Eigen::VectorXd step(240);
  for (int i = 0; i < 240; ++i) step[i] = i < 120 ? 0.0 : 10.0;
  LowPassSeries(step, 30.0, 3.0, false);
  double largest_jump = 0.0;
  for (int i = 1; i < 240; ++i)
    largest_jump = std::max(largest_jump, std::abs(step[i] - step[i - 1]));
  EXPECT_LT(largest_jump, 3.5);                   // was 10 in one frame
  EXPECT_NEAR(step[119] + step[120], 10.0, 0.5);  // symmetric around the middle
  EXPECT_NEAR(step[60], 0.0, 0.5);
  EXPECT_NEAR(step[180], 10.0, 0.5);
}

TEST(StitchClip, SteadyRotationThrough180DegreesGivesNoPop) {
  Clip clip = testing::ArmClip(200, testing::kRootRotationYxz);
  for (int f = 0; f < 200; ++f) {
    const double angle = 100.0 + 1.5 * f;             // 100 .. 398.5 degrees, steady
    clip.values(f, 6) = NearestAlias(angle, 0.0);     // wrapped into (-180, 180]
    clip.values(f, 3) = NearestAlias(-3.0 * f, 0.0);  // root yaw spinning the other way
  }
  Result<StitchReport> report = StitchClip(clip, {}, {}, {});
  ASSERT_TRUE(report.ok());
  for (int f = 1; f < 200; ++f) {
    EXPECT_NEAR(clip.values(f, 6) - clip.values(f - 1, 6), 1.5, 1e-9) << f;
    EXPECT_NEAR(clip.values(f, 3) - clip.values(f - 1, 3), -3.0, 1e-9) << f;
  }
  EXPECT_LT(report->filter_rms_deg, 1e-9);
}

TEST(StitchClip, ReportsRmsChangeAwayFromSeams) {
  Clip clip = testing::ArmClip(300, testing::kRootRotationYxz);
  for (int f = 0; f < 300; ++f)
    clip.values(f, 6) = 2.0 * std::cos(2.0 * M_PI * 10.0 * (f + 0.5) / 30.0);
  Result<StitchReport> report = StitchClip(clip, {150}, {}, {}, 5);
  ASSERT_TRUE(report.ok());
  // A 10 Hz wave of amplitude 2 is removed: RMS 2 / sqrt(2) on its channel, 0 on the other 5.
  EXPECT_NEAR(report->filter_rms_deg, std::sqrt(2.0 / 6.0), 0.01);
}

TEST(StitchClip, RejectsBadCutoffs) {
  Clip clip = testing::ArmClip(10, testing::kRootRotationYxz);
  StitchSettings settings;
  settings.joint_cutoff_hz = 0.0;
  EXPECT_EQ(StitchClip(clip, {}, settings, {}).error().message,
            "filter cutoffs must be positive frequencies in Hz");
  settings = {};
  settings.root_translation_cutoff_hz = std::nan("");
  EXPECT_EQ(StitchClip(clip, {}, settings, {}).error().message,
            "filter cutoffs must be positive frequencies in Hz");
}

}  // namespace choros
