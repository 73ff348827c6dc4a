// Small hand-made clips and graphs for the synthesis tests.
#pragma once

#include <utility>
#include <vector>

#include "core/graph/motion_graph.h"
#include "core/graph/pattern.h"
#include "core/motion/clip.h"
#include "tests/support/arm_clip.h"

namespace choros::testing {

// A graph with exactly the given edges (costs as given); out lists sorted by (cost, target).
inline MotionGraph MakeGraph(int n, const std::vector<GraphEdge>& edges) {
  MotionGraph g;
  g.node_count = n;
  g.excluded = std::vector<bool>(static_cast<size_t>(std::max(n, 1)), false);
  g.excluded.resize(static_cast<size_t>(n));
  g.edges = edges;
  g.out.assign(n, {});
  for (size_t e = 0; e < edges.size(); ++e) {
    g.out[edges[e].from].push_back(static_cast<int>(e));
  }
  for (auto& list : g.out) {
    std::sort(list.begin(), list.end(), [&](int a, int b) {
      return std::make_pair(edges[a].cost, edges[a].to) <
             std::make_pair(edges[b].cost, edges[b].to);
    });
  }
  g.strongly_connected = true;
  return g;
}

// `count` patterns of `frames` frames each, consecutive in one take.
inline PatternSet EqualPatterns(int count, int frames) {
  std::vector<int> boundaries;
  for (int k = 0; k <= count; ++k) boundaries.push_back(k * frames);
  return BuildPatternSet({ArmClip(count * frames, kRootRotationYxz)}, {boundaries}).value();
}

// Brute force: the lengths r <= limit of closed walks v0 -> ... -> v0 (whole patterns, the first
// counted, back to v0 through an edge): reach[r][v] = some walk from v0 covers r frames and ends
// with pattern v.
inline std::vector<char> ClosedLoopLengths(const MotionGraph& g, const PatternSet& patterns,
                                           int start, int limit) {
  std::vector<std::vector<char>> reach(static_cast<size_t>(limit) + 1,
                                       std::vector<char>(static_cast<size_t>(g.node_count), 0));
  if (patterns.FramesOf(start) <= limit) reach[patterns.FramesOf(start)][start] = 1;
  std::vector<char> closed(static_cast<size_t>(limit) + 1, 0);
  for (int r = 1; r <= limit; ++r) {
    for (int v = 0; v < g.node_count; ++v) {
      if (!reach[r][v]) continue;
      for (int e : g.out[v]) {
        const int w = g.edges[e].to;
        if (w == start) closed[r] = 1;
        const int next = r + patterns.FramesOf(w);
        if (next <= limit) reach[next][w] = 1;
      }
    }
  }
  return closed;
}

}  // namespace choros::testing
