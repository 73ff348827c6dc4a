#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "core/graph/motion_graph.h"
#include "core/graph/scc.h"

namespace choros {
namespace {

// Same(u, v) and count() against Tarjan on the same edges, for every pair of active nodes.
void ExpectSameAsTarjan(IncrementalComponents& incremental,
                        const std::vector<std::vector<int>>& adjacency,
                        const std::vector<bool>& active, const std::string& where) {
  const std::vector<int> truth = StronglyConnectedComponents(adjacency, active);
  ASSERT_EQ(incremental.count(), ComponentCount(truth)) << where;
  for (size_t u = 0; u < adjacency.size(); ++u) {
    for (size_t v = 0; v < adjacency.size(); ++v) {
      if (truth[u] < 0 || truth[v] < 0) continue;
      ASSERT_EQ(incremental.Same(static_cast<int>(u), static_cast<int>(v)), truth[u] == truth[v])
          << where << ": nodes " << u << " and " << v;
    }
  }
}

}  // namespace

TEST(IncrementalComponents, MatchesTarjanAfterEveryAddedEdge) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 24);
    std::vector<bool> active(static_cast<size_t>(n));
    std::vector<int> active_nodes;
    for (int u = 0; u < n; ++u) {
      active[static_cast<size_t>(u)] = rng() % 5 != 0;
      if (active[static_cast<size_t>(u)]) active_nodes.push_back(u);
    }
    if (active_nodes.empty()) continue;
    // A sparse start (edges may touch inactive nodes, which must be ignored), then edges one by
    // one: self-loops, repeats, edges inside and between components, until all is one component.
    std::vector<std::vector<int>> adjacency(static_cast<size_t>(n));
    const int initial = static_cast<int>(rng() % static_cast<unsigned>(2 * n));
    for (int e = 0; e < initial; ++e) {
      adjacency[rng() % static_cast<unsigned>(n)].push_back(
          static_cast<int>(rng() % static_cast<unsigned>(n)));
    }
    IncrementalComponents incremental(adjacency, active);
    const std::string where = "trial " + std::to_string(trial);
    ExpectSameAsTarjan(incremental, adjacency, active, where + " start");
    const auto pick = [&] { return active_nodes[rng() % active_nodes.size()]; };
    for (int e = 0; e < 4 * n && incremental.count() > 1; ++e) {
      const int u = pick(), v = pick();
      adjacency[static_cast<size_t>(u)].push_back(v);
      incremental.AddEdge(u, v);
      ExpectSameAsTarjan(incremental, adjacency, active,
                         where + " edge " + std::to_string(u) + "->" + std::to_string(v));
    }
  }
}

TEST(IncrementalComponents, LongChainClosedOneEdgeAtATime) {
  // A path 0 -> 1 -> ... -> n-1 in reverse topological insertion order, then back edges that each
  // close a longer cycle: the merges and reorderings a motion graph's fallback makes.
  const int n = 200;
  std::vector<std::vector<int>> adjacency(n);
  IncrementalComponents incremental(adjacency);
  for (int u = n - 2; u >= 0; --u) {
    adjacency[u].push_back(u + 1);
    incremental.AddEdge(u, u + 1);
  }
  ExpectSameAsTarjan(incremental, adjacency, {}, "chain");
  for (int v = n - 1; v > 0; v -= 37) {
    adjacency[v].push_back(v - 20 > 0 ? v - 20 : 0);
    incremental.AddEdge(v, v - 20 > 0 ? v - 20 : 0);
    ExpectSameAsTarjan(incremental, adjacency, {}, "back edge from " + std::to_string(v));
  }
  adjacency[n - 1].push_back(0);
  incremental.AddEdge(n - 1, 0);
  EXPECT_EQ(incremental.count(), 1);
}

// The capped-out fallback against what it did before it kept the components incrementally:
// Tarjan again after every relaxed edge. Same edges in the same order, on random costs with many
// ties (integer costs), small caps, excluded patterns and user edits.
TEST(MotionGraph, RelaxedEdgesAreThoseOfRecomputingComponentsPerEdge) {
  std::mt19937 rng(11);
  int graphs_with_relaxed_edges = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 40);
    Eigen::MatrixXd costs(n, n);
    for (int u = 0; u < n; ++u) {
      for (int v = 0; v < n; ++v) costs(u, v) = static_cast<double>(rng() % 6);
    }
    GraphSettings settings;
    settings.max_degree = 1 + static_cast<int>(rng() % 3);
    settings.min_out_degree =
        1 + static_cast<int>(rng() % static_cast<unsigned>(settings.max_degree));
    GraphEdits edits;
    for (int u = 0; u < n; ++u) {
      if (n > 4 && rng() % 8 == 0) edits.excluded_patterns.push_back(u);
    }
    const auto excluded = [&](int u) {
      return std::find(edits.excluded_patterns.begin(), edits.excluded_patterns.end(), u) !=
             edits.excluded_patterns.end();
    };
    for (int e = 0; e < 3; ++e) {
      const EdgeRef edge{static_cast<int>(rng() % static_cast<unsigned>(n)),
                         static_cast<int>(rng() % static_cast<unsigned>(n))};
      if (excluded(edge.from) || excluded(edge.to)) continue;
      (rng() % 2 == 0 ? edits.added_edges : edits.removed_edges).push_back(edge);
    }
    Result<MotionGraph> graph = BuildMotionGraphFromCosts(costs, settings, edits, {});
    if (!graph.ok()) continue;  // e.g. all but one pattern excluded
    // The reference: the graph without its relaxed edges, then the old loops.
    std::vector<std::vector<int>> adjacency(static_cast<size_t>(n));
    std::vector<int> out_degree(static_cast<size_t>(n), 0);
    std::vector<bool> present(static_cast<size_t>(n) * n, false);
    for (const GraphEdge& e : graph->edges) {
      if (e.origin == EdgeOrigin::kRelaxed) continue;
      adjacency[static_cast<size_t>(e.from)].push_back(e.to);
      ++out_degree[static_cast<size_t>(e.from)];
      present[static_cast<size_t>(e.from) * n + e.to] = true;
    }
    for (const EdgeRef& e : edits.removed_edges) {
      present[static_cast<size_t>(e.from) * n + e.to] = true;  // never a candidate
    }
    std::vector<bool> active(static_cast<size_t>(n));
    for (int u = 0; u < n; ++u) active[static_cast<size_t>(u)] = !excluded(u);
    std::vector<EdgeRef> pairs;
    for (int u = 0; u < n; ++u) {
      for (int v = 0; v < n; ++v) {
        if (!excluded(u) && !excluded(v) && !present[static_cast<size_t>(u) * n + v]) {
          pairs.push_back({u, v});
        }
      }
    }
    std::sort(pairs.begin(), pairs.end(), [&](const EdgeRef& a, const EdgeRef& b) {
      return std::make_tuple(costs(a.from, a.to), a.from, a.to) <
             std::make_tuple(costs(b.from, b.to), b.from, b.to);
    });
    std::vector<EdgeRef> expected;
    if (!graph->relaxed_edges.empty()) {
      std::vector<bool> taken(pairs.size(), false);
      std::vector<int> comp = StronglyConnectedComponents(adjacency, active);
      for (size_t i = 0; i < pairs.size() && ComponentCount(comp) > 1; ++i) {
        if (comp[static_cast<size_t>(pairs[i].from)] == comp[static_cast<size_t>(pairs[i].to)]) {
          continue;
        }
        adjacency[static_cast<size_t>(pairs[i].from)].push_back(pairs[i].to);
        ++out_degree[static_cast<size_t>(pairs[i].from)];
        expected.push_back(pairs[i]);
        taken[i] = true;
        comp = StronglyConnectedComponents(adjacency, active);
      }
      for (size_t i = 0; i < pairs.size(); ++i) {
        if (taken[i] || out_degree[static_cast<size_t>(pairs[i].from)] >= settings.min_out_degree) {
          continue;
        }
        ++out_degree[static_cast<size_t>(pairs[i].from)];
        expected.push_back(pairs[i]);
      }
      ++graphs_with_relaxed_edges;
    }
    EXPECT_EQ(graph->relaxed_edges, expected) << "trial " << trial << ", " << n << " patterns";
  }
  // The fallback ran often enough for the comparison to mean something.
  EXPECT_GT(graphs_with_relaxed_edges, 50);
}

}  // namespace choros
