// The project's character section: its path (relative on disk, like takes and music) and its
// inline joint map (the --map format), old projects without one, and bad values.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/base/file_util.h"
#include "core/project/project.h"
#include "tests/support/temp_dir.h"

namespace choros {
namespace {
namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const std::string dir = choros::testing::MakeTempDir("project_character_" + name);
  fs::create_directories(dir + "/chars");
  return dir;
}

Project ProjectWithCharacter(const std::string& dir) {
  Project p;
  ProjectTake take;
  take.path = dir + "/a.bvh";
  p.takes = {take};
  ProjectCharacter character;
  character.path = dir + "/chars/Knight.glb";
  JointMap map;
  map.pairs = {
      {"Hips", "hips", "hips"}, {"LeftUpLeg", "upperleg.l", "thigh.l"}, {"Head", "head", ""}};
  map.unmapped_targets = {"hand.l"};  // derived, never stored
  character.joint_map = map;
  p.character = character;
  return p;
}

Result<Project> Parse(const std::string& body) {
  return ParseProject(R"({"format": "choros-project", "schema_version": 1, )" + body + "}",
                      "p.choros", "/projects/salsa");
}

}  // namespace

TEST(ProjectCharacter, RoundTripsThePathRelativeAndTheMapInline) {
  const std::string dir = TempDir("roundtrip");
  const Project p = ProjectWithCharacter(dir);
  const std::string text = SerializeProject(p, dir);
  EXPECT_NE(text.find("\"path\": \"chars/Knight.glb\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"choros_joint_map\": 1"), std::string::npos) << text;
  EXPECT_EQ(text.find("unmapped_targets"), std::string::npos) << text;
  ASSERT_TRUE(SaveProject(dir + "/p.choros", p).ok());
  // The folder moves as a whole.
  const std::string moved = dir + "_moved";
  fs::remove_all(moved);
  fs::rename(dir, moved);
  Result<Project> back = LoadProject(moved + "/p.choros");
  ASSERT_TRUE(back.ok()) << back.error().Format();
  ASSERT_TRUE(back->character.has_value());
  EXPECT_EQ(back->character->path, moved + "/chars/Knight.glb");
  ASSERT_TRUE(back->character->joint_map.has_value());
  const std::vector<JointPair>& pairs = back->character->joint_map->pairs;
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[1].source, "LeftUpLeg");
  EXPECT_EQ(pairs[1].target, "upperleg.l");
  EXPECT_EQ(pairs[1].role, "thigh.l");
  EXPECT_EQ(pairs[2].role, "");
  EXPECT_TRUE(back->character->joint_map->unmapped_targets.empty());
  EXPECT_EQ(SerializeProject(*back, moved), SerializeProject(p, dir));
  fs::remove_all(moved);
}

TEST(ProjectCharacter, TheInlineMapIsTheFormatMapFilesUse) {
  const std::string dir = TempDir("format");
  const Project p = ProjectWithCharacter(dir);
  ASSERT_TRUE(WriteJointMap(dir + "/map.json", *p.character->joint_map).ok());
  Result<std::string> file = ReadFileBytes(dir + "/map.json", 1 << 20);
  ASSERT_TRUE(file.ok());
  Result<JointMap> from_file = ParseJointMap(*file, dir + "/map.json");
  ASSERT_TRUE(from_file.ok()) << from_file.error().Format();
  Result<Project> back = ParseProject(SerializeProject(p, dir), "p.choros", dir);
  ASSERT_TRUE(back.ok()) << back.error().Format();
  ASSERT_EQ(from_file->pairs.size(), back->character->joint_map->pairs.size());
  for (size_t i = 0; i < from_file->pairs.size(); ++i) {
    EXPECT_EQ(from_file->pairs[i].source, back->character->joint_map->pairs[i].source);
    EXPECT_EQ(from_file->pairs[i].target, back->character->joint_map->pairs[i].target);
  }
}

TEST(ProjectCharacter, OldProjectsAndCharactersWithoutAMapLoad) {
  Result<Project> old = Parse(R"("takes": [{"path": "a.bvh"}])");
  ASSERT_TRUE(old.ok()) << old.error().Format();
  EXPECT_FALSE(old->character.has_value());
  EXPECT_EQ(SerializeProject(*old, "/projects/salsa").find("character"), std::string::npos);
  Result<Project> automatic = Parse(R"("character": {"path": "Knight.glb"})");
  ASSERT_TRUE(automatic.ok()) << automatic.error().Format();
  ASSERT_TRUE(automatic->character.has_value());
  EXPECT_EQ(automatic->character->path, "/projects/salsa/Knight.glb");
  EXPECT_FALSE(automatic->character->joint_map.has_value());
}

TEST(ProjectCharacter, BadValuesNameTheKey) {
  EXPECT_EQ(Parse(R"("character": [])").error().Format(),
            "p.choros: 'character' must be an object");
  EXPECT_EQ(Parse(R"("character": {"path": 3})").error().Format(),
            "p.choros: 'character.path' must be a string");
  EXPECT_EQ(Parse(R"("character": {"path": ""})").error().Format(),
            "p.choros: 'character.path' must name the file");
  EXPECT_EQ(Parse(R"("character": {"path": "k.glb", "joint_map": {"joints": 1}})").error().Format(),
            "p.choros: 'character.joint_map' must be an object with a \"joints\" array");
  EXPECT_EQ(
      Parse(R"("character": {"path": "k.glb", "joint_map": {"joints": [{"source": "Hips"}]}})")
          .error()
          .Format(),
      "p.choros: character.joint_map.joints[0]: expected {\"source\": NAME, \"target\": NAME}");
  EXPECT_EQ(Parse(R"("character": {"path": "k.glb", "joint_map": {"joints": [
                      {"source": "Hips", "target": "hips"}, {"source": "Spine", "target": "hips"}]}})")
                .error()
                .Format(),
            "p.choros: the character's joint map maps target joint 'hips' twice");
}

TEST(ProjectCharacter, AMissingCharacterFileIsNamedWithTheProject) {
  const std::string dir = TempDir("missing");
  Project p = ProjectWithCharacter(dir);
  EXPECT_TRUE(MissingCharacter(p));
  EXPECT_EQ(MissingCharacterMessage(dir + "/p.choros", p),
            dir + "/p.choros: the character '" + dir +
                "/chars/Knight.glb' was not found; the project opens without it");
  ASSERT_TRUE(WriteFileAtomically(dir + "/chars/Knight.glb", "glTF").ok());
  EXPECT_FALSE(MissingCharacter(p));
  p.character.reset();
  EXPECT_FALSE(MissingCharacter(p));
}

}  // namespace choros
