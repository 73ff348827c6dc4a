#include "core/io/bvh_reader.h"

#include <gtest/gtest.h>

namespace choros {
namespace {
TEST(BvhReader, RejectsEmptyFile) {
  const Result<BvhReadResult> r = ParseBvh("", "empty.bvh");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().Format(), "empty.bvh:1:1: file is empty (expected HIERARCHY)");
}
}  // namespace
}  // namespace choros
