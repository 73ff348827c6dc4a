#include "core/graph/motion_graph.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <tuple>
#include <utility>

#include "core/graph/scc.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"

namespace choros {
namespace {

std::string PatternRange(int n) { return "patterns are 0-" + std::to_string(n - 1); }

// Working state of one construction: degrees and adjacency of the edges accepted so far.
struct Builder {
  explicit Builder(int n) : out_degree(n, 0), in_degree(n, 0), adjacency(n) {}
  std::vector<int> out_degree;
  std::vector<int> in_degree;
  std::vector<std::vector<int>> adjacency;
  void Add(int u, int v) {
    ++out_degree[u];
    ++in_degree[v];
    adjacency[u].push_back(v);
  }
};

bool StronglyConnected(const std::vector<std::vector<int>>& adjacency,
                       const std::vector<bool>& active) {
  const std::vector<int> comp = StronglyConnectedComponents(adjacency, active);
  return ComponentCount(comp) == 1;
}

bool MinOutDegreeMet(const std::vector<int>& out_degree, const std::vector<bool>& active,
                     int k_min) {
  for (size_t u = 0; u < out_degree.size(); ++u) {
    if (active[u] && out_degree[u] < k_min) return false;
  }
  return true;
}

Result<MotionGraph> BuildFromCosts(Eigen::MatrixXd owned_costs, const GraphSettings& settings,
                                   const GraphEdits& edits, const TaskContext& task);

}  // namespace

Status GraphSettings::Validate() const {
  if (max_degree < 1) return MakeError("the maximum degree D must be at least 1");
  if (min_out_degree < 1) return MakeError("the minimum out-degree k_min must be at least 1");
  if (min_out_degree > max_degree) {
    return MakeError("the minimum out-degree (" + std::to_string(min_out_degree) +
                     ") cannot exceed the maximum degree (" + std::to_string(max_degree) + ")");
  }
  if (up_axis < 0 || up_axis > 2) return MakeError("the up axis must be 0 (X), 1 (Y) or 2 (Z)");
  return Status::Ok();
}

int MotionGraph::in_degree(int v) const {
  int count = 0;
  for (const GraphEdge& e : edges) count += e.to == v ? 1 : 0;
  return count;
}

bool MotionGraph::HasEdge(int from, int to) const {
  for (int e : out[from]) {
    if (edges[e].to == to) return true;
  }
  return false;
}

int MotionGraph::active_count() const {
  return static_cast<int>(std::count(excluded.begin(), excluded.end(), false));
}

std::vector<std::vector<int>> MotionGraph::Adjacency() const {
  std::vector<std::vector<int>> adjacency(node_count);
  for (int u = 0; u < node_count; ++u) {
    for (int e : out[u]) adjacency[u].push_back(edges[e].to);
  }
  return adjacency;
}

double RootHeadingDegrees(const Clip& clip, int frame, int up_axis) {
  const Joint& root = clip.skeleton.joints[0];
  const Eigen::Matrix3d r = JointLocalRotation(root, clip.values.row(frame));
  const Eigen::Vector3d forward = r.col((up_axis + 1) % 3);
  return std::atan2(forward[(up_axis + 2) % 3], forward[(up_axis + 1) % 3]) * 180.0 / M_PI;
}

Eigen::VectorXd PoseFeature(const Clip& clip, int frame, bool heading_invariant, int up_axis) {
  WorldPose pose;
  ComputeWorldPose(clip.skeleton, clip.values.row(frame), pose);
  Eigen::Matrix3Xd relative = pose.positions.colwise() - pose.positions.col(0);
  if (heading_invariant) {
    const Eigen::Matrix3d unturn = AxisRotation(up_axis, -RootHeadingDegrees(clip, frame, up_axis));
    relative = unturn * relative;
  }
  return Eigen::Map<const Eigen::VectorXd>(relative.data(), relative.size());
}

Eigen::MatrixXd TransitionCosts(const PatternSet& patterns, const GraphSettings& settings) {
  const int n = patterns.size();
  std::vector<Eigen::VectorXd> last(n), first(n);
  for (int k = 0; k < n; ++k) {
    const Pattern& p = patterns.patterns[k];
    const Clip& clip = patterns.takes[p.take];
    last[k] = PoseFeature(clip, p.frames.end - 1, settings.heading_invariant, settings.up_axis);
    first[k] = PoseFeature(clip, p.frames.begin, settings.heading_invariant, settings.up_axis);
  }
  Eigen::MatrixXd costs(n, n);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) costs(u, v) = (last[u] - first[v]).norm();
  }
  return costs;
}

Result<MotionGraph> BuildMotionGraph(const PatternSet& patterns, const GraphSettings& settings,
                                     const GraphEdits& edits, const TaskContext& task) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  if (patterns.size() < 2) {
    return MakeError("need at least 2 patterns to build a motion graph, got " +
                     std::to_string(patterns.size()));
  }
  if (task.Cancelled()) return CancelledError();
  return BuildFromCosts(TransitionCosts(patterns, settings), settings, edits, task);
}

Result<MotionGraph> BuildMotionGraphFromCosts(const Eigen::MatrixXd& costs,
                                              const GraphSettings& settings,
                                              const GraphEdits& edits, const TaskContext& task) {
  return BuildFromCosts(costs, settings, edits, task);
}

namespace {

// The graph takes over `owned_costs` (n x n doubles: moved, not copied, from TransitionCosts).
Result<MotionGraph> BuildFromCosts(Eigen::MatrixXd owned_costs, const GraphSettings& settings,
                                   const GraphEdits& edits, const TaskContext& task) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  const int n = static_cast<int>(owned_costs.rows());
  if (n < 2) {
    return MakeError("need at least 2 patterns to build a motion graph, got " + std::to_string(n));
  }
  if (owned_costs.cols() != n || !owned_costs.allFinite()) {
    return MakeError("transition costs must be a finite square matrix");
  }
  MotionGraph graph;
  graph.node_count = n;
  graph.costs = std::move(owned_costs);
  const Eigen::MatrixXd& costs = graph.costs;
  graph.excluded.assign(n, false);
  for (int x : edits.excluded_patterns) {
    if (x < 0 || x >= n) {
      return MakeError("excluded pattern " + std::to_string(x) + " does not exist (" +
                       PatternRange(n) + ")");
    }
    graph.excluded[x] = true;
  }
  const int active = graph.active_count();
  if (active == 0) {
    return MakeError("all " + std::to_string(n) + " patterns are excluded; include at least 2");
  }
  if (active == 1) {
    return MakeError("only 1 pattern is not excluded; a motion graph needs at least 2");
  }
  std::vector<bool> forbidden(static_cast<size_t>(n) * n, false);
  auto check_edge = [&](const EdgeRef& e, const char* what) -> Status {
    for (int node : {e.from, e.to}) {
      if (node < 0 || node >= n) {
        return MakeError(std::string(what) + " " + std::to_string(e.from) + "->" +
                         std::to_string(e.to) + " names pattern " + std::to_string(node) +
                         ", which does not exist (" + PatternRange(n) + ")");
      }
    }
    return Status::Ok();
  };
  for (const EdgeRef& e : edits.removed_edges) {
    if (Status s = check_edge(e, "removed edge"); !s.ok()) return s.error();
    forbidden[static_cast<size_t>(e.from) * n + e.to] = true;
  }
  std::vector<EdgeRef> user_edges;
  for (const EdgeRef& e : edits.added_edges) {
    if (Status s = check_edge(e, "added edge"); !s.ok()) return s.error();
    if (graph.excluded[e.from] || graph.excluded[e.to]) {
      return MakeError("added edge " + std::to_string(e.from) + "->" + std::to_string(e.to) +
                       " touches an excluded pattern");
    }
    if (std::find(user_edges.begin(), user_edges.end(), e) == user_edges.end()) {
      user_edges.push_back(e);
    }
    forbidden[static_cast<size_t>(e.from) * n + e.to] = true;  // never twice
  }

  // All candidate pairs, sorted stably on (W, u, v).
  std::vector<EdgeRef> pairs;
  pairs.reserve(static_cast<size_t>(n) * n);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      if (graph.excluded[u] || graph.excluded[v] || forbidden[static_cast<size_t>(u) * n + v]) {
        continue;
      }
      pairs.push_back({u, v});
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(), [&](const EdgeRef& a, const EdgeRef& b) {
    return std::make_tuple(costs(a.from, a.to), a.from, a.to) <
           std::make_tuple(costs(b.from, b.to), b.from, b.to);
  });

  // First pass: the order in which capped insertion accepts edges (independent of the stop).
  Builder base(n);
  for (const EdgeRef& e : user_edges) base.Add(e.from, e.to);
  std::vector<EdgeRef> accepted;
  std::vector<bool> taken(pairs.size(), false);
  for (size_t i = 0; i < pairs.size(); ++i) {
    const EdgeRef& e = pairs[i];
    if (base.out_degree[e.from] >= settings.max_degree ||
        base.in_degree[e.to] >= settings.max_degree) {
      continue;
    }
    base.Add(e.from, e.to);
    accepted.push_back(e);
    taken[i] = true;
  }
  if (task.Cancelled()) return CancelledError();

  const std::vector<bool> active_nodes = [&] {
    std::vector<bool> a(n);
    for (int u = 0; u < n; ++u) a[u] = !graph.excluded[u];
    return a;
  }();
  auto prefix_ok = [&](size_t length) {
    Builder b(n);
    for (const EdgeRef& e : user_edges) b.Add(e.from, e.to);
    for (size_t i = 0; i < length; ++i) b.Add(accepted[i].from, accepted[i].to);
    return MinOutDegreeMet(b.out_degree, active_nodes, settings.min_out_degree) &&
           StronglyConnected(b.adjacency, active_nodes);
  };
  size_t keep = accepted.size();
  if (prefix_ok(accepted.size())) {
    size_t lo = 0, hi = accepted.size();  // prefix_ok(hi) holds
    while (lo < hi) {
      const size_t mid = lo + (hi - lo) / 2;
      if (prefix_ok(mid)) {
        hi = mid;
      } else {
        lo = mid + 1;
      }
    }
    keep = hi;
  }
  Builder final_graph(n);
  for (const EdgeRef& e : user_edges) {
    final_graph.Add(e.from, e.to);
    graph.edges.push_back({e.from, e.to, costs(e.from, e.to), EdgeOrigin::kUser});
  }
  for (size_t i = 0; i < keep; ++i) {
    final_graph.Add(accepted[i].from, accepted[i].to);
    graph.edges.push_back({accepted[i].from, accepted[i].to,
                           costs(accepted[i].from, accepted[i].to), EdgeOrigin::kAutomatic});
  }
  // Capped-out fallback: ignore the cap, add only edges joining different components (cheapest
  // first), then the cheapest missing out-edges of nodes still below k_min.
  if (keep == accepted.size()) {
    auto relax = [&](const EdgeRef& e) {
      final_graph.Add(e.from, e.to);
      graph.edges.push_back({e.from, e.to, costs(e.from, e.to), EdgeOrigin::kRelaxed});
      graph.relaxed_edges.push_back(e);
    };
    IncrementalComponents components(final_graph.adjacency, active_nodes);
    for (size_t i = 0; i < pairs.size() && components.count() > 1; ++i) {
      if (taken[i] || components.Same(pairs[i].from, pairs[i].to)) continue;
      relax(pairs[i]);
      taken[i] = true;
      components.AddEdge(pairs[i].from, pairs[i].to);
    }
    for (size_t i = 0; i < pairs.size(); ++i) {
      if (taken[i] || final_graph.out_degree[pairs[i].from] >= settings.min_out_degree) continue;
      relax(pairs[i]);
      taken[i] = true;
    }
  }
  graph.out.assign(n, {});
  for (size_t e = 0; e < graph.edges.size(); ++e)
    graph.out[graph.edges[e].from].push_back(static_cast<int>(e));
  for (std::vector<int>& list : graph.out) {
    std::sort(list.begin(), list.end(), [&](int a, int b) {
      return std::make_tuple(graph.edges[a].cost, graph.edges[a].to) <
             std::make_tuple(graph.edges[b].cost, graph.edges[b].to);
    });
  }
  graph.strongly_connected = StronglyConnected(final_graph.adjacency, active_nodes);
  task.Report(1.0);
  return graph;
}

}  // namespace

}  // namespace choros
