// The tests' BVH generator (tests/support/tiny_bvh.h) read back by the BVH reader: the skeleton,
// channels and values it was asked for, and the Frames: line as given.
#include "tests/support/tiny_bvh.h"

#include <gtest/gtest.h>

#include <string>

#include "core/io/bvh_reader.h"

namespace choros {
namespace {

TEST(TinyBvh, DefaultTakeReadsBackAsDescribed) {
  const std::string text = testing::TinyBvhText({});
  Result<BvhReadResult> read = ParseBvh(text, "tiny.bvh");
  ASSERT_TRUE(read.ok()) << read.error().Format();
  EXPECT_TRUE(read->warnings.empty());
  const Clip& clip = read->clip;
  ASSERT_EQ(clip.skeleton.joints.size(), 3u);
  EXPECT_EQ(clip.skeleton.joints[0].name, "Hips");
  EXPECT_EQ(clip.skeleton.joints[1].name, "Spine");
  EXPECT_EQ(clip.skeleton.joints[1].parent, 0);
  EXPECT_EQ(clip.skeleton.joints[1].offset, Eigen::Vector3d(0, 150, 0));
  EXPECT_EQ(clip.skeleton.joints[1].channels,
            (std::vector<Channel>{Channel::kZrotation, Channel::kXrotation, Channel::kYrotation}));
  EXPECT_TRUE(clip.skeleton.joints[2].end_site);
  EXPECT_EQ(clip.skeleton.joints[2].offset, Eigen::Vector3d(0, 20, 0));
  ASSERT_EQ(clip.frame_count(), 3);
  ASSERT_EQ(clip.values.cols(), 9);
  EXPECT_NEAR(clip.frame_rate_hz, 30.0, 1e-3);
  EXPECT_EQ(clip.values(2, 0), 2.0);
  EXPECT_EQ(clip.values(1, 3), 5.0);
  EXPECT_EQ(clip.values(2, 6), 30.0);
}

TEST(TinyBvh, ChainRootChannelsAndFrameLinesAreWrittenAsGiven) {
  testing::TinyBvh bvh = testing::SnakeBvh();
  bvh.root_channels = "Xposition Yposition Zposition";
  bvh.frames = {"1 2 3 0 0 0 0 0 0", "4 5 6.5 0 0 0 0 0 0"};
  Result<BvhReadResult> read = ParseBvh(testing::TinyBvhText(bvh), "snake.bvh");
  ASSERT_TRUE(read.ok()) << read.error().Format();
  const Skeleton& skeleton = read->clip.skeleton;
  ASSERT_EQ(skeleton.joints.size(), 4u);
  EXPECT_EQ(skeleton.joints[0].name, "a");
  EXPECT_EQ(skeleton.joints[0].channels.size(), 3u);
  EXPECT_EQ(skeleton.joints[2].name, "c");
  EXPECT_EQ(skeleton.joints[2].parent, 1);
  EXPECT_EQ(skeleton.joints[3].offset, Eigen::Vector3d(10, 0, 0));
  EXPECT_EQ(read->clip.values(1, 2), 6.5);
  // The Frames: line as given (line 22: one line a token group), here more rows than the bytes
  // can hold, which the reader refuses at that line.
  bvh.frames_line = "Frames: 9";
  read = ParseBvh(testing::TinyBvhText(bvh), "snake.bvh");
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().Format().find("snake.bvh:22:9: Frames: 9"), std::string::npos)
      << read.error().Format();
}

}  // namespace
}  // namespace choros
