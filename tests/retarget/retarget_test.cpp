// Retargeting against ground truth on the synthetic sample dance: onto its own skeleton (the
// identity), onto a uniformly scaled copy (the scaled motion), onto a copy whose rest rotations
// differ but whose world rest pose is the same (the same world positions), onto an A-pose copy of
// a T-pose rig; and the errors of bad input.
#include "core/retarget/retarget.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "core/base/file_util.h"
#include "core/motion/kinematics.h"
#include "core/sample/sample_dance.h"
#include "tests/support/rest_rotated.h"

namespace choros {
namespace {

Clip Sample() {
  SampleDanceSettings settings;
  settings.periods = 4;
  Result<SampleDance> dance = GenerateSampleDance(settings);
  EXPECT_TRUE(dance.ok());
  return dance->clip;
}

RetargetResult RetargetOnto(const Clip& source, const Character& character, bool plant_feet) {
  Result<JointMap> map =
      AutoMapJoints(MakeRigView(source.skeleton, "sample"), MakeRigView(character));
  EXPECT_TRUE(map.ok()) << map.error().Format();
  RetargetSettings settings;
  settings.plant_feet = plant_feet;
  Result<RetargetResult> out = Retarget(source, character, *map, settings);
  EXPECT_TRUE(out.ok()) << out.error().Format();
  return *out;
}

// Largest distance between corresponding joints (the character's first joints are the source's).
double LargestDeviation(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, int joints) {
  return (a.leftCols(3 * joints) - b.leftCols(3 * joints)).cwiseAbs().maxCoeff();
}

TEST(Retarget, OntoItsOwnSkeletonIsTheIdentity) {
  const Clip source = Sample();
  const Character character = CharacterFromSkeleton(source.skeleton, "sample.bvh");
  const RetargetResult out = RetargetOnto(source, character, false);
  const double height = RestPoseExtent(source.skeleton);
  EXPECT_NEAR(out.report.scale, 1.0, 1e-9);
  // The same scene positions, but for one vertical shift: the planted ankles go to the
  // character's planted ankle height above its floor (a BVH skeleton's is y = 0), wherever the
  // take's floor was.
  const Eigen::MatrixXd expected = WorldPositions(source);
  const Eigen::MatrixXd actual = WorldPositions(out.clip);
  const double shift = actual(0, 1) - expected(0, 1);
  Eigen::MatrixXd shifted = expected;
  for (int j = 0; j < character.joint_count(); ++j) shifted.col(3 * j + 1).array() += shift;
  EXPECT_LT(LargestDeviation(actual, shifted, character.joint_count()), 1e-6 * height);
  EXPECT_LT(std::abs(shift), 0.02 * height);
}

TEST(Retarget, OntoAScaledCopyIsTheScaledMotion) {
  const Clip source = Sample();
  Skeleton scaled = source.skeleton;
  for (Joint& joint : scaled.joints) joint.offset *= 2.5;
  const Character character = CharacterFromSkeleton(scaled, "scaled.bvh");
  const RetargetResult out = RetargetOnto(source, character, false);
  EXPECT_NEAR(out.report.scale, 2.5, 1e-9);
  const Eigen::MatrixXd s = WorldPositions(source);
  const Eigen::MatrixXd t = WorldPositions(out.clip);
  // Relative to the hips (joint 0) and to the first frame's hips, everything is 2.5 times as far.
  double worst = 0.0;
  for (int f = 0; f < source.frame_count(); ++f) {
    for (int j = 0; j < character.joint_count(); ++j) {
      const Eigen::Vector3d source_rel =
          (s.block<1, 3>(f, 3 * j) - s.block<1, 3>(0, 0)).transpose();
      const Eigen::Vector3d target_rel =
          (t.block<1, 3>(f, 3 * j) - t.block<1, 3>(0, 0)).transpose();
      worst = std::max(worst, (target_rel - 2.5 * source_rel).norm());
    }
  }
  EXPECT_LT(worst, 1e-6 * RestPoseExtent(scaled));
}

TEST(Retarget, OtherRestRotationsSameWorldRestGiveTheSameWorldPositions) {
  const Clip source = Sample();
  const Character plain = CharacterFromSkeleton(source.skeleton, "sample.bvh");
  const Character turned = testing::RestRotatedCopy(plain);
  for (int j = 0; j < turned.joint_count(); ++j) {
    ASSERT_LT((turned.RestPosition(j) - plain.RestPosition(j)).norm(), 1e-9);
  }
  const RetargetResult a = RetargetOnto(source, plain, true);
  const RetargetResult b = RetargetOnto(source, turned, true);
  EXPECT_LT(LargestDeviation(WorldPositions(a.clip), WorldPositions(b.clip), plain.joint_count()),
            1e-6 * RestPoseExtent(source.skeleton));
  // And the channels differ: the rest rotations went somewhere.
  EXPECT_GT((a.clip.values - b.clip.values).cwiseAbs().maxCoeff(), 1.0);
}

TEST(Retarget, TPoseSourceOntoAPoseCharacterKeepsArmDirections) {
  const Clip source = Sample();
  Character apose = CharacterFromSkeleton(source.skeleton, "apose.bvh");
  // Turn each arm 40 degrees down at the shoulder: every joint below it moves, rest rotations stay
  // identity (a different rest *pose*, not only different rest rotations).
  for (const char* side : {"Left", "Right"}) {
    const int arm = apose.FindJoint(std::string(side) + "Arm");
    ASSERT_GE(arm, 0);
    const double sign = std::string(side) == "Left" ? -1.0 : 1.0;
    const Eigen::Matrix3d down =
        Eigen::AngleAxisd(sign * 40.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int j = arm + 1; j < apose.joint_count(); ++j) {
      bool below = false;
      for (int a = apose.joints[static_cast<size_t>(j)].parent; a >= 0;
           a = apose.joints[static_cast<size_t>(a)].parent) {
        below = below || a == arm;
      }
      if (below && apose.joints[static_cast<size_t>(j)].parent == arm) {
        apose.joints[static_cast<size_t>(j)].rest_translation =
            down * apose.joints[static_cast<size_t>(j)].rest_translation;
      }
    }
  }
  for (int j = 0; j < apose.joint_count(); ++j) {
    CharacterJoint& joint = apose.joints[static_cast<size_t>(j)];
    Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
    local.block<3, 1>(0, 3) = joint.rest_translation;
    joint.rest_world =
        (joint.parent < 0 ? Eigen::Matrix4d::Identity()
                          : apose.joints[static_cast<size_t>(joint.parent)].rest_world) *
        local;
  }
  Result<JointMap> map = AutoMapJoints(MakeRigView(source.skeleton, "sample"), MakeRigView(apose));
  ASSERT_TRUE(map.ok()) << map.error().Format();
  Result<RetargetResult> out = Retarget(source, apose, *map);
  ASSERT_TRUE(out.ok()) << out.error().Format();
  Result<RetargetQuality> q = MeasureRetarget(source, apose, *map, out->clip);
  ASSERT_TRUE(q.ok());
  for (const BoneDirectionError& b : q->bones) {
    if (b.target.find("Arm") != std::string::npos) {
      EXPECT_LT(b.p95_deg, 1e-3) << b.target;
    }
  }
  EXPECT_LT(q->direction_median_deg, 1e-3);
  EXPECT_LE(q->sliding_ratio, 1.1);
}

TEST(Retarget, MapNamingAbsentJointIsAnErrorNamingFileAndJoint) {
  const Clip source = Sample();
  const Character character = CharacterFromSkeleton(source.skeleton, "target.bvh");
  const std::string path = ::testing::TempDir() + "/bad_map.json";
  ASSERT_TRUE(WriteFileAtomically(path, R"({"joints": [{"source": "Hips", "target": "Hips"},
    {"source": "NoSuchJoint", "target": "Spine"}]})")
                  .ok());
  Result<JointMap> map =
      ReadJointMap(path, MakeRigView(source.skeleton, "source.bvh"), MakeRigView(character));
  ASSERT_FALSE(map.ok());
  EXPECT_EQ(map.error().file, path);
  EXPECT_NE(map.error().message.find("joints[1]"), std::string::npos) << map.error().message;
  EXPECT_NE(map.error().message.find("'NoSuchJoint'"), std::string::npos) << map.error().message;
  ASSERT_TRUE(
      WriteFileAtomically(path, R"({"joints": [{"source": "Hips", "target": "Tail"}]})").ok());
  map = ReadJointMap(path, MakeRigView(source.skeleton, "source.bvh"), MakeRigView(character));
  ASSERT_FALSE(map.ok());
  EXPECT_NE(map.error().message.find("target joint 'Tail' does not exist in target.bvh"),
            std::string::npos)
      << map.error().message;
  ASSERT_TRUE(WriteFileAtomically(path, "{not json").ok());
  map = ReadJointMap(path, MakeRigView(source.skeleton, "source.bvh"), MakeRigView(character));
  ASSERT_FALSE(map.ok());
  EXPECT_NE(map.error().message.find("not valid JSON"), std::string::npos);
}

TEST(Retarget, MapRoundTripsThroughJson) {
  const Clip source = Sample();
  const Character character = CharacterFromSkeleton(source.skeleton, "target.bvh");
  const RigView s = MakeRigView(source.skeleton, "source.bvh");
  const RigView t = MakeRigView(character);
  Result<JointMap> map = AutoMapJoints(s, t);
  ASSERT_TRUE(map.ok());
  const std::string path = ::testing::TempDir() + "/map.json";
  ASSERT_TRUE(WriteJointMap(path, *map).ok());
  Result<JointMap> back = ReadJointMap(path, s, t);
  ASSERT_TRUE(back.ok()) << back.error().Format();
  ASSERT_EQ(back->pairs.size(), map->pairs.size());
  for (size_t i = 0; i < map->pairs.size(); ++i) {
    EXPECT_EQ(back->pairs[i].source, map->pairs[i].source);
    EXPECT_EQ(back->pairs[i].target, map->pairs[i].target);
    EXPECT_EQ(back->pairs[i].role, map->pairs[i].role);
  }
  EXPECT_EQ(back->unmapped_targets, map->unmapped_targets);
}

TEST(Retarget, CharacterWithoutLegsIsAnErrorNamingTheFile) {
  // A chain (a tail, a snake): nothing branches into two legs.
  Skeleton chain;
  for (int j = 0; j < 6; ++j) {
    Joint joint;
    joint.name = "bone" + std::to_string(j);
    joint.parent = j - 1;
    joint.offset = j == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(10, 0, 0);
    joint.channels = {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
    chain.joints.push_back(joint);
  }
  chain.AssignChannelColumns();
  const Character snake = CharacterFromSkeleton(chain, "snake.bvh");
  const Clip source = Sample();
  Result<JointMap> map =
      AutoMapJoints(MakeRigView(source.skeleton, "source.bvh"), MakeRigView(snake));
  ASSERT_FALSE(map.ok());
  EXPECT_EQ(map.error().file, "snake.bvh");
  EXPECT_NE(map.error().message.find("cannot find the legs"), std::string::npos)
      << map.error().message;
  // A map that leaves the legs out is refused by the retargeter.
  const Character character = CharacterFromSkeleton(source.skeleton, "target.bvh");
  JointMap partial;
  partial.pairs.push_back({"Hips", "Hips", "hips"});
  Result<RetargetResult> out = Retarget(source, character, partial);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().file, "target.bvh");
  EXPECT_NE(out.error().message.find("leg"), std::string::npos) << out.error().message;
}

TEST(Retarget, FindsRolesOfCommonNamingConventions) {
  struct Rig {
    std::vector<std::string>
        names;  // hips, thigh.l, shin.l, foot.l, thigh.r, shin.r, foot.r, spine, head
  };
  const std::vector<Rig> rigs = {
      {{"mixamorig:Hips", "mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot",
        "mixamorig:RightUpLeg", "mixamorig:RightLeg", "mixamorig:RightFoot", "mixamorig:Spine",
        "mixamorig:Head"}},
      {{"pelvis", "thigh_l", "calf_l", "foot_l", "thigh_r", "calf_r", "foot_r", "spine_01",
        "head"}},
      {{"hips", "thigh.L", "shin.L", "foot.L", "thigh.R", "shin.R", "foot.R", "spine", "head"}},
      {{"hip", "lThigh", "lShin", "lFoot", "rThigh", "rShin", "rFoot", "abdomen", "head"}},
      {{"Hips", "UpperLeg_L", "LowerLeg_L", "Foot_L", "UpperLeg_R", "LowerLeg_R", "Foot_R", "Spine",
        "Head"}},
  };
  for (const Rig& rig : rigs) {
    RigView view;
    view.file = rig.names[0];
    view.names = rig.names;
    view.parents = {-1, 0, 1, 2, 0, 4, 5, 0, 7};
    view.usable.assign(9, true);
    view.rest_positions.resize(3, 9);
    view.rest_positions << 0, 0.1, 0.1, 0.1, -0.1, -0.1, -0.1, 0, 0,  //
        1, 0.95, 0.5, 0.1, 0.95, 0.5, 0.1, 1.2, 1.6,                  //
        0, 0, 0, 0, 0, 0, 0, 0, 0;
    Result<HumanoidRoles> roles = FindHumanoidRoles(view);
    ASSERT_TRUE(roles.ok()) << rig.names[0] << ": " << roles.error().Format();
    EXPECT_TRUE(roles->by_name) << rig.names[0];
    EXPECT_EQ(roles->hips, 0) << rig.names[0];
    EXPECT_EQ(roles->legs[0].upper, 1) << rig.names[0];
    EXPECT_EQ(roles->legs[0].lower, 2) << rig.names[0];
    EXPECT_EQ(roles->legs[0].end, 3) << rig.names[0];
    EXPECT_EQ(roles->legs[1].upper, 4) << rig.names[0];
    EXPECT_EQ(roles->legs[1].end, 6) << rig.names[0];
    EXPECT_EQ(roles->head, 8) << rig.names[0];
  }
}

}  // namespace
}  // namespace choros
