#include "core/sample/sample_dance.h"

#include <gtest/gtest.h>

namespace choros {
namespace {

TEST(SampleDance, DefaultSettingsGiveAValidClip) {
  const Result<SampleDance> dance = GenerateSampleDance();
  ASSERT_TRUE(dance.ok()) << dance.error().message;
  EXPECT_TRUE(dance->clip.Validate().ok());
  EXPECT_EQ(dance->period_starts.size(), 16u);
  EXPECT_EQ(dance->dance_end_frame, dance->clip.frame_count());
}

}  // namespace
}  // namespace choros
