#include "ui/data/view_data.h"

#include <algorithm>

namespace choros::ui {

std::vector<WalkCounts> CountWalk(const std::vector<int>& walk, int pattern_count,
                                  int up_to_index) {
  std::vector<WalkCounts> counts(static_cast<size_t>(std::max(pattern_count, 0)));
  const auto valid = [&](int id) { return id >= 0 && id < pattern_count; };
  const int last = std::min(up_to_index, static_cast<int>(walk.size()) - 1);
  if (last < 0 || !valid(walk[0])) return counts;
  counts[static_cast<size_t>(walk[0])].traversals = 1;
  for (int i = 1; i <= last; ++i) {
    const int current = walk[static_cast<size_t>(i - 1)];
    const int next = walk[static_cast<size_t>(i)];
    if (!valid(current) || !valid(next)) continue;
    if (counts[static_cast<size_t>(next)].traversals > 0) {
      ++counts[static_cast<size_t>(current)].revisits;
    }
    ++counts[static_cast<size_t>(next)].traversals;
  }
  return counts;
}

}  // namespace choros::ui
