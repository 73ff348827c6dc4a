#include "core/graph/motion_graph.h"

#include <gtest/gtest.h>

#include "core/graph/scc.h"
#include "tests/support/random_costs.h"

namespace choros {
namespace {

using testing::RandomCosts;

bool IsStronglyConnected(const MotionGraph& g) {
  std::vector<bool> active(g.node_count);
  for (int u = 0; u < g.node_count; ++u) active[u] = !g.excluded[u];
  return ComponentCount(StronglyConnectedComponents(g.Adjacency(), active)) == 1;
}

std::vector<std::pair<int, int>> EdgeList(const MotionGraph& g) {
  std::vector<std::pair<int, int>> list;
  for (const GraphEdge& e : g.edges) list.emplace_back(e.from, e.to);
  return list;
}

}  // namespace

TEST(StronglyConnectedComponents, FindsCyclesAndSingletons) {
  // 0 <-> 1, 1 -> 2, 2 -> 3 -> 2, 4 alone.
  const std::vector<std::vector<int>> adjacency{{1}, {0, 2}, {3}, {2}, {}};
  const std::vector<int> c = StronglyConnectedComponents(adjacency);
  EXPECT_EQ(ComponentCount(c), 3);
  EXPECT_EQ(c[0], c[1]);
  EXPECT_EQ(c[2], c[3]);
  EXPECT_NE(c[0], c[2]);
  EXPECT_NE(c[4], c[0]);
  EXPECT_NE(c[4], c[2]);
  const std::vector<int> without =
      StronglyConnectedComponents(adjacency, {true, true, false, true, false});
  EXPECT_EQ(without[2], -1);
  EXPECT_EQ(ComponentCount(without), 2);
}

TEST(MotionGraph, RespectsDegreeCapAndIsStronglyConnected) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    GraphSettings settings;
    settings.max_degree = 3;
    Result<MotionGraph> g = BuildMotionGraphFromCosts(RandomCosts(25, seed), settings, {}, {});
    ASSERT_TRUE(g.ok()) << g.error().message;
    EXPECT_TRUE(g->strongly_connected);
    EXPECT_TRUE(IsStronglyConnected(*g));
    if (!g->relaxed_edges.empty()) continue;
    for (int u = 0; u < g->node_count; ++u) {
      EXPECT_LE(g->out_degree(u), 3);
      EXPECT_LE(g->in_degree(u), 3);
    }
  }
}

TEST(MotionGraph, StopsAtShortestStronglyConnectedPrefix) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Eigen::MatrixXd costs = RandomCosts(12, seed);
    Result<MotionGraph> g = BuildMotionGraphFromCosts(costs, {}, {}, {});
    ASSERT_TRUE(g.ok());
    ASSERT_TRUE(g->relaxed_edges.empty());
    // Edges come cheapest first; without the last one the graph is not strongly connected.
    for (size_t i = 1; i < g->edges.size(); ++i) {
      EXPECT_LE(g->edges[i - 1].cost, g->edges[i].cost);
    }
    MotionGraph shorter = *g;
    const GraphEdge last = shorter.edges.back();
    shorter.edges.pop_back();
    auto& list = shorter.out[last.from];
    list.erase(std::find(list.begin(), list.end(), static_cast<int>(shorter.edges.size())));
    EXPECT_FALSE(IsStronglyConnected(shorter));
  }
}

TEST(MotionGraph, DeterministicUnderTies) {
  const Eigen::MatrixXd costs = Eigen::MatrixXd::Constant(3, 3, 1.0);
  Result<MotionGraph> g = BuildMotionGraphFromCosts(costs, {}, {}, {});
  ASSERT_TRUE(g.ok());
  // Sorted on (W, u, v): 0->0 0->1 0->2 1->0 1->1 1->2 2->0 is the first strongly connected prefix.
  const std::vector<std::pair<int, int>> expected{{0, 0}, {0, 1}, {0, 2}, {1, 0},
                                                  {1, 1}, {1, 2}, {2, 0}};
  EXPECT_EQ(EdgeList(*g), expected);
  Result<MotionGraph> again = BuildMotionGraphFromCosts(costs, {}, {}, {});
  EXPECT_EQ(EdgeList(*again), expected);
}

TEST(MotionGraph, SaturatedCapFallsBackToRelaxedEdgesBetweenComponents) {
  // D = 1 and free self-loops: every node saturates on its own loop, nothing else fits the cap.
  Eigen::MatrixXd costs = Eigen::MatrixXd::Constant(3, 3, 10.0);
  costs.diagonal().setZero();
  costs(0, 1) = 1.0;
  costs(1, 2) = 2.0;
  costs(1, 0) = 2.5;
  costs(2, 0) = 3.0;
  GraphSettings settings;
  settings.max_degree = 1;
  Result<MotionGraph> g = BuildMotionGraphFromCosts(costs, settings, {}, {});
  ASSERT_TRUE(g.ok());
  EXPECT_TRUE(g->strongly_connected);
  // Cheapest first among edges joining different components: 0->1 and 1->2 leave {0} {1} {2}
  // separate, 1->0 merges {0, 1}, 2->0 merges everything.
  const std::vector<EdgeRef> relaxed{{0, 1}, {1, 2}, {1, 0}, {2, 0}};
  EXPECT_EQ(g->relaxed_edges, relaxed);
  int automatic = 0;
  for (const GraphEdge& e : g->edges) automatic += e.origin == EdgeOrigin::kAutomatic ? 1 : 0;
  EXPECT_EQ(automatic, 3);
}

TEST(MotionGraph, MinOutDegreeKeepsInserting) {
  GraphSettings settings;
  settings.min_out_degree = 3;
  Result<MotionGraph> g = BuildMotionGraphFromCosts(RandomCosts(15, 7), settings, {}, {});
  ASSERT_TRUE(g.ok());
  for (int u = 0; u < g->node_count; ++u) EXPECT_GE(g->out_degree(u), 3);
  Result<MotionGraph> plain = BuildMotionGraphFromCosts(RandomCosts(15, 7), {}, {}, {});
  EXPECT_GT(g->edges.size(), plain->edges.size());
}

TEST(MotionGraph, UserEditsOverrideTheAutomaticGraph) {
  const Eigen::MatrixXd costs = RandomCosts(6, 3);
  Result<MotionGraph> g0 = BuildMotionGraphFromCosts(costs, {}, {}, {});
  ASSERT_TRUE(g0.ok());
  const GraphEdge cheapest = g0->edges.front();
  GraphEdits edits;
  edits.removed_edges.push_back({cheapest.from, cheapest.to});
  edits.added_edges.push_back({5, 4});
  edits.excluded_patterns.push_back(2);
  Result<MotionGraph> g = BuildMotionGraphFromCosts(costs, {}, edits, {});
  ASSERT_TRUE(g.ok());
  EXPECT_FALSE(g->HasEdge(cheapest.from, cheapest.to));
  ASSERT_TRUE(g->HasEdge(5, 4));
  EXPECT_EQ(g->edges.front().origin, EdgeOrigin::kUser);
  EXPECT_TRUE(g->excluded[2]);
  for (const GraphEdge& e : g->edges) {
    EXPECT_NE(e.from, 2);
    EXPECT_NE(e.to, 2);
  }
  EXPECT_TRUE(g->strongly_connected);
}

TEST(MotionGraph, RejectsInvalidInputWithClearErrors) {
  auto error = [](const Eigen::MatrixXd& costs, const GraphSettings& settings,
                  const GraphEdits& edits) {
    Result<MotionGraph> g = BuildMotionGraphFromCosts(costs, settings, edits, {});
    return g.ok() ? std::string("ok") : g.error().message;
  };
  const Eigen::MatrixXd four = RandomCosts(4, 1);
  EXPECT_EQ(error(RandomCosts(1, 1), {}, {}),
            "need at least 2 patterns to build a motion graph, got 1");
  GraphEdits all;
  all.excluded_patterns = {0, 1, 2, 3};
  EXPECT_EQ(error(four, {}, all), "all 4 patterns are excluded; include at least 2");
  GraphEdits three;
  three.excluded_patterns = {0, 1, 2};
  EXPECT_EQ(error(four, {}, three),
            "only 1 pattern is not excluded; a motion graph needs at least 2");
  GraphEdits unknown;
  unknown.excluded_patterns = {9};
  EXPECT_EQ(error(four, {}, unknown), "excluded pattern 9 does not exist (patterns are 0-3)");
  GraphEdits bad_edge;
  bad_edge.added_edges = {{1, 7}};
  EXPECT_EQ(error(four, {}, bad_edge),
            "added edge 1->7 names pattern 7, which does not exist (patterns are 0-3)");
  GraphSettings settings;
  settings.min_out_degree = 11;
  EXPECT_EQ(error(four, settings, {}),
            "the minimum out-degree (11) cannot exceed the maximum degree (10)");
  settings = {};
  settings.max_degree = 0;
  EXPECT_EQ(error(four, settings, {}), "the maximum degree D must be at least 1");
}

}  // namespace choros
