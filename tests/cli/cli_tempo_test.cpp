// choros-cli tempo, end to end: click tracks with known beats, errors, and one real loop.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/cli_runner.h"
#include "tests/tempo/click_track.h"

namespace choros {
namespace {

using testing::RunChorosCli;

// A click track (tests/tempo/click_track.h) at 22.05 kHz in dir/clicks.wav: clicks every 60 / bpm s
// from `first_beat_s`, none when bpm is 0.
std::string WriteClicks(const std::string& dir, double bpm, double duration_s,
                        double first_beat_s = 0.25) {
  tempo::testing::ClickTrack track;
  track.bpm = bpm;
  track.first_beat_s = first_beat_s;
  track.duration_s = duration_s;
  track.sample_rate_hz = 22050.0;
  const std::string path = dir + "/clicks.wav";
  EXPECT_TRUE(tempo::testing::WriteClickTrackWav(path, track)) << path;
  return path;
}

TEST(CliTempo, PrintsBpmBeatsAndConfidenceAsJson) {
  const std::string path = WriteClicks(testing::MakeTempDir("cli_tempo_json"), 96.0, 15.0);
  const testing::CliRun run = RunChorosCli({"tempo", path, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_NEAR(out["bpm"].get<double>(), 96.0, 0.96);
  EXPECT_GT(out["confidence"].get<double>(), 0.5);
  EXPECT_NEAR(out["duration_s"].get<double>(), 15.0, 1e-3);
  const std::vector<double> beats = out["beats"].get<std::vector<double>>();
  ASSERT_GE(beats.size(), 22u);
  for (size_t i = 0; i < beats.size(); ++i) {
    const double k = std::round((beats[i] - 0.25) / 0.625);
    EXPECT_NEAR(beats[i], 0.25 + k * 0.625, 0.02) << i;
  }
  EXPECT_TRUE(out["alternatives"].is_array());
  EXPECT_EQ(out["file"], path);
}

TEST(CliTempo, ManualAndCorrectedTempo) {
  const std::string path = WriteClicks(testing::MakeTempDir("cli_tempo_manual"), 100.0, 12.0);
  testing::CliRun run = RunChorosCli({"tempo", path, "--json", "--bpm", "100"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out)["bpm"].get<double>(), 100.0);
  run = RunChorosCli({"tempo", path, "--json", "--double"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NEAR(nlohmann::json::parse(run.out)["bpm"].get<double>(), 200.0, 2.0);
  run = RunChorosCli({"tempo", path, "--bpm", "100", "--half"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--bpm excludes --half"), std::string::npos) << run.err;
}

TEST(CliTempo, TextReportNamesTheTempo) {
  const std::string path = WriteClicks(testing::MakeTempDir("cli_tempo_text"), 120.0, 10.0);
  const testing::CliRun run = RunChorosCli({"tempo", path});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("bpm           120.0"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("beats         "), std::string::npos) << run.out;
}

TEST(CliTempo, ReportsMissingUnreadableSilentAndShortAudio) {
  const std::string dir = testing::MakeTempDir("cli_tempo_errors");
  testing::CliRun run = RunChorosCli({"tempo", dir + "/missing.ogg"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            dir + "/missing.ogg: error: cannot open audio file: No such file or directory\n");

  const std::string silent = WriteClicks(dir, 0.0, 8.0);
  run = RunChorosCli({"tempo", silent});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, silent + ": error: no beats found: the audio is silent\n");

  const std::string short_clip = WriteClicks(dir, 120.0, 2.0);
  run = RunChorosCli({"tempo", short_clip});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, short_clip +
                         ": error: audio is too short for tempo tracking: 2.00 s (at least 4.00 s "
                         "needed)\n");

  run = RunChorosCli({"tempo", short_clip, "--bpm-min", "150", "--bpm-max", "100"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "error: tempo range must satisfy 10 <= bpm-min < bpm-max <= 1000 BPM\n");
}

TEST(CliTempo, FindsTheTempoOfARealLoop) {
  if (!testing::SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const testing::CliRun run = RunChorosCli(
      {"tempo", testing::SharedDataPath("sonic-pi-samples/loop_compus.flac"), "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NEAR(nlohmann::json::parse(run.out)["bpm"].get<double>(), 148.0, 0.02 * 148.0);
}

}  // namespace
}  // namespace choros
