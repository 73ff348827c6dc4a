// choros-cli sample: writes the sample dance and its truth file, matching the generator exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/io/clip_io.h"
#include "core/sample/sample_dance.h"
#include "tests/cli/cli_runner.h"

namespace choros {
namespace {

using testing::MakeTempDir;
using testing::RunChorosCli;

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
}

TEST(CliSample, WritesTheDanceAndItsTruthFile) {
  const std::string dir = MakeTempDir("cli_sample_writes");
  const std::string bvh = dir + "/syrtos.bvh";
  const testing::CliRun run = RunChorosCli({"sample", bvh, "--seed", "7", "--periods", "5",
                                            "--variants", "4", "--noise", "0.2", "--fps", "24"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("syrtos.truth.json"), std::string::npos) << run.out;
  ASSERT_TRUE(std::filesystem::exists(bvh));
  const nlohmann::json truth = ReadJson(dir + "/syrtos.truth.json");
  ASSERT_TRUE(truth.is_object());

  SampleDanceSettings settings;
  settings.seed = 7;
  settings.periods = 5;
  settings.variant_count = 4;
  settings.noise_deg = 0.2;
  settings.frame_rate_hz = 24;
  const Result<SampleDance> expected = GenerateSampleDance(settings);
  ASSERT_TRUE(expected.ok());
  EXPECT_DOUBLE_EQ(truth["fps"].get<double>(), 24.0);
  EXPECT_EQ(truth["frames"].get<int>(), expected->clip.frame_count());
  EXPECT_EQ(truth["periods"].get<int>(), 5);
  EXPECT_EQ(truth["starts"].get<std::vector<int>>(), expected->period_starts);
  EXPECT_EQ(truth["figures"].get<std::vector<int>>(), expected->figure_of_period);
  EXPECT_EQ(truth["dance_end_frame"].get<int>(), expected->dance_end_frame);
  EXPECT_EQ(truth["figure_names"][0].get<std::string>(), "basic");

  // The BVH holds the same motion (to the writer's 6 decimals).
  const Result<Clip> loaded = LoadClip(bvh);
  ASSERT_TRUE(loaded.ok()) << loaded.error().Format();
  EXPECT_EQ(loaded->frame_count(), expected->clip.frame_count());
  EXPECT_NEAR(loaded->frame_rate_hz, 24.0, 1e-4);
  EXPECT_TRUE(CompareSkeletons(loaded->skeleton, expected->clip.skeleton).ok());
  ASSERT_EQ(loaded->values.cols(), expected->clip.values.cols());
  EXPECT_LT((loaded->values - expected->clip.values).cwiseAbs().maxCoeff(), 1e-5);
  std::filesystem::remove_all(dir);
}

TEST(CliSample, RejectsBadSettingsWithTheGeneratorsMessage) {
  const std::string dir = MakeTempDir("cli_sample_bad");
  const testing::CliRun run = RunChorosCli({"sample", dir + "/x.bvh", "--variants", "9"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "error: variant count must be between 1 and 6\n");
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.bvh"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.truth.json"));
  std::filesystem::remove_all(dir);
}

TEST(CliSample, MissingFileIsAUsageError) {
  const testing::CliRun run = RunChorosCli({"sample"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("file"), std::string::npos) << run.err;
}

TEST(CliSample, UnwritableFolderIsBadInput) {
  const testing::CliRun run =
      RunChorosCli({"sample", "/nonexistent-choros-dir/x.bvh", "--periods", "2"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "/nonexistent-choros-dir/x.bvh: error: cannot write the dance: the folder "
            "'/nonexistent-choros-dir' does not exist\n");
}

}  // namespace
}  // namespace choros
