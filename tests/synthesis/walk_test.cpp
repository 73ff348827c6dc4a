#include "core/synthesis/walk.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <random>
#include <set>

#include "tests/support/random_costs.h"
#include "tests/synthesis/test_util.h"

namespace choros {
namespace {

using testing::EqualPatterns;
using testing::MakeGraph;
using testing::RandomCosts;

}  // namespace

TEST(SnakeScore, MatchesThePaperFormula) {
  EXPECT_DOUBLE_EQ(SnakeScore(3, 0, 0), 3.0);                // unvisited: deg / 1
  EXPECT_DOUBLE_EQ(SnakeScore(3, 1, 0), 3.0 / (3.0 + 1.0));  // D_v = deg, D_f = 1
  EXPECT_DOUBLE_EQ(SnakeScore(3, 2, 1), 3.0 / (6.0 + 4.0));  // D_v = 2 deg, D_f = 2 * 2
  EXPECT_DOUBLE_EQ(SnakeScore(1, 1, 3), 1.0 / (2.0 + 8.0));
  EXPECT_LT(SnakeScore(1, 1, 0), 1.0);  // any visited node scores below every unvisited one
}

TEST(SnakeWalk, FollowsHandComputedScores) {
  // deg: 0 -> 2, 1 -> 2, 2 -> 1.
  const MotionGraph g =
      MakeGraph(3, {{0, 1, 1.0}, {0, 2, 2.0}, {1, 0, 1.0}, {1, 2, 0.5}, {2, 0, 1.0}});
  const PatternSet patterns = EqualPatterns(3, 10);
  WalkSettings settings;
  settings.start_pattern = 0;
  Result<Walk> walk = SnakeWalk(g, patterns, settings, 60, {}, {});
  ASSERT_TRUE(walk.ok()) << walk.error().message;
  // 0 (M0=1) -> 1 (unvisited 2 beats unvisited 1) -> 2 (unvisited 1 beats visited 2/3)
  // -> 0 (only edge, visited: F2=1) -> 1 (2/(2+1) beats 1/(1*2+2)) ; F0=1
  // -> tie 2/(2*2+2*2) = 1/(1*2+1*2) = 0.25 between 0 and 2: cheaper W(1,2) wins; F1=1.
  EXPECT_EQ(walk->patterns, (std::vector<int>{0, 1, 2, 0, 1, 2}));
  EXPECT_EQ(walk->visits, (std::vector<int>{2, 2, 2}));
  EXPECT_EQ(walk->failures, (std::vector<int>{1, 1, 1}));
}

TEST(SnakeWalk, CoversCompleteGraphInPMinusOneSteps) {
  const int n = 9;
  std::vector<GraphEdge> edges;
  std::mt19937 rng(5);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v)
      edges.push_back({u, v, std::uniform_real_distribution<double>(0, 1)(rng)});
  }
  const MotionGraph g = MakeGraph(n, edges);
  const PatternSet patterns = EqualPatterns(n, 4);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    WalkSettings settings;
    settings.seed = seed;
    Result<Walk> walk = SnakeWalk(g, patterns, settings, n * 4, {}, {});
    ASSERT_TRUE(walk.ok());
    ASSERT_EQ(walk->patterns.size(), static_cast<size_t>(n));
    EXPECT_EQ(std::set<int>(walk->patterns.begin(), walk->patterns.end()).size(),
              static_cast<size_t>(n));
  }
}

TEST(SnakeWalk, NeverStuckOnStronglyConnectedGraphs) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    GraphSettings graph_settings;
    graph_settings.max_degree = 2 + static_cast<int>(seed % 4);
    Result<MotionGraph> g =
        BuildMotionGraphFromCosts(RandomCosts(20, seed), graph_settings, {}, {});
    ASSERT_TRUE(g.ok());
    const PatternSet patterns = EqualPatterns(20, 3);
    WalkSettings settings;
    settings.seed = seed;
    settings.tie_break = seed % 2 ? TieBreak::kCheapest : TieBreak::kSeededRandom;
    Result<Walk> walk = SnakeWalk(*g, patterns, settings, 3 * 5000, {}, {});
    ASSERT_TRUE(walk.ok());
    ASSERT_EQ(walk->patterns.size(), 5000u);
    for (size_t i = 1; i < walk->patterns.size(); ++i) {
      ASSERT_TRUE(g->HasEdge(walk->patterns[i - 1], walk->patterns[i]));
    }
    EXPECT_EQ(std::set<int>(walk->patterns.begin(), walk->patterns.end()).size(), 20u);
  }
}

TEST(SnakeWalk, SeededStartIsDeterministic) {
  Result<MotionGraph> g = BuildMotionGraphFromCosts(RandomCosts(12, 2), {}, {}, {});
  const PatternSet patterns = EqualPatterns(12, 5);
  WalkSettings settings;
  settings.seed = 42;
  Result<Walk> a = SnakeWalk(*g, patterns, settings, 500, {}, {});
  Result<Walk> b = SnakeWalk(*g, patterns, settings, 500, {}, {});
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->patterns, b->patterns);
  std::set<int> starts;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    settings.seed = seed;
    starts.insert(SnakeWalk(*g, patterns, settings, 5, {}, {})->patterns.front());
  }
  EXPECT_GT(starts.size(), 3u);
}

TEST(SnakeWalk, EntryFramesSetTheWalkLength) {
  Result<MotionGraph> g = BuildMotionGraphFromCosts(RandomCosts(5, 2), {}, {}, {});
  const PatternSet patterns = EqualPatterns(5, 10);
  Result<Walk> walk = SnakeWalk(*g, patterns, {}, 100, std::vector<int>(20, 5), {});
  ASSERT_TRUE(walk.ok());
  EXPECT_EQ(walk->patterns.size(), 20u);
}

TEST(SnakeWalk, ReachesPinsAtTheirPositions) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    GraphSettings graph_settings;
    graph_settings.max_degree = 3;
    Result<MotionGraph> g =
        BuildMotionGraphFromCosts(RandomCosts(15, seed), graph_settings, {}, {});
    ASSERT_TRUE(g.ok());
    const PatternSet patterns = EqualPatterns(15, 10);
    WalkSettings settings;
    settings.start_pattern = 3;
    settings.pins = {{45, 7}, {8, 11}, {30, 11}};
    settings.end_pattern = 5;
    Result<Walk> walk = SnakeWalk(*g, patterns, settings, 600, {}, {});
    ASSERT_TRUE(walk.ok()) << walk.error().message;
    EXPECT_EQ(walk->patterns[0], 3);
    EXPECT_EQ(walk->patterns[8], 11);
    EXPECT_EQ(walk->patterns[30], 11);
    EXPECT_EQ(walk->patterns[45], 7);
    EXPECT_EQ(walk->patterns.back(), 5);
    for (size_t i = 1; i < walk->patterns.size(); ++i) {
      ASSERT_TRUE(g->HasEdge(walk->patterns[i - 1], walk->patterns[i]));
    }
  }
}

TEST(SnakeWalk, RejectsUnknownOrExcludedPatterns) {
  MotionGraph g = MakeGraph(3, {{0, 1, 1.0}, {1, 2, 1.0}, {2, 0, 1.0}});
  const PatternSet patterns = EqualPatterns(3, 10);
  WalkSettings settings;
  settings.start_pattern = 7;
  EXPECT_EQ(SnakeWalk(g, patterns, settings, 50, {}, {}).error().message,
            "start pattern 7 does not exist (patterns are 0-2)");
  g.excluded[1] = true;
  settings.start_pattern = 1;
  EXPECT_EQ(SnakeWalk(g, patterns, settings, 50, {}, {}).error().message,
            "start pattern 1 is excluded");
  settings.start_pattern.reset();
  settings.end_pattern = -1;
  EXPECT_EQ(SnakeWalk(g, patterns, settings, 50, {}, {}).error().message,
            "last pattern -1 does not exist (patterns are 0-2)");
  EXPECT_EQ(SnakeWalk(g, patterns, {}, 0, {}, {}).error().message,
            "the output must have at least 1 frame");
}

TEST(SnakeWalk, RejectsUnreachablePins) {
  const MotionGraph g = MakeGraph(3, {{0, 1, 1.0}, {1, 2, 1.0}, {2, 0, 1.0}});  // a 3-cycle
  WalkSettings settings;
  settings.start_pattern = 0;
  settings.pins = {{4, 0}};
  EXPECT_EQ(SnakeWalk(g, EqualPatterns(3, 10), settings, 100, {}, {}).error().message,
            "pattern 0 cannot be at walk position 4 after pattern 0 at position 0");
  settings.pins = {{6, 0}};
  Result<Walk> walk = SnakeWalk(g, EqualPatterns(3, 10), settings, 100, {}, {});
  ASSERT_TRUE(walk.ok());
  EXPECT_EQ(walk->patterns[6], 0);
}

TEST(SnakeWalk, ReportsDeadEnds) {
  const MotionGraph g = MakeGraph(3, {{0, 1, 1.0}, {1, 2, 1.0}});
  WalkSettings settings;
  settings.start_pattern = 0;
  EXPECT_EQ(SnakeWalk(g, EqualPatterns(3, 10), settings, 100, {}, {}).error().message,
            "pattern 2 has no outgoing edge; the motion graph is not strongly connected");
}

// Two million pins are checked for duplicates by sorting: a pairwise check (2e12 comparisons)
// would not finish within the test timeout.
TEST(WalkSettings, FindsADuplicateAmongTwoMillionPins) {
  WalkSettings settings;
  constexpr int kPins = 2000000;
  settings.pins.reserve(kPins + 1);
  for (int i = 0; i < kPins; ++i) settings.pins.push_back({kPins - i, i % 3});
  EXPECT_TRUE(settings.Validate().ok());
  settings.pins.push_back({1234567, 0});
  EXPECT_EQ(settings.Validate().error().message, "two pins at walk position 1234567");
  settings.pins.push_back({-5, 0});
  EXPECT_EQ(settings.Validate().error().message, "a walk pin position cannot be negative");
}

// A pin no walk of the output's length can reach is refused before anything is sized by its
// position (it used to allocate about 27 bytes per position: 54 GB here, std::bad_alloc).
TEST(SnakeWalk, RefusesAPinBeyondTheOutputBeforeSizingAnything) {
  const MotionGraph g = MakeGraph(3, {{0, 1, 1.0}, {1, 2, 1.0}, {2, 0, 1.0}});
  WalkSettings settings;
  settings.start_pattern = 0;
  settings.pins = {{2000000000, 1}};
  EXPECT_EQ(SnakeWalk(g, EqualPatterns(3, 10), settings, 100, {}, {}).error().message,
            "walk pin at position 2000000000 lies beyond the output: 100 frames hold at most 100 "
            "patterns");
}

// The reachable sets of a far pin repeat with the graph's cycles: on a 3-cycle a pin three million
// entries away is reachable exactly at multiples of 3 from its start, as a near one is.
TEST(SnakeWalk, AFarPinFollowsTheGraphsCycle) {
  const MotionGraph g = MakeGraph(3, {{0, 1, 1.0}, {1, 2, 1.0}, {2, 0, 1.0}});
  const PatternSet patterns = EqualPatterns(3, 1);
  WalkSettings settings;
  settings.start_pattern = 0;
  settings.pins = {{3000001, 0}};
  EXPECT_EQ(SnakeWalk(g, patterns, settings, 3000010, {}, {}).error().message,
            "pattern 0 cannot be at walk position 3000001 after pattern 0 at position 0");
  settings.pins = {{3000000, 0}, {3000002, 2}};
  Result<Walk> walk = SnakeWalk(g, patterns, settings, 3000010, {}, {});
  ASSERT_TRUE(walk.ok()) << walk.error().message;
  EXPECT_EQ(walk->patterns[3000000], 0);
  EXPECT_EQ(walk->patterns[3000002], 2);
}

}  // namespace choros

namespace choros {
namespace {

// Patterns of the given lengths, consecutive in one take.
PatternSet PatternsOfLengths(const std::vector<int>& lengths) {
  std::vector<int> boundaries{0};
  for (int length : lengths) boundaries.push_back(boundaries.back() + length);
  return BuildPatternSet({testing::ArmClip(boundaries.back(), testing::kRootRotationYxz)},
                         {boundaries})
      .value();
}

// Brute force over (frames covered, last pattern, patterns played so far): the most distinct
// patterns any closed walk from `start` plays, per length r <= limit (-1: no closed walk).
// Patterns <= 10.
std::vector<int> MostPatternsPerLoopLength(const MotionGraph& g, const PatternSet& patterns,
                                           int start, int limit) {
  const int n = g.node_count;
  const size_t masks = size_t{1} << n;
  std::vector<std::vector<std::vector<char>>> reach(
      static_cast<size_t>(limit) + 1,
      std::vector<std::vector<char>>(static_cast<size_t>(n), std::vector<char>(masks, 0)));
  if (patterns.FramesOf(start) <= limit) reach[patterns.FramesOf(start)][start][1u << start] = 1;
  std::vector<int> most(static_cast<size_t>(limit) + 1, -1);
  for (int r = 1; r <= limit; ++r) {
    for (int v = 0; v < n; ++v) {
      for (size_t mask = 0; mask < masks; ++mask) {
        if (!reach[r][v][mask]) continue;
        for (int e : g.out[v]) {
          const int w = g.edges[e].to;
          if (w == start) most[r] = std::max(most[r], std::popcount(mask));
          const int next = r + patterns.FramesOf(w);
          if (next <= limit) reach[next][w][mask | (size_t{1} << w)] = 1;
        }
      }
    }
  }
  return most;
}

int MedianPatternFrames(const PatternSet& patterns) {
  std::vector<int> lengths;
  for (int p = 0; p < patterns.size(); ++p) lengths.push_back(patterns.FramesOf(p));
  std::sort(lengths.begin(), lengths.end());
  return lengths[lengths.size() / 2];
}

}  // namespace

TEST(SnakeWalkLoop, ClosesThroughAnEdgeAtALengthNearTheAskedOne) {
  const std::vector<int> lengths{9, 10, 11, 10, 12, 8, 10, 11};
  const PatternSet patterns = PatternsOfLengths(lengths);
  const int half_pattern = MedianPatternFrames(patterns) / 2;
  int exact = 0, rounded = 0, moved_for_patterns = 0, best_of_all = 0, searched = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    GraphSettings graph_settings;
    graph_settings.max_degree = 2;
    Result<MotionGraph> g = BuildMotionGraphFromCosts(RandomCosts(8, seed), graph_settings, {}, {});
    ASSERT_TRUE(g.ok());
    for (int frames : {7, 19, 37, 100, 333, 1001}) {
      WalkSettings settings;
      settings.start_pattern = static_cast<int>(seed % 8);
      settings.loop = true;
      SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(frames) + " frames");
      Result<Walk> walk = SnakeWalk(*g, patterns, settings, frames, {}, {});
      ASSERT_TRUE(walk.ok()) << walk.error().message;
      long long total = 0;
      for (int p : walk->patterns) total += patterns.FramesOf(p);
      EXPECT_EQ(walk->frames, total);
      EXPECT_EQ(walk->patterns.front(), *settings.start_pattern);
      for (size_t i = 1; i < walk->patterns.size(); ++i) {
        ASSERT_TRUE(g->HasEdge(walk->patterns[i - 1], walk->patterns[i]));
      }
      EXPECT_TRUE(g->HasEdge(walk->patterns.back(), walk->patterns.front()));  // the wrap
      const std::vector<char> closed =
          testing::ClosedLoopLengths(*g, patterns, *settings.start_pattern, 2 * frames + 200);
      // The nearest length any closed walk has (the longer on a tie), by brute force.
      int nearest = -1;
      for (int r = 1; r < static_cast<int>(closed.size()); ++r) {
        if (closed[static_cast<size_t>(r)] &&
            (nearest < 0 || std::abs(r - frames) <= std::abs(nearest - frames))) {
          nearest = r;
        }
      }
      const int window = std::max(half_pattern, std::abs(nearest - frames));
      ASSERT_TRUE(closed[static_cast<size_t>(walk->frames)]);
      EXPECT_LE(std::abs(walk->frames - frames), window);
      const LoopLengthChoice& choice = walk->loop_choice;
      if (choice.lengths_tried == 0) {
        // Beyond the searched horizon (4 x the longest pattern x the patterns): the graph is
        // taken to be flexible enough there, and the asked length is met.
        EXPECT_GT(frames, 4 * 12 * 8);
        if (closed[static_cast<size_t>(frames)]) {
          EXPECT_EQ(walk->frames, frames);
          ++exact;
        }
        continue;
      }
      EXPECT_EQ(choice.asked_frames, frames);
      EXPECT_EQ(choice.nearest_frames, nearest);
      EXPECT_EQ(choice.window_frames, window);
      const int distinct =
          static_cast<int>(std::set<int>(walk->patterns.begin(), walk->patterns.end()).size());
      EXPECT_EQ(choice.chosen_patterns, distinct);
      EXPECT_GE(choice.chosen_patterns, choice.nearest_patterns);  // never fewer than the nearest
      if (walk->frames == nearest) {
        EXPECT_EQ(choice.chosen_patterns, choice.nearest_patterns);
        ++(closed[static_cast<size_t>(frames)] ? exact : rounded);
      } else {
        EXPECT_GT(choice.chosen_patterns, choice.nearest_patterns);  // moved only to play more
        ++moved_for_patterns;
      }
      if (frames <= 100) {
        // Against every closed walk within the window: how close the snake's choice comes.
        const std::vector<int> most =
            MostPatternsPerLoopLength(*g, patterns, *settings.start_pattern, frames + window);
        int best = 0;
        for (int r = std::max(1, frames - window); r <= frames + window; ++r) {
          best = std::max(best, most[static_cast<size_t>(r)]);
        }
        EXPECT_GE(most[static_cast<size_t>(walk->frames)], distinct);
        best_of_all += distinct == best ? 1 : 0;
        ++searched;
      }
    }
  }
  std::printf(
      "loops: %d at the asked length, %d at the nearest, %d moved to play more patterns; "
      "%d of %d short loops play as many patterns as the best closed walk in the window\n",
      exact, rounded, moved_for_patterns, best_of_all, searched);
  EXPECT_GT(exact, 10);
  EXPECT_GT(rounded, 5);  // 7 frames is shorter than any pattern
  EXPECT_GT(moved_for_patterns, 0);
  EXPECT_GE(best_of_all, searched * 3 / 4);
}

// The sample dance's case in small: from pattern 0 (12 frames) with three 10-frame patterns, 48
// frames close only as 0 0 0 0 (one pattern); 52 = 12 + 4 x 10 plays all four, 4 frames away
// (within half a median pattern, 5), 44 = 2 x 12 + 2 x 10 three and 46 = 3 x 12 + 10 two.
TEST(SnakeWalkLoop, PrefersANearbyLengthThatPlaysMorePatterns) {
  std::vector<GraphEdge> edges;
  for (int u = 0; u < 4; ++u) {
    for (int v = 0; v < 4; ++v) edges.push_back({u, v, 1.0 + 0.1 * u + 0.01 * v});
  }
  const MotionGraph g = MakeGraph(4, edges);
  const PatternSet patterns = PatternsOfLengths({12, 10, 10, 10});
  WalkSettings settings;
  settings.start_pattern = 0;
  settings.loop = true;
  Result<Walk> walk = SnakeWalk(g, patterns, settings, 48, {}, {});
  ASSERT_TRUE(walk.ok()) << walk.error().message;
  EXPECT_EQ(walk->frames, 52);
  EXPECT_EQ(std::set<int>(walk->patterns.begin(), walk->patterns.end()).size(), 4u);
  EXPECT_TRUE(g.HasEdge(walk->patterns.back(), 0));
  const LoopLengthChoice& choice = walk->loop_choice;
  EXPECT_EQ(choice.nearest_frames, 48);
  EXPECT_EQ(choice.nearest_patterns, 1);
  EXPECT_EQ(choice.chosen_patterns, 4);
  EXPECT_EQ(choice.window_frames, 5);
  EXPECT_EQ(choice.Reason(walk->frames),
            "of the 4 lengths closed walks have within 5 frames (half a median pattern) of the "
            "asked one, it plays the most patterns: 4, against 1 at 48 frames");
  // Seeded: the same settings give the same loop.
  Result<Walk> again = SnakeWalk(g, patterns, settings, 48, {}, {});
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->patterns, walk->patterns);
}

TEST(SnakeWalkLoop, EqualPatternsRoundToWholePeriods) {
  const MotionGraph g = MakeGraph(3, {{0, 1, 1.0}, {1, 2, 1.0}, {2, 0, 1.0}, {1, 0, 2.0}});
  WalkSettings settings;
  settings.start_pattern = 0;
  settings.loop = true;
  // Closed walks from 0 last 20 (0 1), 30 (0 1 2) and any sum of those: 20, 30, 40, 50, ...
  for (const auto& [asked, got] : std::vector<std::pair<int, int>>{
           {10, 20}, {24, 20}, {25, 30}, {31, 30}, {200, 200}, {205, 210}, {4999, 5000}}) {
    Result<Walk> walk = SnakeWalk(g, EqualPatterns(3, 10), settings, asked, {}, {});
    ASSERT_TRUE(walk.ok()) << walk.error().message;
    EXPECT_EQ(walk->frames, got) << asked;
    EXPECT_TRUE(g.HasEdge(walk->patterns.back(), 0));
  }
}

TEST(SnakeWalkLoop, RefusesWhatCannotLoop) {
  const MotionGraph g = MakeGraph(3, {{0, 1, 1.0}, {1, 2, 1.0}, {2, 1, 1.0}});
  WalkSettings settings;
  settings.start_pattern = 0;
  settings.loop = true;
  EXPECT_EQ(SnakeWalk(g, EqualPatterns(3, 10), settings, 100, {}, {}).error().message,
            "no edge leads back to the start pattern 0; a loop cannot close there");
  settings.start_pattern = 1;
  settings.end_pattern = 2;
  EXPECT_EQ(SnakeWalk(g, EqualPatterns(3, 10), settings, 100, {}, {}).error().message,
            "a loop ends where it starts; it cannot also pin the last pattern");
  settings.end_pattern.reset();
  EXPECT_EQ(SnakeWalk(g, EqualPatterns(3, 10), settings, 100, {12, 12}, {}).error().message,
            "a loop keeps its patterns' own lengths; it cannot be beat-synced");
}

}  // namespace choros
