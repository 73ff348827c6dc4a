#include "core/motion/kinematics.h"

#include <gtest/gtest.h>

#include "tests/support/arm_clip.h"

namespace choros {
namespace {
// Two frames of the arm take: the second moves the root 5 along X, turns it 90 degrees about Z and
// twists the arm 90 degrees about Y.
Clip TwoBoneClip() {
  Clip clip = testing::ArmClip(2);
  clip.values.row(1) << 5, 0, 0, 90, 0, 0, 0, 0, 90;
  return clip;
}
}  // namespace

TEST(Kinematics, RestPoseFollowsOffsets) {
  const Clip clip = TwoBoneClip();
  ASSERT_TRUE(clip.Validate().ok());
  const Eigen::Matrix3Xd p = WorldPositionsAt(clip, 0);
  EXPECT_TRUE(p.col(1).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(p.col(2).isApprox(Eigen::Vector3d(1, 1, 0)));
  EXPECT_DOUBLE_EQ(RestPoseExtent(clip.skeleton), 1.0);
}

// A standing skeleton `height` units tall: root -> head End Site straight up.
Skeleton StandingSkeleton(double height) {
  Skeleton skeleton;
  skeleton.joints = {Joint{"hips", -1, {0, 0, 0}, {Channel::kYrotation}, 0, false},
                     Joint{"head", 0, {0, height, 0}, {}, 0, true}};
  skeleton.AssignChannelColumns();
  return skeleton;
}

TEST(Skeleton, LengthUnitGuessCoversEveryExtentAndFlagsImplausibleHeights) {
  struct Case {
    double extent;
    const char* unit;
    double metres_per_unit;
    bool plausible;
  };
  const Case cases[] = {
      {1.7, "m", 1.0, true},
      {0.2, "m", 1.0, false},
      {30.0, "CMU units", 2.54 / 45.0, true},
      {5.0, "CMU units", 2.54 / 45.0, false},
      {68.0, "inches", 0.0254, true},
      {170.0, "cm", 0.01, true},
      {400.0, "cm", 0.01, false},
      {1700.0, "mm", 0.001, true},
      {90000.0, "mm", 0.001, false},
  };
  for (const Case& c : cases) {
    const LengthUnitGuess guess = GuessLengthUnit(StandingSkeleton(c.extent));
    EXPECT_STREQ(guess.name, c.unit) << "extent " << c.extent;
    EXPECT_DOUBLE_EQ(guess.metres_per_unit, c.metres_per_unit) << "extent " << c.extent;
    EXPECT_EQ(guess.plausible, c.plausible) << "extent " << c.extent;
  }
}

TEST(Kinematics, ComposesRotationsInChannelOrder) {
  const Clip clip = TwoBoneClip();
  const Eigen::Matrix3Xd p = WorldPositionsAt(clip, 1);
  // Root at x=5 rotated 90 about Z: arm offset (0,1,0) -> (-1,0,0). Arm twist about its Y turns the
  // tip offset (1,0,0) into (0,0,-1), then the root's Z turn leaves it at (0,0,-1).
  EXPECT_TRUE(p.col(0).isApprox(Eigen::Vector3d(5, 0, 0)));
  EXPECT_TRUE(p.col(1).isApprox(Eigen::Vector3d(4, 0, 0)));
  EXPECT_LT((p.col(2) - Eigen::Vector3d(4, 0, -1)).norm(), 1e-12);
  const Eigen::MatrixXd all = WorldPositions(clip);
  ASSERT_EQ(all.rows(), 2);
  ASSERT_EQ(all.cols(), 9);
  EXPECT_LT((all.row(1).segment<3>(6).transpose() - p.col(2)).norm(), 1e-12);
}

TEST(Clip, ValidateNamesTheProblem) {
  Clip clip = TwoBoneClip();
  clip.values(0, 3) = std::nan("");
  EXPECT_EQ(clip.Validate().error().message, "motion contains non-finite values");
  clip = TwoBoneClip();
  clip.frame_rate_hz = 0;
  EXPECT_EQ(clip.Validate().error().message,
            "frame rate must be a positive number of frames per second");
  clip = TwoBoneClip();
  clip.values = Eigen::MatrixXd::Zero(1, 4);
  EXPECT_EQ(clip.Validate().error().message, "motion has 4 channels but the skeleton declares 9");
}

}  // namespace choros
