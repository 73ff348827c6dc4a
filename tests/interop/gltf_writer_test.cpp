#include "core/io/gltf_writer.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

#include "core/base/file_util.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "gltf_eval.h"
#include "interop_util.h"
#include "test_clips.h"

namespace choros {
namespace {

using testing::GltfDocument;
using testing::LoadGltfDocument;
using testing::MakeTestClip;

GltfDocument WriteAndLoad(const Clip& clip, const GltfWriteOptions& options,
                          const std::string& name) {
  const std::string path = testing::MakeUniqueTempDir("writer") + "/" + name;
  const Status written = WriteGltfFile(clip, path, options);
  EXPECT_TRUE(written.ok()) << (written.ok() ? "" : written.error().Format());
  std::string error;
  GltfDocument doc = LoadGltfDocument(path, error);
  EXPECT_TRUE(error.empty()) << error;
  return doc;
}

// Max distance between the glTF node world positions and our FK (scaled, optionally rotated) over
// every frame of the clip, for animation 0.
double MaxPositionError(const GltfDocument& doc, const Clip& clip, double scale,
                        const Eigen::Matrix3d& to_gltf = Eigen::Matrix3d::Identity()) {
  double worst = 0.0;
  for (int f = 0; f < clip.frame_count(); ++f) {
    const Eigen::Matrix3Xd expected = to_gltf * WorldPositionsAt(clip, f) * scale;
    const Eigen::Matrix3Xd actual = testing::EvaluateNodeWorldPositions(doc, 0, f);
    worst =
        std::max(worst, (actual.leftCols(expected.cols()) - expected).colwise().norm().maxCoeff());
  }
  return worst;
}

TEST(GltfWriter, RejectsInvalidInputWithClearErrors) {
  const Clip clip = MakeTestClip();
  GltfWriteOptions options;
  options.metres_per_unit = std::numeric_limits<double>::quiet_NaN();
  Result<std::string> nan_scale = EncodeGlb(clip, options);
  ASSERT_FALSE(nan_scale.ok());
  EXPECT_NE(nan_scale.error().message.find("scale"), std::string::npos);
  options.metres_per_unit = 0.0;
  EXPECT_FALSE(EncodeGlb(clip, options).ok());

  options = {};
  options.animation_name = "";
  EXPECT_NE(EncodeGlb(clip, options).error().message.find("animation name"), std::string::npos);

  options = {};
  options.extra_animations = {{"pattern_0", {30, 41}}};
  Result<std::string> outside = EncodeGlb(clip, options);
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(
      outside.error().message.find("'pattern_0' has frames [30, 41) outside the clip's 40 frames"),
      std::string::npos);
  options.extra_animations = {{"", {0, 10}}};
  EXPECT_FALSE(EncodeGlb(clip, options).ok());
  options.extra_animations = {{"empty", {5, 5}}};
  EXPECT_FALSE(EncodeGlb(clip, options).ok());

  Clip no_frames = clip;
  no_frames.values.resize(0, clip.channel_count());
  EXPECT_FALSE(EncodeGlb(no_frames, {}).ok());
  Clip bad_rate = clip;
  bad_rate.frame_rate_hz = 0.0;
  EXPECT_FALSE(EncodeGlb(bad_rate, {}).ok());

  const Status bad_extension =
      WriteGltfFile(clip, testing::MakeUniqueTempDir("ext") + "/a.fbx", {});
  ASSERT_FALSE(bad_extension.ok());
  EXPECT_NE(bad_extension.error().message.find(".gltf or .glb"), std::string::npos);
}

TEST(GltfWriter, GuessesUnitsFromSkeletonHeight) {
  Skeleton skeleton;
  skeleton.joints.resize(2);
  skeleton.joints[1].parent = 0;
  const std::pair<double, double> cases[] = {
      {1.7, 1.0}, {30.0, 2.54 / 45.0}, {68.0, 0.0254}, {175.0, 0.01}, {1750.0, 0.001}};
  for (const auto& [height, metres_per_unit] : cases) {
    skeleton.joints[1].offset = {0.0, height, 0.0};
    EXPECT_DOUBLE_EQ(GuessMetresPerUnit(skeleton), metres_per_unit) << "height " << height;
  }
}

TEST(GltfWriter, GlbFollowsTheExportConventions) {
  const Clip clip = MakeTestClip();
  const GltfDocument doc = WriteAndLoad(clip, {}, "dance.glb");
  const nlohmann::json& json = doc.json;
  ASSERT_TRUE(json.is_object());
  const int joints = clip.skeleton.joint_count();
  ASSERT_EQ(json["nodes"].size(), static_cast<size_t>(joints + 1));  // + the stick figure
  for (int j = 0; j < joints; ++j) {
    EXPECT_EQ(json["nodes"][j]["name"], clip.skeleton.joints[static_cast<size_t>(j)].name);
    EXPECT_FALSE(json["nodes"][j].contains("matrix"));
  }
  const nlohmann::json& mesh_node = json["nodes"][joints];
  EXPECT_EQ(mesh_node["mesh"], 0);
  EXPECT_EQ(mesh_node["skin"], 0);
  EXPECT_FALSE(mesh_node.contains("translation") || mesh_node.contains("rotation"));
  EXPECT_EQ(json["scenes"][0]["nodes"], nlohmann::json::array({0, joints}));
  ASSERT_EQ(json["skins"].size(), 1u);
  EXPECT_EQ(json["skins"][0]["joints"].size(), static_cast<size_t>(joints));

  for (const nlohmann::json& view : json["bufferViews"]) {
    EXPECT_FALSE(view.contains("byteStride"));
    EXPECT_EQ(view.value("byteOffset", 0) % 4, 0);
  }
  ASSERT_EQ(json["animations"].size(), 1u);
  const nlohmann::json& animation = json["animations"][0];
  EXPECT_EQ(animation["name"], "dance");
  std::set<std::pair<int, std::string>> targets;
  int time_accessor = -1;
  for (const nlohmann::json& channel : animation["channels"]) {
    const std::pair<int, std::string> target{channel["target"]["node"].get<int>(),
                                             channel["target"]["path"].get<std::string>()};
    EXPECT_TRUE(targets.insert(target).second) << "duplicate target";
    const nlohmann::json& sampler = animation["samplers"][channel["sampler"].get<int>()];
    EXPECT_EQ(sampler["interpolation"], "LINEAR");
    if (time_accessor < 0) time_accessor = sampler["input"];
    EXPECT_EQ(sampler["input"], time_accessor) << "one shared time accessor";
    if (channel["target"]["path"] == "rotation") {
      const std::vector<float> q = testing::ReadFloatAccessor(doc, sampler["output"]);
      for (size_t k = 0; k + 4 <= q.size(); k += 4) {
        const Eigen::Vector4f v(q[k], q[k + 1], q[k + 2], q[k + 3]);
        EXPECT_NEAR(v.norm(), 1.0f, 1e-5f);
        if (k >= 4) {
          EXPECT_GE(v.dot(Eigen::Vector4f(q[k - 4], q[k - 3], q[k - 2], q[k - 1])), 0.0f);
        }
      }
    }
  }
  // Root translation and rotation, and the right number of rotation tracks (all non-End-Site
  // joints with rotation channels: every one but Neck).
  EXPECT_TRUE(targets.count({0, "translation"}));
  EXPECT_EQ(
      std::count_if(targets.begin(), targets.end(), [](auto& t) { return t.second == "rotation"; }),
      7);
  const nlohmann::json& times = json["accessors"][time_accessor];
  EXPECT_EQ(times["count"], clip.frame_count());
  EXPECT_DOUBLE_EQ(times["min"][0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(times["max"][0].get<double>(),
                   static_cast<double>(static_cast<float>(39.0 / 30.0)));
  const std::vector<float> t = testing::ReadFloatAccessor(doc, time_accessor);
  for (size_t i = 1; i < t.size(); ++i) EXPECT_LT(t[i - 1], t[i]);
}

TEST(GltfWriter, NodeWorldPositionsMatchForwardKinematicsInMetres) {
  const Clip clip = MakeTestClip();
  const GltfDocument doc = WriteAndLoad(clip, {}, "dance.glb");
  ASSERT_TRUE(doc.json.is_object());
  const double height_m = RestPoseExtent(clip.skeleton) * 0.01;
  EXPECT_LT(MaxPositionError(doc, clip, 0.01), 1e-5 * height_m);
}

TEST(GltfWriter, ScaleOptionOverridesTheGuess) {
  const Clip clip = MakeTestClip();
  GltfWriteOptions options;
  options.metres_per_unit = 0.5;
  const GltfDocument doc = WriteAndLoad(clip, options, "dance.glb");
  ASSERT_TRUE(doc.json.is_object());
  EXPECT_LT(MaxPositionError(doc, clip, 0.5), 1e-5 * RestPoseExtent(clip.skeleton) * 0.5);
}

TEST(GltfWriter, ZUpSourceIsRotatedToYUp) {
  Clip clip = MakeTestClip();
  GltfWriteOptions options;
  options.source_z_up = true;
  const GltfDocument doc = WriteAndLoad(clip, options, "dance.glb");
  ASSERT_TRUE(doc.json.is_object());
  Eigen::Matrix3d z_to_y;
  z_to_y << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // (x, y, z) -> (x, z, -y)
  EXPECT_LT(MaxPositionError(doc, clip, 0.01, z_to_y), 1e-5 * RestPoseExtent(clip.skeleton) * 0.01);
}

TEST(GltfWriter, TextGltfWritesItsBinBesideIt) {
  const Clip clip = MakeTestClip();
  const std::string dir = testing::MakeUniqueTempDir("text");
  ASSERT_TRUE(WriteGltfFile(clip, dir + "/my dance.gltf", {}).ok());
  EXPECT_TRUE(std::filesystem::exists(dir + "/my dance.bin"));
  std::string error;
  const GltfDocument doc = LoadGltfDocument(dir + "/my dance.gltf", error);
  ASSERT_TRUE(error.empty()) << error;
  EXPECT_EQ(doc.json["buffers"][0]["uri"], "my%20dance.bin");
  EXPECT_EQ(doc.json["buffers"][0]["byteLength"].get<size_t>(),
            std::filesystem::file_size(dir + "/my dance.bin"));
  EXPECT_LT(MaxPositionError(
                testing::GltfDocument{doc.json, ReadFileBytes(dir + "/my dance.bin").value()}, clip,
                0.01),
            1e-5 * RestPoseExtent(clip.skeleton) * 0.01);
}

TEST(GltfWriter, NoMeshOmitsTheStickFigure) {
  const Clip clip = MakeTestClip();
  GltfWriteOptions options;
  options.mesh = false;
  const GltfDocument doc = WriteAndLoad(clip, options, "dance.glb");
  ASSERT_TRUE(doc.json.is_object());
  EXPECT_FALSE(doc.json.contains("meshes"));
  EXPECT_EQ(doc.json["nodes"].size(), static_cast<size_t>(clip.skeleton.joint_count()));
  EXPECT_EQ(doc.json["skins"].size(), 1u);
}

TEST(GltfWriter, ExtraAnimationsAreNamedAndStartAtZero) {
  const Clip clip = MakeTestClip();
  GltfWriteOptions options;
  options.extra_animations = {
      {"pattern_0", {0, 12}}, {"pattern_1", {12, 24}}, {"pattern_2", {24, 40}}};
  const GltfDocument doc = WriteAndLoad(clip, options, "dance.glb");
  ASSERT_EQ(doc.json["animations"].size(), 4u);
  EXPECT_EQ(doc.json["animations"][2]["name"], "pattern_1");
  const int input = doc.json["animations"][2]["samplers"][0]["input"];
  EXPECT_EQ(doc.json["accessors"][input]["count"], 12);
  EXPECT_EQ(doc.json["accessors"][input]["min"][0], 0.0);
  // Patterns 0 and 1 have equal length, so they share the time accessor.
  EXPECT_EQ(doc.json["animations"][1]["samplers"][0]["input"], input);
  // Key 3 of pattern_1 is frame 15 of the clip.
  const Eigen::Matrix3Xd expected = WorldPositionsAt(clip, 15) * 0.01;
  const Eigen::Matrix3Xd actual = testing::EvaluateNodeWorldPositions(doc, 2, 3);
  EXPECT_LT((actual.leftCols(expected.cols()) - expected).colwise().norm().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace choros
