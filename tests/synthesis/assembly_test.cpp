#include "core/synthesis/assembly.h"

#include <gtest/gtest.h>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "tests/synthesis/test_util.h"

namespace choros {
namespace {

// Columns of ArmClip(n, kRootRotationYxz): 0-2 root X Y Z position, 3 root Y (yaw), 4 root X, 5
// root Z, 6-8 arm Z X Y. One take, two patterns of 10 frames: pattern 0 walks +Z facing +Z (yaw 0),
// pattern 1 walks +X facing +X (yaw 90). Height oscillates.
PatternSet WalkingPatterns() {
  Clip clip = testing::ArmClip(20, testing::kRootRotationYxz);
  for (int f = 0; f < 20; ++f) {
    clip.values(f, 1) = 1.0 + 0.1 * (f % 3);
    if (f < 10) {
      clip.values(f, 2) = 0.5 * f;
    } else {
      clip.values(f, 0) = 0.5 * (f - 10);
      clip.values(f, 3) = 90.0;
    }
  }
  return BuildPatternSet({clip}, {{0, 10, 20}}).value();
}

AssemblySettings NoBlend() {
  AssemblySettings settings;
  settings.seam_blend_s = 0.0;
  return settings;
}

}  // namespace

TEST(AssembleDance, ContinuesRootPositionAndHeading) {
  const PatternSet patterns = WalkingPatterns();
  Result<AssembledDance> dance = AssembleDance(patterns, {0, 1, 0}, 30, {}, NoBlend(), {});
  ASSERT_TRUE(dance.ok()) << dance.error().message;
  const Eigen::MatrixXd& v = dance->clip.values;
  ASSERT_EQ(v.rows(), 30);
  EXPECT_EQ(dance->seams, (std::vector<int>{10, 20}));
  // The dancer keeps walking straight on +Z with yaw 0 the whole time, 0.5 per frame.
  for (int f = 0; f < 30; ++f) {
    EXPECT_NEAR(v(f, 0), 0.0, 1e-9) << f;
    EXPECT_NEAR(v(f, 2), 0.5 * f, 1e-9) << f;
    EXPECT_NEAR(NearestAlias(v(f, 3), 0.0), 0.0, 1e-9) << f;
    EXPECT_DOUBLE_EQ(v(f, 1), 1.0 + 0.1 * ((f < 20 ? f : f - 20) % 3));  // height kept
  }
}

TEST(AssembleDance, CutsTheLastPatternToTheExactLength) {
  const PatternSet patterns = WalkingPatterns();
  Result<AssembledDance> dance = AssembleDance(patterns, {1, 0, 1}, 23, {}, {}, {});
  ASSERT_TRUE(dance.ok());
  EXPECT_EQ(dance->clip.frame_count(), 23);
  EXPECT_EQ(dance->seams, (std::vector<int>{10, 20}));
  EXPECT_EQ(AssembleDance(patterns, {1, 0}, 23, {}, {}, {}).error().message,
            "the walk covers 20 frames but 23 were asked for");
  EXPECT_EQ(AssembleDance(patterns, {}, 23, {}, {}, {}).error().message, "the walk is empty");
  EXPECT_EQ(AssembleDance(patterns, {0, 4}, 10, {}, {}, {}).error().message,
            "walk entry 1 names pattern 4, which does not exist");
}

TEST(AssembleDance, InPlaceKeepsTheHorizontalRootFixed) {
  AssemblySettings settings;
  settings.in_place = true;
  Result<AssembledDance> dance =
      AssembleDance(WalkingPatterns(), {0, 1, 0, 1}, 40, {}, settings, {});
  ASSERT_TRUE(dance.ok());
  EXPECT_LT(dance->clip.values.col(0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(dance->clip.values.col(2).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(AssembleDance, UnwrapsAnglesAcrossSeamsAndPicksTheEquivalentEulerTriple) {
  Clip clip = testing::ArmClip(20, testing::kRootRotationYxz);
  for (int f = 0; f < 10; ++f) clip.values.row(f).segment<3>(6) << 179.0, 20.0, 30.0;
  // The arm rotation (180, 20, 30), one degree on, written as its flipped triple (0, 160, -150).
  for (int f = 10; f < 20; ++f) clip.values.row(f).segment<3>(6) << 0.0, 160.0, -150.0;
  const PatternSet patterns = BuildPatternSet({clip}, {{0, 10, 20}}).value();
  Result<AssembledDance> dance = AssembleDance(patterns, {0, 1}, 20, {}, NoBlend(), {});
  ASSERT_TRUE(dance.ok());
  const Eigen::Vector3d at_seam = dance->clip.values.row(10).segment<3>(6).transpose();
  EXPECT_LT((at_seam - Eigen::Vector3d(180.0, 20.0, 30.0)).norm(), 1e-9);
  // Same pose as the source frame.
  const Eigen::Matrix3Xd source = WorldPositionsAt(clip, 10);
  const Eigen::Matrix3Xd output = WorldPositionsAt(dance->clip, 10);
  EXPECT_LT((source - output).norm(), 1e-9);
}

TEST(AssembleDance, ResamplesEntriesToTargetLengths) {
  Clip clip = testing::ArmClip(21, testing::kRootRotationYxz);
  for (int f = 0; f < 21; ++f) clip.values(f, 7) = 2.0 * f;
  const PatternSet patterns = BuildPatternSet({clip}, {{0, 10, 21}}).value();
  Result<AssembledDance> dance = AssembleDance(patterns, {0, 0}, 40, {20, 20}, NoBlend(), {});
  ASSERT_TRUE(dance.ok());
  // Source time j * 10 / 20 = j / 2 frames; the frame after the pattern (20 degrees) closes it.
  for (int j = 0; j < 20; ++j) EXPECT_NEAR(dance->clip.values(j, 7), j, 1e-12);
  EXPECT_EQ(dance->seams, (std::vector<int>{20}));
}

TEST(AssembleDance, SeamBlendRemovesTheStepButKeepsTheVelocity) {
  Clip clip = testing::ArmClip(60, testing::kRootRotationYxz);
  for (int f = 0; f < 60; ++f) clip.values(f, 7) = f < 30 ? 1.0 * f : 40.0 + 1.0 * (f - 30);
  const PatternSet patterns = BuildPatternSet({clip}, {{0, 30, 60}}).value();
  AssemblySettings settings;
  settings.seam_blend_s = 0.2;  // 6 frames at 30 fps
  Result<AssembledDance> dance = AssembleDance(patterns, {0, 1}, 60, {}, settings, {});
  ASSERT_TRUE(dance.ok());
  const Eigen::VectorXd x = dance->clip.values.col(7);
  // Without the blend frame 30 jumps by 11 degrees (29 -> 40); with it every step is close to 1.
  for (int f = 1; f < 60; ++f) EXPECT_NEAR(x[f] - x[f - 1], 1.0, 1.5) << f;
  EXPECT_DOUBLE_EQ(x[10], 10.0);  // far from the seam nothing moves
  EXPECT_DOUBLE_EQ(x[50], 60.0);
  EXPECT_NEAR(x[30] - x[29], 1.0, 1e-12);
  settings.seam_blend_s = -1.0;
  EXPECT_EQ(AssembleDance(patterns, {0, 1}, 60, {}, settings, {}).error().message,
            "the seam blend must be a duration of 0 seconds or more");
}

TEST(ResampleFrames, HoldsTheLastFrameWithoutSuccessor) {
  Eigen::MatrixXd frames(2, 1);
  frames << 0.0, 4.0;
  const Eigen::MatrixXd out = ResampleFrames(frames, 4);
  EXPECT_EQ(out.rows(), 4);
  EXPECT_DOUBLE_EQ(out(1, 0), 2.0);
  EXPECT_DOUBLE_EQ(out(3, 0), 4.0);
}

}  // namespace choros
