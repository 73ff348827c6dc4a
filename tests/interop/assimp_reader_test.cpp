#include "core/io/assimp_reader.h"

#include <assimp/config.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>
#include <map>

#include "cli_runner.h"
#include "core/base/file_util.h"
#include "core/io/clip_io.h"
#include "core/io/gltf_writer.h"
#include "core/motion/kinematics.h"
#include "interop_util.h"
#include "test_clips.h"

namespace choros {
namespace {

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (unsigned r = 0; r < 4; ++r) {
    for (unsigned c = 0; c < 4; ++c) out(r, c) = m[r][c];
  }
  return out;
}

// Assimp's own scene evaluation, written independently of the reader: at `time` (ticks, which must
// be a key time of every animated channel) each animated node's transform is T * R * S from its
// keys at exactly that time; returns world positions by node name.
std::map<std::string, Eigen::Vector3d> AssimpWorldPositionsAtKey(const aiScene* scene,
                                                                 const aiAnimation* animation,
                                                                 double time) {
  std::map<std::string, const aiNodeAnim*> channels;
  for (unsigned c = 0; c < animation->mNumChannels; ++c) {
    channels[animation->mChannels[c]->mNodeName.C_Str()] = animation->mChannels[c];
  }
  std::map<std::string, Eigen::Vector3d> positions;
  auto visit = [&](auto&& self, const aiNode* node, const Eigen::Matrix4d& parent) -> void {
    Eigen::Matrix4d local = ToEigen(node->mTransformation);
    const auto it = channels.find(node->mName.C_Str());
    if (it != channels.end()) {
      aiVector3D scaling, position;
      aiQuaternion rotation;
      node->mTransformation.Decompose(scaling, rotation, position);
      const aiNodeAnim* a = it->second;
      for (unsigned k = 0; k < a->mNumPositionKeys; ++k) {
        if (a->mPositionKeys[k].mTime == time) position = a->mPositionKeys[k].mValue;
      }
      for (unsigned k = 0; k < a->mNumRotationKeys; ++k) {
        if (a->mRotationKeys[k].mTime == time) rotation = a->mRotationKeys[k].mValue;
      }
      for (unsigned k = 0; k < a->mNumScalingKeys; ++k) {
        if (a->mScalingKeys[k].mTime == time) scaling = a->mScalingKeys[k].mValue;
      }
      rotation.Normalize();
      local = ToEigen(aiMatrix4x4(scaling, rotation, position));
    }
    const Eigen::Matrix4d world = parent * local;
    positions[node->mName.C_Str()] = world.block<3, 1>(0, 3);
    for (unsigned i = 0; i < node->mNumChildren; ++i) self(self, node->mChildren[i], world);
  };
  visit(visit, scene->mRootNode, Eigen::Matrix4d::Identity());
  return positions;
}

// Compares a clip's FK with Assimp's evaluation of `path` at several key times of its first
// animation channel. Returns the largest distance relative to the skeleton's height.
double MaxRelativeErrorAgainstAssimp(const std::string& path, const Clip& clip, int samples = 7) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  const aiScene* scene = importer.ReadFile(path, 0);
  EXPECT_NE(scene, nullptr) << importer.GetErrorString();
  if (scene == nullptr || scene->mNumAnimations == 0) return 1e9;
  const aiAnimation* animation = scene->mAnimations[0];
  const aiNodeAnim* reference = animation->mChannels[0];
  const double tps = animation->mTicksPerSecond > 0 ? animation->mTicksPerSecond : 25.0;
  const double start = reference->mRotationKeys[0].mTime;
  const double height = RestPoseExtent(clip.skeleton);
  double worst = 0.0;
  for (int s = 0; s < samples; ++s) {
    const unsigned key =
        static_cast<unsigned>((reference->mNumRotationKeys - 1) * s / std::max(samples - 1, 1));
    const double time = reference->mRotationKeys[key].mTime;
    const int frame = static_cast<int>(std::lround((time - start) / tps * clip.frame_rate_hz));
    EXPECT_LT(frame, clip.frame_count());
    if (frame >= clip.frame_count()) return 1e9;
    const std::map<std::string, Eigen::Vector3d> expected =
        AssimpWorldPositionsAtKey(scene, animation, time);
    const Eigen::Matrix3Xd actual = WorldPositionsAt(clip, frame);
    for (int j = 0; j < clip.skeleton.joint_count(); ++j) {
      const auto it = expected.find(clip.skeleton.joints[static_cast<size_t>(j)].name);
      EXPECT_NE(it, expected.end()) << clip.skeleton.joints[static_cast<size_t>(j)].name;
      if (it == expected.end()) continue;
      worst = std::max(worst, (actual.col(j) - it->second).norm() / height);
    }
  }
  return worst;
}

std::string Write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(AssimpReader, ReportsUnreadableFilesWithTheirName) {
  const std::string dir = testing::MakeUniqueTempDir("assimp_bad");
  Result<AssimpReadResult> missing = ReadAssimpFile(dir + "/missing.fbx");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().file, dir + "/missing.fbx");
  EXPECT_NE(missing.error().message.find("No such file or directory"), std::string::npos);

  const std::string garbage = Write(dir, "garbage.fbx", "this is not an FBX file at all");
  Result<AssimpReadResult> bad = ReadAssimpFile(garbage);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().file, garbage);
  EXPECT_NE(bad.error().message.find("Assimp cannot read the file: "), std::string::npos)
      << bad.error().message;

  const std::string empty_gltf = Write(dir, "empty.gltf", "{");
  EXPECT_FALSE(ReadAssimpFile(empty_gltf).ok());

  AssimpReadOptions nan_rate;
  nan_rate.frame_rate_hz = std::nan("");
  EXPECT_NE(ReadAssimpFile(garbage, nan_rate).error().message.find("frame rate"),
            std::string::npos);
}

TEST(AssimpReader, RejectsFilesWithoutAnimationOrSkeleton) {
  const std::string dir = testing::MakeUniqueTempDir("assimp_noanim");
  const std::string still =
      Write(dir, "still.gltf",
            R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
            R"("nodes":[{"name":"a","children":[1]},{"name":"b"}]})");
  Result<AssimpReadResult> no_animation = ReadAssimpFile(still);
  ASSERT_FALSE(no_animation.ok());
  EXPECT_NE(no_animation.error().message.find("the file has no animation"), std::string::npos)
      << no_animation.error().message;

  // One animated node: our own export of a root-only clip.
  Clip single = testing::MakeTestClip();
  single.skeleton.joints.resize(1);
  single.values.conservativeResize(Eigen::NoChange, 6);
  GltfWriteOptions options;
  options.mesh = false;
  ASSERT_TRUE(WriteGltfFile(single, dir + "/single.glb", options).ok());
  Result<AssimpReadResult> one_node = ReadAssimpFile(dir + "/single.glb");
  ASSERT_FALSE(one_node.ok());
  EXPECT_NE(one_node.error().message.find("moves a single node, not a skeleton"), std::string::npos)
      << one_node.error().message;
}

TEST(AssimpReader, OwnGlbExportReimportsWithTheSameWorldPositions) {
  const Clip clip = testing::MakeTestClip();
  const std::string path = testing::MakeUniqueTempDir("assimp_roundtrip") + "/dance.glb";
  ASSERT_TRUE(WriteGltfFile(clip, path, {}).ok());
  Result<AssimpReadResult> read = ReadAssimpFile(path);
  ASSERT_TRUE(read.ok()) << read.error().Format();
  const Clip& back = read->clip;
  EXPECT_EQ(back.frame_count(), clip.frame_count());
  EXPECT_NEAR(back.frame_rate_hz, 30.0, 1e-3);
  EXPECT_EQ(back.skeleton.joint_count(), clip.skeleton.joint_count());
  EXPECT_EQ(back.skeleton.animated_joint_count(), clip.skeleton.animated_joint_count());
  for (int j = 0; j < clip.skeleton.joint_count(); ++j) {
    const Joint& joint = clip.skeleton.joints[static_cast<size_t>(j)];
    const int k = back.skeleton.FindJoint(joint.name);
    ASSERT_GE(k, 0) << joint.name;
    EXPECT_EQ(back.skeleton.joints[static_cast<size_t>(k)].end_site, joint.end_site) << joint.name;
  }
  double worst = 0.0;
  for (int f = 0; f < clip.frame_count(); ++f) {
    const Eigen::Matrix3Xd expected = WorldPositionsAt(clip, f) * 0.01;  // exported in metres
    const Eigen::Matrix3Xd actual = WorldPositionsAt(back, f);
    for (int j = 0; j < clip.skeleton.joint_count(); ++j) {
      const int k = back.skeleton.FindJoint(clip.skeleton.joints[static_cast<size_t>(j)].name);
      worst = std::max(worst, (actual.col(k) - expected.col(j)).norm());
    }
  }
  EXPECT_LT(worst, 1e-5 * RestPoseExtent(clip.skeleton) * 0.01);
  EXPECT_LT(MaxRelativeErrorAgainstAssimp(path, back), 1e-6);
}

TEST(AssimpReader, CmuFbxDanceMatchesAssimpEvaluationAndSurvivesBvh) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const std::string fbx = testing::SharedDataPath("cmu-fbx-isaacgymenvs/55_01_cmu.fbx");
  Result<AssimpReadResult> read = ReadAssimpFile(fbx);
  ASSERT_TRUE(read.ok()) << read.error().Format();
  const Clip& clip = read->clip;
  EXPECT_EQ(clip.name, "55_01|55_01");
  EXPECT_NEAR(clip.frame_rate_hz, 120.0, 1e-6);
  EXPECT_NEAR(clip.duration_s(), 1807.0 / 120.0, 2.0 / 120.0);
  EXPECT_EQ(clip.skeleton.joints[0].name, "Hips");
  EXPECT_GE(clip.skeleton.animated_joint_count(), 31);
  EXPECT_GE(clip.skeleton.FindJoint("Head_end"), 0);
  EXPECT_TRUE(
      clip.skeleton.joints[static_cast<size_t>(clip.skeleton.FindJoint("Head_end"))].end_site);
  EXPECT_LT(MaxRelativeErrorAgainstAssimp(fbx, clip), 1e-5);

  // FBX -> BVH -> our BVH reader: the same world positions as Assimp's scene.
  const std::string bvh = testing::MakeUniqueTempDir("fbx_bvh") + "/55_01.bvh";
  ASSERT_TRUE(SaveClip(bvh, clip).ok());
  Result<Clip> back = LoadClip(bvh);
  ASSERT_TRUE(back.ok()) << back.error().Format();
  EXPECT_EQ(back->frame_count(), clip.frame_count());
  EXPECT_LT(MaxRelativeErrorAgainstAssimp(fbx, *back), 1e-5);
}

TEST(AssimpReader, EveryCmuFbxImports) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  for (const char* name : {"07_01_cmu.fbx", "08_02_cmu.fbx", "09_11_cmu.fbx"}) {
    const std::string fbx = testing::SharedDataPath(std::string("cmu-fbx-isaacgymenvs/") + name);
    Result<AssimpReadResult> read = ReadAssimpFile(fbx);
    ASSERT_TRUE(read.ok()) << read.error().Format();
    EXPECT_GT(read->clip.frame_count(), 100) << name;
    EXPECT_LT(MaxRelativeErrorAgainstAssimp(fbx, read->clip, 3), 1e-5) << name;
  }
}

TEST(AssimpReader, FoxAnimationsSelectableByNameOrIndex) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const std::string fox = testing::SharedDataPath("khronos-fox-gltf/Fox.glb");
  Result<AssimpSceneInfo> info = ReadAssimpSceneInfo(fox);
  ASSERT_TRUE(info.ok()) << info.error().Format();
  ASSERT_EQ(info->animations.size(), 3u);
  EXPECT_EQ(info->animations[0].name, "Survey");
  EXPECT_EQ(info->animations[1].name, "Walk");
  EXPECT_EQ(info->animations[2].name, "Run");
  EXPECT_NEAR(info->animations[1].duration_s, 0.708, 0.01);
  EXPECT_EQ(info->mesh_count, 1);

  AssimpReadOptions options;
  options.animation = "Walk";
  Result<AssimpReadResult> walk = ReadAssimpFile(fox, options);
  ASSERT_TRUE(walk.ok()) << walk.error().Format();
  EXPECT_EQ(walk->clip.name, "Walk");
  EXPECT_NEAR(walk->clip.duration_s(), 0.708 + 1.0 / walk->clip.frame_rate_hz, 0.05);
  EXPECT_GE(walk->clip.skeleton.joint_count(), 24);
  options.animation = "1";
  Result<AssimpReadResult> by_index = ReadAssimpFile(fox, options);
  ASSERT_TRUE(by_index.ok());
  EXPECT_EQ(by_index->clip.name, "Walk");
  EXPECT_EQ(by_index->clip.frame_count(), walk->clip.frame_count());

  options.animation = "Dance";
  Result<AssimpReadResult> unknown = ReadAssimpFile(fox, options);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find(
                "no animation 'Dance' (the file has 0 'Survey', 1 'Walk', 2 'Run')"),
            std::string::npos)
      << unknown.error().message;
  options.animation = "3";
  EXPECT_FALSE(ReadAssimpFile(fox, options).ok());

  // Through LoadClip, with the animation option.
  LoadOptions load;
  load.animation = "Run";
  Result<Clip> run = LoadClip(fox, load);
  ASSERT_TRUE(run.ok()) << run.error().Format();
  EXPECT_EQ(run->name, "Run");
}

}  // namespace
}  // namespace choros
