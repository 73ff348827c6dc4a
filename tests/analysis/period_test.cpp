#include "core/analysis/period.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <random>

#include "core/analysis/periodicity.h"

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

TEST(EstimatePeriod, AutocorrelationOfASineIsOneAtItsPeriod) {
  Eigen::MatrixXd s(400, 2);
  for (int t = 0; t < 400; ++t) {
    s(t, 0) = std::sin(2.0 * std::numbers::pi * t / 40.0) + 3.0;
    s(t, 1) = 0.5 * std::cos(2.0 * std::numbers::pi * t / 40.0);
  }
  const std::vector<double> r = internal::Autocorrelation(s, 100, 0);
  ASSERT_EQ(r.size(), 101u);
  EXPECT_NEAR(r[0], 1.0, 1e-9);
  EXPECT_NEAR(r[40], 1.0, 1e-6);
  EXPECT_NEAR(r[80], 1.0, 1e-6);
  EXPECT_NEAR(r[20], -1.0, 1e-6);
  EXPECT_EQ(internal::AutocorrelationPeaks(r, 10, 99), std::vector<int>({40, 80}));
  EXPECT_NEAR(internal::RefineLag(r, 40), 40.0, 0.01);
}

// A figure of 45 frames (1.5 s at 30 fps) under a random-walk drift, the pink spectrum of real
// takes: the plain FFT maximum is a slow drift bin, the autocorrelation confirms the figure.
Eigen::MatrixXd FigureUnderDrift() {
  const int n = 900;
  Eigen::MatrixXd s(n, 4);
  std::mt19937 rng(5);
  std::normal_distribution<double> step(0.0, 2.0);
  for (int c = 0; c < 4; ++c) {
    double drift = 0.0;
    for (int t = 0; t < n; ++t) {
      const double phase = 2.0 * std::numbers::pi * t / 45.0;
      drift += step(rng);
      s(t, c) = 6.0 * std::sin(phase + c) + 2.0 * std::sin(2.0 * phase + 0.5 * c) + drift;
    }
  }
  return s;
}

TEST(EstimatePeriod, AutocorrelationConfirmsTheFigureUnderDrift) {
  const Eigen::MatrixXd s = FigureUnderDrift();
  PeriodSettings plain;
  plain.confirm_with_autocorrelation = false;
  Result<Spectrum> amplitude_only = EstimatePeriod(s, 30.0, plain);
  ASSERT_TRUE(amplitude_only.ok());
  EXPECT_LE(amplitude_only->peak_bin, 5) << "the drift wins the plain maximum";
  EXPECT_TRUE(amplitude_only->autocorrelation.empty());
  Result<Spectrum> confirmed = EstimatePeriod(s, 30.0);
  ASSERT_TRUE(confirmed.ok());
  EXPECT_EQ(confirmed->peak_bin, 20);  // 900 / 45
  EXPECT_NEAR(confirmed->nominal_period_frames, 45.0, 0.3);
  EXPECT_EQ(confirmed->amplitude_peak_bin, amplitude_only->peak_bin);
  EXPECT_GT(confirmed->peak_autocorrelation, 0.3);
  // The drift bin stays available as an alternative for the user.
  bool drift_listed = false;
  for (const SpectralPeak& peak : confirmed->alternatives)
    drift_listed |= peak.bin == amplitude_only->peak_bin;
  EXPECT_TRUE(drift_listed);
}

TEST(EstimatePeriod, ConfirmationPrefersThePeriodToItsMultiples) {
  // 10.3 cycles of a figure with a strong second harmonic (the step): the lag of the whole figure
  // correlates best; its multiples correlate as well but are longer.
  const Eigen::MatrixXd s = Sines(600, 10.3, 25.0);
  Result<Spectrum> r = EstimatePeriod(s, 30.0);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->peak_bin, 10);
  EXPECT_NEAR(r->refined_cycles, 10.3, 0.05);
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

// A run of 68 frames at 30 fps whose cycle is 22 frames (0.733 s), below the default 0.8 s band
// (the Bandai Namco run). Two periods of the band fit only up to 34 frames, where nothing repeats;
// the plain FFT maximum would be the band edge (a period the motion does not have), so the
// estimate must say what the motion does instead.
TEST(EstimatePeriod, AMotionRepeatingFasterThanTheBandIsNamed) {
  const Eigen::MatrixXd s = Sines(68, 68.0 / 22.0, 0.0);
  Result<Spectrum> r = EstimatePeriod(s, 30.0);
  ASSERT_FALSE(r.ok());
  double seconds = 0.0, again = 0.0;
  ASSERT_EQ(
      std::sscanf(
          r.error().message.c_str(),
          "no period between 0.8 s and 1.13 s: the motion repeats every %lf s, below the minimum "
          "period; lower the minimum period or set the period to %lf s",
          &seconds, &again),
      2)
      << r.error().message;
  EXPECT_NEAR(seconds, 22.0 / 30.0, 0.1 / 30.0);  // within a tenth of a frame
  EXPECT_EQ(seconds, again);
  PeriodSettings lower;
  lower.min_period_s = 0.6;
  r = EstimatePeriod(s, 30.0, lower);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_NEAR(r->nominal_period_frames, 22.0, 1.0);
  // Without the confirmation the FFT maximum is used, but refined inside the band: at least two
  // periods (here exactly two, the band's only bin) instead of the 1.5 cycles the parabola asks
  // for.
  PeriodSettings plain;
  plain.confirm_with_autocorrelation = false;
  const Eigen::MatrixXd slow = Sines(68, 1.6, 0.0);
  r = EstimatePeriod(slow, 30.0, plain);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->peak_bin, 2);
  EXPECT_GE(r->refined_cycles, 2.0);
  EXPECT_LE(r->nominal_period_frames, 34.0);
}

// A Frame Time of several seconds: the longest period of the band spans fewer than two frames, so
// no bin up to Nyquist lies in it (the band's bins were once indexed past the spectrum).
TEST(EstimatePeriod, RefusesAFrameRateTooLowForTheBand) {
  for (const double frame_time_s : {6.5, 10.0, 1e6}) {
    for (const int frames : {4, 5, 40}) {
      Result<Spectrum> r = EstimatePeriod(Sines(frames, 1.0, 0.0), 1.0 / frame_time_s);
      ASSERT_FALSE(r.ok()) << frame_time_s << " s, " << frames << " frames";
      EXPECT_EQ(r.error().message,
                "the frame rate is too low for the period band: one frame every " +
                    std::string(frame_time_s == 6.5    ? "6.5"
                                : frame_time_s == 10.0 ? "10"
                                                       : "1e+06") +
                    " s, so the longest period searched (12 s) spans fewer than 2 frames");
    }
  }
  // Exactly two frames per longest period and an odd frame count: the band's lowest bin (3) lies
  // above Nyquist (2), which is too short, not out of bounds.
  Result<Spectrum> r = EstimatePeriod(Sines(5, 1.0, 0.0), 2.0 / 12.0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind("the clip is too short: 5 frames", 0), 0u) << r.error().message;
}

TEST(EstimatePeriod, RejectsInvalidInput) {
  PeriodSettings band;
  band.min_period_s = 2.0;
  band.max_period_s = 1.0;
  Result<Spectrum> r = EstimatePeriod(Sines(300, 5, 0), 30.0, band);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "period band: min period (2 s) must be shorter than max period (1 s)");
  band.min_period_s = -1.0;
  EXPECT_EQ(band.Validate().error().message,
            "period band: min and max period must be finite and > 0 s");
  PeriodSettings margin;
  margin.autocorrelation_margin = 1.5;
  EXPECT_EQ(margin.Validate().error().message,
            "the autocorrelation margin must be between 0 and 1");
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
