#include "core/graph/motion_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <unordered_set>
#include <utility>

#include "core/graph/cheapest_edges.h"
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

namespace {

// W(u, v) = distance of u's last and v's first pose feature, one row at a time (the n x n matrix
// is never held), and the features as the points of that distance for the k-d tree of refills.
class FeatureRows final : public CostRows {
 public:
  FeatureRows(const PatternSet& patterns, const GraphSettings& settings)
      : last_(static_cast<size_t>(patterns.size())), first_(static_cast<size_t>(patterns.size())) {
    for (int k = 0; k < patterns.size(); ++k) {
      const Pattern& p = patterns.patterns[k];
      const Clip& clip = patterns.takes[p.take];
      last_[k] = PoseFeature(clip, p.frames.end - 1, settings.heading_invariant, settings.up_axis);
      first_[k] = PoseFeature(clip, p.frames.begin, settings.heading_invariant, settings.up_axis);
    }
    // Beyond this a squared distance could overflow: report the costs as not finite.
    constexpr double kLargestCoordinate = 1e150;
    for (const std::vector<Eigen::VectorXd>* features : {&last_, &first_}) {
      for (const Eigen::VectorXd& f : *features) {
        if (!f.allFinite() || f.cwiseAbs().maxCoeff() > kLargestCoordinate) finite_ = false;
      }
    }
  }
  [[nodiscard]] bool finite() const { return finite_; }
  [[nodiscard]] int size() const override { return static_cast<int>(last_.size()); }
  void Row(int u, double* row) const override {
    for (int v = 0; v < size(); ++v) row[v] = Cost(u, v);
  }
  [[nodiscard]] double Cost(int u, int v) const override { return (last_[u] - first_[v]).norm(); }
  [[nodiscard]] int point_dimension() const override {
    return finite_ && !last_.empty() ? static_cast<int>(last_[0].size()) : 0;
  }
  [[nodiscard]] const double* SourcePoint(int u) const override { return last_[u].data(); }
  [[nodiscard]] const double* TargetPoint(int v) const override { return first_[v].data(); }

 private:
  std::vector<Eigen::VectorXd> last_, first_;
  bool finite_ = true;
};

Result<MotionGraph> BuildFromRows(const CostRows& rows, const GraphSettings& settings,
                                  const GraphEdits& edits, const TaskContext& task);

}  // namespace

Eigen::MatrixXd TransitionCosts(const PatternSet& patterns, const GraphSettings& settings) {
  const FeatureRows rows(patterns, settings);
  const int n = rows.size();
  Eigen::MatrixXd costs(n, n);
  std::vector<double> row(static_cast<size_t>(n));
  for (int u = 0; u < n; ++u) {
    rows.Row(u, row.data());
    costs.row(u) = Eigen::Map<const Eigen::RowVectorXd>(row.data(), n);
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
  const FeatureRows rows(patterns, settings);
  if (!rows.finite()) return MakeError("transition costs must be a finite square matrix");
  return BuildFromRows(rows, settings, edits, task);
}

Result<MotionGraph> BuildMotionGraphFromCosts(const Eigen::MatrixXd& costs,
                                              const GraphSettings& settings,
                                              const GraphEdits& edits, const TaskContext& task) {
  if (costs.rows() >= 2 && (costs.cols() != costs.rows() || !costs.allFinite())) {
    if (Status s = settings.Validate(); !s.ok()) return s.error();
    return MakeError("transition costs must be a finite square matrix");
  }
  const MatrixCostRows rows(costs);
  return BuildFromRows(rows, settings, edits, task);
}

namespace {

// Candidates each source selects from its row before the first refill: enough for the D edges
// most sources end with, plus the ones a full target rejects.
int FirstChunk(const GraphSettings& settings) { return 4 * settings.max_degree + 16; }

bool Contains(const std::vector<int>& list, int x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

// The `count` cheapest candidates of `from` in (W, v) order that are not in `skip` (the edges it
// has) or `forbidden` (sorted), into active targets.
std::vector<CandidateEdge> CheapestOutEdges(const CostRows& rows, int from, int count,
                                            const std::vector<bool>& active,
                                            const std::vector<int>& forbidden,
                                            const std::vector<int>& skip) {
  const int n = rows.size();
  std::vector<double> row(static_cast<size_t>(n));
  rows.Row(from, row.data());
  std::vector<CandidateEdge> candidates;
  for (int v = 0; v < n; ++v) {
    if (!active[v] || std::binary_search(forbidden.begin(), forbidden.end(), v) ||
        Contains(skip, v)) {
      continue;
    }
    candidates.push_back({row[static_cast<size_t>(v)], from, v});
  }
  const size_t keep = std::min(candidates.size(), static_cast<size_t>(std::max(0, count)));
  std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(keep),
                    candidates.end(), CheaperEdge);
  candidates.resize(keep);
  return candidates;
}

// The construction of the header on costs read row by row: the candidates come from CheapestEdges
// in the order of the full sort, so every pass sees them as the sorted n^2 pairs would give them
// and the graph is the same, without the n x n matrix, the sorted pairs or their flags.
Result<MotionGraph> BuildFromRows(const CostRows& rows, const GraphSettings& settings,
                                  const GraphEdits& edits, const TaskContext& task) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  const int n = rows.size();
  if (n < 2) {
    return MakeError("need at least 2 patterns to build a motion graph, got " + std::to_string(n));
  }
  MotionGraph graph;
  graph.node_count = n;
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
  // Per source, the targets that are never candidates (removed and user edges), ascending.
  std::vector<std::vector<int>> forbidden(static_cast<size_t>(n));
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
    forbidden[e.from].push_back(e.to);
  }
  std::vector<EdgeRef> user_edges;
  std::unordered_set<int64_t> seen_user_edges;
  for (const EdgeRef& e : edits.added_edges) {
    if (Status s = check_edge(e, "added edge"); !s.ok()) return s.error();
    if (graph.excluded[e.from] || graph.excluded[e.to]) {
      return MakeError("added edge " + std::to_string(e.from) + "->" + std::to_string(e.to) +
                       " touches an excluded pattern");
    }
    if (seen_user_edges.insert(static_cast<int64_t>(e.from) * n + e.to).second) {
      user_edges.push_back(e);
    }
    forbidden[e.from].push_back(e.to);  // never twice
  }
  for (std::vector<int>& list : forbidden) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  const std::vector<bool> active_nodes = [&] {
    std::vector<bool> a(n);
    for (int u = 0; u < n; ++u) a[u] = !graph.excluded[u];
    return a;
  }();

  // First pass: the order in which capped insertion accepts edges (independent of the stop). A
  // source with D out-edges and a target with D in-edges take no more, so the order drops them.
  Builder base(n);
  for (const EdgeRef& e : user_edges) base.Add(e.from, e.to);
  std::vector<CandidateEdge> accepted;
  std::vector<std::vector<int>> taken(static_cast<size_t>(n));  // accepted (and relaxed) heads
  bool finite = true;
  {
    CheapestEdges order(rows, active_nodes, forbidden, FirstChunk(settings), task);
    for (int u = 0; u < n; ++u) {
      if (base.out_degree[u] >= settings.max_degree) order.Drop(u);
      if (base.in_degree[u] >= settings.max_degree) order.CloseTarget(u);
    }
    CandidateEdge e;
    while (order.Next(e)) {
      base.Add(e.from, e.to);
      accepted.push_back(e);
      taken[e.from].push_back(e.to);
      if (base.out_degree[e.from] >= settings.max_degree) order.Drop(e.from);
      if (base.in_degree[e.to] >= settings.max_degree) order.CloseTarget(e.to);
      if (accepted.size() % 4096 == 0 && task.Cancelled()) return CancelledError();
    }
    if (order.cancelled()) return CancelledError();
    finite = order.finite();
  }
  if (task.Cancelled()) return CancelledError();
  if (!finite) return MakeError("transition costs must be a finite square matrix");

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
    graph.edges.push_back({e.from, e.to, rows.Cost(e.from, e.to), EdgeOrigin::kUser});
  }
  for (size_t i = 0; i < keep; ++i) {
    final_graph.Add(accepted[i].from, accepted[i].to);
    graph.edges.push_back(
        {accepted[i].from, accepted[i].to, accepted[i].cost, EdgeOrigin::kAutomatic});
  }
  // Capped-out fallback: ignore the cap, add only edges joining different components (cheapest
  // first), then the cheapest missing out-edges of nodes still below k_min.
  if (keep == accepted.size()) {
    auto relax = [&](const CandidateEdge& e) {
      final_graph.Add(e.from, e.to);
      graph.edges.push_back({e.from, e.to, e.cost, EdgeOrigin::kRelaxed});
      graph.relaxed_edges.push_back({e.from, e.to});
      taken[e.from].push_back(e.to);
    };
    IncrementalComponents components(final_graph.adjacency, active_nodes);
    if (components.count() > 1) {
      CheapestEdges order(rows, active_nodes, forbidden, FirstChunk(settings), task);
      CandidateEdge e;
      size_t read = 0;
      while (components.count() > 1 && order.Next(e)) {
        if (++read % 65536 == 0 && task.Cancelled()) return CancelledError();
        if (Contains(taken[e.from], e.to) || components.Same(e.from, e.to)) continue;
        relax(e);
        components.AddEdge(e.from, e.to);
      }
      if (order.cancelled()) return CancelledError();
    }
    // Each node's missing out-edges depend only on its own edges: collect them per node, then add
    // them in the order of the full sort.
    std::vector<CandidateEdge> missing;
    for (int u = 0; u < n; ++u) {
      if (!active_nodes[u] || final_graph.out_degree[u] >= settings.min_out_degree) continue;
      const std::vector<CandidateEdge> cheapest =
          CheapestOutEdges(rows, u, settings.min_out_degree - final_graph.out_degree[u],
                           active_nodes, forbidden[u], taken[u]);
      missing.insert(missing.end(), cheapest.begin(), cheapest.end());
    }
    std::sort(missing.begin(), missing.end(), CheaperEdge);
    for (const CandidateEdge& e : missing) relax(e);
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
