#include "core/analysis/period.h"

#include <gtest/gtest.h>

#include <numbers>

namespace choros {
namespace {

Eigen::MatrixXd Sines(int n, double cycles, double harmonic_weight) {
  Eigen::MatrixXd s(n, 3);
  for (int t = 0; t < n; ++t) {
    const double phase = 2.0 * std::numbers::pi * cycles * t / n;
    s(t, 0) = 30.0 * std::sin(phase) + 50.0;  // the mean must not matter
    s(t, 1) = 20.0 * std::cos(phase) + harmonic_weight * std::sin(2.0 * phase);
    s(t, 2) = 5.0 * std::sin(phase + 1.0);
  }
  return s;
}

TEST(EstimatePeriod, FindsPeakAndRefinesFractionalCycles) {
  const Eigen::MatrixXd s = Sines(600, 10.3, 12.0);
  Result<Spectrum> r = EstimatePeriod(s, 30.0);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->peak_bin, 10);
  EXPECT_NEAR(r->refined_cycles, 10.3, 0.05);
  EXPECT_NEAR(r->nominal_period_frames, 600.0 / r->refined_cycles, 1e-9);
  EXPECT_EQ(r->amplitude.size(), 301u);
  EXPECT_EQ(r->min_bin, 2);   // 600 / (30 * 12) = 1.67 -> 2
  EXPECT_EQ(r->max_bin, 25);  // 600 / (30 * 0.8)
  ASSERT_FALSE(r->alternatives.empty());
  EXPECT_EQ(r->alternatives[0].bin, 21);  // the harmonic (the "step")
  EXPECT_GT(r->alternatives[0].amplitude, 0.0);
}

TEST(EstimatePeriod, ReportsTooShortAndMotionless) {
  Result<Spectrum> r = EstimatePeriod(Sines(40, 1.0, 0.0), 30.0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "the clip is too short: 40 frames (1.33 s) cannot hold two periods of at least 0.8 s");
  r = EstimatePeriod(Eigen::MatrixXd::Constant(300, 4, 12.5), 30.0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "the clip is motionless: no spectral peak between 0.8 s and 12 s");
}

TEST(EstimatePeriod, RejectsInvalidInput) {
  PeriodSettings band;
  band.min_period_s = 2.0;
  band.max_period_s = 1.0;
  Result<Spectrum> r = EstimatePeriod(Sines(300, 5, 0), 30.0, band);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "period band: min period (2 s) must be shorter than max period (1 s)");
  band.min_period_s = -1.0;
  EXPECT_EQ(band.Validate().error().message, "period band: min and max period must be finite and > 0 s");
  r = EstimatePeriod(Sines(300, 5, 0), 0.0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "frame rate must be finite and > 0 Hz");
  Eigen::MatrixXd nan = Sines(300, 5, 0);
  nan(3, 1) = std::nan("");
  r = EstimatePeriod(nan, 30.0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "the signal contains non-finite values");
  r = EstimatePeriod(Eigen::MatrixXd(300, 0), 30.0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "the signal has no channels");
}

}  // namespace
}  // namespace choros
