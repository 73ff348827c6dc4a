// Ground truth from the built-in sample dance generator (core/sample).
#include <gtest/gtest.h>

#include <cstdio>

#include "core/analysis/segmentation.h"
#include "core/sample/sample_dance.h"

namespace choros {
namespace {

TEST(SampleDanceSegmentation, FindsTruePeriodsAndBoundaries) {
  struct Case {
    SampleDanceSettings dance;
    bool free_start;
  };
  std::vector<Case> cases;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    SampleDanceSettings s;
    s.seed = seed;
    s.periods = 12 + static_cast<int>(seed);
    // 4..5 figures; 6 (with the "spin") in SpinFigureNoLongerHidesThePeriod.
    s.variant_count = 4 + static_cast<int>(seed % 2);
    s.period_jitter = 0.08;
    s.noise_deg = 2.0;
    s.mixed_rotation_orders = seed % 2 == 1;
    s.turn_deg_per_period = 30.0;
    s.lead_in_s = seed % 2 == 0 ? 1.0 : 0.0;
    cases.push_back({s, s.lead_in_s > 0});
  }
  for (const Case& c : cases) {
    Result<SampleDance> dance = GenerateSampleDance(c.dance);
    ASSERT_TRUE(dance.ok()) << dance.error().message;
    std::vector<int> truth = dance->period_starts;
    truth.push_back(dance->dance_end_frame);
    SegmentationSettings settings;
    settings.free_start = c.free_start;
    Result<Segmentation> s = SegmentClip(dance->clip, settings);
    ASSERT_TRUE(s.ok()) << s.error().message;
    int good = 0;
    if (s->boundaries.size() == truth.size()) {
      for (size_t i = 0; i < truth.size(); ++i)
        good += std::abs(s->boundaries[i] - truth[i]) <= 2 ? 1 : 0;
    }
    std::printf("sample seed %d: p %d (true %d), %d of %zu boundaries within 2 frames\n",
                static_cast<int>(c.dance.seed), s->periods, c.dance.periods, good, truth.size());
    // The 1 s standing lead-in cases (free start) once kept p + 1: the q rule now requires the
    // extra period to cost no more than a typical pair.
    EXPECT_EQ(s->periods, c.dance.periods) << "seed " << c.dance.seed;
    EXPECT_GE(good, 0.95 * truth.size()) << "seed " << c.dance.seed;
  }
}

// With 6 figures the "spin" adds a full yaw turn inside some periods. The Euler signal (root yaw
// linearly detrended) kept the turn and its FFT maximum fell on a slow bin; the rotation-log signal
// removes the heading. Both are run here; the old one is asserted to fail so the case
// stays a real test of the change.
TEST(SampleDanceSegmentation, SpinFigureNoLongerHidesThePeriod) {
  int euler_right = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    SampleDanceSettings s;
    s.seed = seed;
    s.periods = 12 + static_cast<int>(seed);
    s.variant_count = 6;
    s.period_jitter = 0.08;
    s.noise_deg = 2.0;
    s.mixed_rotation_orders = seed % 2 == 1;
    s.turn_deg_per_period = 30.0;
    s.lead_in_s = seed % 2 == 0 ? 1.0 : 0.0;
    Result<SampleDance> dance = GenerateSampleDance(s);
    ASSERT_TRUE(dance.ok()) << dance.error().message;
    std::vector<int> truth = dance->period_starts;
    truth.push_back(dance->dance_end_frame);
    SegmentationSettings settings;
    settings.free_start = s.lead_in_s > 0;
    Result<Segmentation> seg = SegmentClip(dance->clip, settings);
    ASSERT_TRUE(seg.ok()) << seg.error().message;
    int good = 0;
    if (seg->boundaries.size() == truth.size()) {
      for (size_t i = 0; i < truth.size(); ++i)
        good += std::abs(seg->boundaries[i] - truth[i]) <= 2 ? 1 : 0;
    }
    SegmentationSettings euler = settings;
    euler.signal.representation = SignalRepresentation::kEulerAngles;
    euler.signal.periodicity_weights = false;
    euler.period.confirm_with_autocorrelation = false;
    Result<Segmentation> old = SegmentClip(dance->clip, euler);
    const bool old_right = old.ok() && old->periods == s.periods;
    euler_right += old_right ? 1 : 0;
    std::printf(
        "spin seed %d: p %d (true %d), %d of %zu boundaries within 2 frames; Euler baseline: %s\n",
        static_cast<int>(seed), seg->periods, s.periods, good, truth.size(),
        old.ok() ? ("p " + std::to_string(old->periods)).c_str() : old.error().message.c_str());
    EXPECT_EQ(seg->periods, s.periods) << "seed " << seed;
    EXPECT_GE(good, 0.85 * truth.size()) << "seed " << seed;
  }
  EXPECT_EQ(euler_right, 0) << "the baseline was expected to miss the period on every spin dance";
}

}  // namespace
}  // namespace choros
