#include "core/graph/cheapest_edges.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include "core/graph/motion_graph.h"
#include "core/graph/scc.h"
#include "tests/support/arm_clip.h"

namespace choros {
namespace {

// The construction as it was written before CheapestEdges: every candidate pair in one vector,
// stably sorted on (W, u, v), then the capped pass, the shortest good prefix and the fallback,
// each scanning the sorted pairs. The reference the row-by-row construction must equal.
struct ReferenceGraph {
  std::vector<GraphEdge> edges;
  std::vector<EdgeRef> relaxed;
  bool strongly_connected = false;
};

ReferenceGraph BuildReference(const Eigen::MatrixXd& costs, const GraphSettings& settings,
                              const GraphEdits& edits) {
  const int n = static_cast<int>(costs.rows());
  std::vector<bool> excluded(static_cast<size_t>(n), false);
  for (int x : edits.excluded_patterns) excluded[static_cast<size_t>(x)] = true;
  std::vector<bool> active(static_cast<size_t>(n));
  for (int u = 0; u < n; ++u) active[static_cast<size_t>(u)] = !excluded[static_cast<size_t>(u)];
  std::vector<bool> forbidden(static_cast<size_t>(n) * n, false);
  for (const EdgeRef& e : edits.removed_edges)
    forbidden[static_cast<size_t>(e.from) * n + e.to] = true;
  std::vector<EdgeRef> user_edges;
  for (const EdgeRef& e : edits.added_edges) {
    if (std::find(user_edges.begin(), user_edges.end(), e) == user_edges.end()) {
      user_edges.push_back(e);
    }
    forbidden[static_cast<size_t>(e.from) * n + e.to] = true;
  }
  std::vector<EdgeRef> pairs;
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      if (excluded[static_cast<size_t>(u)] || excluded[static_cast<size_t>(v)] ||
          forbidden[static_cast<size_t>(u) * n + v]) {
        continue;
      }
      pairs.push_back({u, v});
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(), [&](const EdgeRef& a, const EdgeRef& b) {
    return std::make_tuple(costs(a.from, a.to), a.from, a.to) <
           std::make_tuple(costs(b.from, b.to), b.from, b.to);
  });
  struct Degrees {
    std::vector<int> out, in;
    std::vector<std::vector<int>> adjacency;
    explicit Degrees(int size) : out(size, 0), in(size, 0), adjacency(size) {}
    void Add(const EdgeRef& e) {
      ++out[static_cast<size_t>(e.from)];
      ++in[static_cast<size_t>(e.to)];
      adjacency[static_cast<size_t>(e.from)].push_back(e.to);
    }
  };
  const auto connected = [&](const Degrees& d) {
    return ComponentCount(StronglyConnectedComponents(d.adjacency, active)) == 1;
  };
  Degrees base(n);
  for (const EdgeRef& e : user_edges) base.Add(e);
  std::vector<EdgeRef> accepted;
  std::vector<bool> taken(pairs.size(), false);
  for (size_t i = 0; i < pairs.size(); ++i) {
    if (base.out[static_cast<size_t>(pairs[i].from)] >= settings.max_degree ||
        base.in[static_cast<size_t>(pairs[i].to)] >= settings.max_degree) {
      continue;
    }
    base.Add(pairs[i]);
    accepted.push_back(pairs[i]);
    taken[i] = true;
  }
  const auto prefix_ok = [&](size_t length) {
    Degrees d(n);
    for (const EdgeRef& e : user_edges) d.Add(e);
    for (size_t i = 0; i < length; ++i) d.Add(accepted[i]);
    for (int u = 0; u < n; ++u) {
      if (active[static_cast<size_t>(u)] &&
          d.out[static_cast<size_t>(u)] < settings.min_out_degree) {
        return false;
      }
    }
    return connected(d);
  };
  size_t keep = accepted.size();
  if (prefix_ok(accepted.size())) {
    size_t lo = 0;  // prefix_ok(keep) holds; prefixes only gain edges, so it is monotone
    while (lo < keep) {
      const size_t mid = lo + (keep - lo) / 2;
      if (prefix_ok(mid)) {
        keep = mid;
      } else {
        lo = mid + 1;
      }
    }
  }
  ReferenceGraph out;
  Degrees graph(n);
  for (const EdgeRef& e : user_edges) {
    graph.Add(e);
    out.edges.push_back({e.from, e.to, costs(e.from, e.to), EdgeOrigin::kUser});
  }
  for (size_t i = 0; i < keep; ++i) {
    graph.Add(accepted[i]);
    out.edges.push_back({accepted[i].from, accepted[i].to, costs(accepted[i].from, accepted[i].to),
                         EdgeOrigin::kAutomatic});
  }
  if (keep == accepted.size()) {
    const auto relax = [&](size_t i) {
      graph.Add(pairs[i]);
      out.edges.push_back(
          {pairs[i].from, pairs[i].to, costs(pairs[i].from, pairs[i].to), EdgeOrigin::kRelaxed});
      out.relaxed.push_back(pairs[i]);
      taken[i] = true;
    };
    std::vector<int> comp = StronglyConnectedComponents(graph.adjacency, active);
    int count = ComponentCount(comp);
    for (size_t i = 0; i < pairs.size() && count > 1; ++i) {
      if (taken[i] ||
          comp[static_cast<size_t>(pairs[i].from)] == comp[static_cast<size_t>(pairs[i].to)]) {
        continue;
      }
      relax(i);
      comp = StronglyConnectedComponents(graph.adjacency, active);
      count = ComponentCount(comp);
    }
    for (size_t i = 0; i < pairs.size(); ++i) {
      if (taken[i] || graph.out[static_cast<size_t>(pairs[i].from)] >= settings.min_out_degree) {
        continue;
      }
      relax(i);
    }
  }
  out.strongly_connected = connected(graph);
  return out;
}

// Same edges (ends, cost, origin) in the same order, same relaxed edges and connectivity.
void ExpectSameGraph(const MotionGraph& graph, const ReferenceGraph& reference) {
  ASSERT_EQ(graph.edges.size(), reference.edges.size());
  for (size_t i = 0; i < graph.edges.size(); ++i) {
    EXPECT_EQ(graph.edges[i].from, reference.edges[i].from) << "edge " << i;
    EXPECT_EQ(graph.edges[i].to, reference.edges[i].to) << "edge " << i;
    EXPECT_EQ(graph.edges[i].cost, reference.edges[i].cost) << "edge " << i;
    EXPECT_EQ(graph.edges[i].origin, reference.edges[i].origin) << "edge " << i;
  }
  EXPECT_EQ(graph.relaxed_edges, reference.relaxed);
  EXPECT_EQ(graph.strongly_connected, reference.strongly_connected);
}

// Integer costs in [0, levels): many exact ties, so the (u, v) tie-break decides.
Eigen::MatrixXd TiedCosts(int n, int levels, std::mt19937& rng) {
  Eigen::MatrixXd costs(n, n);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) costs(u, v) = static_cast<double>(rng() % levels);
  }
  return costs;
}

// Random settings and edits for an n-node graph.
void RandomCase(int n, std::mt19937& rng, GraphSettings& settings, GraphEdits& edits) {
  settings.max_degree = 1 + static_cast<int>(rng() % 4);
  settings.min_out_degree =
      1 + static_cast<int>(rng() % static_cast<unsigned>(settings.max_degree));
  for (int u = 0; u < n; ++u) {
    if (n > 4 && rng() % 8 == 0) edits.excluded_patterns.push_back(u);
  }
  const auto excluded = [&](int u) {
    return std::find(edits.excluded_patterns.begin(), edits.excluded_patterns.end(), u) !=
           edits.excluded_patterns.end();
  };
  const int edit_count = static_cast<int>(rng() % 5);
  for (int e = 0; e < edit_count; ++e) {
    const EdgeRef edge{static_cast<int>(rng() % static_cast<unsigned>(n)),
                       static_cast<int>(rng() % static_cast<unsigned>(n))};
    if (excluded(edge.from) || excluded(edge.to)) continue;
    (rng() % 2 == 0 ? edits.added_edges : edits.removed_edges).push_back(edge);
  }
}

}  // namespace

TEST(CheapestEdges, HandsOutEveryCandidateInTheOrderOfTheFullSort) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 30);
    const Eigen::MatrixXd costs = TiedCosts(n, 1 + static_cast<int>(rng() % 5), rng);
    std::vector<bool> active(static_cast<size_t>(n));
    std::vector<std::vector<int>> forbidden(static_cast<size_t>(n));
    for (int u = 0; u < n; ++u) {
      active[static_cast<size_t>(u)] = rng() % 6 != 0;
      for (int v = 0; v < n; ++v) {
        if (rng() % 7 == 0) forbidden[static_cast<size_t>(u)].push_back(v);
      }
    }
    std::vector<CandidateEdge> expected;
    for (int u = 0; u < n; ++u) {
      for (int v = 0; v < n; ++v) {
        const std::vector<int>& f = forbidden[static_cast<size_t>(u)];
        if (active[static_cast<size_t>(u)] && active[static_cast<size_t>(v)] &&
            !std::binary_search(f.begin(), f.end(), v)) {
          expected.push_back({costs(u, v), u, v});
        }
      }
    }
    std::sort(expected.begin(), expected.end(), CheaperEdge);
    const MatrixCostRows rows(costs);
    // A chunk of 1 refills after every candidate: the refills' "after" bound is exercised.
    CheapestEdges order(rows, active, forbidden, 1 + static_cast<int>(rng() % 3), {});
    std::vector<CandidateEdge> got;
    CandidateEdge e;
    while (order.Next(e)) got.push_back(e);
    ASSERT_EQ(got.size(), expected.size()) << "trial " << trial;
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(std::tie(got[i].cost, got[i].from, got[i].to),
                std::tie(expected[i].cost, expected[i].from, expected[i].to))
          << "trial " << trial << " candidate " << i;
    }
    EXPECT_TRUE(order.finite());
  }
}

TEST(CheapestEdges, DroppedSourcesAndClosedTargetsGiveNoMore) {
  std::mt19937 rng(9);
  const int n = 12;
  const Eigen::MatrixXd costs = TiedCosts(n, 3, rng);
  const std::vector<bool> active(static_cast<size_t>(n), true);
  const MatrixCostRows rows(costs);
  CheapestEdges order(rows, active, {}, 2, {});
  std::vector<int> from_count(static_cast<size_t>(n), 0), to_count(static_cast<size_t>(n), 0);
  CandidateEdge last{-1.0, -1, -1};
  CandidateEdge e;
  while (order.Next(e)) {
    EXPECT_LT(from_count[static_cast<size_t>(e.from)], 3);
    EXPECT_LT(to_count[static_cast<size_t>(e.to)], 2);
    if (last.from >= 0) {
      EXPECT_TRUE(CheaperEdge(last, e));
    }
    last = e;
    if (++from_count[static_cast<size_t>(e.from)] == 3) order.Drop(e.from);
    if (++to_count[static_cast<size_t>(e.to)] == 2) order.CloseTarget(e.to);
  }
  for (int v = 0; v < n; ++v) {
    EXPECT_EQ(to_count[static_cast<size_t>(v)], 2) << v;  // 12 x 3 offers > 12 x 2 slots
  }
}

TEST(CheapestEdges, ReportsCostsThatAreNotFinite) {
  Eigen::MatrixXd costs = Eigen::MatrixXd::Ones(3, 3);
  costs(1, 2) = std::numeric_limits<double>::infinity();
  const std::vector<bool> active(3, true);
  const MatrixCostRows rows(costs);
  const CheapestEdges order(rows, active, {}, 4, {});
  EXPECT_FALSE(order.finite());
}

TEST(CheapestEdges, StopsWhenCancelled) {
  const Eigen::MatrixXd costs = Eigen::MatrixXd::Ones(4, 4);
  const std::vector<bool> active(4, true);
  const MatrixCostRows rows(costs);
  std::atomic<bool> cancel{true};
  CheapestEdges order(rows, active, {}, 4, TaskContext(&cancel, {}));
  EXPECT_TRUE(order.cancelled());
  CandidateEdge e;
  EXPECT_FALSE(order.Next(e));
}

// The row-by-row construction against the full sort on small and medium graphs with many ties,
// small caps (so the capped-out fallback runs), excluded patterns and user edits.
TEST(MotionGraph, SameGraphAsSortingAllPairs) {
  std::mt19937 rng(21);
  int with_relaxed = 0, without_relaxed = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n =
        trial < 290 ? 2 + static_cast<int>(rng() % 40) : 100 + static_cast<int>(rng() % 100);
    const Eigen::MatrixXd costs = TiedCosts(n, 1 + static_cast<int>(rng() % 8), rng);
    GraphSettings settings;
    GraphEdits edits;
    RandomCase(n, rng, settings, edits);
    Result<MotionGraph> graph = BuildMotionGraphFromCosts(costs, settings, edits, {});
    if (!graph.ok()) continue;  // e.g. all but one pattern excluded
    ExpectSameGraph(*graph, BuildReference(costs, settings, edits));
    (graph->relaxed_edges.empty() ? without_relaxed : with_relaxed) += 1;
  }
  EXPECT_GT(with_relaxed, 20);
  EXPECT_GT(without_relaxed, 20);
}

// Identical copies of one take: every transition cost comes in exact ties across the copies, the
// case of many takes of one dance (and of the many-take benchmark).
TEST(MotionGraph, SameGraphAsSortingAllPairsOnCopiesOfATake) {
  const int frames = 120;
  Clip clip = testing::ArmClip(frames);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-2.0, 2.0);
  for (int f = 0; f < frames; ++f) {
    clip.values(f, 4) = 5.0 * f;
    clip.values(f, 6) = 40.0 * std::sin(0.3 * f) + jitter(rng);
    clip.values(f, 7) = 20.0 * std::cos(0.2 * f);
  }
  std::vector<Clip> takes(30, clip);
  takes[7].values(0, 6) += 1.0;  // one copy a little different
  const std::vector<std::vector<int>> boundaries(takes.size(), {0, 12, 30, 41, 60, 75, 90, 120});
  Result<PatternSet> patterns = BuildPatternSet(takes, boundaries);
  ASSERT_TRUE(patterns.ok()) << patterns.error().message;
  for (const bool heading_invariant : {false, true}) {
    for (const int max_degree : {1, 2, 10}) {
      GraphSettings settings;
      settings.max_degree = max_degree;
      settings.heading_invariant = heading_invariant;
      GraphEdits edits;
      edits.excluded_patterns = {3, 100};
      edits.added_edges = {{5, 9}};
      edits.removed_edges = {{0, 1}};
      Result<MotionGraph> graph = BuildMotionGraph(*patterns, settings, edits, {});
      ASSERT_TRUE(graph.ok()) << graph.error().message;
      ExpectSameGraph(*graph,
                      BuildReference(TransitionCosts(*patterns, settings), settings, edits));
    }
  }
}

// Many identical copies (the many-take benchmark's case at a smaller scale): each pattern's copies
// are one group of the k-d tree, every cost is tied 150 ways, and the capped pass closes whole
// groups of targets; the graph must still be the full sort's.
TEST(MotionGraph, SameGraphAsSortingAllPairsOnManyIdenticalCopies) {
  const int frames = 90;
  Clip clip = testing::ArmClip(frames);
  for (int f = 0; f < frames; ++f) {
    clip.values(f, 4) = 3.0 * f;
    clip.values(f, 6) = 35.0 * std::sin(0.25 * f);
    clip.values(f, 7) = 25.0 * std::cos(0.4 * f);
  }
  const std::vector<Clip> takes(150, clip);
  const std::vector<std::vector<int>> boundaries(takes.size(), {0, 15, 33, 50, 71, 90});
  Result<PatternSet> patterns = BuildPatternSet(takes, boundaries);
  ASSERT_TRUE(patterns.ok()) << patterns.error().message;
  ASSERT_EQ(patterns->size(), 750);
  for (const int max_degree : {3, 10}) {
    GraphSettings settings;
    settings.max_degree = max_degree;
    settings.min_out_degree = 2;
    GraphEdits edits;
    edits.excluded_patterns = {4, 404};
    edits.removed_edges = {{0, 1}, {7, 6}};
    Result<MotionGraph> graph = BuildMotionGraph(*patterns, settings, edits, {});
    ASSERT_TRUE(graph.ok()) << graph.error().message;
    ExpectSameGraph(*graph, BuildReference(TransitionCosts(*patterns, settings), settings, edits));
  }
}

}  // namespace choros
