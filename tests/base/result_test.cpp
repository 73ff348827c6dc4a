#include "core/base/result.h"

#include <gtest/gtest.h>

#include "core/base/task.h"

namespace choros {

TEST(Error, FormatsFileLineAndColumn) {
  EXPECT_EQ(MakeFileError("a.bvh", 3, 7, "bad number").Format(), "a.bvh:3:7: bad number");
  EXPECT_EQ(MakeFileError("a.bvh", 3, 0, "bad").Format(), "a.bvh:3: bad");
  EXPECT_EQ(MakeFileError("a.bvh", 0, 0, "bad").Format(), "a.bvh: bad");
  EXPECT_EQ(MakeError("plain").Format(), "plain");
}

TEST(Result, HoldsValueOrError) {
  Result<int> good = 4;
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 4);
  Result<int> bad = MakeError("nope");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "nope");
  Status s = MakeError("x");
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(Status::Ok().ok());
}

TEST(TaskContext, SubRangesMapProgressAndShareCancel) {
  std::atomic<bool> cancel{false};
  double last = -1;
  TaskContext ctx(&cancel, [&](double f) { last = f; });
  TaskContext sub = ctx.Sub(0.5, 1.0);
  sub.Report(0.5);
  EXPECT_DOUBLE_EQ(last, 0.75);
  EXPECT_FALSE(sub.Cancelled());
  cancel = true;
  EXPECT_TRUE(sub.Cancelled());
  EXPECT_TRUE(IsCancelledError(CancelledError()));
}

}  // namespace choros
