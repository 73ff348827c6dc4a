// Root motion arrangements (core/synthesis/root_motion.h) judged by forward kinematics on the
// sample dance and a real take, and after a round trip through BVH and glTF.
#include "core/synthesis/root_motion.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "core/sample/sample_dance.h"
#include "tests/synthesis/test_util.h"

namespace choros {
namespace {

namespace fs = std::filesystem;

Clip SampleClip() {
  SampleDanceSettings sample;
  sample.periods = 4;
  Result<SampleDance> dance = GenerateSampleDance(sample);
  EXPECT_TRUE(dance.ok());
  return dance.ok() ? dance->clip : Clip{};
}

// Largest distance between joint j of `a` and joint j + offset of `b` over all frames.
double LargestJointGap(const Clip& a, const Clip& b, int offset) {
  const Eigen::MatrixXd wa = WorldPositions(a), wb = WorldPositions(b);
  double gap = 0.0;
  for (Eigen::Index j = 0; j < a.skeleton.joint_count(); ++j) {
    gap = std::max(
        gap,
        (wa.middleCols(3 * j, 3) - wb.middleCols(3 * (j + offset), 3)).rowwise().norm().maxCoeff());
  }
  return gap;
}

std::vector<Clip> Subjects() {
  std::vector<Clip> clips{SampleClip()};
  const fs::path take = fs::path(CHOROS_SHARED_DIR) / "data/cmu-salsa-outworldz/61_01_scaled.bvh";
  if (fs::exists(take)) {
    Result<Clip> clip = LoadClip(take.string());
    EXPECT_TRUE(clip.ok()) << (clip.ok() ? "" : clip.error().message);
    if (clip.ok()) clips.push_back(*clip);
  }
  return clips;
}

}  // namespace

TEST(RootMotion, RootBoneKeepsEveryJointWhereItWas) {
  for (const Clip& clip : Subjects()) {
    SCOPED_TRACE(clip.name);
    RootMotionSettings settings;
    settings.mode = RootMotion::kRootBone;
    Result<Clip> out = ApplyRootMotion(clip, settings);
    ASSERT_TRUE(out.ok()) << out.error().message;
    ASSERT_TRUE(out->Validate().ok());
    ASSERT_EQ(out->skeleton.joint_count(), clip.skeleton.joint_count() + 1);
    EXPECT_EQ(out->skeleton.joints[0].name, "root");
    EXPECT_EQ(out->skeleton.joints[1].parent, 0);
    const double height = RestPoseExtent(clip.skeleton);
    EXPECT_LE(LargestJointGap(clip, *out, 1), 1e-9 * height);
    // The root bone stays on the floor; it carries the hips' horizontal travel and heading.
    const Eigen::VectorXd root_height = out->values.col(1);
    EXPECT_LE(root_height.maxCoeff() - root_height.minCoeff(), 1e-12 * height);
    const Eigen::MatrixXd world = WorldPositions(clip);
    const int hips = MotionRootJoint(clip);
    for (int f = 0; f < clip.frame_count(); f += 11) {
      EXPECT_NEAR(out->values(f, 0), world(f, 3 * hips + 0), 1e-9 * height);
      EXPECT_NEAR(out->values(f, 2), world(f, 3 * hips + 2), 1e-9 * height);
    }
    // No 360-degree jumps on the root bone's turn.
    for (int f = 1; f < clip.frame_count(); ++f) {
      ASSERT_LT(std::abs(out->values(f, 3) - out->values(f - 1, 3)), 90.0) << "frame " << f;
    }
    // Round trips: BVH and glTF keep the arrangement (glTF in metres: compared to 1e-4 of height).
    for (const char* extension : {".bvh", ".glb"}) {
      const std::string path =
          (fs::temp_directory_path() / ("root_bone_test" + std::string(extension))).string();
      ASSERT_TRUE(SaveClip(path, *out).ok());
      Result<Clip> read = LoadClip(path);
      ASSERT_TRUE(read.ok()) << read.error().message;
      EXPECT_EQ(read->skeleton.joints[0].name, "root");
      const Eigen::MatrixXd a = WorldPositions(*out), b = WorldPositions(*read);
      const double scale = RestPoseExtent(read->skeleton) / RestPoseExtent(out->skeleton);
      ASSERT_EQ(a.rows(), b.rows());
      ASSERT_EQ(a.cols(), b.cols());
      EXPECT_LE((a * scale - b).cwiseAbs().maxCoeff(), 1e-4 * RestPoseExtent(read->skeleton))
          << extension;
      fs::remove(path);
    }
  }
}

TEST(RootMotion, InPlaceHasNoHorizontalTravelAndKeepsThePose) {
  for (const Clip& clip : Subjects()) {
    SCOPED_TRACE(clip.name);
    RootMotionSettings settings;
    settings.mode = RootMotion::kInPlace;
    Result<Clip> out = ApplyRootMotion(clip, settings);
    ASSERT_TRUE(out.ok()) << out.error().message;
    const int hips = MotionRootJoint(clip);
    const Eigen::MatrixXd before = WorldPositions(clip), after = WorldPositions(*out);
    const double height = RestPoseExtent(clip.skeleton);
    double travel = 0.0, pose_change = 0.0, moved = 0.0;
    for (int f = 0; f < clip.frame_count(); ++f) {
      travel = std::max(travel, std::hypot(after(f, 3 * hips) - after(0, 3 * hips),
                                           after(f, 3 * hips + 2) - after(0, 3 * hips + 2)));
      moved = std::max(moved, std::hypot(before(f, 3 * hips) - before(0, 3 * hips),
                                         before(f, 3 * hips + 2) - before(0, 3 * hips + 2)));
      // Root-relative positions and the height are kept.
      EXPECT_NEAR(after(f, 3 * hips + 1), before(f, 3 * hips + 1), 1e-9 * height);
      for (int j = 0; j < clip.skeleton.joint_count(); ++j) {
        const Eigen::Vector3d a =
            after.block<1, 3>(f, 3 * j).transpose() - after.block<1, 3>(f, 3 * hips).transpose();
        const Eigen::Vector3d b =
            before.block<1, 3>(f, 3 * j).transpose() - before.block<1, 3>(f, 3 * hips).transpose();
        pose_change = std::max(pose_change, (a - b).norm());
      }
    }
    EXPECT_GT(moved, 0.05 * height);  // the source travels
    EXPECT_LE(travel, 1e-9 * height);
    EXPECT_LE(pose_change, 1e-9 * height);
  }
}

TEST(RootMotion, ClearErrors) {
  Clip clip = testing::ArmClip(5, testing::kRootRotationYxz);
  RootMotionSettings settings;
  settings.mode = RootMotion::kRootBone;
  settings.root_name = "arm";
  EXPECT_EQ(ApplyRootMotion(clip, settings).error().message,
            "the skeleton already has a joint named 'arm'; name the root bone otherwise");
  settings.root_name = "";
  EXPECT_EQ(ApplyRootMotion(clip, settings).error().message, "the root bone needs a name");
  settings.root_name = "root_bone";
  clip.skeleton.joints[0].channels = {Channel::kYrotation};
  clip.skeleton.AssignChannelColumns();
  clip.values = Eigen::MatrixXd::Zero(5, clip.skeleton.channel_count());
  EXPECT_EQ(ApplyRootMotion(clip, settings).error().message,
            "joint 'root' needs three position channels and three rotation channels to move under "
            "a root bone");
  EXPECT_EQ(ParseRootMotion("root-bone"), RootMotion::kRootBone);
  EXPECT_EQ(ParseRootMotion("in-place"), RootMotion::kInPlace);
  EXPECT_EQ(ParseRootMotion("hips"), RootMotion::kHips);
  EXPECT_FALSE(ParseRootMotion("root"));
}

}  // namespace choros
