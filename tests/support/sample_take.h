// Test helpers shared by the test programs (header-only: each program includes what it uses).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

#include "core/motion/clip.h"
#include "tests/support/generated_take.h"

namespace choros::testing {

// A generated take of `periods` periods (the built-in sample dance); null, with a test failure,
// when the generator refuses the settings.
inline std::shared_ptr<const Clip> SampleTake(int periods, double frame_rate_hz = 30.0,
                                              std::uint64_t seed = 1, double period_s = 1.6) {
  Result<std::shared_ptr<const Clip>> take =
      GenerateSampleTake(periods, frame_rate_hz, seed, period_s);
  EXPECT_TRUE(take.ok()) << take.error().message;
  if (!take.ok()) return nullptr;
  return *take;
}

}  // namespace choros::testing
