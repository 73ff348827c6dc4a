// The synthetic dances of the segmentation benchmarks: 60 rotation channels (root + 19 joints), 2 s
// periods, 4 figure variants, generated once per period count (300 periods: 10 minutes at 30 fps).
#pragma once

#include <map>

#include "tests/analysis/synthetic_dance.h"

namespace choros::bench {

inline const testing::SyntheticDance& SegmentationDance(int periods) {
  static std::map<int, testing::SyntheticDance> cache;
  auto it = cache.find(periods);
  if (it == cache.end()) {
    testing::SyntheticDanceSettings s;
    s.seed = 42;
    s.periods = periods;
    s.period_s = 2.0;
    s.joint_count = 19;
    s.noise_deg = 1.0;
    s.period_jitter = 0.05;
    it = cache.emplace(periods, testing::MakeSyntheticDance(s)).first;
  }
  return it->second;
}

}  // namespace choros::bench
