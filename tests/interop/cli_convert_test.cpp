// choros-cli convert / info across formats (runs the real executable; build it with the tests:
// `cmake --build BUILD --target test_interop choros-cli`).
#include <assimp/config.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "gltf_eval.h"
#include "interop_util.h"

namespace choros {
namespace {

using testing::RunChorosCli;

double MaxWorldDistance(const Clip& a, const Clip& b, double b_scale_to_a = 1.0) {
  EXPECT_EQ(a.frame_count(), b.frame_count());
  double worst = 0.0;
  for (int f = 0; f < std::min(a.frame_count(), b.frame_count()); f += 7) {
    const Eigen::Matrix3Xd pa = WorldPositionsAt(a, f), pb = WorldPositionsAt(b, f) * b_scale_to_a;
    for (int j = 0; j < a.skeleton.joint_count(); ++j) {
      const int k = b.skeleton.FindJoint(a.skeleton.joints[static_cast<size_t>(j)].name);
      EXPECT_GE(k, 0) << a.skeleton.joints[static_cast<size_t>(j)].name;
      if (k >= 0) worst = std::max(worst, (pa.col(j) - pb.col(k)).norm());
    }
  }
  return worst;
}

TEST(CliConvert, FbxToBvhGltfAndGlbKeepWorldPositions) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const std::string fbx = testing::SharedDataPath("cmu-fbx-isaacgymenvs/07_01_cmu.fbx");
  const std::string dir = testing::MakeUniqueTempDir("cli_fbx");
  Result<Clip> source = LoadClip(fbx);
  ASSERT_TRUE(source.ok()) << source.error().Format();
  const double height = RestPoseExtent(source->skeleton);

  const testing::CliRun to_bvh = RunChorosCli({"convert", fbx, dir + "/walk.bvh"});
  ASSERT_EQ(to_bvh.exit_code, 0) << to_bvh.err;
  EXPECT_NE(to_bvh.out.find("wrote " + dir + "/walk.bvh"), std::string::npos);
  Result<Clip> bvh = LoadClip(dir + "/walk.bvh");
  ASSERT_TRUE(bvh.ok()) << bvh.error().Format();
  EXPECT_LT(MaxWorldDistance(*source, *bvh), 1e-5 * height);

  // glTF in metres: re-imported through Assimp, world positions scaled back agree.
  for (const std::string name : {"walk.glb", "walk.gltf"}) {
    const testing::CliRun run = RunChorosCli({"convert", fbx, dir + "/" + name, "--scale", "0.01"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    Result<Clip> back = LoadClip(dir + "/" + name);
    ASSERT_TRUE(back.ok()) << back.error().Format();
    EXPECT_LT(MaxWorldDistance(*source, *back, 100.0), 1e-4 * height) << name;
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/walk.bin"));

  // BVH -> GLB without mesh.
  const testing::CliRun no_mesh =
      RunChorosCli({"convert", dir + "/walk.bvh", dir + "/bare.glb", "--no-mesh"});
  ASSERT_EQ(no_mesh.exit_code, 0) << no_mesh.err;
  std::string error;
  const testing::GltfDocument bare = testing::LoadGltfDocument(dir + "/bare.glb", error);
  ASSERT_TRUE(error.empty()) << error;
  EXPECT_FALSE(bare.json.contains("meshes"));
  const testing::GltfDocument with_mesh = testing::LoadGltfDocument(dir + "/walk.glb", error);
  EXPECT_TRUE(with_mesh.json.contains("meshes"));
}

TEST(CliConvert, ColladaExportedByAssimpImportsLikeTheFbx) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const std::string fbx = testing::SharedDataPath("cmu-fbx-isaacgymenvs/09_11_cmu.fbx");
  const std::string dae = testing::MakeUniqueTempDir("cli_dae") + "/run.dae";
  {
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
    const aiScene* scene = importer.ReadFile(fbx, 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    Assimp::Exporter exporter;
    ASSERT_EQ(exporter.Export(scene, "collada", dae), aiReturn_SUCCESS)
        << exporter.GetErrorString();
  }
  Result<Clip> from_fbx = LoadClip(fbx);
  ASSERT_TRUE(from_fbx.ok());
  const testing::CliRun run = RunChorosCli({"convert", dae, dae + ".bvh"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  Result<Clip> from_dae = LoadClip(dae + ".bvh");
  ASSERT_TRUE(from_dae.ok()) << from_dae.error().Format();
  // Assimp's COLLADA exporter writes key times in ticks where its importer expects seconds, so the
  // DAE plays at 1 tick per second: frames correspond one to one, the rate does not.
  EXPECT_EQ(from_dae->frame_count(), from_fbx->frame_count());
  EXPECT_LT(MaxWorldDistance(*from_fbx, *from_dae), 1e-4 * RestPoseExtent(from_fbx->skeleton));
}

TEST(CliConvert, AnimationSelectionAndInfoListing) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const std::string fox = testing::SharedDataPath("khronos-fox-gltf/Fox.glb");
  const std::string dir = testing::MakeUniqueTempDir("cli_fox");
  const testing::CliRun info = RunChorosCli({"info", fox, "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const nlohmann::json json = nlohmann::json::parse(info.out);
  ASSERT_EQ(json["animations"].size(), 3u);
  EXPECT_EQ(json["animations"][2]["name"], "Run");
  const testing::CliRun table = RunChorosCli({"info", fox});
  EXPECT_NE(table.out.find("animations     3"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("1 'Walk'"), std::string::npos) << table.out;

  const testing::CliRun by_name =
      RunChorosCli({"convert", fox, dir + "/walk.bvh", "--animation", "Walk"});
  ASSERT_EQ(by_name.exit_code, 0) << by_name.err;
  const testing::CliRun by_index =
      RunChorosCli({"convert", fox, dir + "/walk1.bvh", "--animation", "1"});
  ASSERT_EQ(by_index.exit_code, 0) << by_index.err;
  EXPECT_EQ(testing::ReadTextFile(dir + "/walk.bvh"), testing::ReadTextFile(dir + "/walk1.bvh"));

  const testing::CliRun unknown =
      RunChorosCli({"convert", fox, dir + "/x.bvh", "--animation", "Dance"});
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("no animation 'Dance' (the file has 0 'Survey', 1 'Walk', 2 'Run')"),
            std::string::npos)
      << unknown.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.bvh"));
}

TEST(CliConvert, ReportsUnsupportedAndBrokenFiles) {
  const std::string dir = testing::MakeUniqueTempDir("cli_bad");
  { std::ofstream(dir + "/broken.fbx") << "not an fbx"; }
  const testing::CliRun broken = RunChorosCli({"convert", dir + "/broken.fbx", dir + "/out.glb"});
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.err.find(dir + "/broken.fbx"), std::string::npos) << broken.err;
  EXPECT_NE(broken.err.find("Assimp cannot read the file"), std::string::npos) << broken.err;
  if (!testing::SharedDataAvailable()) return;
  const testing::CliRun to_dae = RunChorosCli(
      {"convert",
       testing::SharedDataPath("bandai-namco-motiondataset/dataset-1_run_normal_001.bvh"),
       dir + "/out.dae"});
  EXPECT_EQ(to_dae.exit_code, 1);
  EXPECT_NE(to_dae.err.find("supported: .bvh, .gltf, .glb, .fbx"), std::string::npos) << to_dae.err;
}

}  // namespace
}  // namespace choros
