// choros-cli synth --character and synth PROJECT onto the project's character, run as a child
// process. Test characters from ../shared/data/characters: CesiumMan by Cesium, CC BY 4.0;
// KayKit Knight, CC0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "core/base/file_util.h"
#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "core/project/project.h"
#include "core/retarget/character.h"
#include "core/retarget/joint_map.h"
#include "tests/support/arm_clip.h"

namespace choros::testing {
namespace {

const char kTake[] = "cmu-salsa-outworldz/61_04_scaled.bvh";

std::string CharacterPath(const std::string& name) {
  return SharedDataPath("characters/" + name + ".glb");
}

// The synth arguments of every test: 8 s of the salsa take, seed 1.
std::vector<std::string> Synth(const std::vector<std::string>& inputs, const std::string& out,
                               std::vector<std::string> more = {}) {
  std::vector<std::string> args{"synth"};
  args.insert(args.end(), inputs.begin(), inputs.end());
  for (const std::string& a : {std::string("-o"), out, std::string("--seconds"), std::string("8"),
                               std::string("--seed"), std::string("1")}) {
    args.push_back(a);
  }
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

nlohmann::json ReadJson(const std::string& path) {
  Result<std::string> bytes = ReadFileBytes(path);
  EXPECT_TRUE(bytes.ok()) << path;
  return bytes.ok() ? nlohmann::json::parse(*bytes) : nlohmann::json();
}

// The "dance" animation of a character's .glb as our glTF reader loads it.
Clip LoadDance(const std::string& path) {
  LoadOptions load;
  load.animation = "dance";
  Result<Clip> clip = LoadClip(path, load);
  EXPECT_TRUE(clip.ok()) << (clip.ok() ? "" : clip.error().Format());
  return clip.ok() ? std::move(clip).value() : Clip();
}

double MaxWorldGap(const Clip& a, const Clip& b) {
  const Eigen::MatrixXd pa = WorldPositions(a);
  const Eigen::MatrixXd pb = WorldPositions(b);
  if (pa.rows() != pb.rows() || pa.cols() != pb.cols()) return INFINITY;
  return (pa - pb).cwiseAbs().maxCoeff();
}

// A project of the salsa take with `character` (and its inline map), saved in `dir`.
std::string WriteProject(const std::string& dir, const std::string& character,
                         std::optional<JointMap> map = std::nullopt) {
  Project project;
  ProjectTake take;
  take.path = SharedDataPath(kTake);
  project.takes.push_back(take);
  project.synthesis.walk.seed = 1;
  project.character = ProjectCharacter{character, std::move(map)};
  const std::string path = dir + "/dance.choros";
  const Status saved = SaveProject(path, project);
  EXPECT_TRUE(saved.ok()) << saved.error().Format();
  return path;
}

void ExpectDancesOn(const std::string& name) {
  const std::string dir = MakeTempDir("cli_synth_character_" + name);
  const std::string character = CharacterPath(name);
  const std::string out = dir + "/" + name + ".glb";
  const std::string report = dir + "/report.json";
  const CliRun run = RunChorosCli(
      Synth({SharedDataPath(kTake)}, out, {"--character", character, "--report", report}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("bone directions"), std::string::npos) << run.out;
  const nlohmann::json r = ReadJson(report);
  const int frames = r["frames"];
  EXPECT_EQ(frames, static_cast<int>(std::lround(8 * r["fps"].get<double>())));
  // The file is the character: its joints, its meshes, its clips and the dance.
  Result<Character> original = LoadCharacter(character);
  Result<Character> back = LoadCharacter(out);
  ASSERT_TRUE(original.ok() && back.ok());
  EXPECT_EQ(back->joint_count(), original->joint_count());
  EXPECT_EQ(back->meshes.size(), original->meshes.size());
  ASSERT_FALSE(back->clip_names.empty());
  EXPECT_EQ(back->clip_names.back(), "dance");
  EXPECT_EQ(back->clip_names.size(), original->clip_names.size() + 1);
  const Clip dance = LoadDance(out);
  EXPECT_EQ(dance.frame_count(), frames);
  for (const CharacterJoint& joint : original->joints) {
    if (joint.deforming) {
      EXPECT_GE(dance.skeleton.FindJoint(joint.name), 0) << joint.name;
    }
  }
  // The report carries what `retarget --json` gives for the same dance.
  const nlohmann::json& retarget = r["retarget"];
  EXPECT_EQ(retarget["character"], character);
  EXPECT_FALSE(retarget["joints"].empty());
  EXPECT_LE(retarget["quality"]["direction_median_deg"].get<double>(), 2.0);

  // synth -o dance.bvh, then retarget dance.bvh CHARACTER: the same dance up to the BVH's
  // decimals (so not byte-equal: the GLB's floats differ in their last bits).
  const std::string bvh = dir + "/dance.bvh";
  const CliRun plain = RunChorosCli(Synth({SharedDataPath(kTake)}, bvh));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const std::string two_step = dir + "/two_step.glb";
  const CliRun retargeted = RunChorosCli({"retarget", bvh, character, "-o", two_step, "--json"});
  ASSERT_EQ(retargeted.exit_code, 0) << retargeted.err;
  const nlohmann::json j = nlohmann::json::parse(retargeted.out);
  EXPECT_EQ(j["joints"], retarget["joints"]);
  EXPECT_EQ(j["unmapped_targets"], retarget["unmapped_targets"]);
  EXPECT_NEAR(j["quality"]["scale"].get<double>(), retarget["quality"]["scale"].get<double>(),
              1e-6);
  EXPECT_NEAR(j["quality"]["direction_p95_deg"].get<double>(),
              retarget["quality"]["direction_p95_deg"].get<double>(), 1e-2);
  EXPECT_EQ(j["quality"]["locked_runs"], retarget["quality"]["locked_runs"]);
  const Clip two = LoadDance(two_step);
  ASSERT_EQ(two.frame_count(), frames);
  // Within 1e-4 of the character's height (the BVH's six decimals of a degree and of a centimetre).
  const Eigen::Matrix3Xd rest = WorldPositionsAt(dance, 0);
  const double height = rest.row(1).maxCoeff() - rest.row(1).minCoeff();
  const double gap = MaxWorldGap(dance, two);
  std::printf(
      "%s: %d frames; synth --character against synth + retarget: joints within %.2e of "
      "the height\n",
      name.c_str(), frames, gap / height);
  EXPECT_LT(gap, 1e-4 * height);
}

TEST(CliSynthCharacter, DancesOnCesiumMan) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  ExpectDancesOn("CesiumMan");
}

TEST(CliSynthCharacter, DancesOnTheKnight) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  ExpectDancesOn("KayKit_Knight");
}

TEST(CliSynthCharacter, WritesBvhOnTheCharactersSkeletonAndFbx) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  const std::string dir = MakeTempDir("cli_synth_character_formats");
  const std::string bvh = dir + "/knight.bvh";
  CliRun run = RunChorosCli(
      Synth({SharedDataPath(kTake)}, bvh, {"--character", CharacterPath("KayKit_Knight")}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  Result<Clip> clip = LoadClip(bvh);
  ASSERT_TRUE(clip.ok()) << clip.error().Format();
  EXPECT_EQ(clip->skeleton.joints[0].name, "root");
  EXPECT_GE(clip->skeleton.FindJoint("upperleg.l"), 0);
  EXPECT_EQ(clip->frame_count(), static_cast<int>(std::lround(8 * clip->frame_rate_hz)));
  const std::string fbx = dir + "/knight.fbx";
  run = RunChorosCli(
      Synth({SharedDataPath(kTake)}, fbx, {"--character", CharacterPath("KayKit_Knight")}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  Result<std::string> bytes = ReadFileBytes(fbx);
  ASSERT_TRUE(bytes.ok());
  EXPECT_EQ(bytes->rfind("Kaydara FBX Binary", 0), 0u);
  EXPECT_NE(run.out.find("FBX with the character's mesh"), std::string::npos) << run.out;
}

// An FBX character (the Knight written as FBX by choros-cli itself) keeps its mesh: the .glb of
// the dance on it is the character dancing, with every mesh of the FBX, not a stick figure.
TEST(CliSynthCharacter, FbxCharacterDancesWithItsMeshInTheGlb) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  const std::string dir = MakeTempDir("cli_synth_character_fbx");
  const std::string fbx = dir + "/knight.fbx";
  const CliRun made =
      RunChorosCli({"retarget", SharedDataPath(kTake), CharacterPath("KayKit_Knight"), "-o", fbx});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string out = dir + "/dance.glb";
  const CliRun run = RunChorosCli(Synth({SharedDataPath(kTake)}, out, {"--character", fbx}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("the character's mesh"), std::string::npos) << run.out;
  Result<Character> source = LoadCharacter(fbx);
  Result<Character> back = LoadCharacter(out);
  ASSERT_TRUE(source.ok()) << source.error().Format();
  ASSERT_TRUE(back.ok()) << back.error().Format();
  ASSERT_FALSE(source->meshes.empty());
  EXPECT_EQ(back->meshes.size(), source->meshes.size());
  EXPECT_FALSE(back->skins.empty());
  ASSERT_FALSE(back->clip_names.empty());
  EXPECT_EQ(back->clip_names.back(), "dance");
}

TEST(CliSynthCharacter, MapFileIsWrittenAndReadBack) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  const std::string dir = MakeTempDir("cli_synth_character_map");
  const std::string character = CharacterPath("CesiumMan");
  const std::string map = dir + "/map.json";
  CliRun run = RunChorosCli(
      Synth({SharedDataPath(kTake)}, dir + "/a.glb",
            {"--character", character, "--write-map", map, "--report", dir + "/a.json"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json automatic = ReadJson(dir + "/a.json")["retarget"];
  nlohmann::json written = ReadJson(map);
  ASSERT_EQ(written["joints"].size(), automatic["joints"].size());
  // The map read back gives the same figures; without the left arm the arm keeps its rest pose.
  run = RunChorosCli(Synth({SharedDataPath(kTake)}, dir + "/b.glb",
                           {"--character", character, "--map", map, "--report", dir + "/b.json"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(ReadJson(dir + "/b.json")["retarget"]["quality"], automatic["quality"]);
  nlohmann::json joints = nlohmann::json::array();
  for (const nlohmann::json& pair : written["joints"]) {
    if (pair["target"] != "Skeleton_arm_joint_L__3_") joints.push_back(pair);
  }
  ASSERT_EQ(joints.size() + 1, written["joints"].size());
  written["joints"] = joints;
  const std::string partial = dir + "/partial.json";
  std::ofstream(partial) << written.dump();
  run = RunChorosCli(
      Synth({SharedDataPath(kTake)}, dir + "/c.glb",
            {"--character", character, "--map", partial, "--report", dir + "/c.json"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json c = ReadJson(dir + "/c.json")["retarget"];
  EXPECT_EQ(c["joints"].size(), joints.size());
  EXPECT_EQ(c["unmapped_targets"], nlohmann::json::array({"Skeleton_arm_joint_L__3_"}));
  // --drop-clips: the dance is the character's only animation.
  run = RunChorosCli(
      Synth({SharedDataPath(kTake)}, dir + "/d.glb", {"--character", character, "--drop-clips"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  Result<Character> dropped = LoadCharacter(dir + "/d.glb");
  ASSERT_TRUE(dropped.ok());
  EXPECT_EQ(dropped->clip_names, std::vector<std::string>{"dance"});
  EXPECT_NE(run.out.find("the dance as its only clip"), std::string::npos) << run.out;
}

TEST(CliSynthCharacter, ProjectDancesOnItsCharacterWithItsMap) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  const std::string dir = MakeTempDir("cli_synth_character_project");
  // The project's inline map: the automatic one without the left forearm.
  const std::string map_file = dir + "/auto.json";
  CliRun run = RunChorosCli({"retarget", SharedDataPath(kTake), CharacterPath("CesiumMan"), "-o",
                             dir + "/probe.bvh", "--write-map", map_file});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  Result<std::string> text = ReadFileBytes(map_file);
  ASSERT_TRUE(text.ok());
  Result<JointMap> map = ParseJointMap(*text, map_file);
  ASSERT_TRUE(map.ok()) << map.error().Format();
  const size_t all = map->pairs.size();
  std::erase_if(map->pairs,
                [](const JointPair& p) { return p.target == "Skeleton_arm_joint_L__3_"; });
  ASSERT_EQ(map->pairs.size() + 1, all);
  const std::string project = WriteProject(dir, CharacterPath("CesiumMan"), *map);

  run = RunChorosCli(
      {"synth", project, "-o", dir + "/p.glb", "--seconds", "8", "--report", dir + "/p.json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json p = ReadJson(dir + "/p.json")["retarget"];
  EXPECT_TRUE(
      std::filesystem::equivalent(p["character"].get<std::string>(), CharacterPath("CesiumMan")));
  EXPECT_EQ(p["joints"].size(), all - 1);
  EXPECT_EQ(p["unmapped_targets"], nlohmann::json::array({"Skeleton_arm_joint_L__3_"}));
  EXPECT_EQ(LoadCharacter(dir + "/p.glb")->joint_count(), 19);

  // --character overrides the project's (and its map, which is for the project's character).
  run = RunChorosCli({"synth", project, "-o", dir + "/k.glb", "--seconds", "8", "--character",
                      CharacterPath("KayKit_Knight"), "--report", dir + "/k.json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(ReadJson(dir + "/k.json")["retarget"]["character"], CharacterPath("KayKit_Knight"));
  EXPECT_EQ(LoadCharacter(dir + "/k.glb")->joint_count(), 41);

  // --no-character: the recorded skeleton, and no retarget figures.
  run = RunChorosCli({"synth", project, "-o", dir + "/s.bvh", "--seconds", "8", "--no-character",
                      "--report", dir + "/s.json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_FALSE(ReadJson(dir + "/s.json").contains("retarget"));
  Result<Clip> recorded = LoadClip(dir + "/s.bvh");
  Result<Clip> take = LoadClip(SharedDataPath(kTake));
  ASSERT_TRUE(recorded.ok() && take.ok());
  EXPECT_EQ(recorded->skeleton.joints.size(), take->skeleton.joints.size());
  run = RunChorosCli({"synth", project, "-o", dir + "/x.bvh", "--no-character", "--character",
                      CharacterPath("KayKit_Knight")});
  EXPECT_EQ(run.exit_code, 2) << run.err;
}

TEST(CliSynthCharacter, ProjectWhoseCharacterIsMissingIsRefused) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  const std::string dir = MakeTempDir("cli_synth_character_missing");
  const std::string gone = dir + "/gone.glb";
  const std::string project = WriteProject(dir, gone);
  const std::string out = dir + "/out.glb";
  CliRun run = RunChorosCli({"synth", project, "-o", out, "--seconds", "8"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(project + ": error: the character '" + gone + "' was not found"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("--no-character"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  run =
      RunChorosCli({"synth", project, "-o", dir + "/out.bvh", "--seconds", "8", "--no-character"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

TEST(CliSynthCharacter, BadCharacterInputIsRefusedBeforeTheSynthesis) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  const std::string dir = MakeTempDir("cli_synth_character_bad");
  const std::string take = SharedDataPath(kTake);
  const std::string out = dir + "/out.glb";
  const std::string report = dir + "/report.json";
  const auto refused = [&](const std::vector<std::string>& more,
                           const std::vector<std::string>& expected) {
    std::vector<std::string> args = more;
    args.push_back("--report");
    args.push_back(report);
    const CliRun run = RunChorosCli(Synth({take}, out, args));
    EXPECT_EQ(run.exit_code, 1) << run.err;
    for (const std::string& text : expected) {
      EXPECT_NE(run.err.find(text), std::string::npos) << text << "\n" << run.err;
    }
    // Refused before the synthesis: no progress line, nothing written.
    EXPECT_EQ(run.out, "");
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_FALSE(std::filesystem::exists(report));
  };
  // A character file that does not exist.
  refused({"--character", dir + "/nobody.glb"}, {dir + "/nobody.glb"});
  // A map naming joints that do not exist.
  const std::string map = dir + "/map.json";
  std::ofstream(map) << R"({"joints": [{"source": "hip", "target": "Skeleton_torso_joint_1"},
                                     {"source": "lThigh", "target": "leg_joint_L_9"}]})";
  refused({"--character", CharacterPath("CesiumMan"), "--map", map},
          {map, "target joint 'leg_joint_L_9' does not exist"});
  std::ofstream(map) << R"({"joints": [{"source": "hip", "target": "Skeleton_torso_joint_1"},
                                     {"source": "lKnee", "target": "leg_joint_L_1"}]})";
  refused({"--character", CharacterPath("CesiumMan"), "--map", map},
          {map, "source joint 'lKnee' does not exist"});
  // A map that leaves out the legs.
  std::ofstream(map) << R"({"joints": [{"source": "hip", "target": "Skeleton_torso_joint_1"}]})";
  refused({"--character", CharacterPath("CesiumMan"), "--map", map}, {map, "leg"});
  // A character whose legs cannot be found: a root with one arm.
  const std::string snake = dir + "/arm.bvh";
  ASSERT_TRUE(SaveClip(snake, ArmClip(2)).ok());
  refused({"--character", snake}, {snake, "cannot find the legs"});
  // A map without a character, and root motion on a root bone the character does not carry.
  refused({"--map", map}, {"--map needs a character"});
  refused({"--character", CharacterPath("CesiumMan"), "--root-motion", "root-bone"},
          {CharacterPath("CesiumMan"),
           "the hips 'Skeleton_torso_joint_1' are the character's root: it has no root bone",
           "--no-character"});
}

TEST(CliSynthCharacter, LoopsAndDancesInPlaceOnTheCharacter) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  const std::string dir = MakeTempDir("cli_synth_character_loop");
  const std::string out = dir + "/loop.glb";
  const CliRun run =
      RunChorosCli(Synth({SharedDataPath(kTake)}, out,
                         {"--character", CharacterPath("KayKit_Knight"), "--loop", "--root-motion",
                          "in-place", "--report", dir + "/loop.json"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json r = ReadJson(dir + "/loop.json");
  ASSERT_TRUE(r["loop"].is_object());
  const Clip dance = LoadDance(out);
  EXPECT_EQ(dance.frame_count(), r["loop"]["frames"].get<int>());
  // In place: the hips keep their horizontal place (the Knight is +Y up) within 1 % of the
  // character's height (retargeting moves them a little to keep the planted feet still).
  const int hips = dance.skeleton.FindJoint("hips");
  ASSERT_GE(hips, 0);
  const Eigen::MatrixXd world = WorldPositions(dance);
  const Eigen::Matrix3Xd rest = WorldPositionsAt(dance, 0);
  const double height = rest.row(1).maxCoeff() - rest.row(1).minCoeff();
  for (int axis : {0, 2}) {
    const Eigen::VectorXd x = world.col(3 * hips + axis);
    std::printf("in place: the hips move %.4f of the height along axis %d\n",
                (x.maxCoeff() - x.minCoeff()) / height, axis);
    EXPECT_LT(x.maxCoeff() - x.minCoeff(), 0.01 * height) << "axis " << axis;
  }
}

// --root-motion root-bone onto the Knight: its own `root` bone (at the floor, above the hips)
// carries the travel and the heading, and every joint below the hips stays where the hips-carried
// dance puts it.
TEST(CliSynthCharacter, RootBoneOfTheCharacterCarriesTheRootMotion) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "../shared/data absent";
  const std::string dir = MakeTempDir("cli_synth_character_root_bone");
  const std::string knight = CharacterPath("KayKit_Knight");
  CliRun run = RunChorosCli(Synth({SharedDataPath(kTake)}, dir + "/hips.glb",
                                  {"--character", knight, "--root-motion", "hips"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  run = RunChorosCli(
      Synth({SharedDataPath(kTake)}, dir + "/root.glb",
            {"--character", knight, "--root-motion", "root-bone", "--report", dir + "/root.json"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(ReadJson(dir + "/root.json")["root_motion"], "root-bone");
  const Clip hips_carried = LoadDance(dir + "/hips.glb");
  const Clip root_carried = LoadDance(dir + "/root.glb");
  ASSERT_EQ(hips_carried.frame_count(), root_carried.frame_count());
  ASSERT_GT(hips_carried.frame_count(), 0);
  const int root = root_carried.skeleton.FindJoint("root");
  const int hips = root_carried.skeleton.FindJoint("hips");
  ASSERT_TRUE(root >= 0 && hips >= 0);
  const Eigen::MatrixXd before = WorldPositions(hips_carried);
  const Eigen::MatrixXd after = WorldPositions(root_carried);
  const Eigen::Matrix3Xd rest = WorldPositionsAt(hips_carried, 0);
  const double height = rest.row(1).maxCoeff() - rest.row(1).minCoeff();
  // The joints that deform (all below the hips) keep their world positions.
  Result<Character> character = LoadCharacter(knight);
  ASSERT_TRUE(character.ok());
  double worst = 0.0;
  for (const CharacterJoint& joint : character->joints) {
    if (!joint.deforming) continue;
    const int j = root_carried.skeleton.FindJoint(joint.name);
    ASSERT_GE(j, 0) << joint.name;
    worst = std::max(
        worst, (after.middleCols(3 * j, 3) - before.middleCols(3 * j, 3)).cwiseAbs().maxCoeff());
  }
  // The root follows the hips over the floor; with the hips-carried dance it stays at rest.
  double root_travel = 0.0, root_lag = 0.0, root_rise = 0.0, resting_root = 0.0;
  for (int f = 0; f < root_carried.frame_count(); ++f) {
    const Eigen::Vector3d r = after.block(f, 3 * root, 1, 3).transpose();
    const Eigen::Vector3d h = after.block(f, 3 * hips, 1, 3).transpose();
    const Eigen::Vector3d r0 = after.block(0, 3 * root, 1, 3).transpose();
    root_travel = std::max(root_travel, std::hypot(r.x() - r0.x(), r.z() - r0.z()));
    root_lag = std::max(root_lag, std::hypot(r.x() - h.x(), r.z() - h.z()));
    root_rise = std::max(root_rise, std::abs(r.y() - r0.y()));
    resting_root = std::max(
        resting_root,
        (before.block(f, 3 * root, 1, 3) - before.block(0, 3 * root, 1, 3)).cwiseAbs().maxCoeff());
  }
  std::printf(
      "root bone: deforming joints within %.2e of the height, the root travels %.3f of the "
      "height, at most %.3f from below the hips\n",
      worst / height, root_travel / height, root_lag / height);
  EXPECT_LT(worst, 1e-4 * height);
  EXPECT_GT(root_travel, 0.05 * height);
  EXPECT_LT(root_lag, 0.05 * height);
  EXPECT_LT(root_rise, 1e-6 * height);
  EXPECT_LT(resting_root, 1e-6 * height);
}

TEST(CliSynthCharacter, HelpNamesTheCharacterOptions) {
  const CliRun help = RunChorosCli({"synth", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option :
       {"--character", "--map", "--write-map", "--drop-clips", "--no-character"}) {
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  }
}

}  // namespace
}  // namespace choros::testing
