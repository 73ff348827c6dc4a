// Test helpers shared by the test programs (header-only: each program includes what it uses).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <utility>

#include "core/motion/clip.h"
#include "core/sample/sample_dance.h"

namespace choros::testing {

// A generated take of `periods` periods (the built-in sample dance); null, with a test failure,
// when the generator refuses the settings.
inline std::shared_ptr<const Clip> SampleTake(int periods, double frame_rate_hz = 30.0,
                                              std::uint64_t seed = 1, double period_s = 1.6) {
  SampleDanceSettings settings;
  settings.periods = periods;
  settings.period_s = period_s;
  settings.frame_rate_hz = frame_rate_hz;
  settings.seed = seed;
  Result<SampleDance> sample = GenerateSampleDance(settings);
  EXPECT_TRUE(sample.ok()) << sample.error().message;
  if (!sample.ok()) return nullptr;
  return std::make_shared<const Clip>(std::move(sample->clip));
}

}  // namespace choros::testing
