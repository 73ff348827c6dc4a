#include "core/analysis/pin_feasibility.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "core/analysis/pin_edits.h"
#include "core/analysis/segmentation_internal.h"
#include "core/sample/sample_dance.h"
#include "tests/analysis/segmentation_brute_force.h"
#include "tests/analysis/synthetic_dance.h"

namespace choros {
namespace {

// Exhaustive answer from the definition: reach[k][b] = some b_0..b_k = b exists with b_0 in the
// start range, every length in [L_min, L_max] (at most L_max - 1 for a segment ending at the clip
// end when clip frames follow the last whole analysis frame), no pin strictly inside a segment and
// none before b_0; feasible when some tried count reaches the end range at or after the last pin.
bool BruteFeasible(const PinRule& r, const std::vector<int>& clip_pins) {
  const int n = r.frame_count;
  std::vector<int> pins;
  for (int p : clip_pins) {
    if (p < 0 || p > r.clip_frame_count) return false;
    pins.push_back(
        std::min(n, static_cast<int>(std::lround(static_cast<double>(p) / r.decimation))));
  }
  std::sort(pins.begin(), pins.end());
  const int begin = std::clamp(r.lead_in, 0, n), end = std::clamp(n - r.tail, begin, n);
  const int s_lo = begin, s_hi = r.free_start ? std::min(begin + r.max_length - 1, end) : begin;
  const int e_lo = r.free_start ? std::max(begin, end - r.max_length + 1) : end, e_hi = end;
  const bool remainder = r.clip_frame_count > n * r.decimation;
  const auto pin_inside = [&](int a, int b) {
    return std::any_of(pins.begin(), pins.end(), [&](int p) { return p > a && p < b; });
  };
  const int q_max = *std::max_element(r.periods.begin(), r.periods.end());
  std::vector<std::vector<char>> reach(static_cast<size_t>(q_max + 1),
                                       std::vector<char>(static_cast<size_t>(n + 1), 0));
  for (int b = s_lo; b <= s_hi; ++b) {
    if (pins.empty() || b <= pins.front()) reach[0][static_cast<size_t>(b)] = 1;
  }
  for (int k = 1; k <= q_max; ++k) {
    for (int b = 0; b <= n; ++b) {
      for (int a = 0; a < b; ++a) {
        const int len = b - a;
        const int longest = b == n && remainder ? r.max_length - 1 : r.max_length;
        if (reach[static_cast<size_t>(k - 1)][static_cast<size_t>(a)] && len >= r.min_length &&
            len <= longest && !pin_inside(a, b)) {
          reach[static_cast<size_t>(k)][static_cast<size_t>(b)] = 1;
        }
      }
    }
  }
  for (int q : r.periods) {
    if (q < 2) continue;
    for (int b = e_lo; b <= e_hi; ++b) {
      if (reach[static_cast<size_t>(q)][static_cast<size_t>(b)] &&
          (pins.empty() || b >= pins.back()))
        return true;
    }
  }
  return false;
}

TEST(PinFeasibility, MatchesExhaustiveSearchOnRandomRules) {
  std::mt19937 rng(7);
  const auto uniform = [&](int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(rng);
  };
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    PinRule r;
    r.decimation = uniform(1, 3);
    r.frame_count = uniform(12, 60);
    r.clip_frame_count = r.frame_count * r.decimation + uniform(0, r.decimation - 1);
    r.min_length = uniform(2, 7);
    r.max_length = r.min_length + uniform(0, 4);
    r.free_start = uniform(0, 1) == 1;
    r.lead_in = uniform(0, 2) == 0 ? uniform(0, 8) : 0;
    r.tail = uniform(0, 2) == 0 ? uniform(0, 8) : 0;
    const int p0 =
        std::max(2, (r.frame_count - r.lead_in - r.tail) * 2 / (r.min_length + r.max_length));
    r.periods = {p0 - 1, p0, p0 + 1};
    std::erase_if(r.periods, [](int q) { return q < 2; });
    std::vector<int> pins;
    const int count = uniform(0, 3);
    for (int i = 0; i < count; ++i) pins.push_back(uniform(-1, r.clip_frame_count + 1));
    const PinVerdict verdict = CheckPinFeasibility(r, pins);
    const bool expected = BruteFeasible(r, pins);
    ASSERT_EQ(verdict.feasible(), expected)
        << "trial " << trial << " n " << r.frame_count << " clip " << r.clip_frame_count << " f "
        << r.decimation << " L " << r.min_length << ".." << r.max_length << " free " << r.free_start
        << " lead " << r.lead_in << " tail " << r.tail << " pins " << pins.size() << " "
        << PinVerdictMessage(r, verdict);
    (expected ? feasible : infeasible) += 1;
  }
  // Both verdicts are common, so the comparison means something.
  EXPECT_GT(feasible, 300);
  EXPECT_GT(infeasible, 300);
}

TEST(PinFeasibility, CodesCarryThePinAndTheBounds) {
  PinRule r;
  r.frame_count = 100;
  r.clip_frame_count = 200;
  r.decimation = 2;
  r.min_length = 8;
  r.max_length = 12;
  r.free_start = true;
  r.lead_in = 10;
  r.tail = 5;
  r.periods = {8, 9};
  PinVerdict v = CheckPinFeasibility(r, {201});
  EXPECT_EQ(v.code, PinVerdict::Code::kOutsideTake);
  EXPECT_EQ(v.pin, 201);
  EXPECT_EQ(v.range_end, 200);
  EXPECT_EQ(PinVerdictMessage(r, v), "pinned frame 201 is outside the clip (0 to 200)");
  v = CheckPinFeasibility(r, {150, 12});
  EXPECT_EQ(v.code, PinVerdict::Code::kInLeadIn);
  EXPECT_EQ(v.pin, 12);
  EXPECT_EQ(v.range_begin, 0);
  EXPECT_EQ(v.range_end, 20);
  v = CheckPinFeasibility(r, {195});
  EXPECT_EQ(v.code, PinVerdict::Code::kInTail);
  EXPECT_EQ(v.range_begin, 190);
  EXPECT_EQ(v.range_end, 200);
  v = CheckPinFeasibility(r, {60, 62});
  EXPECT_EQ(v.code, PinVerdict::Code::kNoBoundarySet);
  EXPECT_EQ(v.periods, 9);
  EXPECT_EQ(v.min_length, 16);  // clip frames
  EXPECT_EQ(v.max_length, 24);
  EXPECT_EQ(v.pins, (std::vector<int>{60, 62}));
  EXPECT_EQ(PinVerdictMessage(r, v),
            "infeasible pins: no segmentation into 9 periods of 16 to 24 frames has a boundary at "
            "every pinned frame (60, 62)");
  EXPECT_TRUE(CheckPinFeasibility(r, {60}).feasible());
  r.min_length = 0;
  EXPECT_EQ(CheckPinFeasibility(r, {60}).code, PinVerdict::Code::kNoSegmentation);
}

struct ProblemCase {
  std::string name;
  Clip clip;
  SegmentationSettings settings;
};

std::vector<ProblemCase> ProblemCases() {
  std::vector<ProblemCase> cases;
  for (const bool free_start : {false, true}) {
    SampleDanceSettings s;
    s.periods = 8;
    Result<SampleDance> d = GenerateSampleDance(s);
    EXPECT_TRUE(d.ok());
    if (!d.ok()) return cases;
    SegmentationSettings settings;
    settings.free_start = free_start;
    cases.push_back({free_start ? "free start" : "tiled", d->clip, settings});
  }
  SampleDanceSettings lead;
  lead.periods = 8;
  lead.lead_in_s = 4.0;
  Result<SampleDance> d = GenerateSampleDance(lead);
  EXPECT_TRUE(d.ok());
  if (!d.ok()) return cases;
  SegmentationSettings free;
  free.free_start = true;
  cases.push_back({"trimmed lead-in", d->clip, free});
  SampleDanceSettings fast;
  fast.frame_rate_hz = 120.0;
  fast.periods = 6;
  d = GenerateSampleDance(fast);
  EXPECT_TRUE(d.ok());
  if (!d.ok()) return cases;
  cases.push_back({"decimated, clip end after the last analysis frame",
                   d->clip.Slice({0, d->clip.frame_count() - 2}),
                   {}});
  return cases;
}

// The editor's rule (from the last segmentation) is the solver's, and its verdict is whether Solve
// (and the pin edit solver) succeed; refusals are the rule's sentence.
TEST(PinFeasibility, VerdictIsTheSolversOnRealProblems) {
  for (const ProblemCase& c : ProblemCases()) {
    Result<SegmentationProblem> problem = SegmentationProblem::Build(c.clip, c.settings);
    ASSERT_TRUE(problem.ok()) << c.name << ": " << problem.error().Format();
    Result<Segmentation> plain = problem->Solve({});
    ASSERT_TRUE(plain.ok()) << c.name;
    const int clip_frames = c.clip.frame_count();
    const PinRule rule = PinRuleOf(*plain, c.settings.free_start, clip_frames);
    EXPECT_EQ(rule, internal::RuleOf(problem->data(), problem->candidate_periods())) << c.name;
    Result<PinEditSolver> edits = PinEditSolver::Build(*problem, {});
    ASSERT_TRUE(edits.ok()) << c.name;
    int infeasible = 0, checked = 0;
    const auto check = [&](const std::vector<int>& pins) {
      const PinVerdict verdict = CheckPinFeasibility(rule, pins);
      Result<Segmentation> full = problem->Solve(pins);
      Result<Segmentation> fast = edits->Solve(pins);
      EXPECT_EQ(verdict.feasible(), full.ok()) << c.name << " pin " << pins.front();
      EXPECT_EQ(full.ok(), fast.ok()) << c.name << " pin " << pins.front();
      if (!full.ok()) {
        EXPECT_EQ(full.error().message, PinVerdictMessage(rule, verdict)) << c.name;
        ++infeasible;
      }
      ++checked;
    };
    const int step = std::max(1, clip_frames / 150);
    for (int pin = -1; pin <= clip_frames + 1; pin += step) check({pin});
    const int period = plain->min_length;
    for (int a = 0; a < 3 * period; a += period / 3 + 1) {
      for (int gap = period / 2; gap < 3 * period; gap += period / 4 + 1) check({a, a + gap});
    }
    EXPECT_GT(infeasible, 5) << c.name;
    EXPECT_LT(infeasible, checked - 5) << c.name;
  }
}

// On clips small enough to enumerate, the verdict is whether any boundary set of a tried count
// holds the pins (the brute force's minimum is finite).
TEST(PinFeasibility, VerdictMatchesBruteForceEnumeration) {
  testing::SyntheticDanceSettings s;
  s.periods = 5;
  s.period_s = 0.5;
  s.joint_count = 3;
  const testing::SyntheticDance dance = testing::MakeSyntheticDance(s);
  for (const bool free_start : {false, true}) {
    SegmentationSettings settings;
    settings.free_start = free_start;
    settings.lead_in_speed = 0.0;
    Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, settings);
    ASSERT_TRUE(problem.ok()) << problem.error().Format();
    const PinRule rule = internal::RuleOf(problem->data(), problem->candidate_periods());
    const int n = problem->frame_count();
    int infeasible = 0;
    for (int a = 0; a <= n; a += 2) {
      for (int b = a + 3; b <= n; b += 5) {
        const std::vector<int> pins{a, b};
        bool any = false;
        for (int q : problem->candidate_periods()) {
          testing::BruteForce brute{*problem, q, pins, std::numeric_limits<double>::infinity(), {}};
          brute.Run();
          any = any || brute.best < std::numeric_limits<double>::infinity();
        }
        EXPECT_EQ(CheckPinFeasibility(rule, pins).feasible(), any) << a << " " << b;
        infeasible += any ? 0 : 1;
      }
    }
    EXPECT_GT(infeasible, 10);
  }
}

}  // namespace
}  // namespace choros
