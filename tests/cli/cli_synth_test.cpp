// End-to-end tests of `choros-cli synth` on the built-in sample dance (written by `choros-cli
// sample`) and, when the shared data is there, a real take with another skeleton.
#include <gtest/gtest.h>

#include <cmath>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/io/clip_io.h"
#include "tests/analysis/synthetic_dance.h"
#include "tests/cli/cli_runner.h"

namespace choros {
namespace {

using testing::RunChorosCli;

// A sample dance of 8 periods in a fresh folder; returns its path.
std::string WriteSample(const std::string& name) {
  const std::string path = testing::MakeTempDir("synth_" + name) + "/sample.bvh";
  const testing::CliRun run = RunChorosCli({"sample", path, "--periods", "8", "--seed", "4"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return path;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace

// A dance that stands for 3.5 s first: --free-start leaves the standing out of the patterns,
// --lead-in-speed 0 keeps it (the L_max window alone cannot reach the dance), --step-weight is
// taken.
TEST(CliSynth, SegmentationOptionsTrimTheLeadIn) {
  testing::SyntheticDanceSettings s;
  s.periods = 8;
  s.period_s = 1.2;
  s.noise_deg = 0.3;
  s.variant_count = 1;
  s.lead_in_s = 3.5;
  const testing::SyntheticDance dance = testing::MakeSyntheticDance(s);
  const std::string dir = testing::MakeTempDir("synth_lead_in");
  ASSERT_TRUE(SaveClip(dir + "/take.bvh", dance.clip).ok());
  const int lead = dance.boundaries.front();
  testing::CliRun run =
      RunChorosCli({"synth", dir + "/take.bvh", "-o", dir + "/dance.bvh", "--frames", "600",
                    "--free-start", "--step-weight", "0.15", "--report", dir + "/trimmed.json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  nlohmann::json report = ReadJson(dir + "/trimmed.json");
  ASSERT_FALSE(report["patterns"].empty());
  EXPECT_NEAR(report["patterns"][0]["begin"].get<int>(), lead, 2);
  run = RunChorosCli({"synth", dir + "/take.bvh", "-o", dir + "/dance.bvh", "--frames", "600",
                      "--free-start", "--lead-in-speed", "0", "--report", dir + "/untrimmed.json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  report = ReadJson(dir + "/untrimmed.json");
  EXPECT_LT(report["patterns"][0]["begin"].get<int>(), lead - 30);
  run = RunChorosCli({"synth", dir + "/take.bvh", "-o", dir + "/dance.bvh", "--step-weight", "-1"});
  EXPECT_EQ(run.exit_code, 2);
}

TEST(CliSynth, WritesExactLengthAndReport) {
  const std::string input = WriteSample("report");
  const std::string dir = input.substr(0, input.rfind('/'));
  const testing::CliRun run =
      RunChorosCli({"synth", input, "-o", dir + "/dance.bvh", "--frames", "1234", "--periods", "8",
                    "--seed", "5", "--report", dir + "/report.json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("wrote " + dir + "/dance.bvh (1234 frames"), std::string::npos) << run.out;
  Result<Clip> dance = LoadClip(dir + "/dance.bvh");
  ASSERT_TRUE(dance.ok()) << dance.error().Format();
  EXPECT_EQ(dance->frame_count(), 1234);
  const nlohmann::json report = ReadJson(dir + "/report.json");
  ASSERT_EQ(report["patterns"].size(), 8u);
  EXPECT_EQ(report["patterns"][0]["take"], 0);
  EXPECT_EQ(report["patterns"][1]["begin"], report["patterns"][0]["end"]);
  EXPECT_EQ(report["graph"]["nodes"], 8);
  EXPECT_TRUE(report["graph"]["strongly_connected"].get<bool>());
  EXPECT_TRUE(report["graph"]["relaxed_edges"].is_array());
  ASSERT_FALSE(report["graph"]["edges"].empty());
  for (const char* key : {"from", "to", "cost"})
    EXPECT_TRUE(report["graph"]["edges"][0].contains(key));
  const std::vector<int> walk = report["walk"];
  const std::vector<int> seams = report["seams"];
  ASSERT_EQ(seams.size() + 1, walk.size());
  // Seams are the first output frames of every entry after the first; each entry plays its
  // pattern with the cut moved by at most the cut search (0.2 s), in natural length.
  ASSERT_EQ(report["entries"].size(), walk.size());
  const double fps = report["fps"].get<double>();
  int frame = 0;
  for (size_t i = 0; i < walk.size(); ++i) {
    const nlohmann::json& entry = report["entries"][i];
    const nlohmann::json& pattern = report["patterns"][walk[i]];
    EXPECT_EQ(entry["pattern"], walk[i]);
    EXPECT_EQ(entry["output_begin"].get<int>(), frame);
    EXPECT_EQ(entry["output_frames"].get<int>(),
              entry["end"].get<int>() - entry["begin"].get<int>());
    EXPECT_LE(std::abs(entry["begin"].get<int>() - pattern["begin"].get<int>()),
              std::lround(0.2 * fps));
    EXPECT_LE(std::abs(entry["end"].get<int>() - pattern["end"].get<int>()),
              std::lround(0.2 * fps));
    if (i > 0) {
      EXPECT_EQ(seams[i - 1], frame);
    }
    frame += entry["output_frames"].get<int>();
  }
  for (const char* key : {"coverage", "novelty", "seam_smoothness", "filter_rms_deg",
                          "joints_moved_pct", "lean_change_deg", "foot_sliding_ratio",
                          "planted_ratio", "seam_speed_ratio", "seam_acceleration_ratio"}) {
    EXPECT_TRUE(report["metrics"][key].is_number()) << key;
  }
  ASSERT_EQ(report["seam_quality"].size(), seams.size());
  for (size_t i = 0; i < seams.size(); ++i) {
    EXPECT_EQ(report["seam_quality"][i]["frame"], seams[i]);
    EXPECT_TRUE(report["seam_quality"][i]["cut"].is_boolean());
    for (const char* key : {"pose_jump_ratio", "peak_acceleration_ratio", "foot_sliding_ratio"}) {
      EXPECT_TRUE(report["seam_quality"][i][key].is_number()) << key;
    }
  }
  // Foot contacts as [begin, end) runs inside the dance.
  for (const char* foot : {"left", "right"}) {
    ASSERT_TRUE(report["contacts"][foot].is_array()) << foot;
    EXPECT_FALSE(report["contacts"][foot].empty()) << foot;
    for (const nlohmann::json& contact : report["contacts"][foot]) {
      EXPECT_LT(contact[0].get<int>(), contact[1].get<int>());
      EXPECT_LE(contact[1].get<int>(), 1234);
    }
  }
  // On the generated sample the dance is the recording away from seams.
  EXPECT_LE(report["metrics"]["joints_moved_pct"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(report["metrics"]["coverage"].get<double>(), 1.0);
}

TEST(CliSynth, StartPatternMustExist) {
  const std::string input = WriteSample("start");
  const testing::CliRun run =
      RunChorosCli({"synth", input, "-o", input + ".out.bvh", "--periods", "8", "--start", "99"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "error: start pattern 99 does not exist (patterns are 0-7)\n");
}

TEST(CliSynth, StartsWithTheRequestedPatternAndIsDeterministic) {
  const std::string input = WriteSample("seeded");
  const std::string dir = input.substr(0, input.rfind('/'));
  for (const char* name : {"a", "b"}) {
    const testing::CliRun run =
        RunChorosCli({"synth", input, "-o", dir + "/" + name + ".bvh", "--seconds", "20", "--start",
                      "3", "--in-place", "--report", dir + "/" + name + ".json"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  const nlohmann::json a = ReadJson(dir + "/a.json");
  EXPECT_EQ(a["walk"][0], 3);
  EXPECT_EQ(a["frames"], 600);  // 20 s at 30 fps
  EXPECT_EQ(a["walk"], ReadJson(dir + "/b.json")["walk"]);
}

TEST(CliSynth, FramesAndSecondsAreExclusive) {
  const testing::CliRun run =
      RunChorosCli({"synth", "in.bvh", "-o", "out.bvh", "--frames", "10", "--seconds", "2"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("excludes"), std::string::npos) << run.err;
}

TEST(CliSynth, RefusesTakesWithAnotherSkeleton) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "shared data not available";
  const std::string input = WriteSample("skeleton");
  const std::string salsa = testing::SharedDataPath("cmu-salsa-outworldz/60_10_scaled.bvh");
  const testing::CliRun run = RunChorosCli({"synth", input, salsa, "-o", input + ".out.bvh"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind("error: " + salsa + " has another skeleton than " + input + ": ", 0), 0u)
      << run.err;
}

// --loop and --root-motion from the settings table: the loop's length is the file's, its
// displacement is reported, the root bone is the written skeleton's root; a mode that does not
// exist is a usage error naming the flag.
TEST(CliSynth, LoopWithARootBone) {
  const std::string input = WriteSample("loop");
  const std::string dir = input.substr(0, input.rfind('/'));
  const testing::CliRun run =
      RunChorosCli({"synth", input, "-o", dir + "/loop.bvh", "--seconds", "10", "--loop",
                    "--root-motion", "root-bone", "--report", dir + "/report.json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("loop: "), std::string::npos) << run.out;
  Result<Clip> dance = LoadClip(dir + "/loop.bvh");
  ASSERT_TRUE(dance.ok()) << dance.error().Format();
  EXPECT_EQ(dance->skeleton.joints[0].name, "root");
  const nlohmann::json report = ReadJson(dir + "/report.json");
  EXPECT_EQ(report["root_motion"], "root-bone");
  ASSERT_TRUE(report["loop"].is_object()) << report.dump();
  EXPECT_EQ(report["loop"]["frames"].get<int>(), dance->frame_count());
  EXPECT_EQ(report["loop"]["asked_frames"].get<int>(), 300);
  EXPECT_LE(std::abs(dance->frame_count() - 300), 30);  // whole patterns of about 1.6 s
  EXPECT_EQ(report["loop"]["translation"].size(), 3u);

  const testing::CliRun plain =
      RunChorosCli({"synth", input, "-o", dir + "/plain.bvh", "--seconds", "10"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.out.find("loop: "), std::string::npos) << plain.out;

  const testing::CliRun bad =
      RunChorosCli({"synth", input, "-o", dir + "/bad.bvh", "--root-motion", "sideways"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--root-motion"), std::string::npos) << bad.err;
}

}  // namespace choros
