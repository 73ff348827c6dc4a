// The character dancing as GLB (core/retarget/character_export.h) on the test characters of
// ../shared/data/characters: the Khronos validator reports no error and no warning, the file
// reads back as the same character with the dance among its clips, and the world joint positions
// of the animation, evaluated independently (gltf_eval) and as Blender 3.4 imports it, match our
// forward kinematics (CharacterLocalPose) within 0.1 % of the character's height.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/io/clip_io.h"
#include "core/retarget/character.h"
#include "core/retarget/character_export.h"
#include "core/retarget/retarget.h"
#include "gltf_eval.h"
#include "interop_util.h"
#include "test_clips.h"

namespace choros {
namespace {

constexpr int kFrames = 48;

Eigen::Matrix3Xd OurWorldPositions(const Character& character, const Clip& clip, int frame) {
  Result<std::vector<JointLocalTransform>> pose = CharacterLocalPose(character, clip, frame);
  EXPECT_TRUE(pose.ok()) << (pose.ok() ? "" : pose.error().message);
  return pose.ok() ? CharacterWorldPositions(character, *pose) : Eigen::Matrix3Xd();
}

// Blender 3.4 imports the character's .glb (its only animation: the dance) with every joint's bone
// head where our forward kinematics puts the joint (0.1 % of the character's height).
void ExpectBlenderShowsOurFk(const std::string& path, const Character& character, const Clip& clip,
                             const std::string& name, double file_gap) {
  const double height = testing::CharacterHeight(character);
  const int last = clip.frame_count() - 1;
  const std::vector<int> frames{0, last / 4, last / 2, 3 * last / 4, last};
  const nlohmann::json dump = testing::DumpJointsInBlender(path, clip.frame_rate_hz, frames);
  ASSERT_TRUE(dump.is_object());
  EXPECT_EQ(dump["armatures"], 1);
  const nlohmann::json& bones = dump["bones"];
  double blender_worst = 0.0;
  for (size_t s = 0; s < frames.size(); ++s) {
    const Eigen::Matrix3Xd ours = OurWorldPositions(character, clip, frames[s]);
    for (int j = 0; j < character.joint_count(); ++j) {
      const std::string& joint = character.joints[static_cast<size_t>(j)].name;
      ASSERT_TRUE(bones.contains(joint)) << "no bone " << joint;
      const Eigen::Vector3d head = testing::JsonVector(bones[joint]["head"][s]);
      const double gap = (head - testing::ToBlender(ours.col(j))).norm();
      blender_worst = std::max(blender_worst, gap);
      EXPECT_LT(gap, 1e-3 * height) << joint << " at frame " << frames[s];
    }
  }
  std::printf("%s: Blender's joints within %.2e of height of our FK", name.c_str(),
              blender_worst / height);
  if (file_gap >= 0.0) std::printf(", the file's (gltf_eval) within %.2e", file_gap);
  std::printf("\n");
}

void ExpectCharacterDances(const std::string& name) {
  const std::string source = testing::SharedDataPath("characters/" + name + ".glb");
  Result<Character> character = LoadCharacter(source);
  ASSERT_TRUE(character.ok()) << character.error().Format();
  const Clip clip = testing::SwingingClip(*character, kFrames);
  const double height = testing::CharacterHeight(*character);
  const std::string dir = testing::MakeUniqueTempDir("character_export");
  for (bool keep : {true, false}) {
    SCOPED_TRACE(name + (keep ? " keeping its clips" : " without its clips"));
    const std::string path = dir + "/" + name + (keep ? "_kept" : "_dropped") + ".glb";
    CharacterExportOptions options;
    options.keep_clips = keep;
    const Status written = SaveCharacterGlb(path, *character, clip, options);
    ASSERT_TRUE(written.ok()) << written.error().Format();
    testing::ExpectGltfValidatorAccepts(path);

    Result<Character> back = LoadCharacter(path);
    ASSERT_TRUE(back.ok()) << back.error().Format();
    ASSERT_EQ(back->joint_count(), character->joint_count());
    EXPECT_EQ(back->meshes.size(), character->meshes.size());
    std::vector<std::string> clips = keep ? character->clip_names : std::vector<std::string>{};
    clips.push_back("dance");
    EXPECT_EQ(back->clip_names, clips);

    std::string error;
    const testing::GltfDocument doc = testing::LoadGltfDocument(path, error);
    ASSERT_TRUE(error.empty()) << error;
    const testing::GltfDocument original = testing::LoadGltfDocument(source, error);
    EXPECT_EQ(doc.json["images"].size(), original.json["images"].size());
    if (!keep && original.json.contains("animations")) {
      // The dropped clips' data goes with them: only the dance's accessors are new.
      const size_t dance_accessors = 1 + doc.json["animations"][0]["samplers"].size();
      EXPECT_LT(doc.json["accessors"].size() - dance_accessors, original.json["accessors"].size());
      EXPECT_LT(doc.bin.size(), original.bin.size() + 4 * dance_accessors * 4 * kFrames);
    }
    const int animation = static_cast<int>(doc.json["animations"].size()) - 1;
    double worst = 0.0;
    for (int f = 0; f < kFrames; f += 5) {
      const Eigen::Matrix3Xd ours = OurWorldPositions(*character, clip, f);
      const Eigen::Matrix3Xd file = testing::EvaluateNodeWorldPositions(doc, animation, f);
      for (int j = 0; j < character->joint_count(); ++j) {
        const int node = character->joints[static_cast<size_t>(j)].source_node;
        worst = std::max(worst, (file.col(node) - ours.col(j)).norm());
      }
    }
    EXPECT_LE(worst, 1e-5 * height);
    if (!keep) ExpectBlenderShowsOurFk(path, *character, clip, name, worst / height);
  }
}

}  // namespace

TEST(CharacterExport, CesiumManDancesInTheValidatorBlenderAndOurFk) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  ExpectCharacterDances("CesiumMan");
}

TEST(CharacterExport, KayKitKnightDancesInTheValidatorBlenderAndOurFk) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  ExpectCharacterDances("KayKit_Knight");
}

TEST(CharacterExport, RetargetedSalsaOnCesiumManInTheValidatorAndBlender) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const std::string take = testing::SharedDataPath("cmu-salsa-outworldz/61_01_scaled.bvh");
  Result<Clip> source = LoadClip(take);
  ASSERT_TRUE(source.ok()) << source.error().Format();
  Result<Character> character = LoadCharacter(testing::SharedDataPath("characters/CesiumMan.glb"));
  ASSERT_TRUE(character.ok()) << character.error().Format();
  Result<JointMap> map =
      AutoMapJoints(MakeRigView(source->skeleton, take), MakeRigView(*character));
  ASSERT_TRUE(map.ok()) << map.error().Format();
  Result<RetargetResult> dance = Retarget(source->Slice({0, 600}), *character, *map);
  ASSERT_TRUE(dance.ok()) << dance.error().Format();
  const std::string path = testing::MakeUniqueTempDir("character_salsa") + "/salsa.glb";
  CharacterExportOptions options;
  options.keep_clips = false;
  ASSERT_TRUE(SaveCharacterGlb(path, *character, dance->clip, options).ok());
  testing::ExpectGltfValidatorAccepts(path);
  ExpectBlenderShowsOurFk(path, *character, dance->clip, "61_01 on CesiumMan", -1.0);
}

TEST(CharacterExport, CliRetargetWritesTheCharacterWithItsMesh) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const std::string character = testing::SharedDataPath("characters/KayKit_Knight.glb");
  const std::string dir = testing::MakeUniqueTempDir("cli_character");
  for (bool drop : {false, true}) {
    const std::string out = dir + (drop ? "/dropped.glb" : "/kept.glb");
    std::vector<std::string> args{"retarget",
                                  testing::SharedDataPath("cmu-salsa-outworldz/60_01_scaled.bvh"),
                                  character, "-o", out};
    if (drop) args.push_back("--drop-clips");
    const testing::CliRun run = testing::RunChorosCli(args);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find(drop ? "the character's mesh, the dance as its only clip"
                                : "the character's mesh and clips, the dance added"),
              std::string::npos)
        << run.out;
    testing::ExpectGltfValidatorAccepts(out);
    Result<Character> original = LoadCharacter(character);
    Result<Character> back = LoadCharacter(out);
    ASSERT_TRUE(original.ok() && back.ok());
    EXPECT_EQ(back->meshes.size(), original->meshes.size());
    EXPECT_EQ(back->clip_names.size(), drop ? 1u : original->clip_names.size() + 1);
    EXPECT_EQ(back->clip_names.back(), "dance");
  }
}

TEST(CharacterExport, RefusesWhatItCannotWrite) {
  Character bvh = CharacterFromSkeleton(testing::MakeTestClip().skeleton, "/tmp/x.bvh");
  const Clip rest = CharacterRestClip(bvh, 30.0);
  EXPECT_EQ(SaveCharacterGlb("/tmp/out.glb", bvh, rest).error().Format(),
            "/tmp/x.bvh: only a glTF, GLB, FBX or DAE character can be written with its mesh");
  EXPECT_EQ(SaveCharacterGlb("/tmp/out.gltf", bvh, rest).error().Format(),
            "/tmp/out.gltf: a character is written as .glb");
  if (!testing::SharedDataAvailable()) return;
  Result<Character> cesium = LoadCharacter(testing::SharedDataPath("characters/CesiumMan.glb"));
  ASSERT_TRUE(cesium.ok());
  const std::string dir = testing::MakeUniqueTempDir("character_refusal");
  EXPECT_EQ(SaveCharacterGlb(dir + "/a.glb", *cesium, rest).error().message,
            "the clip has fewer joints than the character");
  EXPECT_EQ(
      SaveCharacterGlb(dir + "/a.glb", *cesium, CharacterRestClip(*cesium, 30.0)).error().message,
      "the dance does not move the character: no joint leaves its rest pose");
  CharacterExportOptions unnamed;
  unnamed.animation_name = "";
  EXPECT_EQ(
      SaveCharacterGlb(dir + "/a.glb", *cesium, testing::SwingingClip(*cesium, kFrames), unnamed)
          .error()
          .message,
      "the dance's animation name must not be empty");
}

}  // namespace choros
