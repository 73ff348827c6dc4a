#include "core/base/limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace choros {

// Both limits, whole and huge counts, NaN; the message names the limit and, for values, how many
// frames of this skeleton would fit.
TEST(ClipLimits, CheckClipSizeNamesTheLimit) {
  EXPECT_TRUE(CheckClipSize(kMaxClipFrames, 1, "the dance").ok());
  EXPECT_TRUE(CheckClipSize(static_cast<double>(kMaxClipValues / 64), 64, "the dance").ok());
  EXPECT_EQ(CheckClipSize(2147483647.0, 60, "the dance").error().message,
            "the dance would have 2147483647 frames; a clip may have at most 16777216");
  EXPECT_EQ(CheckClipSize(3e301, 60, "the dance").error().message,
            "the dance would have 3e+301 frames; a clip may have at most 16777216");
  EXPECT_EQ(CheckClipSize(std::numeric_limits<double>::infinity(), 60, "the dance").error().message,
            "the dance would have inf frames; a clip may have at most 16777216");
  EXPECT_EQ(CheckClipSize(3000000, 66, "the take").error().message,
            "the take would have 3000000 frames x 66 channels = 198000000 values; a clip may have "
            "at most 134217728 (2033601 frames of this skeleton)");
  EXPECT_EQ(CheckClipSize(std::nan(""), 3, "the take").error().message,
            "the take has no valid frame count");
}

}  // namespace choros
