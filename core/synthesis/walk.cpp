#include "core/synthesis/walk.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <unordered_map>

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
  return tree;
}

// at(r)[v]: some walk of exactly r edges leads from v to `target` (r = 0..steps). Each set follows
// from the one before, so the sequence repeats once a set recurs (after at most a few times the
// graph's size in practice); only the sets up to the first repeat are kept, so a pin a hundred
// million entries away costs what a near one does.
class ExactReach {
 public:
  ExactReach(const MotionGraph& graph, int target, int steps) {
    const size_t n = static_cast<size_t>(graph.node_count);
    std::vector<char> set(n, 0);
    set[static_cast<size_t>(target)] = 1;
    std::unordered_map<std::string, int> seen;
    for (int r = 0; r <= steps; ++r) {
      std::string key(set.begin(), set.end());
      const auto [it, inserted] = seen.emplace(std::move(key), r);
      if (!inserted) {
        cycle_start_ = it->second;
        cycle_length_ = r - it->second;
        break;
      }
      sets_.push_back(set);
      if (r == steps) break;
      std::vector<char> before(n, 0);
      for (const GraphEdge& e : graph.edges) {
        if (set[static_cast<size_t>(e.to)]) before[static_cast<size_t>(e.from)] = 1;
      }
      set = std::move(before);
    }
  }
  [[nodiscard]] const std::vector<char>& at(int r) const {
    if (static_cast<size_t>(r) < sets_.size()) return sets_[static_cast<size_t>(r)];
    return sets_[static_cast<size_t>(cycle_start_ + (r - cycle_start_) % cycle_length_)];
  }

 private:
  std::vector<std::vector<char>> sets_;
  int cycle_start_ = 0;
  int cycle_length_ = 1;
};

std::string Range(int n) { return "patterns are 0-" + std::to_string(n - 1); }

Status CheckPattern(const MotionGraph& graph, int pattern, const std::string& what) {
  if (pattern < 0 || pattern >= graph.node_count) {
    return MakeError(what + " " + std::to_string(pattern) + " does not exist (" +
                     Range(graph.node_count) + ")");
  }
  if (graph.excluded[pattern])
    return MakeError(what + " " + std::to_string(pattern) + " is excluded");
  return Status::Ok();
}

// The loop lengths to try (LoopLengthChoice): every r a closed walk from `start` has
// (closes[r][start]) within the window of `asked`, nearest first, the longer first on a tie.
// Empty when no closed walk exists within the horizon.
struct LoopSearch {
  std::vector<int> lengths;
  int window_frames = 0;
};

LoopSearch LoopLengthCandidates(const std::vector<std::vector<char>>& closes, int start, int asked,
                                const PatternSet& patterns, const MotionGraph& graph) {
  const int horizon = static_cast<int>(closes.size()) - 1;
  LoopSearch search;
  int nearest = -1;
  for (int r = 1; r <= horizon; ++r) {
    if (closes[static_cast<size_t>(r)][static_cast<size_t>(start)] &&
        (nearest < 0 || std::abs(r - asked) <= std::abs(nearest - asked))) {
      nearest = r;
    }
  }
  if (nearest < 0) return search;
  std::vector<int> lengths;
  for (int u = 0; u < graph.node_count; ++u) {
    if (!graph.excluded[u]) lengths.push_back(patterns.FramesOf(u));
  }
  std::sort(lengths.begin(), lengths.end());
  const int median = lengths.empty() ? 0 : lengths[lengths.size() / 2];
  search.window_frames = std::max(median / 2, std::abs(nearest - asked));
  for (int r = std::max(1, asked - search.window_frames);
       r <= std::min(horizon, asked + search.window_frames); ++r) {
    if (closes[static_cast<size_t>(r)][static_cast<size_t>(start)]) search.lengths.push_back(r);
  }
  std::sort(search.lengths.begin(), search.lengths.end(), [asked](int a, int b) {
    return std::abs(a - asked) != std::abs(b - asked) ? std::abs(a - asked) < std::abs(b - asked)
                                                      : a > b;
  });
  return search;
}

int DistinctPatterns(const std::vector<int>& walk) {
  std::vector<int> sorted = walk;
  std::sort(sorted.begin(), sorted.end());
  return static_cast<int>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
}

// Walks every candidate length (`walk_to(frames, task)`) and keeps the walk with the most distinct
// patterns; candidates come nearest first, so a tie keeps the nearer length. When no candidate can
// be walked (pins in the way), the nearest one's error is returned.
template <typename WalkTo>
Result<Walk> ChooseLoop(const LoopSearch& search, int asked, const TaskContext& task,
                        WalkTo&& walk_to) {
  std::optional<Walk> best;
  std::optional<Error> first_error;
  LoopLengthChoice choice;
  choice.asked_frames = asked;
  choice.nearest_frames = search.lengths.front();
  choice.window_frames = search.window_frames;
  choice.lengths_tried = static_cast<int>(search.lengths.size());
  const double count = static_cast<double>(search.lengths.size());
  for (size_t i = 0; i < search.lengths.size(); ++i) {
    Result<Walk> walk =
        walk_to(search.lengths[i], task.Sub(static_cast<double>(i) / count, (i + 1) / count));
    if (!walk.ok()) {
      if (IsCancelledError(walk.error())) return walk.error();
      if (!first_error) first_error = walk.error();
      continue;
    }
    const int distinct = DistinctPatterns(walk->patterns);
    if (i == 0) choice.nearest_patterns = distinct;
    if (!best || distinct > DistinctPatterns(best->patterns)) best = std::move(*walk);
  }
  if (!best) return *first_error;
  choice.chosen_patterns = DistinctPatterns(best->patterns);
  best->loop_choice = choice;
  task.Report(1.0);
  return std::move(*best);
}
}  // namespace

Status WalkSettings::Validate() const {
  // Sorted rather than compared pairwise: a project may hold hundreds of thousands of pins.
  std::vector<int> positions;
  positions.reserve(pins.size());
  for (const WalkPin& pin : pins) {
    if (pin.position < 0) return MakeError("a walk pin position cannot be negative");
    positions.push_back(pin.position);
  }
  std::sort(positions.begin(), positions.end());
  const auto twice = std::adjacent_find(positions.begin(), positions.end());
  if (twice != positions.end()) {
    return MakeError("two pins at walk position " + std::to_string(*twice));
  }
  return Status::Ok();
}

std::string LoopLengthChoice::Reason(long long chosen_frames) const {
  if (lengths_tried == 0) {
    return chosen_frames == asked_frames
               ? "the asked length"
               : "the nearest length the walk could close at (beyond the lengths searched)";
  }
  if (chosen_frames == asked_frames && chosen_frames == nearest_frames) {
    return "the asked length";
  }
  if (chosen_frames == nearest_frames) {
    return "the nearest length a closed walk has (" + std::to_string(lengths_tried) +
           " lengths within " + std::to_string(window_frames) +
           " frames tried, none plays more patterns)";
  }
  return "of the " + std::to_string(lengths_tried) + " lengths closed walks have within " +
         std::to_string(window_frames) + " frames (half a median pattern) of the asked one, it " +
         "plays the most patterns: " + std::to_string(chosen_patterns) + ", against " +
         std::to_string(nearest_patterns) + " at " + std::to_string(nearest_frames) + " frames";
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
  std::vector<ExactReach> pin_reach;
  for (const WalkPin& pin : pins) {
    // A walk of output_frames frames has at most that many entries (each lasts a frame or more):
    // refused before anything is sized by the pin's position.
    if (pin.position >= output_frames) {
      return MakeError("walk pin at position " + std::to_string(pin.position) +
                       " lies beyond the output: " + std::to_string(output_frames) +
                       " frames hold at most " + std::to_string(output_frames) + " patterns");
    }
  }
  for (size_t i = 0; i < pins.size(); ++i) {
    const int from_position = i == 0 ? 0 : pins[i - 1].position;
    const int from_pattern = i == 0 ? *start : pins[i - 1].pattern;
    pin_trees.push_back(BuildPathTree(graph, pins[i].pattern));
    const int steps = pins[i].position - from_position;
    pin_reach.emplace_back(graph, pins[i].pattern, steps);
    if (!pin_reach.back().at(steps)[static_cast<size_t>(from_pattern)]) {
      return MakeError("pattern " + std::to_string(pins[i].pattern) +
                       " cannot be at walk position " + std::to_string(pins[i].position) +
                       " after pattern " + std::to_string(from_pattern) + " at position " +
                       std::to_string(from_position));
    }
  }
  // End pin: can[R][v] = a walk whose entry v starts with R frames left can end with the last
  // pattern (natural pattern lengths). Beyond the horizon the graph is assumed flexible enough.
  const bool end_pinned = settings.end_pattern.has_value();
  int horizon = 0;
  std::vector<std::vector<char>> can;
  if (end_pinned) {
    int longest = 1;
    for (int u = 0; u < n; ++u) longest = std::max(longest, patterns.FramesOf(u));
    horizon = static_cast<int>(std::min<long long>(output_frames, 4LL * longest * n + longest));
    can.assign(static_cast<size_t>(horizon) + 1, std::vector<char>(static_cast<size_t>(n), 0));
    const int t = *settings.end_pattern;
    for (int r = 1; r <= horizon; ++r) {
      for (int v = 0; v < n; ++v) {
        const int len = patterns.FramesOf(v);
        bool ok = v == t && len >= r;
        if (!ok && len < r) {
          for (int e : graph.out[v]) ok = ok || can[r - len][graph.edges[e].to];
        }
        can[r][v] = ok ? 1 : 0;
      }
    }
  }
  auto end_allows = [&](long long frames_left, int v) {
    return !end_pinned || frames_left > horizon || can[frames_left][v];
  };
  // Loop: closes[r][v] = a walk whose entry v starts with exactly r frames left ends exactly at
  // the output's end with a pattern that has an edge back to the start (natural lengths).
  // Beyond the horizon the graph is assumed flexible enough; within it (twice the output, so the
  // nearest longer loop is seen too) the loop's length is chosen among the lengths closed walks
  // have near the asked one (LoopLengthChoice, ChooseLoop).
  LoopSearch loop_search;
  int loop_horizon = 0;
  std::vector<std::vector<char>> closes;
  if (settings.loop) {
    if (end_pinned)
      return MakeError("a loop ends where it starts; it cannot also pin the last pattern");
    for (int length : entry_frames) {
      if (length > 0)
        return MakeError("a loop keeps its patterns' own lengths; it cannot be beat-synced");
    }
    std::vector<char> returns(static_cast<size_t>(n), 0);
    bool any_return = false;
    for (const GraphEdge& e : graph.edges) {
      if (e.to == *start && !graph.excluded[e.from]) returns[static_cast<size_t>(e.from)] = 1;
      any_return = any_return || (e.to == *start && !graph.excluded[e.from]);
    }
    if (!any_return) {
      return MakeError("no edge leads back to the start pattern " + std::to_string(*start) +
                       "; a loop cannot close there");
    }
    int longest = 1;
    for (int u = 0; u < n; ++u) longest = std::max(longest, patterns.FramesOf(u));
    loop_horizon = static_cast<int>(
        std::min<long long>(std::max<long long>(2LL * output_frames, 1LL * longest * n) + longest,
                            4LL * longest * n + 2LL * longest));
    closes.assign(static_cast<size_t>(loop_horizon) + 1,
                  std::vector<char>(static_cast<size_t>(n), 0));
    for (int r = 1; r <= loop_horizon; ++r) {
      for (int v = 0; v < n; ++v) {
        if (graph.excluded[v]) continue;
        const int len = patterns.FramesOf(v);
        bool ok = returns[static_cast<size_t>(v)] && len == r;
        if (!ok && len < r) {
          for (int e : graph.out[v]) ok = ok || closes[r - len][graph.edges[e].to];
        }
        closes[r][v] = ok ? 1 : 0;
      }
    }
    if (output_frames <= loop_horizon) {
      loop_search = LoopLengthCandidates(closes, *start, output_frames, patterns, graph);
      if (loop_search.lengths.empty()) {
        return MakeError("no closed walk through the motion graph returns to pattern " +
                         std::to_string(*start));
      }
    }
  }
  // Nearest length within the loop horizon a closed walk starting with `v` reaches, or -1.
  auto nearest_close = [&](long long frames_left, int v) {
    int best = -1;
    for (int r = 1; r <= loop_horizon; ++r) {
      if (!closes[r][v]) continue;
      if (best < 0 || std::abs(r - frames_left) <= std::abs(best - frames_left)) best = r;
    }
    return best;
  };

  const std::mt19937_64 rng_after_start = rng;
  auto walk_to = [&](long long target_frames, const TaskContext& walk_task) -> Result<Walk> {
    std::mt19937_64 walk_rng = rng_after_start;
    Walk walk;
    walk.visits.assign(n, 0);
    walk.failures.assign(n, 0);
    int c = *start;
    walk.patterns.push_back(c);
    walk.visits[c] = 1;
    if (end_pinned && !end_allows(output_frames, c)) {
      return MakeError("the last pattern " + std::to_string(*settings.end_pattern) +
                       " cannot end a dance of " + std::to_string(output_frames) +
                       " frames that starts with pattern " + std::to_string(c));
    }
    long long covered = length_of(0, c);
    size_t next_pin = 0;
    std::vector<int> tied;
    while (covered < target_frames) {
      if (walk.patterns.size() % 1024 == 0) {
        if (walk_task.Cancelled()) return CancelledError();
        walk_task.Report(static_cast<double>(covered) / output_frames);
      }
      const size_t entry = walk.patterns.size();
      if (graph.out[c].empty()) {
        return MakeError("pattern " + std::to_string(c) +
                         " has no outgoing edge; the motion graph is not strongly connected");
      }
      int chosen = -1;
      const bool pinned = next_pin < pins.size();
      const int remaining = pinned ? pins[next_pin].position - static_cast<int>(entry) + 1 : 0;
      // Tight: the pin is exactly as many hops away as steps remain; follow the cheapest such path.
      if (pinned && pin_trees[next_pin].hops[c] >= remaining) chosen = pin_trees[next_pin].next[c];
      if (chosen < 0) {
        double best = -1.0;
        tied.clear();
        for (int e : graph.out[c]) {
          const int q = graph.edges[e].to;
          if (pinned && !pin_reach[next_pin].at(remaining - 1)[static_cast<size_t>(q)]) continue;
          if (!pinned && !end_allows(output_frames - covered, q)) continue;
          const long long left = target_frames - covered;
          if (settings.loop && left <= loop_horizon && !closes[static_cast<size_t>(left)][q])
            continue;
          const double score = SnakeScore(graph.out_degree(q), walk.visits[q], walk.failures[q]);
          if (score > best * (1.0 + 1e-12)) {
            best = score;
            tied.assign(1, e);
          } else if (score >= best * (1.0 - 1e-12)) {
            tied.push_back(e);
          }
        }
        if (tied.empty() && settings.loop && !pinned) {
          // No successor closes the loop at the length asked: round it to the nearest one a
          // successor's closed walk reaches.
          int best_left = -1;
          const long long left = target_frames - covered;
          for (int e : graph.out[c]) {
            const int r = nearest_close(left, graph.edges[e].to);
            if (r < 0) continue;
            if (best_left < 0 || std::abs(r - left) < std::abs(best_left - left)) {
              best_left = r;
              tied.assign(1, e);
            }
          }
          if (best_left > 0) target_frames = covered + best_left;
        }
        if (tied.empty()) return MakeError("the walk is stuck at pattern " + std::to_string(c));
        if (settings.tie_break == TieBreak::kSeededRandom) {
          chosen = graph.edges[tied[walk_rng() % tied.size()]].to;
        } else {
          // out[c] is sorted by (cost, target): the first tied edge is the cheapest.
          chosen = graph.edges[tied.front()].to;
        }
      }
      if (walk.visits[chosen] > 0) ++walk.failures[c];
      ++walk.visits[chosen];
      c = chosen;
      walk.patterns.push_back(c);
      covered += length_of(entry, c);
      if (pinned && static_cast<int>(entry) == pins[next_pin].position) ++next_pin;
    }
    if (next_pin < pins.size()) {
      return MakeError("the output ends before walk position " +
                       std::to_string(pins[next_pin].position) + " (pinned to pattern " +
                       std::to_string(pins[next_pin].pattern) + ")");
    }
    if (end_pinned && walk.patterns.back() != *settings.end_pattern) {
      return MakeError("the last pattern " + std::to_string(*settings.end_pattern) +
                       " cannot end a dance of " + std::to_string(output_frames) +
                       " frames here; try another length or start");
    }
    if (settings.loop) {
      bool closed = false;
      for (int e : graph.out[walk.patterns.back()]) closed = closed || graph.edges[e].to == *start;
      if (!closed || covered != target_frames) {
        return MakeError("the loop cannot return to pattern " + std::to_string(*start) +
                         " with these pins; try another length or start");
      }
    }
    walk.frames = covered;
    walk_task.Report(1.0);
    return walk;
  };
  if (loop_search.lengths.empty()) {
    Result<Walk> plain = walk_to(output_frames, task);
    if (plain.ok() && settings.loop) plain->loop_choice.asked_frames = output_frames;
    return plain;
  }
  return ChooseLoop(loop_search, output_frames, task, walk_to);
}

}  // namespace choros
