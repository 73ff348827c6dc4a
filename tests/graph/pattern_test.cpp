#include "core/graph/pattern.h"

#include <gtest/gtest.h>

#include "core/graph/motion_graph.h"
#include "tests/support/arm_clip.h"

namespace choros {
namespace {

// `frames` frames of a slow arm swing.
Clip ArmClip(int frames, double arm_length = 1.0) {
  Clip clip = testing::ArmClip(frames, testing::kRootRotationZyx, arm_length);
  for (int f = 0; f < frames; ++f) clip.values(f, 6) = 3.0 * f;
  return clip;
}

}  // namespace

TEST(PatternSet, NumbersPatternsAcrossTakes) {
  Result<PatternSet> set = BuildPatternSet({ArmClip(30), ArmClip(20)}, {{0, 10, 30}, {5, 20}});
  ASSERT_TRUE(set.ok()) << set.error().message;
  ASSERT_EQ(set->size(), 3);
  EXPECT_EQ(set->patterns[2], (Pattern{2, 1, {5, 20}}));
  EXPECT_TRUE(set->IsRecordedSuccessor(0, 1));
  EXPECT_FALSE(set->IsRecordedSuccessor(1, 2));
  EXPECT_FALSE(set->IsRecordedSuccessor(1, 0));
}

TEST(PatternSet, RejectsAnotherSkeletonNamingTheDifference) {
  Clip other = ArmClip(20, 2.0);
  other.name = "big";
  Result<PatternSet> set = BuildPatternSet({ArmClip(20), other}, {{0, 20}, {0, 20}});
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.error().message,
            "take 1 ('big') has another skeleton than take 0: joint 2 ('arm_end') has a different "
            "offset (1 0 0 vs 2 0 0)");
}

TEST(PatternSet, RejectsBadBoundaries) {
  EXPECT_EQ(BuildPatternSet({ArmClip(20)}, {{0, 25}}).error().message,
            "take 0 ('arm'): boundary 25 lies outside [0, 20]");
  EXPECT_EQ(BuildPatternSet({ArmClip(20)}, {{0, 10, 10}}).error().message,
            "take 0 ('arm'): boundaries must be strictly increasing (10 then 10)");
  EXPECT_EQ(BuildPatternSet({ArmClip(20)}, {{0}}).error().message,
            "take 0 ('arm') needs at least 2 boundaries (one pattern)");
  EXPECT_EQ(BuildPatternSet({ArmClip(20)}, {}).error().message,
            "got boundaries for 0 takes but 1 takes");
  EXPECT_EQ(BuildPatternSet({}, {}).error().message,
            "no takes given; need at least one motion clip");
}

TEST(TransitionCosts, DistanceOfRootRelativeLastAndFirstPoses) {
  Clip clip = ArmClip(20);
  clip.values.col(0).setLinSpaced(20, 0.0, 50.0);  // travelling root does not matter
  Result<PatternSet> set = BuildPatternSet({clip}, {{0, 10, 20}});
  ASSERT_TRUE(set.ok());
  const Eigen::MatrixXd w = TransitionCosts(*set, {});
  // Pattern 0 ends with the arm at 27 degrees, pattern 1 starts at 30: the tip moves by a chord.
  const double chord = 2.0 * std::sin(3.0 / 2.0 * M_PI / 180.0);
  EXPECT_NEAR(w(0, 1), chord, 1e-12);
  const double far = 2.0 * std::sin((57.0 - 0.0) / 2.0 * M_PI / 180.0);
  EXPECT_NEAR(w(1, 0), far, 1e-12);
  EXPECT_NEAR(w(0, 0), 2.0 * std::sin(27.0 / 2.0 * M_PI / 180.0), 1e-12);
}

TEST(TransitionCosts, HeadingInvariantIgnoresRootYaw) {
  Clip clip = ArmClip(20);
  for (int f = 10; f < 20; ++f) {
    clip.values(f, 4) = 70.0;  // root yaw about Y (the up axis)
    clip.values(f, 6) = 0.0;
  }
  for (int f = 0; f < 10; ++f) clip.values(f, 6) = 0.0;
  Result<PatternSet> set = BuildPatternSet({clip}, {{0, 10, 20}});
  ASSERT_TRUE(set.ok());
  EXPECT_GT(TransitionCosts(*set, {})(0, 1), 0.5);
  GraphSettings invariant;
  invariant.heading_invariant = true;
  EXPECT_NEAR(TransitionCosts(*set, invariant)(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(RootHeadingDegrees(clip, 15, 1), 70.0, 1e-9);
}

TEST(BuildMotionGraph, SinglePatternIsAnError) {
  Result<PatternSet> set = BuildPatternSet({ArmClip(20)}, {{0, 20}});
  ASSERT_TRUE(set.ok());
  EXPECT_EQ(BuildMotionGraph(*set, {}, {}, {}).error().message,
            "need at least 2 patterns to build a motion graph, got 1");
}

}  // namespace choros
