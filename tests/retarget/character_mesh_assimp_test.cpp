// The meshes of characters read through Assimp (LoadCharacterMesh on FBX). Test material is made
// here: CesiumMan (by Cesium, CC BY 4.0) and the KayKit Knight (CC0) from ../shared/data/characters
// written as FBX by SaveCharacterFbx. Ground truth: the glTF mesh. Assimp splits and reorders
// vertices, so the meshes are compared as point sets: every skinned vertex of one has a vertex of
// the other within 1e-4 of the height (at rest and in a dance pose), with the same texture
// coordinates there; triangle counts, base colours and texture bytes are equal.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/base/file_util.h"
#include "core/retarget/character.h"
#include "core/retarget/character_export.h"
#include "core/retarget/character_mesh.h"
#include "mesh_compare.h"
#include "tests/support/shared_data.h"

namespace choros {
namespace {

std::string TempDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("choros_mesh_assimp_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

// The character's rest clip, one frame longer so that it is a dance of two frames.
Clip RestDance(const Character& character) {
  Clip clip = CharacterRestClip(character, 30.0);
  clip.values = clip.values.replicate(2, 1).eval();
  return clip;
}

using mesh_compare::Loaded;

// The glTF character as FBX (SaveCharacterFbx at rest), read back through Assimp: same skinned
// mesh at rest and in a pose, same materials and textures; and that FBX character written as FBX
// again keeps its mesh.
void ExpectFbxKeepsTheMesh(const std::string& name) {
  const std::string source = testing::SharedDataPath("characters/" + name + ".glb");
  if (!std::filesystem::exists(source)) GTEST_SKIP() << source << " absent";
  Loaded gltf;
  ASSERT_TRUE(mesh_compare::LoadWithMesh(source, gltf));
  const std::string dir = TempDir(name);
  const std::string fbx_path = dir + "/" + name + ".fbx";
  const Status saved = SaveCharacterFbx(fbx_path, gltf.character, RestDance(gltf.character));
  ASSERT_TRUE(saved.ok()) << saved.error().Format();
  Loaded fbx;
  ASSERT_TRUE(mesh_compare::LoadWithMesh(fbx_path, fbx));
  EXPECT_EQ(fbx.character.format, CharacterFormat::kAssimp);
  EXPECT_EQ(fbx.mesh.primitives.size(), gltf.mesh.primitives.size());
  EXPECT_EQ(fbx.mesh.triangle_count(), gltf.mesh.triangle_count());
  EXPECT_TRUE(fbx.mesh.notes.empty()) << fbx.mesh.notes.front();

  const double height = mesh_compare::RestSkinHeight(gltf.character, gltf.mesh);
  const std::vector<std::vector<JointLocalTransform>> poses =
      mesh_compare::TestPoses(gltf.character, height);
  for (size_t p = 0; p < poses.size(); ++p) {
    SCOPED_TRACE(p == 0 ? "at rest" : "in a dance pose");
    const mesh_compare::SkinnedPoints expected = mesh_compare::SkinAll(
        gltf.character, gltf.mesh, CharacterWorldMatrices(gltf.character, poses[p]));
    Result<std::vector<Eigen::Matrix4d>> world =
        mesh_compare::WorldByName(fbx.character, gltf.character, poses[p], height);
    ASSERT_TRUE(world.ok()) << world.error().message;
    const mesh_compare::SkinnedPoints actual =
        mesh_compare::SkinAll(fbx.character, fbx.mesh, *world);
    const mesh_compare::PointSetGap gap =
        mesh_compare::ComparePointSets(expected, actual, 1e-4 * height);
    EXPECT_LT(gap.worst_position, 1e-4 * height);
    EXPECT_LT(gap.worst_texcoord, 1e-4);
    EXPECT_EQ(gap.unmatched, 0);
    EXPECT_LT(gap.worst_normal_deg, 1.0);
    std::printf(
        "%s as FBX through Assimp, %s: %d vs %d vertices, worst gap %.2e of height, UV %.2e, "
        "normal %.3f deg\n",
        name.c_str(), p == 0 ? "rest" : "pose", static_cast<int>(expected.positions.size()),
        static_cast<int>(actual.positions.size()), gap.worst_position / height, gap.worst_texcoord,
        gap.worst_normal_deg);
  }
  mesh_compare::ExpectSameMaterials(gltf.mesh, fbx.mesh);

  // The FBX character written as FBX again (its mesh from LoadCharacterMesh through Assimp).
  const std::string again_path = dir + "/" + name + "_again.fbx";
  const Status again = SaveCharacterFbx(again_path, fbx.character, RestDance(fbx.character));
  ASSERT_TRUE(again.ok()) << again.error().Format();
  Loaded back;
  ASSERT_TRUE(mesh_compare::LoadWithMesh(again_path, back));
  EXPECT_EQ(back.mesh.triangle_count(), gltf.mesh.triangle_count());
  const mesh_compare::SkinnedPoints expected = mesh_compare::SkinAll(
      gltf.character, gltf.mesh, CharacterWorldMatrices(gltf.character, poses.back()));
  Result<std::vector<Eigen::Matrix4d>> world =
      mesh_compare::WorldByName(back.character, gltf.character, poses.back(), height);
  ASSERT_TRUE(world.ok()) << world.error().message;
  const mesh_compare::PointSetGap gap = mesh_compare::ComparePointSets(
      expected, mesh_compare::SkinAll(back.character, back.mesh, *world), 1e-4 * height);
  EXPECT_LT(gap.worst_position, 1e-4 * height);
  EXPECT_EQ(gap.unmatched, 0);
  mesh_compare::ExpectSameMaterials(gltf.mesh, back.mesh);
  std::filesystem::remove_all(dir);
}

TEST(CharacterMeshAssimp, CesiumManAsFbxKeepsItsSkinAndTexture) {
  ExpectFbxKeepsTheMesh("CesiumMan");
}

TEST(CharacterMeshAssimp, KnightAsFbxKeepsItsSkinRigidPartsAndTexture) {
  ExpectFbxKeepsTheMesh("KayKit_Knight");
}

// A character whose file has changed since it was loaded, or has gone: errors naming the file.
TEST(CharacterMeshAssimp, BadInputNamesTheFile) {
  const std::string cesium = testing::SharedDataPath("characters/CesiumMan.glb");
  const std::string knight = testing::SharedDataPath("characters/KayKit_Knight.glb");
  if (!std::filesystem::exists(cesium) || !std::filesystem::exists(knight)) {
    GTEST_SKIP() << "no shared characters";
  }
  const std::string dir = TempDir("bad");
  const std::string path = dir + "/character.fbx";
  for (const std::string& glb : {cesium, knight}) {
    Result<Character> character = LoadCharacter(glb);
    ASSERT_TRUE(character.ok()) << character.error().Format();
    ASSERT_TRUE(SaveCharacterFbx(glb == cesium ? path : dir + "/knight.fbx", *character,
                                 RestDance(*character))
                    .ok());
  }
  Result<Character> character = LoadCharacter(path);
  ASSERT_TRUE(character.ok()) << character.error().Format();
  ASSERT_TRUE(LoadCharacterMesh(*character).ok());
  // Another character's file in its place: its joints are not the file's nodes.
  std::filesystem::copy_file(dir + "/knight.fbx", path,
                             std::filesystem::copy_options::overwrite_existing);
  Result<CharacterMeshData> other = LoadCharacterMesh(*character);
  ASSERT_FALSE(other.ok());
  EXPECT_EQ(other.error().Format().rfind(path + ": joint '", 0), 0u) << other.error().Format();
  EXPECT_NE(other.error().message.find("does not name a node of the file"), std::string::npos);
  // Gone.
  std::filesystem::remove(path);
  Result<CharacterMeshData> gone = LoadCharacterMesh(*character);
  ASSERT_FALSE(gone.ok());
  EXPECT_EQ(gone.error().Format().rfind(path, 0), 0u) << gone.error().Format();
  // Not a model at all.
  ASSERT_TRUE(WriteFileAtomically(path, std::string("not an FBX file\n")).ok());
  Result<CharacterMeshData> garbage = LoadCharacterMesh(*character);
  ASSERT_FALSE(garbage.ok());
  EXPECT_NE(garbage.error().Format().find(path + ": Assimp cannot read the file"),
            std::string::npos)
      << garbage.error().Format();
  std::filesystem::remove_all(dir);
}

// A mocap FBX without a skin is a character (its animated skeleton) without a mesh: the editor
// draws its skeleton, and the error says why.
TEST(CharacterMeshAssimp, MocapFbxWithoutSkinHasNoMesh) {
  const std::string path = testing::SharedDataPath("cmu-fbx-isaacgymenvs/07_01_cmu.fbx");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
  Result<Character> character = LoadCharacter(path);
  ASSERT_TRUE(character.ok()) << character.error().Format();
  Result<CharacterMeshData> mesh = LoadCharacterMesh(*character);
  ASSERT_FALSE(mesh.ok());
  EXPECT_EQ(mesh.error().Format(),
            path + ": no skinned mesh: the character is the skeleton of the file's animation");
}

}  // namespace
}  // namespace choros
