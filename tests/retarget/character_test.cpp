// Characters as retargeting targets. Test characters from ../shared/data/characters:
// CesiumMan by Cesium, CC BY 4.0; KayKit Knight by Kay Lousberg, CC0.
#include "core/retarget/character.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/motion/kinematics.h"
#include "core/sample/sample_dance.h"
#include "tests/support/shared_data.h"

namespace choros {
namespace {

#define SKIP_WITHOUT(path) \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent"

// Largest distance between the clip's FK and the character's rest world positions.
double RestClipError(const Character& character) {
  const Clip rest = CharacterRestClip(character, 30.0);
  const Eigen::Matrix3Xd fk = WorldPositionsAt(rest, 0);
  double worst = 0.0;
  for (int j = 0; j < character.joint_count(); ++j) {
    worst = std::max(worst, (fk.col(j) - character.RestPosition(j)).norm());
  }
  return worst;
}

TEST(Character, CesiumManKeepsMatrixAncestorsAndRestRotations) {
  const std::string path = testing::SharedDataPath("characters/CesiumMan.glb");
  SKIP_WITHOUT(path);
  Result<Character> c = LoadCharacter(path);
  ASSERT_TRUE(c.ok()) << c.error().Format();
  EXPECT_EQ(c->joint_count(), 19);
  EXPECT_EQ(c->joints[0].name, "Skeleton_torso_joint_1");
  EXPECT_EQ(c->deforming_joint_count(), 19);
  EXPECT_FALSE(c->root_parent_world.isIdentity(1e-6));  // Z_UP and Armature
  EXPECT_EQ(c->meshes.size(), 1u);
  EXPECT_EQ(c->clip_names.size(), 1u);
  // The inverse bind matrix of every joint undoes its rest transform below the armature
  // (CesiumMan is bound in its rest pose, in the space of the Armature node's parent).
  const Eigen::Matrix4d scene_to_bind = c->root_parent_world.inverse();
  for (const CharacterJoint& joint : c->joints) {
    EXPECT_TRUE((joint.inverse_bind * scene_to_bind * joint.rest_world).isIdentity(1e-3))
        << joint.name << "\n"
        << joint.inverse_bind * scene_to_bind * joint.rest_world;
  }
  // The head is up (+Y, scene space) from the hips.
  EXPECT_GT(c->RestPosition(c->FindJoint("Skeleton_neck_joint_2")).y(),
            c->RestPosition(0).y() + 0.3);
  EXPECT_LT(RestClipError(*c), 1e-9);
}

TEST(Character, KayKitControlBonesDoNotDeform) {
  const std::string path = testing::SharedDataPath("characters/KayKit_Knight.glb");
  SKIP_WITHOUT(path);
  Result<Character> c = LoadCharacter(path);
  ASSERT_TRUE(c.ok()) << c.error().Format();
  EXPECT_EQ(c->joint_count(), 41);
  for (const char* name : {"kneeIK.l", "control-heel-roll.r", "IK-foot.l", "handIK.r"}) {
    const int j = c->FindJoint(name);
    ASSERT_GE(j, 0) << name;
    EXPECT_TRUE(c->joints[static_cast<size_t>(j)].in_skin) << name;
    EXPECT_FALSE(c->joints[static_cast<size_t>(j)].deforming) << name;
  }
  for (const char* name : {"hips", "upperleg.l", "foot.r", "head", "upperarm.l"}) {
    const int j = c->FindJoint(name);
    ASSERT_GE(j, 0) << name;
    EXPECT_TRUE(c->joints[static_cast<size_t>(j)].deforming) << name;
  }
  EXPECT_EQ(c->clip_names.size(), 76u);
  EXPECT_LT(RestClipError(*c), 1e-6);  // its rest scales differ from 1 by up to 1e-6
}

TEST(Character, LocalPoseOfRestClipIsTheFilesRestPose) {
  const std::string path = testing::SharedDataPath("characters/CesiumMan.glb");
  SKIP_WITHOUT(path);
  Result<Character> c = LoadCharacter(path);
  ASSERT_TRUE(c.ok()) << c.error().Format();
  const Clip rest = CharacterRestClip(*c, 30.0, {3});
  Result<std::vector<JointLocalTransform>> pose = CharacterLocalPose(*c, rest, 0);
  ASSERT_TRUE(pose.ok()) << pose.error().Format();
  for (int j = 0; j < c->joint_count(); ++j) {
    const JointLocalTransform& p = (*pose)[static_cast<size_t>(j)];
    const CharacterJoint& joint = c->joints[static_cast<size_t>(j)];
    EXPECT_LT((p.translation - joint.rest_translation).norm(), 1e-6) << joint.name;
    EXPECT_GT(std::abs(p.rotation.dot(joint.rest_rotation)), 1.0 - 1e-9) << joint.name;
  }
  const Eigen::Matrix3Xd world = CharacterWorldPositions(*c, *pose);
  const Eigen::Matrix3Xd fk = WorldPositionsAt(rest, 0);
  EXPECT_LT((world - fk.leftCols(c->joint_count())).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Character, BvhSkeletonIsATarget) {
  Result<SampleDance> dance = GenerateSampleDance();
  ASSERT_TRUE(dance.ok());
  const Clip& sample = dance->clip;
  const Character c = CharacterFromSkeleton(sample.skeleton, "sample.bvh");
  ASSERT_TRUE(c.Validate().ok());
  EXPECT_EQ(c.joint_count(), sample.skeleton.joint_count());
  EXPECT_LT(RestClipError(c), 1e-9);
}

TEST(Character, FbxMocapWithoutSkinIsItsAnimatedSkeleton) {
  const std::string path = testing::SharedDataPath("cmu-fbx-isaacgymenvs/07_01_cmu.fbx");
  SKIP_WITHOUT(path);
  Result<Character> c = LoadCharacter(path);
  ASSERT_TRUE(c.ok()) << c.error().Format();
  EXPECT_EQ(c->format, CharacterFormat::kAssimp);
  EXPECT_GT(c->joint_count(), 10);
  EXPECT_EQ(c->clip_names.size(), 1u);
  EXPECT_TRUE(c->meshes.empty());
  EXPECT_LT(RestClipError(*c), 1e-6 * RestPoseExtent(CharacterClipSkeleton(*c)) + 1e-9);
}

TEST(Character, RefusesFileWithoutSkeleton) {
  const std::string dir = ::testing::TempDir();
  const std::string path = dir + "/no_skeleton.gltf";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(R"({"asset":{"version":"2.0"},"nodes":[{"name":"a"}],"scenes":[{"nodes":[0]}]})", f);
    std::fclose(f);
  }
  Result<Character> c = LoadCharacter(path);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().file, path);
  EXPECT_NE(c.error().message.find("no skeleton"), std::string::npos) << c.error().message;
}

}  // namespace
}  // namespace choros
