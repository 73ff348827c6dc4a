#include "core/analysis/segmentation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <optional>

#include "core/analysis/segmentation_reference.h"
#include "core/sample/sample_dance.h"
#include "tests/analysis/segmentation_brute_force.h"
#include "tests/analysis/synthetic_dance.h"

namespace choros {
namespace {

using testing::BruteForce;
using testing::MakeSyntheticDance;
using testing::SyntheticDance;
using testing::SyntheticDanceSettings;

SyntheticDance SmallDance(unsigned seed, int periods, double noise_deg) {
  SyntheticDanceSettings s;
  s.seed = seed;
  s.periods = periods;
  s.period_s = 0.9;  // 27 frames at 30 fps
  s.noise_deg = noise_deg;
  s.joint_count = 4;
  s.period_jitter = 0.08;
  return MakeSyntheticDance(s);
}

// Solve(pins, q) of every candidate q against brute force for each pin set: same feasibility, the
// same minimum, pins honoured and the ends inside free start's windows. Returns the feasible cases.
int ExpectMatchesBruteForce(const SegmentationProblem& problem,
                            const std::vector<std::vector<int>>& pin_sets,
                            const std::string& where) {
  int cases = 0;
  for (const std::vector<int>& pins : pin_sets) {
    for (int q : problem.candidate_periods()) {
      BruteForce brute{problem, q, pins, std::numeric_limits<double>::infinity(), {}};
      brute.Run();
      Result<Segmentation> dp = problem.Solve(pins, q);
      if (brute.best == std::numeric_limits<double>::infinity()) {
        EXPECT_FALSE(dp.ok()) << where << " q " << q;
        continue;
      }
      if (!dp.ok()) {
        ADD_FAILURE() << where << " q " << q << ": " << dp.error().message;
        continue;
      }
      EXPECT_NEAR(dp->energy, brute.best, 1e-9 * (1.0 + brute.best)) << where << " q " << q;
      for (int pin : pins) {
        EXPECT_NE(std::find(dp->boundaries.begin(), dp->boundaries.end(), pin),
                  dp->boundaries.end())
            << where;
      }
      if (problem.free_start()) {
        EXPECT_GE(dp->boundaries.front(), problem.lead_in()) << where;
        EXPECT_LE(dp->boundaries.back(), problem.frame_count() - problem.tail()) << where;
      }
      ++cases;
    }
  }
  return cases;
}

TEST(SegmentationExactness, MatchesBruteForceForBothDistancesPinsAndFreeStart) {
  int cases = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    for (int periods : {3, 5}) {
      const SyntheticDance dance = SmallDance(seed, periods, 8.0);  // noisy: many near-optimal sets
      ASSERT_LE(dance.clip.frame_count(), 150);
      for (SegmentDistance distance : {SegmentDistance::kResample, SegmentDistance::kLag}) {
        for (bool free_start : {false, true}) {
          SegmentationSettings settings;
          settings.distance = distance;
          settings.free_start = free_start;
          settings.period_s = 0.9;
          Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, settings);
          ASSERT_TRUE(problem.ok()) << problem.error().message;
          const int mid = dance.boundaries[static_cast<size_t>(periods / 2)];
          cases += ExpectMatchesBruteForce(
              *problem, {{}, {mid + 2}},
              "seed " + std::to_string(seed) + " free " + std::to_string(free_start));
        }
      }
    }
  }
  EXPECT_GT(cases, 40);
}

// The same with a lead-in and a tail that free start trims (b_0 and b_p windows moved inward).
TEST(SegmentationExactness, MatchesBruteForceWithATrimmedLeadInAndTail) {
  int cases = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const SyntheticDance dance = testing::SmallDanceWithLeadInAndTail(seed);
    for (SegmentDistance distance : {SegmentDistance::kResample, SegmentDistance::kLag}) {
      SegmentationSettings settings;
      settings.distance = distance;
      settings.free_start = true;
      settings.period_s = 0.9;
      Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, settings);
      ASSERT_TRUE(problem.ok()) << problem.error().message;
      ASSERT_GT(problem->lead_in(), problem->max_length() / 2) << "seed " << seed;
      ASSERT_GT(problem->tail(), 0) << "seed " << seed;
      cases += ExpectMatchesBruteForce(*problem, {{}, {dance.boundaries[2] + 1}},
                                       "seed " + std::to_string(seed));
    }
  }
  EXPECT_GT(cases, 8);
}

TEST(SegmentationExactness, TableMatchesDirectDistancesAndReferenceSearch) {
  const SyntheticDance dance = SmallDance(7, 5, 2.0);
  Result<Eigen::MatrixXd> signal = PrepareSegmentationSignal(dance.clip);
  ASSERT_TRUE(signal.ok());
  for (SegmentDistance distance : {SegmentDistance::kResample, SegmentDistance::kLag}) {
    SegmentationSettings settings;
    settings.distance = distance;
    settings.periods = 5;
    Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, settings);
    ASSERT_TRUE(problem.ok());
    const int n = problem->frame_count();
    const int k = static_cast<int>(std::lround(problem->nominal_period_frames()));
    for (int b = problem->min_length(); b + problem->min_length() <= n; b += 3) {
      for (int l1 = problem->min_length(); l1 <= problem->max_length() && b - l1 >= 0; ++l1) {
        for (int l2 = problem->min_length(); l2 <= problem->max_length() && b + l2 <= n; l2 += 2) {
          const double direct = ReferenceSegmentDistance(*signal, b - l1, b, b + l2, distance, k);
          EXPECT_NEAR(problem->Distance(b - l1, b, b + l2), direct, 1e-5 * (1.0 + direct));
        }
      }
    }
    ReferenceProblem ref;
    ref.periods = 5;
    ref.min_length = problem->min_length();
    ref.max_length = problem->max_length();
    ref.resample_length = k;
    ref.distance = distance;
    const ReferenceResult expected = ReferenceSegment(*signal, ref);
    Result<Segmentation> dp = problem->Solve({});
    ASSERT_TRUE(expected.feasible && dp.ok());
    EXPECT_NEAR(dp->energy, expected.energy, 1e-4 * (1.0 + expected.energy));
    EXPECT_EQ(dp->boundaries, expected.boundaries);
  }
}

double FractionWithin(const std::vector<int>& found, const std::vector<int>& truth, int frames) {
  if (found.size() != truth.size()) return 0.0;
  int good = 0;
  for (size_t i = 0; i < truth.size(); ++i) good += std::abs(found[i] - truth[i]) <= frames ? 1 : 0;
  return static_cast<double>(good) / truth.size();
}

TEST(SegmentationAccuracy, FindsTruePeriodsOnSyntheticDances) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SyntheticDanceSettings s;
    s.seed = seed;
    s.periods = 10 + static_cast<int>(seed);
    s.period_jitter = 0.08;
    s.noise_deg = 2.0;
    s.variant_count = 4 + static_cast<int>(seed % 3);
    s.period_s = 1.2 + 0.2 * seed;
    s.turn_deg_per_period = 45.0;
    const bool lead_in = seed % 2 == 0;
    s.lead_in_s = lead_in ? 0.6 * s.period_s : 0.0;
    const SyntheticDance dance = MakeSyntheticDance(s);
    SegmentationSettings settings;
    settings.free_start = lead_in;
    Result<Segmentation> r = SegmentClip(dance.clip, settings);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->periods, s.periods) << "seed " << seed;
    EXPECT_GE(FractionWithin(r->boundaries, dance.boundaries, 2), 0.95) << "seed " << seed;
    EXPECT_EQ(r->pair_energies.size(), static_cast<size_t>(r->periods - 1));
  }
}

// A lead-in and a tail much longer than L_max (the CMU salsa takes stand and warm up for 2-3 s):
// free start trims them whole, so the dance segments exactly as it does without them, instead of
// standing still being cut into periods.
TEST(SegmentationAccuracy, FreeStartTrimsLongStandingLeadInAndTail) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    SyntheticDanceSettings s;
    s.seed = seed;
    s.periods = 10;
    s.period_s = 1.3;
    s.period_jitter = 0.06;
    s.noise_deg = 0.3;
    const SyntheticDance plain = MakeSyntheticDance(s);
    s.lead_in_s = 2.6 * s.period_s;
    s.tail_s = 1.8 * s.period_s;
    const SyntheticDance dance = MakeSyntheticDance(s);
    const int lead = dance.boundaries.front(), end = dance.boundaries.back();
    SegmentationSettings settings;
    settings.free_start = true;
    Result<Segmentation> r = SegmentClip(dance.clip, settings);
    Result<Segmentation> reference = SegmentClip(plain.clip, settings);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_TRUE(reference.ok()) << reference.error().message;
    // What was trimmed: standing only, all but the last ~0.25 s of it (the speed's 0.5 s mean).
    EXPECT_LE(r->lead_in_frames, lead) << "seed " << seed;
    EXPECT_GE(r->lead_in_frames, lead - 10) << "seed " << seed;
    EXPECT_LE(r->tail_frames, dance.clip.frame_count() - end) << "seed " << seed;
    EXPECT_GE(r->tail_frames, dance.clip.frame_count() - end - 10) << "seed " << seed;
    // The same periods as the dance without standing (the p-1/p/p+1 rule may drop an end period
    // under free start in both), on the true boundaries.
    EXPECT_EQ(r->periods, reference->periods) << "seed " << seed;
    std::vector<int> shifted = reference->boundaries;
    for (int& b : shifted) b += lead;
    EXPECT_GE(FractionWithin(r->boundaries, shifted, 2), 0.95) << "seed " << seed;
    int on_truth = 0;
    for (int b : r->boundaries) {
      for (int t : dance.boundaries) on_truth += std::abs(b - t) <= 2 ? 1 : 0;
    }
    EXPECT_EQ(on_truth, static_cast<int>(r->boundaries.size()))
        << "every boundary on a true one, seed " << seed;
    EXPECT_GE(r->periods, s.periods - 1) << "seed " << seed;
    // Without it the L_max windows cannot reach the dance: standing becomes periods.
    settings.lead_in_speed = 0.0;
    Result<Segmentation> untrimmed = SegmentClip(dance.clip, settings);
    ASSERT_TRUE(untrimmed.ok()) << untrimmed.error().message;
    EXPECT_EQ(untrimmed->lead_in_frames, 0);
    EXPECT_LT(untrimmed->boundaries.front(), lead - untrimmed->min_length);
    // Without free start the same lead-in and tail are trimmed, the periods start and end exactly
    // at the danced span, and no period is dropped: standing never becomes a pattern by default.
    settings = {};
    Result<Segmentation> whole = SegmentClip(dance.clip, settings);
    ASSERT_TRUE(whole.ok()) << whole.error().message;
    EXPECT_EQ(whole->lead_in_frames, r->lead_in_frames) << "seed " << seed;
    EXPECT_EQ(whole->tail_frames, r->tail_frames) << "seed " << seed;
    EXPECT_EQ(whole->boundaries.front(), whole->lead_in_frames) << "seed " << seed;
    EXPECT_EQ(whole->boundaries.back(), dance.clip.frame_count() - whole->tail_frames)
        << "seed " << seed;
    EXPECT_GE(whole->periods, s.periods - 1) << "seed " << seed;
  }
}

TEST(Segmentation, PinInTheTrimmedLeadInIsRefusedWithTheReason) {
  SyntheticDanceSettings s;
  s.periods = 8;
  s.noise_deg = 0.3;
  s.lead_in_s = 4.0;
  const SyntheticDance dance = MakeSyntheticDance(s);
  SegmentationSettings settings;
  settings.free_start = true;
  Result<Segmentation> free = SegmentClip(dance.clip, settings);
  ASSERT_TRUE(free.ok()) << free.error().message;
  ASSERT_GT(free->lead_in_frames, 60);
  settings.pinned_frames = {30};
  Result<Segmentation> pinned = SegmentClip(dance.clip, settings);
  ASSERT_FALSE(pinned.ok());
  EXPECT_EQ(pinned.error().message,
            "infeasible pins: pinned frame 30 lies in the lead-in that is trimmed (frames 0 to " +
                std::to_string(free->lead_in_frames) +
                ", where the dancer barely moves); pin a frame of the dance or lower the lead-in "
                "speed (0 keeps the whole take)");
  // A pin in the dance is honoured as usual.
  settings.pinned_frames = {free->boundaries[3] + 4};
  pinned = SegmentClip(dance.clip, settings);
  ASSERT_TRUE(pinned.ok()) << pinned.error().message;
  EXPECT_EQ(pinned->lead_in_frames, free->lead_in_frames);
}

TEST(Segmentation, LeadInSpeedIsValidated) {
  SegmentationSettings settings;
  for (double bad : {-0.1, 1.0, std::numeric_limits<double>::quiet_NaN()}) {
    settings.lead_in_speed = bad;
    ASSERT_FALSE(settings.Validate().ok());
    EXPECT_EQ(settings.Validate().error().message.rfind(
                  "the lead-in speed must be at least 0 and below 1", 0),
              0u);
  }
}

TEST(SegmentationAccuracy, LagDistanceAlsoFindsThePeriods) {
  SyntheticDanceSettings s;
  s.seed = 11;
  s.periods = 14;
  s.noise_deg = 1.0;
  const SyntheticDance dance = MakeSyntheticDance(s);
  SegmentationSettings settings;
  settings.distance = SegmentDistance::kLag;
  Result<Segmentation> r = SegmentClip(dance.clip, settings);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->periods, 14);
  EXPECT_EQ(r->resample_length, 0);
  EXPECT_GE(FractionWithin(r->boundaries, dance.boundaries, 2), 0.95);
}

TEST(Segmentation, PinsAreHonouredAndReuseTheTable) {
  SyntheticDanceSettings s;
  s.periods = 10;
  const SyntheticDance dance = MakeSyntheticDance(s);
  Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, {});
  ASSERT_TRUE(problem.ok());
  Result<Segmentation> free = problem->Solve({});
  ASSERT_TRUE(free.ok());
  const int pin = free->boundaries[4] + 5;
  Result<Segmentation> pinned = problem->Solve({pin});
  ASSERT_TRUE(pinned.ok()) << pinned.error().message;
  EXPECT_NE(std::find(pinned->boundaries.begin(), pinned->boundaries.end(), pin),
            pinned->boundaries.end());
  EXPECT_GE(pinned->energy, free->energy);
  // Copies share the table.
  const SegmentationProblem copy = *problem;
  EXPECT_EQ(copy.table_bytes(), problem->table_bytes());
  EXPECT_GT(copy.table_bytes(), 0u);
}

TEST(Segmentation, PeriodCountRuleReportsCandidates) {
  SyntheticDanceSettings s;
  s.periods = 12;
  const SyntheticDance dance = MakeSyntheticDance(s);
  Result<Segmentation> r = SegmentClip(dance.clip, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->candidate_periods_tried, (std::vector<int>{11, 12, 13}));
  EXPECT_EQ(r->candidate_periods, r->candidate_periods_tried);
  ASSERT_EQ(r->candidate_mean_energies.size(), 3u);
  EXPECT_LT(r->candidate_mean_energies[1], r->candidate_mean_energies[2]);
  EXPECT_EQ(r->spectrum.peak_bin, 12);
  EXPECT_EQ(r->boundaries.front(), 0);
  EXPECT_EQ(r->boundaries.back(), dance.clip.frame_count());
}

TEST(Segmentation, OverridesByCountAndBySeconds) {
  SyntheticDanceSettings s;
  s.periods = 12;
  s.period_s = 1.0;
  const SyntheticDance dance = MakeSyntheticDance(s);
  SegmentationSettings settings;
  settings.periods = 6;  // pairs of figures
  Result<Segmentation> r = SegmentClip(dance.clip, settings);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->periods, 6);
  EXPECT_EQ(r->candidate_periods_tried, std::vector<int>{6});
  settings.periods.reset();
  settings.period_s = 1.0;
  r = SegmentClip(dance.clip, settings);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->periods, 12);
  EXPECT_DOUBLE_EQ(r->nominal_period_frames, 30.0);
  EXPECT_EQ(r->min_length, 24);
  EXPECT_EQ(r->max_length, 36);
  EXPECT_EQ(r->resample_length, 30);
}

TEST(StepState, FindsTheFeetOfCommonRigs) {
  const auto feet_of = [](std::vector<std::string> names) {
    Skeleton skeleton;
    for (size_t i = 0; i < names.size(); ++i) {
      Joint joint;
      joint.name = names[i];
      joint.parent = i == 0 ? -1 : 0;
      skeleton.joints.push_back(joint);
    }
    const FootJoints feet = FindFootJoints(skeleton);
    return std::pair<int, int>(feet.left, feet.right);
  };
  using P = std::pair<int, int>;
  EXPECT_EQ(feet_of({"Hips", "LeftUpLeg", "LeftFoot", "RightFoot"}), P(2, 3));  // CMU cgspeed
  EXPECT_EQ(feet_of({"hip", "rFoot", "lFoot"}), P(2, 1));                       // CMU salsa (Poser)
  EXPECT_EQ(feet_of({"joint_Root", "Foot_L", "Foot_R"}), P(1, 2));              // Bandai Namco
  EXPECT_EQ(feet_of({"root", "foot"}), P(-1, -1));                              // no side
  EXPECT_FALSE(FindFootJoints(Skeleton{}).found());
}

// The term is step_weight x (median distance / 8) x (|phi(a) - phi(b)|^2 + |phi(b) - phi(c)|^2) / 2
// on top of the pose distance, phi the z-scored foot heights and vertical velocities: checked
// against phi computed here from the foot heights, up to the one scale factor, and linear in the
// weight.
TEST(StepState, AddsTheFootStateDifferenceOfTheBoundaries) {
  SampleDanceSettings dance_settings;
  dance_settings.periods = 6;
  Result<SampleDance> dance = GenerateSampleDance(dance_settings);
  ASSERT_TRUE(dance.ok());
  const FootJoints feet = FindFootJoints(dance->clip.skeleton);
  ASSERT_TRUE(feet.found());
  SegmentationSettings off;
  off.step_weight = 0.0;
  SegmentationSettings on = off;
  on.step_weight = 0.3;
  SegmentationSettings twice = off;
  twice.step_weight = 0.6;
  Result<SegmentationProblem> p0 = SegmentationProblem::Build(dance->clip, off);
  Result<SegmentationProblem> p1 = SegmentationProblem::Build(dance->clip, on);
  Result<SegmentationProblem> p2 = SegmentationProblem::Build(dance->clip, twice);
  ASSERT_TRUE(p0.ok() && p1.ok() && p2.ok());
  const int f = p0->decimation();
  const Eigen::MatrixXd h = FootHeights(dance->clip, feet, 1, f);
  const int n = static_cast<int>(h.rows());
  ASSERT_EQ(n, p0->frame_count());
  Eigen::MatrixXd phi(n, 4);
  for (int t = 0; t < n; ++t) {
    for (int side = 0; side < 2; ++side) {
      phi(t, side) = h(t, side);
      phi(t, 2 + side) = (h(std::min(n - 1, t + 1), side) - h(std::max(0, t - 1), side)) /
                         (std::min(n - 1, t + 1) - std::max(0, t - 1));
    }
  }
  for (int c = 0; c < 4; ++c) {
    const double mean = phi.col(c).mean();
    phi.col(c) =
        (phi.col(c).array() - mean) / std::sqrt((phi.col(c).array() - mean).square().mean());
  }
  double scale = 0.0;  // the one unknown: weight x median / 16
  int checked = 0;
  const int lmin = p0->min_length(), lmax = p0->max_length();
  for (int b = lmax; b + lmax < n; b += 7) {
    for (int l1 : {lmin, (lmin + lmax) / 2, lmax}) {
      for (int l2 : {lmin, lmax}) {
        const int a = b - l1, c = b + l2;
        const double expected =
            (phi.row(a) - phi.row(b)).squaredNorm() + (phi.row(b) - phi.row(c)).squaredNorm();
        const double added = p1->Distance(a, b, c) - p0->Distance(a, b, c);
        EXPECT_GE(added, -1e-3 * (1.0 + p0->Distance(a, b, c)));
        EXPECT_NEAR(p2->Distance(a, b, c) - p0->Distance(a, b, c), 2.0 * added,
                    1e-3 * (1.0 + p0->Distance(a, b, c)));
        if (expected < 1.0) continue;  // too small to read the scale off float table values
        if (scale == 0.0) scale = added / expected;
        EXPECT_NEAR(added, scale * expected, 2e-3 * (1.0 + p0->Distance(a, b, c)))
            << a << " " << b << " " << c;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 20);
  EXPECT_GT(scale, 0.0);
}

TEST(SegmentationErrors, ReportsInvalidSettings) {
  SegmentationSettings s;
  s.tolerance = 0.0;
  EXPECT_EQ(s.Validate().error().message, "tolerance must be between 0 and 1 (exclusive), got 0");
  s = {};
  s.periods = 1;
  EXPECT_EQ(s.Validate().error().message, "the period count must be at least 2, got 1");
  s = {};
  s.periods = 3;
  s.period_s = 1.0;
  EXPECT_EQ(s.Validate().error().message,
            "give either a period count or a period length, not both");
  s = {};
  s.period_s = -1.0;
  EXPECT_EQ(s.Validate().error().message, "the period length must be finite and > 0 s");
  s = {};
  s.thread_count = 0;
  EXPECT_EQ(s.Validate().error().message, "the thread count must be at least 1");
  s = {};
  s.step_weight = -0.1;
  EXPECT_EQ(s.Validate().error().message, "the step weight must be finite and >= 0");
}

TEST(SegmentationErrors, ShortMotionlessAndOverridesThatDoNotFit) {
  SyntheticDanceSettings s;
  s.periods = 10;
  s.period_s = 1.0;
  const SyntheticDance dance = MakeSyntheticDance(s);
  Clip short_clip = dance.clip.Slice({0, 40});
  Result<Segmentation> r = SegmentClip(short_clip, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "the clip is too short: 40 frames (1.33 s) cannot hold two periods of at least 0.8 s");
  Clip still = dance.clip;
  still.values.rowwise() = dance.clip.values.row(0);
  r = SegmentClip(still, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "the clip is motionless: no spectral peak between 0.8 s and 12 s");

  SegmentationSettings settings;
  settings.period_s = 8.0;
  r = SegmentClip(dance.clip, settings);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "the period override does not fit: the clip (" +
                                   std::to_string(dance.clip.frame_count()) +
                                   " frames) is shorter than two periods of at least 192 frames");

  Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, {});
  ASSERT_TRUE(problem.ok());
  const int n = dance.clip.frame_count();
  r = problem->Solve({}, 3);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "the period override does not fit: 3 periods of " +
                                   std::to_string(problem->min_length()) + " to " +
                                   std::to_string(problem->max_length()) + " frames cannot cover " +
                                   std::to_string(n) + " frames");
}

TEST(SegmentationErrors, InfeasibleAndOutOfRangePins) {
  SyntheticDanceSettings s;
  s.periods = 8;
  s.period_s = 1.0;
  const SyntheticDance dance = MakeSyntheticDance(s);
  Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, {});
  ASSERT_TRUE(problem.ok());
  Result<Segmentation> r = problem->Solve({100, 103}, 8);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "infeasible pins: no segmentation into 8 periods of " +
                                   std::to_string(problem->min_length()) + " to " +
                                   std::to_string(problem->max_length()) +
                                   " frames has a boundary at every pinned frame (100, 103)");
  r = problem->Solve({-4});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "pinned frame -4 is outside the clip (0 to " +
                                   std::to_string(dance.clip.frame_count()) + ")");
}

TEST(Segmentation, CancelsAndReportsProgress) {
  SyntheticDanceSettings s;
  s.periods = 12;
  const SyntheticDance dance = MakeSyntheticDance(s);
  std::atomic<bool> cancel{true};
  Result<Segmentation> r = SegmentClip(dance.clip, {}, TaskContext(&cancel, nullptr));
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(IsCancelledError(r.error()));
  cancel = false;
  std::vector<double> reported;
  r = SegmentClip(dance.clip, {}, TaskContext(&cancel, [&](double f) { reported.push_back(f); }));
  ASSERT_TRUE(r.ok());
  ASSERT_GT(reported.size(), 3u);
  EXPECT_DOUBLE_EQ(reported.back(), 1.0);
  for (double f : reported) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
  }
}

TEST(Segmentation, SeveralTakesAreSegmentedOnTheirOwn) {
  SyntheticDanceSettings a, b;
  a.periods = 9;
  b.periods = 13;
  b.seed = 5;
  b.period_s = 1.1;
  const std::vector<Clip> clips = {MakeSyntheticDance(a).clip, MakeSyntheticDance(b).clip};
  Result<std::vector<Segmentation>> r = SegmentClips(clips, {});
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ((*r)[0].periods, 9);
  EXPECT_EQ((*r)[1].periods, 13);
  std::vector<Clip> with_short = clips;
  with_short.push_back(clips[0].Slice({0, 30}));
  with_short.back().name = "tiny";
  r = SegmentClips(with_short, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(
      r.error().message,
      "tiny: the clip is too short: 30 frames (1 s) cannot hold two periods of at least 0.8 s");
}

}  // namespace
}  // namespace choros

namespace choros {
namespace {
TEST(SegmentationSettings, RejectsBadExtraPairFactor) {
  SegmentationSettings settings;
  settings.q_rule_extra_pair_factor = -1.0;
  EXPECT_EQ(settings.Validate().error().message,
            "the period-count rule extra pair factor must be finite and >= 0");
}
// Every period of every result lies within the bounds the result reports, in clip frames, also
// when the clip is decimated and its frame count is no multiple of the factor (the clip end is
// kept exactly, so the last period holds the frames after the last whole analysis frame).
TEST(Segmentation, EveryPeriodRespectsTheReportedBoundsWhenDecimated) {
  SampleDanceSettings sample;
  sample.frame_rate_hz = 120.0;  // analysed at 30 fps (decimation 4)
  sample.periods = 8;
  sample.variant_count = 2;
  sample.period_jitter = 0.1;
  const SampleDance dance = GenerateSampleDance(sample).value();
  int checked = 0;
  for (int dropped = 0; dropped < 4; ++dropped) {
    const Clip clip = dance.clip.Slice({0, dance.clip.frame_count() - dropped});
    for (double tolerance : {0.05, 0.1, 0.2}) {
      for (bool free_start : {false, true}) {
        for (std::optional<int> periods : {std::optional<int>(), std::optional<int>(7),
                                           std::optional<int>(8), std::optional<int>(9)}) {
          SegmentationSettings settings;
          settings.tolerance = tolerance;
          settings.free_start = free_start;
          settings.periods = periods;
          Result<Segmentation> s = SegmentClip(clip, settings);
          if (!s) continue;  // a tight tolerance may admit no segmentation into 7 or 9 periods
          ++checked;
          EXPECT_EQ(s->decimation, 4);
          for (size_t k = 0; k + 1 < s->boundaries.size(); ++k) {
            const int length = s->boundaries[k + 1] - s->boundaries[k];
            EXPECT_GE(length, s->min_length) << dropped << " " << tolerance << " " << k;
            EXPECT_LE(length, s->max_length) << dropped << " " << tolerance << " " << k;
          }
        }
      }
    }
  }
  EXPECT_GE(checked, 60);
}

}  // namespace
}  // namespace choros
