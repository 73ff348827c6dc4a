#include "core/base/utf8.h"

#include <gtest/gtest.h>

namespace choros {
namespace {

TEST(Utf8, AcceptsWellFormedText) {
  EXPECT_TRUE(IsValidUtf8(""));
  EXPECT_TRUE(IsValidUtf8("Hips"));
  EXPECT_TRUE(IsValidUtf8("caf\xC3\xA9 \xCE\xA7\xCE\xBF\xCF\x81\xCF\x8C\xCF\x82 \xF0\x9F\x92\x83"));
  EXPECT_EQ(ToValidUtf8("caf\xC3\xA9"), "caf\xC3\xA9");
}

TEST(Utf8, ReplacesEveryMalformedByte) {
  EXPECT_FALSE(IsValidUtf8("caf\xE9"));  // Latin-1
  EXPECT_EQ(ToValidUtf8("caf\xE9.bvh"), "caf\xEF\xBF\xBD.bvh");
  EXPECT_FALSE(IsValidUtf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(IsValidUtf8("\xED\xA0\x80"));      // a surrogate
  EXPECT_FALSE(IsValidUtf8("\xF4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_FALSE(IsValidUtf8("\xE2\x82"));          // truncated
  EXPECT_EQ(ToValidUtf8("\xE2\x82"), "\xEF\xBF\xBD\xEF\xBF\xBD");
}

}  // namespace
}  // namespace choros
