// The search strategies of SegmentationProblem::Solve (segmentation_search.cpp) against the single
// pass that keeps every back pointer: the penalised search's certificate and the checkpointed
// recovery at budgets that force one, two and many levels of recomputation must give the same
// boundaries and energy on every case, with pins, free start and both distances.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

#include "core/analysis/segmentation.h"
#include "core/analysis/segmentation_internal.h"
#include "tests/analysis/segmentation_brute_force.h"
#include "tests/analysis/synthetic_dance.h"

namespace choros {
namespace {

using internal::FullSearch;
using internal::SearchOptions;
using internal::SearchResult;

SearchResult Search(const SegmentationProblem& problem, int q, const std::vector<int>& pins,
                    const SearchOptions& options) {
  Result<SearchResult> r = FullSearch(problem.data(), q, pins, {}, options);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(r).value() : SearchResult{};
}

SearchOptions FullTable() {
  SearchOptions o;
  o.penalised = false;
  o.memory_budget_bytes = std::numeric_limits<std::size_t>::max();
  return o;
}

SearchOptions Checkpointed(std::size_t budget_bytes) {
  SearchOptions o;
  o.penalised = false;
  o.memory_budget_bytes = budget_bytes;
  return o;
}

struct Counts {
  int cases = 0;
  int feasible = 0;
  int certified = 0;
};

// Every strategy against the full table for each candidate q (and q +- 1 beyond them).
void ExpectSameAsFullTable(const SegmentationProblem& problem, const std::vector<int>& pins,
                           const std::string& where, Counts& counts) {
  std::vector<int> qs = problem.candidate_periods();
  qs.push_back(qs.front() - 1);
  qs.push_back(qs.back() + 1);
  for (int q : qs) {
    if (q < 2) continue;
    const SearchResult full = Search(problem, q, pins, FullTable());
    ++counts.cases;
    counts.feasible += full.feasible ? 1 : 0;
    const SearchOptions defaults;
    for (const SearchOptions& options :
         {defaults, Checkpointed(1), Checkpointed(200), Checkpointed(4000)}) {
      const SearchResult r = Search(problem, q, pins, options);
      const std::string what = where + " q " + std::to_string(q) + " penalised " +
                               std::to_string(options.penalised) + " budget " +
                               std::to_string(options.memory_budget_bytes);
      EXPECT_EQ(r.feasible, full.feasible) << what;
      EXPECT_EQ(r.boundaries, full.boundaries) << what;
      if (r.feasible && full.feasible) {
        EXPECT_NEAR(r.energy, full.energy, 1e-12 * (1.0 + full.energy)) << what;
      }
      if (options.penalised && r.certified_by_penalty) ++counts.certified;
    }
  }
}

testing::SyntheticDance RandomDance(std::mt19937& rng, int periods) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  testing::SyntheticDanceSettings s;
  s.seed = static_cast<unsigned>(rng());
  s.periods = periods;
  s.period_s = 0.6 + 0.6 * unit(rng);
  s.noise_deg = unit(rng) < 0.3 ? 12.0 : 0.5 + 4.0 * unit(rng);  // some barely periodic
  s.joint_count = 3;
  s.period_jitter = 0.12 * unit(rng);
  s.lead_in_s = unit(rng) < 0.3 ? 1.5 : 0.0;
  s.tail_s = unit(rng) < 0.3 ? 1.0 : 0.0;
  return testing::MakeSyntheticDance(s);
}

TEST(SegmentationSearch, EveryStrategyGivesTheFullTableOptimumOnRandomCases) {
  std::mt19937 rng(20261220);
  Counts counts;
  for (int trial = 0; trial < 40; ++trial) {
    const int periods = 3 + static_cast<int>(rng() % 14);
    const testing::SyntheticDance dance = RandomDance(rng, periods);
    SegmentationSettings settings;
    settings.distance = trial % 3 == 2 ? SegmentDistance::kLag : SegmentDistance::kResample;
    settings.free_start = trial % 2 == 1;
    settings.tolerance = trial % 4 == 3 ? 0.35 : 0.2;
    if (trial % 5 == 4) settings.periods = periods;
    Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, settings);
    if (!problem.ok()) continue;  // e.g. a noisy clip whose spectrum has no peak
    const int n = problem->frame_count();
    // Pins near true boundaries, off them, and two at once.
    std::vector<std::vector<int>> pin_sets = {{}};
    const int f = problem->decimation();
    const auto near = [&](size_t k, int offset) {
      return std::clamp(dance.boundaries[std::min(k, dance.boundaries.size() - 1)] / f + offset, 0,
                        n);
    };
    pin_sets.push_back({near(dance.boundaries.size() / 2, static_cast<int>(rng() % 5) - 2)});
    pin_sets.push_back({near(1, 1), near(dance.boundaries.size() - 2, -3)});
    pin_sets.push_back({static_cast<int>(rng() % static_cast<unsigned>(n + 1))});
    for (const std::vector<int>& pins : pin_sets) {
      ExpectSameAsFullTable(*problem, pins, "trial " + std::to_string(trial), counts);
    }
  }
  EXPECT_GT(counts.cases, 300);
  EXPECT_GT(counts.feasible, 150);
  // The certificate answers most cases (the benchmark's long takes rely on it); the rest fall
  // back to the checkpointed layered search.
  EXPECT_GT(counts.certified, counts.feasible / 3);
}

// Against exhaustive enumeration too, on clips small enough for it.
TEST(SegmentationSearch, PenalisedAndCheckpointedMatchBruteForce) {
  int cases = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    testing::SyntheticDanceSettings s;
    s.seed = seed;
    s.periods = 5;
    s.period_s = 0.7;
    s.noise_deg = 6.0;
    s.joint_count = 3;
    s.period_jitter = 0.1;
    const testing::SyntheticDance dance = testing::MakeSyntheticDance(s);
    for (bool free_start : {false, true}) {
      SegmentationSettings settings;
      settings.free_start = free_start;
      settings.period_s = 0.7;
      Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, settings);
      ASSERT_TRUE(problem.ok()) << problem.error().message;
      for (const std::vector<int>& pins :
           std::vector<std::vector<int>>{{}, {dance.boundaries[2] + 2}}) {
        for (int q : problem->candidate_periods()) {
          testing::BruteForce brute{*problem, q, pins, std::numeric_limits<double>::infinity(), {}};
          brute.Run();
          for (const SearchOptions& options : {SearchOptions{}, Checkpointed(1)}) {
            const SearchResult r = Search(*problem, q, pins, options);
            EXPECT_EQ(r.feasible, brute.best < std::numeric_limits<double>::infinity())
                << "seed " << seed;
            if (r.feasible) {
              EXPECT_NEAR(r.energy, brute.best, 1e-9 * (1.0 + brute.best))
                  << "seed " << seed << " q " << q;
              ++cases;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(cases, 20);
}

// A longer clip, so that the budgets force several levels of checkpoints.
TEST(SegmentationSearch, DeepCheckpointRecursionKeepsThePath) {
  testing::SyntheticDanceSettings s;
  s.seed = 11;
  s.periods = 60;
  s.period_s = 0.8;
  s.noise_deg = 3.0;
  s.joint_count = 3;
  const testing::SyntheticDance dance = testing::MakeSyntheticDance(s);
  Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, {});
  ASSERT_TRUE(problem.ok()) << problem.error().message;
  const std::vector<int> pins = {dance.boundaries[17] + 1};
  for (int q : problem->candidate_periods()) {
    const SearchResult full = Search(*problem, q, pins, FullTable());
    ASSERT_TRUE(full.feasible);
    for (std::size_t budget :
         {std::size_t{1}, std::size_t{5000}, std::size_t{60000}, std::size_t{400000}}) {
      const SearchResult r = Search(*problem, q, pins, Checkpointed(budget));
      EXPECT_EQ(r.boundaries, full.boundaries) << "q " << q << " budget " << budget;
    }
    const SearchResult fast = Search(*problem, q, pins, {});
    EXPECT_EQ(fast.boundaries, full.boundaries) << "q " << q;
  }
}

TEST(SegmentationSearch, CancelsInEveryStrategy) {
  const testing::SyntheticDance dance = testing::MakeSyntheticDance({});
  Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, {});
  ASSERT_TRUE(problem.ok());
  std::atomic<bool> cancel{true};
  const TaskContext ctx(&cancel, nullptr);
  for (const SearchOptions& options : {SearchOptions{}, Checkpointed(1), FullTable()}) {
    Result<SearchResult> r =
        FullSearch(problem->data(), problem->candidate_periods().front(), {}, ctx, options);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(IsCancelledError(r.error()));
  }
}

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
// In the death test's child: limits the address space to what is mapped now plus `headroom_mb`,
// segments, prints the outcome and exits 0 when it was an error.
void SegmentUnderAMemoryLimit(const Clip& clip, int headroom_mb) {
  std::FILE* statm = std::fopen("/proc/self/statm", "r");
  long pages = 0;
  if (statm == nullptr || std::fscanf(statm, "%ld", &pages) != 1) std::_Exit(3);
  std::fclose(statm);
  const rlim_t limit = static_cast<rlim_t>(pages) * 4096 + (static_cast<rlim_t>(headroom_mb) << 20);
  const rlimit rl{limit, limit};
  setrlimit(RLIMIT_AS, &rl);
  SegmentationSettings settings;
  settings.thread_count = 1;
  Result<Segmentation> r = SegmentClip(clip, settings);
  std::fprintf(stderr, "%s\n", r.ok() ? "segmented" : r.error().message.c_str());
  std::_Exit(r.ok() ? 2 : 0);
}

// Under an address-space limit a take too long for the machine is refused with a message, not
// std::bad_alloc's abort (exit 134).
TEST(SegmentationSearchDeathTest, OutOfMemoryIsAnError) {
  testing::SyntheticDanceSettings s;
  s.periods = 700;  // 700 x 2 s at 30 fps: a distance table of about 100 MB, the rest about 30 MB
  s.period_s = 2.0;
  s.joint_count = 4;
  const testing::SyntheticDance dance = testing::MakeSyntheticDance(s);
  EXPECT_EXIT(SegmentUnderAMemoryLimit(dance.clip, 60), ::testing::ExitedWithCode(0),
              "not enough memory to segment [0-9]+ frames");
}
#endif

}  // namespace
}  // namespace choros
