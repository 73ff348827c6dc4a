// The segmentation cache: every path (cached problem, pin-edit solver, reused result) gives
// exactly SegmentClip's result; settings and take changes invalidate; the solver budget; idle work
// that is cancelled leaves results exact. Its speed (a pin edit against the full solve, how fast a
// cancelled step stops) is measured in bench/bench_segmentation_cache.cpp.
#include "core/project/segmentation_cache.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/sample/sample_dance.h"
#include "tests/support/sample_take.h"

namespace choros {
namespace {

using choros::testing::SampleTake;

// Bit-for-bit the same answer (or the same error).
void ExpectIdentical(const Result<Segmentation>& got, const Result<Segmentation>& want,
                     const std::string& where) {
  ASSERT_EQ(got.ok(), want.ok()) << where << ": "
                                 << (got.ok() ? want.error().message : got.error().message);
  if (!want.ok()) {
    EXPECT_EQ(got.error().message, want.error().message) << where;
    return;
  }
  EXPECT_EQ(got->boundaries, want->boundaries) << where;
  EXPECT_EQ(got->periods, want->periods) << where;
  EXPECT_EQ(got->energy, want->energy) << where;
  EXPECT_EQ(got->pair_energies, want->pair_energies) << where;
  EXPECT_EQ(got->candidate_periods_tried, want->candidate_periods_tried) << where;
  EXPECT_EQ(got->candidate_mean_energies, want->candidate_mean_energies) << where;
  EXPECT_EQ(got->nominal_period_frames, want->nominal_period_frames) << where;
  EXPECT_EQ(got->min_length, want->min_length) << where;
  EXPECT_EQ(got->max_length, want->max_length) << where;
  EXPECT_EQ(got->resample_length, want->resample_length) << where;
  EXPECT_EQ(got->decimation, want->decimation) << where;
  EXPECT_EQ(got->spectrum.peak_bin, want->spectrum.peak_bin) << where;
  EXPECT_EQ(got->spectrum.amplitude, want->spectrum.amplitude) << where;
}

// One random editor edit: add a pin near a boundary of `current`, move a pin, or remove one.
std::vector<int> RandomPinEdit(std::vector<int> pins, const std::vector<int>& current,
                               int frame_count, std::mt19937& rng) {
  const int kind = pins.empty() ? 0 : std::uniform_int_distribution<int>(0, 2)(rng);
  std::uniform_int_distribution<int> shift(-12, 12);
  if (kind == 0) {
    const size_t k = std::uniform_int_distribution<size_t>(1, current.size() - 2)(rng);
    pins.push_back(std::clamp(current[k] + shift(rng), 0, frame_count));
  } else {
    const size_t i = std::uniform_int_distribution<size_t>(0, pins.size() - 1)(rng);
    if (kind == 1) {
      pins[i] = std::clamp(pins[i] + shift(rng), 0, frame_count);
    } else {
      pins.erase(pins.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
  return pins;
}

// Runs idle steps until none is left (each must complete).
void RunIdleWorkToEnd(SegmentationCache& cache) {
  for (int step = 0; step < 20 && cache.has_idle_work(); ++step) {
    const Status status = cache.RunIdleStep();
    ASSERT_TRUE(status.ok()) << status.error().message;
  }
  EXPECT_FALSE(cache.has_idle_work());
}

struct Variant {
  std::string name;
  double frame_rate_hz = 30.0;
  std::function<void(SegmentationSettings&)> configure;
};

TEST(SegmentationCache, RandomPinEditsMatchSegmentClipThroughEveryPath) {
  const std::vector<Variant> variants = {
      {"defaults", 30.0, [](SegmentationSettings&) {}},
      {"free start", 30.0, [](SegmentationSettings& s) { s.free_start = true; }},
      {"periods override", 30.0, [](SegmentationSettings& s) { s.periods = 19; }},
      {"period override", 30.0, [](SegmentationSettings& s) { s.period_s = 1.7; }},
      {"lag distance", 30.0, [](SegmentationSettings& s) { s.distance = SegmentDistance::kLag; }},
      {"120 fps (decimated)", 120.0, [](SegmentationSettings&) {}},
  };
  for (const Variant& variant : variants) {
    SCOPED_TRACE(variant.name);
    const std::shared_ptr<const Clip> take = SampleTake(20, variant.frame_rate_hz);
    ASSERT_NE(take, nullptr);
    SegmentationSettings settings;
    variant.configure(settings);
    SegmentationCache cache;
    std::mt19937 rng(7);
    std::vector<int> pins;
    Result<Segmentation> first = cache.Segment(take, settings);
    ExpectIdentical(first, SegmentClip(*take, settings), "no pins");
    ASSERT_TRUE(first.ok());
    std::vector<int> current = first->boundaries;
    int feasible_edits = 0;
    // Before the solver exists: the cached problem's search.
    const auto edit = [&](const std::string& where) {
      std::vector<int> edited = pins;
      while (edited == pins) edited = RandomPinEdit(pins, current, take->frame_count(), rng);
      settings.pinned_frames = edited;
      Result<Segmentation> got = cache.Segment(take, settings);
      ExpectIdentical(got, SegmentClip(*take, settings), where);
      if (!got.ok()) return;  // infeasible: the editor keeps the previous pins
      ++feasible_edits;
      pins = edited;
      current = got->boundaries;
    };
    for (int i = 0; i < 4; ++i) edit("problem path, edit " + std::to_string(i));
    EXPECT_EQ(cache.counters().problem_builds, 1);
    EXPECT_EQ(cache.counters().problem_solves, 4);
    EXPECT_EQ(cache.counters().solver_solves, 0);
    // The solver, built on the latest pins, answers the next edits; rebases between some of them.
    RunIdleWorkToEnd(cache);
    ASSERT_TRUE(cache.solver_ready(take.get()));
    for (int i = 0; i < 8; ++i) {
      edit("solver path, edit " + std::to_string(i));
      if (i % 3 == 2) RunIdleWorkToEnd(cache);
    }
    EXPECT_EQ(cache.counters().problem_builds, 1);
    EXPECT_EQ(cache.counters().solver_solves, 8);
    EXPECT_EQ(cache.counters().solver_builds, 1);
    EXPECT_GE(cache.counters().rebases, 1);
    EXPECT_EQ(cache.counters().failed_steps, 0);
    EXPECT_GE(feasible_edits, 8);
    // Same pins again (another take's edit in the editor): the last result, unchanged.
    settings.pinned_frames = pins;
    Result<Segmentation> again = cache.Segment(take, settings);
    ExpectIdentical(again, SegmentClip(*take, settings), "same pins");
    EXPECT_EQ(cache.counters().reused_results, 1);
    // A pin outside the take fails exactly like SegmentClip and leaves the cache usable.
    SegmentationSettings outside = settings;
    outside.pinned_frames.push_back(take->frame_count() + 5);
    ExpectIdentical(cache.Segment(take, outside), SegmentClip(*take, outside), "pin outside");
    ExpectIdentical(cache.Segment(take, settings), SegmentClip(*take, settings), "after error");
  }
}

TEST(SegmentationCache, ComparesEverySettingButThePins) {
  const SegmentationSettings base;
  const std::vector<std::pair<std::string, std::function<void(SegmentationSettings&)>>> changes = {
      {"periods", [](SegmentationSettings& s) { s.periods = 12; }},
      {"period_s", [](SegmentationSettings& s) { s.period_s = 1.5; }},
      {"tolerance", [](SegmentationSettings& s) { s.tolerance = 0.25; }},
      {"distance", [](SegmentationSettings& s) { s.distance = SegmentDistance::kLag; }},
      {"free_start", [](SegmentationSettings& s) { s.free_start = !s.free_start; }},
      {"q_rule_tolerance", [](SegmentationSettings& s) { s.q_rule_tolerance = 0.1; }},
      {"q_rule_extra_pair_factor",
       [](SegmentationSettings& s) { s.q_rule_extra_pair_factor = 2.0; }},
      {"step_weight", [](SegmentationSettings& s) { s.step_weight = 0.3; }},
      {"thread_count", [](SegmentationSettings& s) { s.thread_count = 1; }},
      {"decimation", [](SegmentationSettings& s) { s.decimation = 2; }},
      {"period.min_period_s", [](SegmentationSettings& s) { s.period.min_period_s = 0.9; }},
      {"period.max_period_s", [](SegmentationSettings& s) { s.period.max_period_s = 10.0; }},
      {"period.confirm_with_autocorrelation",
       [](SegmentationSettings& s) {
         s.period.confirm_with_autocorrelation = !s.period.confirm_with_autocorrelation;
       }},
      {"period.autocorrelation_margin",
       [](SegmentationSettings& s) { s.period.autocorrelation_margin = 0.2; }},
      {"signal.representation",
       [](SegmentationSettings& s) {
         s.signal.representation = SignalRepresentation::kEulerAngles;
       }},
      {"signal.channel_weights", [](SegmentationSettings& s) { s.signal.channel_weights = {1.0}; }},
      {"signal.detrend_root_orientation",
       [](SegmentationSettings& s) {
         s.signal.detrend_root_orientation = !s.signal.detrend_root_orientation;
       }},
      {"signal.up_axis", [](SegmentationSettings& s) { s.signal.up_axis = 2; }},
      {"signal.periodicity_weights",
       [](SegmentationSettings& s) {
         s.signal.periodicity_weights = !s.signal.periodicity_weights;
       }},
      {"signal.periodic_min_period_s",
       [](SegmentationSettings& s) { s.signal.periodic_min_period_s = 0.5; }},
      {"signal.periodic_max_period_s",
       [](SegmentationSettings& s) { s.signal.periodic_max_period_s = 5.0; }},
  };
  for (const auto& [name, change] : changes) {
    SegmentationSettings changed = base;
    change(changed);
    EXPECT_FALSE(SameProblemSettings(base, changed)) << name;
    EXPECT_FALSE(SameProblemSettings(changed, base)) << name;
  }
  SegmentationSettings pinned = base;
  pinned.pinned_frames = {100, 200};
  EXPECT_TRUE(SameProblemSettings(base, pinned));
  EXPECT_TRUE(SameProblemSettings(base, base));
}

TEST(SegmentationCache, SettingsChangeRebuildsTheProblem) {
  const std::shared_ptr<const Clip> take = SampleTake(20);
  ASSERT_NE(take, nullptr);
  SegmentationCache cache;
  SegmentationSettings settings;
  ASSERT_TRUE(cache.Segment(take, settings).ok());
  RunIdleWorkToEnd(cache);
  ASSERT_TRUE(cache.solver_ready(take.get()));
  settings.pinned_frames = {200};
  ExpectIdentical(cache.Segment(take, settings), SegmentClip(*take, settings), "pins only");
  EXPECT_EQ(cache.counters().problem_builds, 1);
  // Each of these changes the problem: a rebuild, exactly SegmentClip's answer, no old solver.
  int builds = 1;
  for (const auto& change : std::vector<std::function<void(SegmentationSettings&)>>{
           [](SegmentationSettings& s) { s.tolerance = 0.15; },
           [](SegmentationSettings& s) { s.free_start = !s.free_start; },
           [](SegmentationSettings& s) {
             s.signal.periodicity_weights = !s.signal.periodicity_weights;
           },
           [](SegmentationSettings& s) { s.period.max_period_s = 6.0; }}) {
    change(settings);
    ExpectIdentical(cache.Segment(take, settings), SegmentClip(*take, settings),
                    "change " + std::to_string(builds));
    EXPECT_EQ(cache.counters().problem_builds, ++builds);
    EXPECT_EQ(cache.entry_count(), 1u);
    EXPECT_FALSE(cache.solver_ready(take.get()));
  }
}

TEST(SegmentationCache, TakeSwapRebuildsAndGoneTakesAreFreed) {
  const std::shared_ptr<const Clip> a = SampleTake(20, 30.0, 1);
  const std::shared_ptr<const Clip> b = SampleTake(20, 30.0, 2);  // other motion
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  SegmentationCache cache;
  SegmentationSettings settings;
  settings.pinned_frames = {300};
  ExpectIdentical(cache.Segment(a, settings), SegmentClip(*a, settings), "take a");
  RunIdleWorkToEnd(cache);
  // The same pins and settings on another take: its own problem, not a's result.
  ExpectIdentical(cache.Segment(b, settings), SegmentClip(*b, settings), "take b");
  EXPECT_EQ(cache.counters().problem_builds, 2);
  EXPECT_EQ(cache.counters().reused_results, 0);
  EXPECT_EQ(cache.entry_count(), 2u);
  // A copy of a's clip is another take (a reloaded file): rebuilt, not matched by content.
  const auto a_copy = std::make_shared<const Clip>(*a);
  ExpectIdentical(cache.Segment(a_copy, settings), SegmentClip(*a, settings), "copy of a");
  EXPECT_EQ(cache.counters().problem_builds, 3);
  const std::size_t with_solver = cache.solver_bytes();
  EXPECT_GT(with_solver, 0u);
  cache.Retain({b, a_copy});  // a is gone: its entry and solver are freed
  EXPECT_FALSE(cache.has_entry(a.get()));
  EXPECT_TRUE(cache.has_entry(b.get()));
  EXPECT_EQ(cache.entry_count(), 2u);
  EXPECT_EQ(cache.solver_bytes(), 0u);
  cache.Retain({});
  EXPECT_EQ(cache.entry_count(), 0u);
}

TEST(SegmentationCache, SolverBudgetDropsTheLeastRecentlyEditedSolver) {
  const std::shared_ptr<const Clip> a = SampleTake(20, 30.0, 1);
  const std::shared_ptr<const Clip> b = SampleTake(20, 30.0, 2);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  SegmentationCache::Options options;
  options.max_solver_bytes = 1;  // room for the newest solver only
  SegmentationCache cache(options);
  SegmentationSettings settings;
  ASSERT_TRUE(cache.Segment(a, settings).ok());
  RunIdleWorkToEnd(cache);
  EXPECT_TRUE(cache.solver_ready(a.get()));
  ASSERT_TRUE(cache.Segment(b, settings).ok());
  RunIdleWorkToEnd(cache);  // b's solver replaces a's; a is not rebuilt in a loop
  EXPECT_TRUE(cache.solver_ready(b.get()));
  EXPECT_FALSE(cache.solver_ready(a.get()));
  EXPECT_EQ(cache.counters().solver_builds, 2);
  settings.pinned_frames = {250};
  ExpectIdentical(cache.Segment(a, settings), SegmentClip(*a, settings), "a without solver");
  EXPECT_EQ(cache.counters().problem_solves, 1);
}

// A 4-minute take: a drag and a second pin on a ready solver, each answered by the solver with
// the pins among the boundaries, the last exactly SegmentClip's.
TEST(SegmentationCache, PinEditsOnAReadySolverOfALongTakeAreExact) {
  const std::shared_ptr<const Clip> take = SampleTake(150);
  ASSERT_NE(take, nullptr);
  SegmentationSettings settings;
  Result<Segmentation> full = SegmentClip(*take, settings);
  ASSERT_TRUE(full.ok());
  SegmentationCache cache;
  ExpectIdentical(cache.Segment(take, settings), full, "first");
  RunIdleWorkToEnd(cache);
  ASSERT_TRUE(cache.solver_ready(take.get()));
  const std::vector<int>& b = full->boundaries;
  std::vector<std::vector<int>> edits;
  for (int offset = -20; offset <= 20; offset += 5) edits.push_back({b[75] + offset});  // a drag
  edits.push_back({b[75] + 20, b[120] + 3});  // a second pin added
  edits.push_back({b[120] + 3});              // the first one removed
  for (size_t i = 0; i < edits.size(); ++i) {
    const std::vector<int>& pins = edits[i];
    // The editor rebases when idle after each committed edit: after the drag, after the add.
    if (i + 2 >= edits.size()) RunIdleWorkToEnd(cache);
    settings.pinned_frames = pins;
    Result<Segmentation> got = cache.Segment(take, settings);
    ASSERT_TRUE(got.ok()) << got.error().message;
    for (int pin : pins) {
      EXPECT_NE(std::find(got->boundaries.begin(), got->boundaries.end(), pin),
                got->boundaries.end());
    }
  }
  EXPECT_EQ(cache.counters().solver_solves, static_cast<int>(edits.size()));
  // Exactness on the last edit (the full solve is too slow to repeat for every one).
  ExpectIdentical(cache.Segment(take, settings), SegmentClip(*take, settings), "last edit");
}

// A step cancelled part of the way in (as a new request does) builds nothing and stays to do;
// a rebase cancelled part of the way leaves the solver exact. The cancel is raised from the step's
// own progress, so where it lands does not depend on the machine's speed.
TEST(SegmentationCache, CancelledIdleStepsKeepResultsExact) {
  const std::shared_ptr<const Clip> take = SampleTake(250);  // 6.7 minutes
  ASSERT_NE(take, nullptr);
  SegmentationCache cache;
  SegmentationSettings settings;
  ASSERT_TRUE(cache.Segment(take, settings).ok());
  std::atomic<bool> cancel{false};
  std::atomic<double> cancelled_at{-1.0};
  const auto cancel_after = [&](double fraction) {
    return TaskContext(&cancel, [&cancel, &cancelled_at, fraction](double f) {
      if (f >= fraction && !cancel.exchange(true)) cancelled_at = f;
    });
  };
  Status status = cache.RunIdleStep(cancel_after(0.2));
  ASSERT_FALSE(status.ok());
  EXPECT_TRUE(IsCancelledError(status.error()));
  EXPECT_GE(cancelled_at.load(), 0.2);
  EXPECT_LT(cancelled_at.load(), 1.0);
  EXPECT_FALSE(cache.solver_ready(take.get()));
  EXPECT_TRUE(cache.has_idle_work());
  EXPECT_EQ(cache.counters().cancelled_steps, 1);
  // Still exact without a solver; then built, a rebase cancelled mid-way leaves it exact too.
  settings.pinned_frames = {take->frame_count() / 2};
  ExpectIdentical(cache.Segment(take, settings), SegmentClip(*take, settings), "after cancel");
  RunIdleWorkToEnd(cache);
  ASSERT_TRUE(cache.solver_ready(take.get()));
  settings.pinned_frames = {take->frame_count() / 3};
  ExpectIdentical(cache.Segment(take, settings), SegmentClip(*take, settings), "solver");
  ASSERT_TRUE(cache.has_idle_work());  // the rebase onto the new pins
  cancel = false;
  cancelled_at = -1.0;
  (void)cache.RunIdleStep(cancel_after(0.1));
  for (const std::vector<int>& pins :
       {std::vector<int>{take->frame_count() / 3 + 7}, std::vector<int>{}}) {
    settings.pinned_frames = pins;
    ExpectIdentical(cache.Segment(take, settings), SegmentClip(*take, settings), "after rebase");
  }
}

}  // namespace
}  // namespace choros
