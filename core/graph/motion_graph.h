// Motion graph (ALGORITHM.md section 4): one node per pattern, directed edges u->v weighted by the
// distance W(u, v) between u's last pose and v's first pose (Eq. 2 of the paper).
//
// Construction: all ordered pairs (self-loops included) sorted stably on (W, u, v); an edge is
// accepted unless outdeg(u) >= D or indeg(v) >= D. The graph is the shortest prefix of the accepted
// order that is strongly connected (over the patterns that are not excluded) and in which every
// node has out-degree >= k_min. When the cap makes that impossible, a second pass ignores the cap
// and adds only edges joining different strongly connected components ("relaxed" edges, reported).
// User edits (added / removed edges, excluded patterns) are applied on top of the automatic graph.
// The pairs are never all sorted or held: CheapestEdges (cheapest_edges.h) hands them out in that
// order, each pattern's next few from a k-d tree of the patterns' first poses (target_index.h), so
// memory stays linear in the patterns and time close to it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/graph/pattern.h"

namespace choros {

struct GraphSettings {
  int max_degree = 10;             // D: cap on in- and out-degree during the first pass (>= 1)
  int min_out_degree = 1;          // k_min: keep inserting until every node has this out-degree
  bool heading_invariant = false;  // also remove the root yaw before comparing poses
  int up_axis = 1;                 // vertical axis of the skeleton: 0 X, 1 Y (BVH default), 2 Z
  [[nodiscard]] Status Validate() const;
  friend bool operator==(const GraphSettings&, const GraphSettings&) = default;
};

struct EdgeRef {
  int from = 0;
  int to = 0;
  friend bool operator==(const EdgeRef&, const EdgeRef&) = default;
};

// Overrides applied after the automatic construction. Pattern ids refer to the PatternSet.
struct GraphEdits {
  std::vector<EdgeRef> added_edges;
  std::vector<EdgeRef> removed_edges;
  std::vector<int> excluded_patterns;
  [[nodiscard]] bool empty() const {
    return added_edges.empty() && removed_edges.empty() && excluded_patterns.empty();
  }
  friend bool operator==(const GraphEdits&, const GraphEdits&) = default;
};

enum class EdgeOrigin { kAutomatic, kRelaxed, kUser };

struct GraphEdge {
  int from = 0;
  int to = 0;
  double cost = 0.0;  // W(from, to), skeleton units
  EdgeOrigin origin = EdgeOrigin::kAutomatic;
};

struct MotionGraph {
  int node_count = 0;
  std::vector<GraphEdge> edges;        // in insertion order (automatic, relaxed, then user)
  std::vector<std::vector<int>> out;   // out[u] = indices into edges, ascending cost then target
  std::vector<bool> excluded;          // per node
  bool strongly_connected = false;     // over the nodes that are not excluded
  std::vector<EdgeRef> relaxed_edges;  // edges added by the capped-out fallback

  [[nodiscard]] int out_degree(int u) const { return static_cast<int>(out[u].size()); }
  [[nodiscard]] int in_degree(int v) const;
  [[nodiscard]] bool HasEdge(int from, int to) const;
  [[nodiscard]] int active_count() const;
  // Adjacency lists of heads, for SCC and path searches.
  [[nodiscard]] std::vector<std::vector<int>> Adjacency() const;
};

// Root-relative (and optionally heading-free) stacked joint positions of one frame: 3 * joints.
Eigen::VectorXd PoseFeature(const Clip& clip, int frame, bool heading_invariant, int up_axis);

// Yaw of the root about `up_axis` in a frame, degrees (the heading of the dancer).
double RootHeadingDegrees(const Clip& clip, int frame, int up_axis);

// W(u, v) for every ordered pair: distance of u's last frame and v's first frame features (the n x
// n matrix, for tests and small sets; BuildMotionGraph computes the same values row by row).
Eigen::MatrixXd TransitionCosts(const PatternSet& patterns, const GraphSettings& settings);

// The automatic graph with the edits applied. Errors: fewer than 2 patterns, invalid settings,
// edits naming patterns that do not exist, every pattern (or all but one) excluded.
Result<MotionGraph> BuildMotionGraph(const PatternSet& patterns, const GraphSettings& settings,
                                     const GraphEdits& edits, const TaskContext& task);
// Same from precomputed costs (a finite square matrix).
Result<MotionGraph> BuildMotionGraphFromCosts(const Eigen::MatrixXd& costs,
                                              const GraphSettings& settings,
                                              const GraphEdits& edits, const TaskContext& task);

}  // namespace choros
