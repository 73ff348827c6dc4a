// choros-cli retarget and info on characters, run as a child process. Test characters from
// ../shared/data/characters: CesiumMan by Cesium, CC BY 4.0.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"
#include "core/io/clip_io.h"
#include "tests/support/tiny_bvh.h"

namespace choros::testing {
namespace {

// A skinned two-joint character with no animation: joints "hip" -> "spine", one triangle weighted
// to both (inverse bind matrices of the rest pose, buffer as a data URI).
std::string WriteSkinOnlyGltf(const std::string& dir) {
  const std::string path = dir + "/skin_only.gltf";
  std::ofstream(path, std::ios::binary) << R"({"asset":{"version":"2.0"},
 "scenes":[{"nodes":[0,1]}],"scene":0,
 "nodes":[{"name":"body","mesh":0,"skin":0},{"name":"hip","children":[2]},{"name":"spine","translation":[0,1,0]}],
 "skins":[{"name":"rig","joints":[1,2],"inverseBindMatrices":0}],
 "meshes":[{"name":"body","primitives":[{"attributes":{"POSITION":1,"JOINTS_0":2,"WEIGHTS_0":3}}]}],
 "buffers":[{"byteLength":224,"uri":"data:application/octet-stream;base64,AACAPwAAAAAAAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAAAAAACAPwAAgD8AAAAAAAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIC/AAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAAAAAAAAQAAAAAAAAAAAAAAAAAEAAAAAAIA/AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAA="}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":128},{"buffer":0,"byteOffset":128,"byteLength":36},
                {"buffer":0,"byteOffset":164,"byteLength":12},{"buffer":0,"byteOffset":176,"byteLength":48}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":2,"type":"MAT4"},
              {"bufferView":1,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,2,0]},
              {"bufferView":2,"componentType":5121,"count":3,"type":"VEC4"},
              {"bufferView":3,"componentType":5126,"count":3,"type":"VEC4"}]})";
  return path;
}

TEST(CliInfo, ShowsASkinOnlyCharacter) {
  const std::string dir = MakeTempDir("cli_info_skin_only");
  const std::string path = WriteSkinOnlyGltf(dir);
  const CliRun run = RunChorosCli({"info", path});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("glTF character"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("2 (2 deforming)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("'body' 3 vertices, skin 0"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("clips          0"), std::string::npos) << run.out;
  const CliRun json = RunChorosCli({"info", "--character", "--json", path});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["joints"], 2);
  EXPECT_EQ(j["joint_details"][1]["name"], "spine");
  EXPECT_EQ(j["joint_details"][1]["parent"], "hip");
  EXPECT_EQ(j["joint_details"][1]["rest_position"][1], 1.0);
  EXPECT_EQ(j["clips"].size(), 0u);
}

TEST(CliInfo, CharacterViewListsNonDeformingBones) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  const CliRun run =
      RunChorosCli({"info", "--character", SharedDataPath("characters/KayKit_Knight.glb")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("41 (20 deforming)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("kneeIK.l"), std::string::npos);
  EXPECT_NE(run.out.find("no (in the skin, no vertex weights)"), std::string::npos);
  EXPECT_NE(run.out.find("'T-Pose'"), std::string::npos);
}

TEST(CliRetarget, SalsaOntoCesiumManWritesBvhAndMap) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  const std::string dir = MakeTempDir("cli_retarget_cesium");
  const std::string out = dir + "/dance.bvh";
  const std::string map = dir + "/map.json";
  const std::string source = SharedDataPath("cmu-salsa-outworldz/61_04_scaled.bvh");
  const std::string character = SharedDataPath("characters/CesiumMan.glb");
  const CliRun run =
      RunChorosCli({"retarget", source, character, "-o", out, "--write-map", map, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_LE(j["quality"]["direction_median_deg"].get<double>(), 2.0);
  EXPECT_LE(j["quality"]["direction_p95_deg"].get<double>(), 5.0);
  EXPECT_LE(j["quality"]["sliding_ratio"].get<double>(), 1.1);
  EXPECT_EQ(j["joints"].size(), 19u);  // every CesiumMan joint is mapped
  const CliRun info = RunChorosCli({"info", "--json", out});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const nlohmann::json i = nlohmann::json::parse(info.out);
  EXPECT_EQ(i["joints"], 19);
  EXPECT_EQ(i["joint_names"][0], "Skeleton_torso_joint_1");
  // The written map reproduces the same result.
  const std::string again = dir + "/again.bvh";
  const CliRun with_map =
      RunChorosCli({"retarget", source, character, "-o", again, "--map", map, "--json"});
  ASSERT_EQ(with_map.exit_code, 0) << with_map.err;
  EXPECT_EQ(nlohmann::json::parse(with_map.out)["quality"], j["quality"]);
}

// A mocap FBX as the character (the sample written as FBX: a skeleton, no skin) is written as its
// skeleton dancing, in .fbx as in .bvh: no mesh is asked of a character that has none.
TEST(CliRetarget, OntoASkeletonOnlyFbxWritesItsSkeletonAsFbx) {
  const std::string dir = MakeTempDir("cli_retarget_skeleton_fbx");
  const std::string take = dir + "/sample.bvh";
  ASSERT_EQ(RunChorosCli({"sample", take}).exit_code, 0);
  const std::string skeleton = dir + "/skeleton.fbx";
  const CliRun converted = RunChorosCli({"convert", take, skeleton});
  ASSERT_EQ(converted.exit_code, 0) << converted.err;
  const std::string out = dir + "/dance.fbx";
  const CliRun run = RunChorosCli({"retarget", take, skeleton, "-o", out});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("FBX of the skeleton"), std::string::npos) << run.out;
  Result<Clip> source = LoadClip(take);
  Result<Clip> back = LoadClip(out);
  ASSERT_TRUE(source.ok() && back.ok());
  EXPECT_EQ(back->frame_count(), source->frame_count());
}

TEST(CliRetarget, BadInputNamesTheFileAndTheProblem) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  const std::string dir = MakeTempDir("cli_retarget_bad");
  const std::string source = SharedDataPath("cmu-salsa-outworldz/61_04_scaled.bvh");
  const std::string character = SharedDataPath("characters/CesiumMan.glb");
  const std::string out = dir + "/out.bvh";
  // A map naming a joint that does not exist.
  const std::string map = dir + "/map.json";
  std::ofstream(map) << R"({"joints": [{"source": "hip", "target": "Skeleton_torso_joint_1"},
                                     {"source": "lThigh", "target": "leg_joint_L_9"}]})";
  CliRun run = RunChorosCli({"retarget", source, character, "-o", out, "--map", map});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(map), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("target joint 'leg_joint_L_9' does not exist"), std::string::npos)
      << run.err;
  // A character with no skeleton.
  const std::string empty = dir + "/empty.gltf";
  std::ofstream(empty)
      << R"({"asset":{"version":"2.0"},"nodes":[{"name":"a"}],"scenes":[{"nodes":[0]}]})";
  run = RunChorosCli({"retarget", source, empty, "-o", out});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(empty), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("no skeleton"), std::string::npos) << run.err;
  // A character whose legs cannot be found, and a source unrelated to a human.
  const std::string snake = WriteTinyBvh(dir + "/snake.bvh", SnakeBvh());
  run = RunChorosCli({"retarget", source, snake, "-o", out});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(snake), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("cannot find the legs"), std::string::npos) << run.err;
  run = RunChorosCli({"retarget", snake, character, "-o", out});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(snake), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace choros::testing
