// CarryRootMotionOnCharacterRoot against known answers: the sample dancer's skeleton under a floor
// root, its hips moved and turned by known amounts.
#include "core/retarget/character_root_motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "tests/support/arm_clip.h"
#include "tests/support/generated_take.h"

namespace choros {
namespace {

constexpr int kFrames = 24;

// The sample skeleton below a joint "root" at the origin; the hips 90 up and 3 forward of it.
Character FloorRootedCharacter() {
  Result<std::shared_ptr<const Clip>> take = testing::GenerateSampleTake(2);
  EXPECT_TRUE(take.ok());
  Skeleton skeleton;
  skeleton.joints.push_back(Joint{"root", -1, {0, 0, 0}, {}, 0, false});
  for (Joint joint : (*take)->skeleton.joints) {
    joint.parent += 1;
    if (joint.parent == 0) joint.offset = {0, 90, 3};
    skeleton.joints.push_back(std::move(joint));
  }
  skeleton.AssignChannelColumns();
  return CharacterFromSkeleton(skeleton, "floor_rooted.bvh");
}

// The rest pose with the hips travelling along X and Z, turning 7.5 degrees a frame about the
// vertical and bobbing.
Clip TravellingClip(const Character& character, int hips) {
  const Clip rest = CharacterRestClip(character, 30.0, {hips});
  Clip clip = rest;
  clip.values = rest.values.replicate(kFrames, 1);
  const Skeleton& s = clip.skeleton;
  for (int f = 0; f < kFrames; ++f) {
    clip.values(f, s.ChannelColumn(hips, Channel::kXposition)) += 4.0 * f;
    clip.values(f, s.ChannelColumn(hips, Channel::kZposition)) -= 2.0 * f;
    clip.values(f, s.ChannelColumn(hips, Channel::kYposition)) += 3.0 * std::sin(f);
    clip.values(f, s.ChannelColumn(hips, Channel::kYrotation)) += 7.5 * f;
  }
  return clip;
}

TEST(CharacterRootMotion, TheRootCarriesTheHipsTravelAndHeading) {
  const Character character = FloorRootedCharacter();
  ASSERT_TRUE(CheckCharacterRootBone(character).ok());
  const int hips = character.FindJoint("Hips");
  ASSERT_EQ(hips, 1);
  const Clip before = TravellingClip(character, hips);
  Result<Clip> after = CarryRootMotionOnCharacterRoot(character, before);
  ASSERT_TRUE(after.ok()) << after.error().Format();
  ASSERT_EQ(after->frame_count(), kFrames);
  // Every joint but the root stays where it was.
  const Eigen::MatrixXd was = WorldPositions(before);
  const Eigen::MatrixXd is = WorldPositions(*after);
  EXPECT_LT((was.rightCols(was.cols() - 3) - is.rightCols(is.cols() - 3)).cwiseAbs().maxCoeff(),
            1e-9);
  WorldPose pose;
  for (int f = 0; f < kFrames; ++f) {
    SCOPED_TRACE(f);
    ComputeWorldPose(after->skeleton, after->values.row(f), pose);
    // The root: turned by the hips' heading, at the floor, the rest vector from the hips to it
    // (0, -90, -3) turned with it.
    const Eigen::Matrix3d turn = AxisRotation(1, 7.5 * f);
    EXPECT_LT((pose.rotations[0] - turn).norm(), 1e-9);
    const Eigen::Vector3d hips_at = pose.positions.col(hips);
    Eigen::Vector3d expected = hips_at + turn * Eigen::Vector3d(0, -90, -3);
    expected.y() = 0.0;
    EXPECT_LT((pose.positions.col(0) - expected).norm(), 1e-9);
    EXPECT_NEAR(hips_at.x(), 4.0 * f, 1e-9);
    EXPECT_NEAR(hips_at.z(), 3.0 - 2.0 * f, 1e-9);
  }
}

TEST(CharacterRootMotion, RefusesACharacterWithoutARootBoneAndAnotherSkeleton) {
  Result<std::shared_ptr<const Clip>> take = testing::GenerateSampleTake(2);
  ASSERT_TRUE(take.ok());
  const Character hips_rooted = CharacterFromSkeleton((*take)->skeleton, "sample.bvh");
  const Status none = CheckCharacterRootBone(hips_rooted);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().Format(),
            "sample.bvh: the hips 'Hips' are the character's root: it has no root bone to "
            "carry the root motion");
  Result<Clip> refused =
      CarryRootMotionOnCharacterRoot(FloorRootedCharacter(), testing::ArmClip(3));
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().file, "floor_rooted.bvh");
  EXPECT_NE(refused.error().message.find("not a clip on the character's skeleton"),
            std::string::npos)
      << refused.error().message;
}

}  // namespace
}  // namespace choros
