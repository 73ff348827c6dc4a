#include "core/synthesis/walk.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <tuple>

namespace choros {
namespace {

constexpr int kUnreachable = std::numeric_limits<int>::max() / 4;

// Cheapest-of-the-shortest paths towards one target: hops(v) = fewest edges v -> target and
// next(v) = the first step of the cheapest (in W) path with that many edges (a shortest-path tree).
struct PathTree {
  int target = 0;
  std::vector<int> hops;
  std::vector<double> cost;
  std::vector<int> next;
  int cycle_next = -1;  // first step of the cheapest cycle target -> ... -> target
};

PathTree BuildPathTree(const MotionGraph& graph, int target) {
  const int n = graph.node_count;
  PathTree tree;
  tree.target = target;
  tree.hops.assign(n, kUnreachable);
  tree.cost.assign(n, std::numeric_limits<double>::infinity());
  tree.next.assign(n, -1);
  std::vector<std::vector<int>> incoming(n);
  for (const GraphEdge& e : graph.edges) incoming[e.to].push_back(e.from);
  std::vector<int> layer{target}, order{target};
  tree.hops[target] = 0;
  tree.cost[target] = 0.0;
  while (!layer.empty()) {
    std::vector<int> next_layer;
    for (int w : layer) {
      for (int v : incoming[w]) {
        if (tree.hops[v] == kUnreachable) {
          tree.hops[v] = tree.hops[w] + 1;
          next_layer.push_back(v);
        }
      }
    }
    std::sort(next_layer.begin(), next_layer.end());
    next_layer.erase(std::unique(next_layer.begin(), next_layer.end()), next_layer.end());
    for (int v : next_layer) {
      for (int e : graph.out[v]) {
        const int w = graph.edges[e].to;
        if (tree.hops[w] != tree.hops[v] - 1) continue;
        const double c = graph.edges[e].cost + tree.cost[w];
        if (c < tree.cost[v] || (c == tree.cost[v] && w < tree.next[v])) {
          tree.cost[v] = c;
          tree.next[v] = w;
        }
      }
    }
    layer = std::move(next_layer);
  }
  auto cycle_key = [&](int e) {
    const int w = graph.edges[e].to;
    return std::make_tuple(w == target ? 0 : tree.hops[w], graph.edges[e].cost + tree.cost[w], w);
  };
  for (int e : graph.out[target]) {
    if (tree.hops[graph.edges[e].to] == kUnreachable) continue;
    if (tree.cycle_next < 0) {
      tree.cycle_next = graph.edges[e].to;
      continue;
    }
    for (int f : graph.out[target]) {
      if (graph.edges[f].to == tree.cycle_next && cycle_key(e) < cycle_key(f)) {
        tree.cycle_next = graph.edges[e].to;
      }
    }
  }
  return tree;
}

std::string Range(int n) { return "patterns are 0-" + std::to_string(n - 1); }

Status CheckPattern(const MotionGraph& graph, int pattern, const std::string& what) {
  if (pattern < 0 || pattern >= graph.node_count) {
    return MakeError(what + " " + std::to_string(pattern) + " does not exist (" +
                     Range(graph.node_count) + ")");
  }
  if (graph.excluded[pattern]) return MakeError(what + " " + std::to_string(pattern) + " is excluded");
  return Status::Ok();
}

}  // namespace

Status WalkSettings::Validate() const {
  for (size_t i = 0; i < pins.size(); ++i) {
    if (pins[i].position < 0) return MakeError("a walk pin position cannot be negative");
    for (size_t j = 0; j < i; ++j) {
      if (pins[j].position == pins[i].position) {
        return MakeError("two pins at walk position " + std::to_string(pins[i].position));
      }
    }
  }
  return Status::Ok();
}

double SnakeScore(int out_degree, int visits, int failures) {
  const double sgn_m = visits > 0 ? 1.0 : 0.0;
  const double sgn_f = failures > 0 ? 1.0 : 0.0;
  const double deg = out_degree;
  const double d_u = 1.0 - sgn_m;
  const double d_v = deg * (sgn_m + sgn_f);
  const double d_f = std::ldexp(static_cast<double>(visits), failures);
  return deg / (d_u + d_v + d_f);
}

Result<Walk> SnakeWalk(const MotionGraph& graph, const PatternSet& patterns,
                       const WalkSettings& settings, int output_frames,
                       const std::vector<int>& entry_frames, const TaskContext& task) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  if (output_frames < 1) return MakeError("the output must have at least 1 frame");
  const int n = graph.node_count;
  if (n != patterns.size()) return MakeError("the motion graph does not match the patterns");
  std::mt19937_64 rng(settings.seed);

  std::vector<WalkPin> pins = settings.pins;
  std::sort(pins.begin(), pins.end(),
            [](const WalkPin& a, const WalkPin& b) { return a.position < b.position; });
  std::optional<int> start = settings.start_pattern;
  if (start) {
    if (Status s = CheckPattern(graph, *start, "start pattern"); !s.ok()) return s.error();
  }
  for (const WalkPin& pin : pins) {
    if (Status s = CheckPattern(graph, pin.pattern, "pinned pattern"); !s.ok()) return s.error();
    if (pin.position == 0) {
      if (start && *start != pin.pattern) {
        return MakeError("walk position 0 is pinned to pattern " + std::to_string(pin.pattern) +
                         " but the start pattern is " + std::to_string(*start));
      }
      start = pin.pattern;
    }
  }
  if (!pins.empty() && pins.front().position == 0) pins.erase(pins.begin());
  if (settings.end_pattern) {
    if (Status s = CheckPattern(graph, *settings.end_pattern, "last pattern"); !s.ok()) {
      return s.error();
    }
  }
  if (!start) {
    std::vector<int> active;
    for (int u = 0; u < n; ++u) {
      if (!graph.excluded[u]) active.push_back(u);
    }
    if (active.empty()) return MakeError("every pattern is excluded");
    start = active[rng() % active.size()];
  }
  auto length_of = [&](size_t entry, int pattern) {
    return entry < entry_frames.size() && entry_frames[entry] > 0 ? entry_frames[entry]
                                                                   : patterns.FramesOf(pattern);
  };

  std::vector<PathTree> pin_trees;
  for (const WalkPin& pin : pins) pin_trees.push_back(BuildPathTree(graph, pin.pattern));
  std::optional<PathTree> end_tree;
  if (settings.end_pattern) end_tree = BuildPathTree(graph, *settings.end_pattern);

  Walk walk;
  walk.visits.assign(n, 0);
  walk.failures.assign(n, 0);
  int c = *start;
  walk.patterns.push_back(c);
  walk.visits[c] = 1;
  long long covered = length_of(0, c);
  size_t next_pin = 0;
  if (!pins.empty() && pin_trees[0].hops[c] > pins[0].position) {
    return MakeError("pattern " + std::to_string(pins[0].pattern) + " cannot be reached by walk position " +
                     std::to_string(pins[0].position) + " from pattern " + std::to_string(c));
  }
  // Frames the walk needs, from entry `entry` at node v (not yet counted), to start the end pattern.
  auto frames_before_end = [&](size_t entry, int v) -> long long {
    long long frames = 0;
    int w = v;
    bool first = true;
    while (first || w != end_tree->target) {
      if (w < 0) return std::numeric_limits<long long>::max() / 4;
      frames += length_of(entry++, w);
      w = (first && w == end_tree->target) ? end_tree->cycle_next : end_tree->next[w];
      first = false;
      if (frames > output_frames) break;
    }
    return frames;
  };
  // Taking v as entry `entry` keeps the end pattern reachable as the last entry.
  auto end_feasible = [&](size_t entry, int v) {
    if (v == end_tree->target && covered + length_of(entry, v) >= output_frames) return true;
    return covered + frames_before_end(entry, v) < output_frames;
  };

  std::vector<int> tied;
  while (covered < output_frames) {
    if (walk.patterns.size() % 1024 == 0) {
      if (task.Cancelled()) return CancelledError();
      task.Report(static_cast<double>(covered) / output_frames);
    }
    const size_t entry = walk.patterns.size();
    if (graph.out[c].empty()) {
      return MakeError("pattern " + std::to_string(c) +
                       " has no outgoing edge; the motion graph is not strongly connected");
    }
    int chosen = -1;
    const PathTree* pin_tree = next_pin < pins.size() ? &pin_trees[next_pin] : nullptr;
    const int remaining = pin_tree ? pins[next_pin].position - static_cast<int>(entry) + 1 : 0;
    if (pin_tree && pin_tree->hops[c] >= remaining) chosen = pin_tree->next[c];  // tight: follow
    if (chosen < 0) {
      double best = -1.0;
      tied.clear();
      for (int e : graph.out[c]) {
        const int q = graph.edges[e].to;
        if (pin_tree && pin_tree->hops[q] > remaining - 1) continue;
        const double score = SnakeScore(graph.out_degree(q), walk.visits[q], walk.failures[q]);
        if (score > best * (1.0 + 1e-12)) {
          best = score;
          tied.assign(1, e);
        } else if (score >= best * (1.0 - 1e-12)) {
          tied.push_back(e);
        }
      }
      if (tied.empty()) return MakeError("the walk is stuck at pattern " + std::to_string(c));
      if (settings.tie_break == TieBreak::kSeededRandom) {
        chosen = graph.edges[tied[rng() % tied.size()]].to;
      } else {
        // out[c] is sorted by (cost, target): the first tied edge is the cheapest.
        chosen = graph.edges[tied.front()].to;
      }
      if (!pin_tree && end_tree && !end_feasible(entry, chosen)) {
        chosen = c == end_tree->target ? end_tree->cycle_next : end_tree->next[c];
        if (chosen < 0) return MakeError("the last pattern cannot be reached from pattern " + std::to_string(c));
      }
    }
    if (walk.visits[chosen] > 0) ++walk.failures[c];
    ++walk.visits[chosen];
    c = chosen;
    walk.patterns.push_back(c);
    covered += length_of(entry, c);
    if (pin_tree && static_cast<int>(entry) == pins[next_pin].position) ++next_pin;
  }
  if (next_pin < pins.size()) {
    return MakeError("the output ends before walk position " + std::to_string(pins[next_pin].position) +
                     " (pinned to pattern " + std::to_string(pins[next_pin].pattern) + ")");
  }
  if (end_tree && walk.patterns.back() != end_tree->target) {
    return MakeError("the last pattern " + std::to_string(end_tree->target) + " cannot end a dance of " +
                     std::to_string(output_frames) + " frames here; try another length or start");
  }
  task.Report(1.0);
  return walk;
}

}  // namespace choros
