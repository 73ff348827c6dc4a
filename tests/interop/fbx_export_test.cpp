// Binary FBX export (core/io/fbx_writer.h, SaveCharacterFbx) read by other software: Blender 3.4
// imports our .fbx as one armature with every bone, the world joint positions it shows at sampled
// frames equal our forward kinematics within 0.1 % of the height, and a character's meshes come in
// skinned to that armature, their vertices (as Blender's armature modifier deforms them) where our
// linear blend skinning puts them; Assimp reads the files back (our reader) with the same joint
// positions. Like the other interop tests these FAIL when Blender is missing (see CMakeLists.txt)
// and skip without ../shared/data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "core/io/clip_io.h"
#include "core/io/fbx_writer.h"
#include "core/io/gltf_writer.h"
#include "core/motion/kinematics.h"
#include "core/retarget/character.h"
#include "core/retarget/character_export.h"
#include "core/retarget/character_mesh.h"
#include "core/retarget/retarget.h"
#include "core/sample/sample_dance.h"
#include "interop_util.h"
#include "test_clips.h"

namespace choros {
namespace {

constexpr double kRelativeTolerance = 1e-3;

std::vector<int> SampleFrames(int frame_count) {
  const int last = frame_count - 1;
  std::vector<int> frames{0, last / 5, 2 * last / 5, 3 * last / 5, 4 * last / 5, last};
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

// Blender's frame for a 0-based frame of the file: seconds times the scene's integer fps, from 1.
double BlenderFrame(int frame, double frame_rate_hz) {
  return frame / frame_rate_hz * std::round(frame_rate_hz) + 1.0;
}

// Positions Assimp gives (our reader) against `ours` (3 x joints of `names`), by joint name.
double AssimpGap(const Clip& read, const std::vector<std::string>& names,
                 const Eigen::Matrix3Xd& ours, int frame, int* compared) {
  const Eigen::Matrix3Xd theirs = WorldPositionsAt(read, frame);
  double worst = 0.0;
  for (size_t j = 0; j < names.size(); ++j) {
    const int k = read.skeleton.FindJoint(names[j]);
    if (k < 0) continue;
    worst = std::max(worst, (theirs.col(k) - ours.col(static_cast<Eigen::Index>(j))).norm());
    ++*compared;
  }
  return worst;
}

void ExpectClipFbxReadsBack(const Clip& clip, const std::string& name) {
  const std::string path = testing::MakeUniqueTempDir("fbx_clip") + "/" + name + ".fbx";
  const Status saved = SaveClip(path, clip);
  ASSERT_TRUE(saved.ok()) << saved.error().Format();
  Result<FbxScene> scene = FbxSceneFromClip(clip);  // the bone names the file holds
  ASSERT_TRUE(scene.ok());
  std::vector<std::string> names;
  for (const FbxBone& bone : scene->bones) names.push_back(bone.name);
  const double scale = GuessMetresPerUnit(clip.skeleton);
  const double extent = RestPoseExtent(clip.skeleton);
  const std::vector<int> frames = SampleFrames(clip.frame_count());

  const nlohmann::json dump = testing::DumpJointsInBlender(path, clip.frame_rate_hz, frames);
  ASSERT_TRUE(dump.is_object());
  EXPECT_EQ(dump["armatures"], 1);
  ASSERT_TRUE(dump["frame_range"].is_array());
  EXPECT_NEAR(dump["frame_range"][0].get<double>(), 1.0, 1e-3);
  EXPECT_NEAR(dump["frame_range"][1].get<double>(),
              BlenderFrame(clip.frame_count() - 1, clip.frame_rate_hz), 0.01);
  const nlohmann::json& bones = dump["bones"];
  EXPECT_EQ(bones.size(), names.size());
  double blender_worst = 0.0;
  for (size_t s = 0; s < frames.size(); ++s) {
    const Eigen::Matrix3Xd ours = WorldPositionsAt(clip, frames[s]) * scale;
    for (size_t j = 0; j < names.size(); ++j) {
      ASSERT_TRUE(bones.contains(names[j])) << "no bone " << names[j];
      const Eigen::Vector3d head = testing::JsonVector(bones[names[j]]["head"][s]);
      const double gap = (head - testing::ToBlender(ours.col(static_cast<Eigen::Index>(j)))).norm();
      blender_worst = std::max(blender_worst, gap);
      EXPECT_LT(gap, kRelativeTolerance * extent * scale) << names[j] << " at " << frames[s];
    }
  }

  // Assimp (file units): every joint it keeps (animated ones and their ancestors) where ours is.
  Result<Clip> read = LoadClip(path);
  ASSERT_TRUE(read.ok()) << read.error().Format();
  EXPECT_EQ(read->frame_count(), clip.frame_count());
  EXPECT_NEAR(read->frame_rate_hz, clip.frame_rate_hz, 1e-6 * clip.frame_rate_hz);
  double assimp_worst = 0.0;
  int compared = 0;
  for (int f : frames) {
    assimp_worst =
        std::max(assimp_worst, AssimpGap(*read, names, WorldPositionsAt(clip, f), f, &compared));
  }
  EXPECT_GE(compared, static_cast<int>(frames.size()) * read->skeleton.animated_joint_count());
  EXPECT_LT(assimp_worst, kRelativeTolerance * extent);
  std::printf("%s: Blender's joints within %.2e and Assimp's within %.2e of the height of our FK\n",
              name.c_str(), blender_worst / (extent * scale), assimp_worst / extent);
}

Clip LoadShared(const std::string& relative) {
  Result<Clip> clip = LoadClip(testing::SharedDataPath(relative));
  EXPECT_TRUE(clip.ok()) << clip.error().Format();
  return clip.ok() ? *clip : Clip{};
}

TEST(FbxExport, SyntheticAndSampleClipsInBlenderAndAssimp) {
  ExpectClipFbxReadsBack(testing::MakeTestClip(), "synthetic");
  Result<SampleDance> dance = GenerateSampleDance({});
  ASSERT_TRUE(dance.ok()) << dance.error().Format();
  ExpectClipFbxReadsBack(dance->clip, "sample");
}

TEST(FbxExport, SharedTakesInBlenderAndAssimp) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  ExpectClipFbxReadsBack(LoadShared("cmu-salsa-outworldz/60_01_scaled.bvh"), "60_01");
  ExpectClipFbxReadsBack(LoadShared("cmu-cgspeed-jonathanalderson/05_02.bvh"), "05_02");
  ExpectClipFbxReadsBack(LoadShared("bandai-namco-motiondataset/dataset-2_walk_normal_001.bvh"),
                         "bandai_walk");
}

// A CMU salsa take retargeted onto a test character, written as FBX: Blender's bones and skinned
// vertices against our FK and CPU skinning, Assimp's joints against our FK.
void ExpectCharacterFbxDances(const std::string& character_name) {
  const std::string take = testing::SharedDataPath("cmu-salsa-outworldz/60_01_scaled.bvh");
  Result<Clip> source = LoadClip(take);
  ASSERT_TRUE(source.ok()) << source.error().Format();
  Result<Character> character =
      LoadCharacter(testing::SharedDataPath("characters/" + character_name + ".glb"));
  ASSERT_TRUE(character.ok()) << character.error().Format();
  Result<JointMap> map =
      AutoMapJoints(MakeRigView(source->skeleton, take), MakeRigView(*character));
  ASSERT_TRUE(map.ok()) << map.error().Format();
  Result<RetargetResult> dance = Retarget(source->Slice({0, 480}), *character, *map);
  ASSERT_TRUE(dance.ok()) << dance.error().Format();
  const Clip& clip = dance->clip;
  const std::string path =
      testing::MakeUniqueTempDir("fbx_character") + "/" + character_name + ".fbx";
  const Status saved = SaveCharacterFbx(path, *character, clip);
  ASSERT_TRUE(saved.ok()) << saved.error().Format();
  Result<CharacterMeshData> mesh = LoadCharacterMesh(*character);
  ASSERT_TRUE(mesh.ok()) << mesh.error().Format();

  const double height = testing::CharacterHeight(*character);
  const std::vector<int> frames = SampleFrames(clip.frame_count());
  const nlohmann::json dump = testing::DumpJointsInBlender(path, clip.frame_rate_hz, frames);
  ASSERT_TRUE(dump.is_object());
  EXPECT_EQ(dump["armatures"], 1);
  const nlohmann::json& bones = dump["bones"];
  const nlohmann::json& meshes = dump["meshes"];
  EXPECT_EQ(meshes.size(), mesh->primitives.size());
  std::vector<std::string> names;
  for (const CharacterJoint& joint : character->joints) names.push_back(joint.name);
  double joint_worst = 0.0, vertex_worst = 0.0, assimp_worst = 0.0;
  std::vector<Eigen::Vector3f> positions, normals;
  for (size_t s = 0; s < frames.size(); ++s) {
    Result<std::vector<JointLocalTransform>> pose = CharacterLocalPose(*character, clip, frames[s]);
    ASSERT_TRUE(pose.ok());
    const Eigen::Matrix3Xd ours = CharacterWorldPositions(*character, *pose);
    for (int j = 0; j < character->joint_count(); ++j) {
      const std::string& joint = names[static_cast<size_t>(j)];
      ASSERT_TRUE(bones.contains(joint)) << "no bone " << joint;
      const double gap =
          (testing::JsonVector(bones[joint]["head"][s]) - testing::ToBlender(ours.col(j))).norm();
      joint_worst = std::max(joint_worst, gap);
      EXPECT_LT(gap, kRelativeTolerance * height) << joint << " at frame " << frames[s];
    }
    const std::vector<Eigen::Matrix4f> skinning =
        SkinningMatrices(*character, CharacterWorldMatrices(*character, *pose));
    for (const CharacterPrimitive& primitive : mesh->primitives) {
      ASSERT_TRUE(meshes.contains(primitive.name)) << "no mesh " << primitive.name;
      const nlohmann::json& blender_mesh = meshes[primitive.name];
      EXPECT_EQ(blender_mesh["armature"], character_name) << primitive.name;  // the root Null
      EXPECT_GT(blender_mesh["vertex_groups"].get<int>(), 0) << primitive.name;
      const nlohmann::json& vertices = blender_mesh["vertices"][s];
      ASSERT_EQ(vertices.size(), primitive.positions.size()) << primitive.name;
      SkinPrimitive(primitive, skinning, positions, normals);
      for (size_t v = 0; v < positions.size(); ++v) {
        const double gap =
            (testing::JsonVector(vertices[v]) - testing::ToBlender(positions[v].cast<double>()))
                .norm();
        vertex_worst = std::max(vertex_worst, gap);
      }
    }
  }
  EXPECT_LT(vertex_worst, kRelativeTolerance * height);

  Result<Clip> read = LoadClip(path);
  ASSERT_TRUE(read.ok()) << read.error().Format();
  EXPECT_EQ(read->frame_count(), clip.frame_count());
  int compared = 0;
  for (int f : frames) {
    Result<std::vector<JointLocalTransform>> pose = CharacterLocalPose(*character, clip, f);
    ASSERT_TRUE(pose.ok());
    assimp_worst =
        std::max(assimp_worst,
                 AssimpGap(*read, names, CharacterWorldPositions(*character, *pose), f, &compared));
  }
  EXPECT_GT(compared, 0);
  EXPECT_LT(assimp_worst, kRelativeTolerance * height);
  std::printf(
      "60_01 on %s as FBX: Blender's joints within %.2e, its skinned vertices within %.2e, "
      "Assimp's joints within %.2e of the height of ours (%d meshes, %d vertices)\n",
      character_name.c_str(), joint_worst / height, vertex_worst / height, assimp_worst / height,
      static_cast<int>(mesh->primitives.size()), mesh->vertex_count());
}

TEST(FbxExport, CesiumManDancesInBlenderWithItsSkin) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  ExpectCharacterFbxDances("CesiumMan");
}

TEST(FbxExport, KayKitKnightDancesInBlenderWithItsSkin) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  ExpectCharacterFbxDances("KayKit_Knight");
}

TEST(FbxExport, CliRetargetWritesTheCharacterAsFbx) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const std::string dir = testing::MakeUniqueTempDir("cli_fbx");
  const std::string out = dir + "/cesium.fbx";
  const testing::CliRun run = testing::RunChorosCli(
      {"retarget", testing::SharedDataPath("cmu-salsa-outworldz/60_01_scaled.bvh"),
       testing::SharedDataPath("characters/CesiumMan.glb"), "-o", out});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("FBX with the character's mesh"), std::string::npos) << run.out;
  Result<Character> back = LoadCharacter(out);  // Assimp: a skinned character
  ASSERT_TRUE(back.ok()) << back.error().Format();
  EXPECT_EQ(back->format, CharacterFormat::kAssimp);
  EXPECT_FALSE(back->meshes.empty());
  EXPECT_FALSE(back->skins.empty());
  EXPECT_EQ(back->clip_names, std::vector<std::string>{"dance"});
  // A BVH skeleton as the character: the skeleton dancing.
  const std::string bvh_out = dir + "/bandai.fbx";
  const testing::CliRun bvh = testing::RunChorosCli(
      {"retarget", testing::SharedDataPath("cmu-salsa-outworldz/60_01_scaled.bvh"),
       testing::SharedDataPath("bandai-namco-motiondataset/dataset-2_walk_normal_001.bvh"), "-o",
       bvh_out});
  ASSERT_EQ(bvh.exit_code, 0) << bvh.err;
  EXPECT_NE(bvh.out.find("FBX of the skeleton"), std::string::npos) << bvh.out;
  Result<Clip> read = LoadClip(bvh_out);
  ASSERT_TRUE(read.ok()) << read.error().Format();
}

TEST(FbxExport, RefusesWhatItCannotWrite) {
  Character bvh = CharacterFromSkeleton(testing::MakeTestClip().skeleton, "/tmp/x.bvh");
  const Clip rest = CharacterRestClip(bvh, 30.0);
  EXPECT_EQ(SaveCharacterFbx("/tmp/out.glb", bvh, rest).error().Format(),
            "/tmp/out.glb: this writer writes .fbx");
  Character other = bvh;
  other.joints[1].name = "renamed";
  const std::string dir = testing::MakeUniqueTempDir("fbx_refusal");
  EXPECT_NE(
      SaveCharacterFbx(dir + "/a.fbx", other, rest).error().message.find("is not the character's"),
      std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.fbx"));
  CharacterExportOptions unnamed;
  unnamed.animation_name = "";
  EXPECT_EQ(SaveCharacterFbx(dir + "/a.fbx", bvh, rest, unnamed).error().message,
            "the dance's animation name must not be empty");
}

}  // namespace
}  // namespace choros
