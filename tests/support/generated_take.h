// The built-in sample dance as a shared take, for the tests and the benchmarks (gtest-free: the
// tests' checked wrapper is SampleTake in sample_take.h).
#pragma once

#include <cstdint>
#include <memory>
#include <utility>

#include "core/base/result.h"
#include "core/motion/clip.h"
#include "core/sample/sample_dance.h"

namespace choros::testing {

// A generated take of `periods` periods of about `period_s` seconds, or the generator's error.
inline Result<std::shared_ptr<const Clip>> GenerateSampleTake(int periods,
                                                              double frame_rate_hz = 30.0,
                                                              std::uint64_t seed = 1,
                                                              double period_s = 1.6) {
  SampleDanceSettings settings;
  settings.periods = periods;
  settings.period_s = period_s;
  settings.frame_rate_hz = frame_rate_hz;
  settings.seed = seed;
  Result<SampleDance> sample = GenerateSampleDance(settings);
  if (!sample.ok()) return sample.error();
  return std::make_shared<const Clip>(std::move(sample->clip));
}

}  // namespace choros::testing
