// Characters read through Assimp keep their mesh: CesiumMan (by Cesium, CC BY 4.0) and the KayKit
// Knight (CC0) from ../shared/data/characters, made into FBX by our SaveCharacterFbx and into DAE
// by `assimp export`, load with the glTF's skinned mesh (compared as point sets, at rest and in a
// pose, within 1e-4 of the height), and export dancing: as GLB (Khronos validator: no error, no
// warning; read back with the same skin, colours and texture) and as FBX; Blender 3.4 imports both
// with every joint and skinned vertex where our forward kinematics and skinning put them (0.1 % of
// the height).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/base/file_util.h"
#include "core/retarget/character.h"
#include "core/retarget/character_export.h"
#include "core/retarget/character_mesh.h"
#include "interop_util.h"
#include "mesh_compare.h"

namespace choros {
namespace {

constexpr int kFrames = 24;
constexpr double kBlenderTolerance = 1e-3;  // of the height

using mesh_compare::Loaded;

// `actual` skinned in `actual_world` against `expected` in `expected_world`: no point without a
// partner within `tolerance`; returns the worst gap.
double ExpectSameSkin(const Loaded& expected, const std::vector<Eigen::Matrix4d>& expected_world,
                      const Loaded& actual, const std::vector<Eigen::Matrix4d>& actual_world,
                      double tolerance) {
  const mesh_compare::PointSetGap gap = mesh_compare::ComparePointSets(
      mesh_compare::SkinAll(expected.character, expected.mesh, expected_world),
      mesh_compare::SkinAll(actual.character, actual.mesh, actual_world), tolerance);
  EXPECT_EQ(gap.unmatched, 0);
  EXPECT_LT(gap.worst_position, tolerance);
  EXPECT_LT(gap.worst_texcoord, 1e-4);
  return gap.worst_position;
}

// Blender's import of `path` (the dance of `clip` on `source`): bone heads where our forward
// kinematics puts the joints, and (FBX) the skinned vertices as a point set where SkinPrimitive
// puts the source's. Returns the worst gaps (joints, vertices) over the height.
std::pair<double, double> ExpectBlenderShowsOurPose(const std::string& path, const Loaded& source,
                                                    const Clip& clip, double height) {
  const std::vector<int> frames{0, kFrames / 2, kFrames - 1};
  const nlohmann::json dump = testing::DumpJointsInBlender(path, clip.frame_rate_hz, frames);
  if (!dump.is_object()) {
    ADD_FAILURE() << "Blender did not read " << path;
    return {1.0, 1.0};
  }
  EXPECT_EQ(dump["armatures"], 1) << path;
  EXPECT_EQ(dump["meshes"].size(), source.mesh.primitives.size()) << path;
  double joint_worst = 0.0;
  double vertex_worst = 0.0;
  // The dump script evaluates the deformed meshes of FBX imports only.
  const bool with_vertices = FileExtension(path) == "fbx";
  for (size_t s = 0; s < frames.size(); ++s) {
    Result<std::vector<JointLocalTransform>> pose =
        CharacterLocalPose(source.character, clip, frames[s]);
    EXPECT_TRUE(pose.ok());
    if (!pose.ok()) break;
    const Eigen::Matrix3Xd ours = CharacterWorldPositions(source.character, *pose);
    for (int j = 0; j < source.character.joint_count(); ++j) {
      const std::string& name = source.character.joints[static_cast<size_t>(j)].name;
      if (!dump["bones"].contains(name) || dump["bones"][name]["head"].size() != frames.size()) {
        ADD_FAILURE() << path << ": no bone " << name;
        continue;
      }
      const Eigen::Vector3d head = testing::JsonVector(dump["bones"][name]["head"][s]);
      joint_worst = std::max(joint_worst, (head - testing::ToBlender(ours.col(j))).norm());
    }
    if (!with_vertices) continue;
    mesh_compare::SkinnedPoints blender;
    for (const auto& [name, mesh] : dump["meshes"].items()) {
      if (mesh["vertices"].size() != frames.size()) {
        ADD_FAILURE() << path << ": Blender gave no vertices for " << name;
        return {1.0, 1.0};
      }
      for (const nlohmann::json& v : mesh["vertices"][s]) {
        const Eigen::Vector3d z_up = testing::JsonVector(v);
        blender.positions.emplace_back(
            Eigen::Vector3d(z_up.x(), z_up.z(), -z_up.y()).cast<float>());
        blender.normals.push_back(Eigen::Vector3f::UnitY());
        blender.texcoords.push_back(Eigen::Vector2f::Constant(std::nanf("")));
      }
    }
    mesh_compare::SkinnedPoints skinned = mesh_compare::SkinAll(
        source.character, source.mesh, CharacterWorldMatrices(source.character, *pose));
    for (Eigen::Vector3f& n : skinned.normals) n = Eigen::Vector3f::UnitY();
    const mesh_compare::PointSetGap gap =
        mesh_compare::ComparePointSets(skinned, blender, kBlenderTolerance * height);
    EXPECT_EQ(gap.unmatched, 0) << path << " at frame " << frames[s];
    vertex_worst = std::max(vertex_worst, gap.worst_position);
  }
  EXPECT_LT(joint_worst, kBlenderTolerance * height) << path;
  EXPECT_LT(vertex_worst, kBlenderTolerance * height) << path;
  return {joint_worst / height, vertex_worst / height};
}

// `name`.glb made into `format` (fbx: SaveCharacterFbx at rest; dae: `assimp export`), loaded,
// compared with the glTF, then exported dancing as GLB and FBX.
void ExpectAssimpCharacterKeepsItsMesh(const std::string& name, const std::string& format) {
  const std::string glb = testing::SharedDataPath("characters/" + name + ".glb");
  Loaded gltf;
  ASSERT_TRUE(mesh_compare::LoadWithMesh(glb, gltf));
  const double height = mesh_compare::RestSkinHeight(gltf.character, gltf.mesh);
  const std::string dir = testing::MakeUniqueTempDir("assimp_character_" + format);
  const std::string made = dir + "/" + name + "." + format;
  if (format == "fbx") {
    Clip rest = CharacterRestClip(gltf.character, 30.0);
    rest.values = rest.values.replicate(2, 1).eval();
    const Status saved = SaveCharacterFbx(made, gltf.character, rest);
    ASSERT_TRUE(saved.ok()) << saved.error().Format();
  } else {
    ASSERT_FALSE(testing::AssimpExecutable().empty())
        << "the assimp tool (assimp-utils) is missing";
    const testing::ProcessRun run =
        testing::RunProcess(testing::AssimpExecutable(), {"export", glb, made});
    ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  }
  Loaded source;
  ASSERT_TRUE(mesh_compare::LoadWithMesh(made, source));
  EXPECT_EQ(source.character.format, CharacterFormat::kAssimp);
  EXPECT_EQ(source.mesh.triangle_count(), gltf.mesh.triangle_count());
  for (const std::vector<JointLocalTransform>& pose :
       mesh_compare::TestPoses(gltf.character, height)) {
    Result<std::vector<Eigen::Matrix4d>> world =
        mesh_compare::WorldByName(source.character, gltf.character, pose, height);
    ASSERT_TRUE(world.ok()) << world.error().message;
    const double gap = ExpectSameSkin(gltf, CharacterWorldMatrices(gltf.character, pose), source,
                                      *world, 1e-4 * height);
    std::printf("%s as %s: %d glTF vertices, %d read through Assimp, skin within %.2e of height\n",
                name.c_str(), format.c_str(), gltf.mesh.vertex_count(), source.mesh.vertex_count(),
                gap / height);
  }
  mesh_compare::ExpectSameMaterials(gltf.mesh, source.mesh);

  // Dancing, as GLB.
  const Clip clip = testing::SwingingClip(source.character, kFrames);
  const std::string out_glb = dir + "/" + name + "_dance.glb";
  const Status glb_saved = SaveCharacterGlb(out_glb, source.character, clip);
  ASSERT_TRUE(glb_saved.ok()) << glb_saved.error().Format();
  testing::ExpectGltfValidatorAccepts(out_glb);
  Loaded back;
  ASSERT_TRUE(mesh_compare::LoadWithMesh(out_glb, back));
  EXPECT_EQ(back.character.clip_names, std::vector<std::string>{"dance"});
  EXPECT_EQ(back.mesh.triangle_count(), gltf.mesh.triangle_count());
  mesh_compare::ExpectSameMaterials(source.mesh, back.mesh);
  for (const std::vector<JointLocalTransform>& pose :
       mesh_compare::TestPoses(source.character, height)) {
    Result<std::vector<Eigen::Matrix4d>> world =
        mesh_compare::WorldByName(back.character, source.character, pose, height);
    ASSERT_TRUE(world.ok()) << world.error().message;
    ExpectSameSkin(source, CharacterWorldMatrices(source.character, pose), back, *world,
                   1e-4 * height);
  }
  const double glb_joints = ExpectBlenderShowsOurPose(out_glb, source, clip, height).first;

  // Dancing, as FBX.
  const std::string out_fbx = dir + "/" + name + "_dance.fbx";
  const Status fbx_saved = SaveCharacterFbx(out_fbx, source.character, clip);
  ASSERT_TRUE(fbx_saved.ok()) << fbx_saved.error().Format();
  const auto [fbx_joints, fbx_vertices] = ExpectBlenderShowsOurPose(out_fbx, source, clip, height);
  std::printf(
      "%s from %s dancing in Blender, of the height: GLB joints %.2e; FBX joints %.2e, skinned "
      "vertices %.2e\n",
      name.c_str(), format.c_str(), glb_joints, fbx_joints, fbx_vertices);
}

TEST(AssimpCharacterExport, CesiumManFromFbxKeepsItsMesh) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  ExpectAssimpCharacterKeepsItsMesh("CesiumMan", "fbx");
}

TEST(AssimpCharacterExport, KnightFromFbxKeepsItsMesh) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  ExpectAssimpCharacterKeepsItsMesh("KayKit_Knight", "fbx");
}

TEST(AssimpCharacterExport, CesiumManFromDaeKeepsItsMesh) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  ExpectAssimpCharacterKeepsItsMesh("CesiumMan", "dae");
}

TEST(AssimpCharacterExport, KnightFromDaeKeepsItsMesh) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  ExpectAssimpCharacterKeepsItsMesh("KayKit_Knight", "dae");
}

// An FBX in centimetres (UnitScaleFactor 1, as Mixamo writes; Assimp keeps its coordinates in
// file units): the GLB scales it to metres, the FBX export keeps the unit.
TEST(AssimpCharacterExport, CentimetreFbxIsWrittenInMetres) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  Loaded gltf;
  ASSERT_TRUE(
      mesh_compare::LoadWithMesh(testing::SharedDataPath("characters/CesiumMan.glb"), gltf));
  const std::string dir = testing::MakeUniqueTempDir("centimetre_fbx");
  const std::string fbx = dir + "/cesium_cm.fbx";
  Clip rest = CharacterRestClip(gltf.character, 30.0);
  rest.values = rest.values.replicate(2, 1).eval();
  ASSERT_TRUE(SaveCharacterFbx(fbx, gltf.character, rest).ok());
  // UnitScaleFactor 100 (metres) becomes 1 (centimetres): the same numbers, now in centimetres.
  Result<std::string> bytes = ReadFileBytes(fbx);
  ASSERT_TRUE(bytes.ok());
  const size_t key = bytes->find("UnitScaleFactor");
  ASSERT_NE(key, std::string::npos);
  const double metres = 100.0, centimetres = 1.0;
  const std::string from(reinterpret_cast<const char*>(&metres), sizeof(double));
  const size_t at = bytes->find(from, key);
  ASSERT_LT(at, key + 80);
  bytes->replace(at, sizeof(double), reinterpret_cast<const char*>(&centimetres), sizeof(double));
  ASSERT_TRUE(WriteFileAtomically(fbx, *bytes).ok());
  Loaded source;
  ASSERT_TRUE(mesh_compare::LoadWithMesh(fbx, source));
  EXPECT_DOUBLE_EQ(source.character.metres_per_unit, 0.01);
  const double height = mesh_compare::RestSkinHeight(source.character, source.mesh);
  EXPECT_NEAR(height, mesh_compare::RestSkinHeight(gltf.character, gltf.mesh), 1e-6 * height);

  const std::string glb = dir + "/cesium_cm.glb";
  const Status saved =
      SaveCharacterGlb(glb, source.character, testing::SwingingClip(source.character, kFrames));
  ASSERT_TRUE(saved.ok()) << saved.error().Format();
  testing::ExpectGltfValidatorAccepts(glb);
  Loaded back;
  ASSERT_TRUE(mesh_compare::LoadWithMesh(glb, back));
  EXPECT_NEAR(mesh_compare::RestSkinHeight(back.character, back.mesh), 0.01 * height,
              1e-6 * height);
  const std::string again = dir + "/cesium_cm_again.fbx";
  ASSERT_TRUE(SaveCharacterFbx(again, source.character, rest).ok());
  Result<Character> reread = LoadCharacter(again);
  ASSERT_TRUE(reread.ok()) << reread.error().Format();
  EXPECT_DOUBLE_EQ(reread->metres_per_unit, 0.01);
}

// A DAE whose texture file (written beside it by `assimp export`) has gone: the mesh loads
// untextured with a note naming the image.
TEST(AssimpCharacterExport, DaeWithoutItsTextureFileIsDrawnUntextured) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  ASSERT_FALSE(testing::AssimpExecutable().empty()) << "the assimp tool (assimp-utils) is missing";
  const std::string dir = testing::MakeUniqueTempDir("dae_no_texture");
  const std::string dae = dir + "/cesium.dae";
  const testing::ProcessRun run =
      testing::RunProcess(testing::AssimpExecutable(),
                          {"export", testing::SharedDataPath("characters/CesiumMan.glb"), dae});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  int removed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (FileExtension(entry.path().string()) == "jpg") {
      std::filesystem::remove(entry.path());
      ++removed;
    }
  }
  ASSERT_EQ(removed, 1);
  Loaded loaded;
  ASSERT_TRUE(mesh_compare::LoadWithMesh(dae, loaded));
  ASSERT_EQ(loaded.mesh.primitives.size(), 1u);
  EXPECT_EQ(loaded.mesh.primitives[0].texture, -1);
  EXPECT_FALSE(loaded.mesh.primitives[0].texcoords.empty());
  EXPECT_TRUE(loaded.mesh.images.empty());
  ASSERT_EQ(loaded.mesh.notes.size(), 1u);
  EXPECT_NE(loaded.mesh.notes[0].find("is not beside the model"), std::string::npos)
      << loaded.mesh.notes[0];
  EXPECT_NE(loaded.mesh.notes[0].find(".jpg"), std::string::npos) << loaded.mesh.notes[0];
}

}  // namespace
}  // namespace choros
