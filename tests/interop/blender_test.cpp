// Blender 3.4 (headless) must import our .glb and .bvh exports as one armature with every joint,
// the right number of frames, and world joint positions equal to our forward kinematics within
// 0.1% of the skeleton's height at sampled frames. One Blender process per exported file.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "core/io/clip_io.h"
#include "core/io/gltf_writer.h"
#include "core/motion/kinematics.h"
#include "core/sample/sample_dance.h"
#include "interop_util.h"
#include "test_clips.h"

namespace choros {
namespace {

constexpr double kRelativeTolerance = 1e-3;
constexpr int kSampledFrames = 6;

std::vector<int> SampleFrames(const Clip& clip) {
  std::vector<int> frames;
  for (int i = 0; i < kSampledFrames; ++i) {
    const int f = (clip.frame_count() - 1) * i / (kSampledFrames - 1);
    if (frames.empty() || frames.back() != f) frames.push_back(f);
  }
  return frames;
}

// glTF: every joint (End Sites included) is a bone whose head is the joint, in metres.
void ExpectBlenderImportsGlb(const Clip& clip, const std::string& name) {
  const std::string path = testing::MakeUniqueTempDir("blender_glb") + "/" + name + ".glb";
  ASSERT_TRUE(SaveClip(path, clip).ok());
  const double scale = GuessMetresPerUnit(clip.skeleton);
  const std::vector<int> frames = SampleFrames(clip);
  const nlohmann::json dump = testing::DumpJointsInBlender(path, clip.frame_rate_hz, frames);
  ASSERT_TRUE(dump.is_object());
  EXPECT_EQ(dump["armatures"], 1);
  ASSERT_TRUE(dump["frame_range"].is_array());
  EXPECT_NEAR(dump["frame_range"][0].get<double>(), 0.0, 1e-3);
  // Blender's glTF importer maps seconds to frames with the scene's integer fps.
  const double last_frame =
      (clip.frame_count() - 1.0) / clip.frame_rate_hz * std::round(clip.frame_rate_hz);
  EXPECT_NEAR(dump["frame_range"][1].get<double>(), last_frame, 0.01);
  const nlohmann::json& bones = dump["bones"];
  EXPECT_EQ(bones.size(), static_cast<size_t>(clip.skeleton.joint_count()));
  const double tolerance = kRelativeTolerance * RestPoseExtent(clip.skeleton) * scale;
  double worst = 0.0;
  for (size_t s = 0; s < frames.size(); ++s) {
    const Eigen::Matrix3Xd expected = WorldPositionsAt(clip, frames[s]) * scale;
    for (int j = 0; j < clip.skeleton.joint_count(); ++j) {
      const std::string& joint = clip.skeleton.joints[static_cast<size_t>(j)].name;
      ASSERT_TRUE(bones.contains(joint)) << "no bone " << joint;
      const Eigen::Vector3d head = testing::JsonVector(bones[joint]["head"][s]);
      const double error = (head - testing::ToBlender(expected.col(j))).norm();
      worst = std::max(worst, error);
      EXPECT_LT(error, tolerance) << joint << " at frame " << frames[s];
    }
  }
  ::testing::Test::RecordProperty("max_error_m", std::to_string(worst));
}

// BVH: bones for the joints (heads); an End Site is the tail of its parent's bone when that is
// the parent's only child. Positions in the file's units.
void ExpectBlenderImportsBvh(const Clip& clip, const std::string& name) {
  const std::string path = testing::MakeUniqueTempDir("blender_bvh") + "/" + name + ".bvh";
  ASSERT_TRUE(SaveClip(path, clip).ok());
  const std::vector<int> frames = SampleFrames(clip);
  const nlohmann::json dump = testing::DumpJointsInBlender(path, clip.frame_rate_hz, frames);
  ASSERT_TRUE(dump.is_object());
  EXPECT_EQ(dump["armatures"], 1);
  ASSERT_TRUE(dump["frame_range"].is_array());
  EXPECT_NEAR(dump["frame_range"][0].get<double>(), 1.0, 1e-3);
  EXPECT_NEAR(dump["frame_range"][1].get<double>(), clip.frame_count(), 1e-3);
  const nlohmann::json& bones = dump["bones"];
  EXPECT_EQ(bones.size(), static_cast<size_t>(clip.skeleton.animated_joint_count()));
  const double tolerance = kRelativeTolerance * RestPoseExtent(clip.skeleton);
  int compared_end_sites = 0;
  for (size_t s = 0; s < frames.size(); ++s) {
    const Eigen::Matrix3Xd expected = WorldPositionsAt(clip, frames[s]);
    for (int j = 0; j < clip.skeleton.joint_count(); ++j) {
      const Joint& joint = clip.skeleton.joints[static_cast<size_t>(j)];
      Eigen::Vector3d actual;
      if (!joint.end_site) {
        ASSERT_TRUE(bones.contains(joint.name)) << "no bone " << joint.name;
        actual = testing::JsonVector(bones[joint.name]["head"][s]);
      } else {
        if (clip.skeleton.Children(joint.parent).size() != 1) continue;
        actual = testing::JsonVector(
            bones[clip.skeleton.joints[static_cast<size_t>(joint.parent)].name]["tail"][s]);
        ++compared_end_sites;
      }
      EXPECT_LT((actual - testing::ToBlender(expected.col(j))).norm(), tolerance)
          << joint.name << " at frame " << frames[s];
    }
  }
  EXPECT_GT(compared_end_sites, 0);
}

Clip LoadShared(const std::string& relative) {
  Result<Clip> clip = LoadClip(testing::SharedDataPath(relative));
  EXPECT_TRUE(clip.ok()) << clip.error().Format();
  return clip.ok() ? *clip : Clip{};
}

TEST(Blender, ImportsSyntheticClipGlbAndBvh) {
  const Clip clip = testing::MakeTestClip();
  ExpectBlenderImportsGlb(clip, "synthetic");
  ExpectBlenderImportsBvh(clip, "synthetic");
}

TEST(Blender, ImportsSampleDanceGlbAndBvh) {
  Result<SampleDance> dance = GenerateSampleDance({});
  ASSERT_TRUE(dance.ok()) << dance.error().Format();
  ExpectBlenderImportsGlb(dance->clip, "sample");
  ExpectBlenderImportsBvh(dance->clip, "sample");
}

TEST(Blender, ImportsCmuSalsaGlbAndBvh) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const Clip clip = LoadShared("cmu-salsa-outworldz/60_01_scaled.bvh");
  ASSERT_GT(clip.frame_count(), 0);
  ExpectBlenderImportsGlb(clip, "60_01");
  ExpectBlenderImportsBvh(clip, "60_01");
}

TEST(Blender, ImportsCgspeedGlbAndBvh) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const Clip clip = LoadShared("cmu-cgspeed-jonathanalderson/05_02.bvh");
  ASSERT_GT(clip.frame_count(), 0);
  ExpectBlenderImportsGlb(clip, "05_02");
  ExpectBlenderImportsBvh(clip, "05_02");
}

TEST(Blender, ImportsBandaiGlbAndBvh) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const Clip clip = LoadShared("bandai-namco-motiondataset/dataset-2_walk_normal_001.bvh");
  ASSERT_GT(clip.frame_count(), 0);
  ExpectBlenderImportsGlb(clip, "bandai_walk");
  ExpectBlenderImportsBvh(clip, "bandai_walk");
}

TEST(Blender, ImportsFbxConvertedToGlb) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  Result<Clip> clip = LoadClip(testing::SharedDataPath("cmu-fbx-isaacgymenvs/09_11_cmu.fbx"));
  ASSERT_TRUE(clip.ok()) << clip.error().Format();
  ExpectBlenderImportsGlb(*clip, "09_11");
}

}  // namespace
}  // namespace choros
