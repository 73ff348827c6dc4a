// Snake walk (ALGORITHM.md section 5): a walk through the motion graph that prefers patterns not
// yet used and avoids leaving nodes towards already-visited ones.
//
// score(q) = deg(q) / (D_u + D_v + D_f), D_u = 1 - sgn M(q), D_v = deg(q) (sgn M(q) + sgn F(q)),
// D_f = M(q) 2^F(q), deg = out-degree, M(q) = times q was traversed (the start counts once),
// F(q) = times q was left towards an already-visited node. Ties: cheapest W(c, q), then the lower
// id, or (tie_break = kSeededRandom) a seeded random choice among the tied candidates.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/graph/motion_graph.h"
#include "core/graph/pattern.h"

namespace choros {

enum class TieBreak { kCheapest, kSeededRandom };

// The walk entry `position` (0 = the start) must be `pattern`.
struct WalkPin {
  int position = 0;
  int pattern = 0;
  friend bool operator==(const WalkPin&, const WalkPin&) = default;
};

struct WalkSettings {
  std::optional<int> start_pattern;  // pinned start; else chosen from `seed`
  std::uint64_t seed = 1;            // start choice and kSeededRandom tie-breaks
  TieBreak tie_break = TieBreak::kCheapest;
  // Pins at given walk positions (position > 0, distinct). The walk reaches each pin exactly at its
  // position: it never moves further (in hops) from the pin than the steps left, and once the hops
  // left equal the steps left it follows the cheapest (in W) of the shortest-hop paths.
  std::vector<WalkPin> pins;
  // The last walk entry: near the end the snake only takes patterns from which the remaining frames
  // can be filled by a walk ending with it (exact for natural pattern lengths).
  std::optional<int> end_pattern;
  // A closed loop: the entries, each at its own length, cover the output exactly and the last
  // pattern has an edge back to the first, so the dance can repeat through a graph edge. Its
  // length is chosen among the lengths closed walks have near output_frames (LoopLengthChoice):
  // the one whose walk plays the most distinct patterns, the nearest (then the longer) on a tie.
  // Walk::frames says which. Not with end_pattern or entry lengths.
  bool loop = false;
  [[nodiscard]] Status Validate() const;
  friend bool operator==(const WalkSettings&, const WalkSettings&) = default;
};

// How a loop's length was chosen. A closed walk of whole patterns rarely lasts exactly the asked
// length, and the nearest length one has can be reachable only through a few patterns (a dance
// of 47-49 frame patterns asked for 600 frames: 588 = twelve 49-frame patterns). So every length
// a closed walk has within `window_frames` of the asked one is walked, and the walk that plays the
// most distinct patterns wins. The window is half the median pattern length: rounding to whole
// patterns of equal length already moves a loop that far, so the choice never costs more length
// than the rounding does; it widens to the nearest length when none lies closer.
struct LoopLengthChoice {
  long long asked_frames = 0;
  long long nearest_frames = 0;  // the nearest length a closed walk has (the longer on a tie)
  int nearest_patterns = 0;      // distinct patterns the walk of that length plays
  int window_frames = 0;
  int lengths_tried = 0;  // closed-walk lengths within the window
  int chosen_patterns = 0;
  // "the asked length", "the nearest length a closed walk has", or why another one won.
  [[nodiscard]] std::string Reason(long long chosen_frames) const;
};

struct Walk {
  std::vector<int> patterns;  // pattern ids in order
  std::vector<int> visits;    // M(q) at the end, per node
  std::vector<int> failures;  // F(q) at the end, per node
  long long frames = 0;       // frames the entries cover (a loop: exactly its length)
  // A loop within the searched horizon: how its length was chosen (lengths_tried == 0 otherwise).
  LoopLengthChoice loop_choice;
};

// Walks until the entries cover at least `output_frames` frames. Entry i lasts
// `entry_frames[i]` frames when i < entry_frames.size() and entry_frames[i] > 0 (beat sync),
// else its pattern's own length. Errors: output_frames < 1, a start / pin / end pattern that does
// not exist or is excluded, a pinned last pattern that cannot start within the output, a graph that
// is not strongly connected and dead-ends.
Result<Walk> SnakeWalk(const MotionGraph& graph, const PatternSet& patterns,
                       const WalkSettings& settings, int output_frames,
                       const std::vector<int>& entry_frames, const TaskContext& task);

// The snake score of q given its out-degree and bookkeeping (exposed for tests and the graph view).
double SnakeScore(int out_degree, int visits, int failures);

}  // namespace choros
