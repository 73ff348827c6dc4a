// choros-cli info, run as a child process.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"
#include "tests/support/tiny_bvh.h"

namespace choros::testing {
namespace {

std::string CorpusFile(const std::string& name) {
  return std::string(CHOROS_SOURCE_DIR) + "/tests/io/corpus/" + name;
}

// Hips (6, ZXY) -> Upper Spine (3, YXZ) -> End Site, 3 frames at 30 fps.
std::string WriteTinyTake(const std::string& dir, const std::string& frames_line = "") {
  TinyBvh bvh;
  bvh.chain[0].name = "Upper Spine";
  bvh.chain[0].channels = "Yrotation Xrotation Zrotation";
  bvh.frames_line = frames_line;
  return WriteTinyBvh(dir + "/tiny.bvh", bvh);
}

TEST(CliInfo, PrintsJsonSummary) {
  const std::string dir = MakeTempDir("cli_info_json");
  const std::string path = WriteTinyTake(dir);
  const CliRun run = RunChorosCli({"info", path, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["file"], path);
  EXPECT_EQ(j["frames"], 3);
  EXPECT_EQ(j["joints"], 2);
  EXPECT_EQ(j["end_sites"], 1);
  EXPECT_EQ(j["channels"], 9);
  EXPECT_NEAR(j["fps"].get<double>(), 30.0, 1e-3);
  EXPECT_NEAR(j["duration_s"].get<double>(), 0.0999999, 1e-6);
  EXPECT_EQ(j["joint_names"], nlohmann::json::array({"Hips", "Upper Spine"}));
  EXPECT_EQ(j["rotation_orders"], nlohmann::json({{"YXZ", 1}, {"ZXY", 1}}));
  EXPECT_EQ(j["joint_details"][1]["rotation_order"], "YXZ");
  EXPECT_EQ(j["joint_details"][1]["parent"], "Hips");
  EXPECT_DOUBLE_EQ(j["height"].get<double>(), 170.0);
  EXPECT_EQ(j["height_unit_guess"], "cm");
  EXPECT_EQ(j["warnings"], nlohmann::json::array());
}

TEST(CliInfo, PrintsReadableTable) {
  const std::string dir = MakeTempDir("cli_info_table");
  const CliRun run = RunChorosCli({"info", WriteTinyTake(dir)});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("joints         2 (+1 End Sites)\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("frames         3\n"), std::string::npos);
  EXPECT_NE(run.out.find("frame rate     30.000 fps (Frame Time 0.0333333 s)\n"),
            std::string::npos);
  EXPECT_NE(run.out.find("height         170.000 (units look like cm: about 1.70 m)\n"),
            std::string::npos);
  EXPECT_NE(run.out.find("rotation order YXZ x1, ZXY x1\n"), std::string::npos);
  EXPECT_NE(run.out.find("Upper Spine"), std::string::npos);
}

TEST(CliInfo, ReportsFramesMismatchAsWarning) {
  const std::string dir = MakeTempDir("cli_info_warning");
  const std::string path = WriteTinyTake(dir, "Frames: 4");
  const CliRun run = RunChorosCli({"info", path, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["frames"], 3);
  EXPECT_EQ(j["warnings"],
            nlohmann::json::array(
                {path + ":17:9: Frames: declares 4 frames but the file has 3 rows; using 3"}));
}

TEST(CliInfo, BadFileGivesLocatedErrorAndExitCode1) {
  const std::string path = CorpusFile("value_garbage_suffix.bvh");
  const CliRun run = RunChorosCli({"info", path});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, path + ":20:8: error: invalid number '5.5x'\n");
}

TEST(CliInfo, MissingAndUnsupportedFilesExit1) {
  CliRun run = RunChorosCli({"info", "/nonexistent/x.bvh"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "/nonexistent/x.bvh: error: cannot open file: No such file or directory\n");
  run = RunChorosCli({"info", "/nonexistent/x.c3d"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(
      run.err.rfind("/nonexistent/x.c3d: error: unsupported format: cannot load '.c3d' files", 0),
      0u)
      << run.err;
}

TEST(CliInfo, UsageErrorsExit2AndHelpExits0) {
  EXPECT_EQ(RunChorosCli({"info"}).exit_code, 2);
  EXPECT_EQ(RunChorosCli({"info", "a.bvh", "--no-such-flag"}).exit_code, 2);
  const CliRun help = RunChorosCli({"info", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--json"), std::string::npos);
}

TEST(CliInfo, DescribesRealSalsaClip) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const CliRun run =
      RunChorosCli({"info", SharedDataPath("cmu-salsa-outworldz/60_01_scaled.bvh"), "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["frames"], 2242);
  EXPECT_EQ(j["joints"], 43);
  EXPECT_EQ(j["end_sites"], 14);
  EXPECT_EQ(j["channels"], 132);
  EXPECT_NEAR(j["fps"].get<double>(), 120.005, 1e-3);
  EXPECT_NEAR(j["duration_s"].get<double>(), 18.68, 0.01);
  EXPECT_EQ(j["rotation_orders"], nlohmann::json({{"ZXY", 42}, {"ZYX", 1}}));
  EXPECT_EQ(j["height_unit_guess"], "m");
}

TEST(CliInfo, GuessesCmuUnitsForCgspeedClip) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const CliRun run =
      RunChorosCli({"info", SharedDataPath("cmu-cgspeed-jonathanalderson/05_16.bvh"), "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["height_unit_guess"], "CMU units");
  EXPECT_EQ(j["rotation_orders"], nlohmann::json({{"ZYX", 31}}));
}

}  // namespace
}  // namespace choros::testing
