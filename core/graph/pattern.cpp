#include "core/graph/pattern.h"

#include <string>

namespace choros {

bool PatternSet::IsRecordedSuccessor(int u, int v) const {
  const Pattern& a = patterns[u];
  const Pattern& b = patterns[v];
  return a.take == b.take && a.frames.end == b.frames.begin;
}

Result<PatternSet> BuildPatternSet(std::vector<Clip> takes,
                                   const std::vector<std::vector<int>>& boundaries) {
  if (takes.empty()) return MakeError("no takes given; need at least one motion clip");
  if (boundaries.size() != takes.size()) {
    return MakeError("got boundaries for " + std::to_string(boundaries.size()) + " takes but " +
                     std::to_string(takes.size()) + " takes");
  }
  PatternSet set;
  for (size_t t = 0; t < takes.size(); ++t) {
    const std::string take_name =
        "take " + std::to_string(t) + (takes[t].name.empty() ? "" : " ('" + takes[t].name + "')");
    if (Status s = takes[t].Validate(); !s.ok())
      return MakeError(take_name + ": " + s.error().message);
    if (t > 0) {
      if (Status s = CompareSkeletons(takes[0].skeleton, takes[t].skeleton); !s.ok()) {
        return MakeError(take_name + " has another skeleton than take 0: " + s.error().message);
      }
      if (takes[t].frame_rate_hz != takes[0].frame_rate_hz) {
        return MakeError(take_name + " runs at " + std::to_string(takes[t].frame_rate_hz) +
                         " fps but take 0 at " + std::to_string(takes[0].frame_rate_hz) +
                         " fps; resample the takes to one frame rate");
      }
    }
    const std::vector<int>& b = boundaries[t];
    if (b.size() < 2) return MakeError(take_name + " needs at least 2 boundaries (one pattern)");
    for (size_t k = 0; k < b.size(); ++k) {
      if (b[k] < 0 || b[k] > takes[t].frame_count()) {
        return MakeError(take_name + ": boundary " + std::to_string(b[k]) + " lies outside [0, " +
                         std::to_string(takes[t].frame_count()) + "]");
      }
      if (k > 0 && b[k] <= b[k - 1]) {
        return MakeError(take_name + ": boundaries must be strictly increasing (" +
                         std::to_string(b[k - 1]) + " then " + std::to_string(b[k]) + ")");
      }
      if (k > 0) {
        set.patterns.push_back(
            {static_cast<int>(set.patterns.size()), static_cast<int>(t), {b[k - 1], b[k]}});
      }
    }
  }
  set.takes = std::move(takes);
  return set;
}

}  // namespace choros
