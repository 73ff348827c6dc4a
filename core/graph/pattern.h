// Patterns: the segments of one or more takes that become the nodes of the motion graph.
//
// Validity rules (BuildPatternSet checks them): at least one take; every take is a valid Clip with
// the first take's skeleton (CompareSkeletons) and frame rate; one boundary list per take, each
// strictly increasing inside [0, frame_count] with at least two entries (boundaries b_0 < ... < b_p
// give the p patterns [b_{k-1}, b_k)). Pattern ids are dense, 0-based, in take order.
#pragma once

#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"

namespace choros {

struct Pattern {
  int id = 0;         // index into PatternSet::patterns (and node of the motion graph)
  int take = 0;       // index into PatternSet::takes
  FrameRange frames;  // half-open, in the take's frames
  friend bool operator==(const Pattern&, const Pattern&) = default;
};

struct PatternSet {
  std::vector<Clip> takes;  // owned copies; all share takes[0].skeleton and frame rate
  std::vector<Pattern> patterns;

  [[nodiscard]] int size() const { return static_cast<int>(patterns.size()); }
  [[nodiscard]] const Clip& ClipOf(int pattern) const { return takes[patterns[pattern].take]; }
  [[nodiscard]] int FramesOf(int pattern) const { return patterns[pattern].frames.size(); }
  // True when v directly follows u in the same recording (the take's own successor).
  [[nodiscard]] bool IsRecordedSuccessor(int u, int v) const;
};

// Builds the pattern set. `boundaries[t]` are the boundaries of take t (Segmentation::boundaries).
Result<PatternSet> BuildPatternSet(std::vector<Clip> takes,
                                   const std::vector<std::vector<int>>& boundaries);

}  // namespace choros
