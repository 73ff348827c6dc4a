// End-to-end tests of `choros-cli segment` on synthetic dances written as BVH.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/io/clip_io.h"
#include "tests/analysis/synthetic_dance.h"
#include "tests/cli/cli_runner.h"
#include "tests/support/tiny_bvh.h"

namespace choros {
namespace {

using testing::RunChorosCli;

struct DanceFile {
  std::string path;
  std::vector<int> boundaries;
  int frames = 0;
};

DanceFile WriteDance(const std::string& name, testing::SyntheticDanceSettings s) {
  const testing::SyntheticDance dance = testing::MakeSyntheticDance(s);
  const std::string dir = testing::MakeTempDir("segment_" + name);
  DanceFile file{dir + "/" + name + ".bvh", dance.boundaries, dance.clip.frame_count()};
  const Status saved = SaveClip(file.path, dance.clip);
  EXPECT_TRUE(saved.ok()) << (saved.ok() ? "" : saved.error().message);
  return file;
}

testing::SyntheticDanceSettings TenPeriods() {
  testing::SyntheticDanceSettings s;
  s.periods = 10;
  s.period_s = 1.2;
  s.noise_deg = 1.0;
  return s;
}

TEST(CliSegment, PrintsJsonWithBoundariesAndSpectrum) {
  const DanceFile file = WriteDance("json", TenPeriods());
  const testing::CliRun run = RunChorosCli({"segment", file.path, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_EQ(out["frames"], file.frames);
  EXPECT_NEAR(out["fps"].get<double>(), 30.0, 1e-3);
  EXPECT_EQ(out["periods"], 10);
  const std::vector<int> boundaries = out["boundaries"].get<std::vector<int>>();
  ASSERT_EQ(boundaries.size(), 11u);
  for (size_t i = 0; i < boundaries.size(); ++i)
    EXPECT_NEAR(boundaries[i], file.boundaries[i], 2) << i;
  EXPECT_EQ(out["pair_energies"].size(), 9u);
  EXPECT_GT(out["energy"].get<double>(), 0.0);
  EXPECT_NEAR(out["nominal_period_frames"].get<double>(), 36.0, 2.0);
  EXPECT_LT(out["min_length"].get<int>(), out["max_length"].get<int>());
  EXPECT_EQ(out["resample_length"], std::lround(out["nominal_period_frames"].get<double>()));
  EXPECT_EQ(out["spectrum"]["peak_bin"], 10);
  EXPECT_TRUE(out["spectrum"]["alternatives"].is_array());
  for (const nlohmann::json& peak : out["spectrum"]["alternatives"])
    EXPECT_GT(peak["amplitude"].get<double>(), 0.0);
  EXPECT_GE(out["seconds"].get<double>(), 0.0);
}

TEST(CliSegment, PrintsReadableTable) {
  const DanceFile file = WriteDance("table", TenPeriods());
  const testing::CliRun run = RunChorosCli({"segment", file.path});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("periods               10\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("pattern    begin      end  frames   seconds    E with next"),
            std::string::npos);
  EXPECT_NE(run.out.find("\n     10 "), std::string::npos);
}

TEST(CliSegment, HonoursOverridesPinsLagAndFreeStart) {
  testing::SyntheticDanceSettings s = TenPeriods();
  s.lead_in_s = 0.7;
  const DanceFile file = WriteDance("options", s);
  const int pin = file.boundaries[5] + 1;
  testing::CliRun run =
      RunChorosCli({"segment", file.path, "--free-start", "--distance", "lag", "--pin",
                    std::to_string(pin), "--tolerance", "0.25", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  nlohmann::json out = nlohmann::json::parse(run.out);
  const std::vector<int> boundaries = out["boundaries"].get<std::vector<int>>();
  EXPECT_NE(std::find(boundaries.begin(), boundaries.end(), pin), boundaries.end());
  EXPECT_EQ(out["resample_length"], 0);
  EXPECT_NEAR(boundaries.front(), file.boundaries.front(), 2);  // the lead-in is trimmed
  run = RunChorosCli({"segment", file.path, "--periods", "5", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out)["periods"], 5);
  run = RunChorosCli({"segment", file.path, "--period-seconds", "1.2", "--free-start", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  out = nlohmann::json::parse(run.out);
  EXPECT_EQ(out["periods"], 10);
  EXPECT_NEAR(out["nominal_period_frames"].get<double>(), 36.0, 1e-6);
}

TEST(CliSegment, FreeStartTrimsALongStandingLeadInAndReportsIt) {
  testing::SyntheticDanceSettings s = TenPeriods();
  s.noise_deg = 0.3;
  s.variant_count = 1;
  s.lead_in_s = 3.5;  // longer than any period: the L_max window alone cannot reach the dance
  s.tail_s = 2.5;
  const DanceFile file = WriteDance("lead_in", s);
  testing::CliRun run = RunChorosCli({"segment", file.path, "--free-start", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  nlohmann::json out = nlohmann::json::parse(run.out);
  const int lead = file.boundaries.front(), tail = file.frames - file.boundaries.back();
  EXPECT_LE(out["lead_in_frames"].get<int>(), lead);
  EXPECT_GE(out["lead_in_frames"].get<int>(), lead - 10);
  EXPECT_LE(out["tail_frames"].get<int>(), tail);
  EXPECT_GE(out["tail_frames"].get<int>(), tail - 10);
  EXPECT_NEAR(out["boundaries"].front().get<int>(), lead, 2);
  EXPECT_NEAR(out["boundaries"].back().get<int>(), file.boundaries.back(), 2);
  run = RunChorosCli({"segment", file.path, "--free-start"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("trimmed               "), std::string::npos) << run.out;
  // --lead-in-speed 0: only the L_max windows trim, so standing is cut into periods.
  run = RunChorosCli({"segment", file.path, "--free-start", "--lead-in-speed", "0", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  out = nlohmann::json::parse(run.out);
  EXPECT_EQ(out["lead_in_frames"], 0);
  EXPECT_LT(out["boundaries"].front().get<int>(), lead - 30);
  run = RunChorosCli({"segment", file.path, "--free-start", "--lead-in-speed", "1.5"});
  EXPECT_EQ(run.exit_code, 2);
}

TEST(CliSegment, ReportsBadInputAndUsage) {
  const DanceFile file = WriteDance("errors", TenPeriods());
  testing::CliRun run = RunChorosCli({"segment", file.path, "--pin", "100", "--pin", "102"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("error: infeasible pins: no segmentation into"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("has a boundary at every pinned frame (100, 102)"), std::string::npos)
      << run.err;
  run = RunChorosCli({"segment", file.path, "--period-seconds", "9"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, file.path + ": error: the period override does not fit: the clip (" +
                         std::to_string(file.frames) +
                         " frames) is shorter than two periods of at least 216 frames\n");
  run = RunChorosCli({"segment", file.path, "--periods", "4", "--period-seconds", "1"});
  EXPECT_EQ(run.exit_code, 2);
  run = RunChorosCli({"segment", file.path, "--distance", "euclid"});
  EXPECT_EQ(run.exit_code, 2);
  run = RunChorosCli({"segment", "/nonexistent/dance.bvh"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("error"), std::string::npos);
}

// A Frame Time of 10^6 s once read past the spectrum; the refusal names the take.
TEST(CliSegment, RefusesAFrameTimeOfSeconds) {
  testing::TinyBvh bvh;
  bvh.chain.clear();
  bvh.end_site = {0, 1, 0};
  bvh.frame_time = "1000000";
  bvh.frames = {"0 0 0 0 0 0", "1 0 0 5 0 0", "0 0 0 0 0 0", "1 0 0 5 0 0"};
  const std::string path =
      testing::WriteTinyBvh(testing::MakeTempDir("cli_segment_frame_time") + "/slow.bvh", bvh);
  const testing::CliRun run = RunChorosCli({"segment", path});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            path +
                ": error: the frame rate is too low for the period band: one frame every "
                "1e+06 s, so the longest period searched (12 s) spans fewer than 2 frames\n");
}

TEST(CliSegment, RejectsTooShortClip) {
  testing::SyntheticDanceSettings s = TenPeriods();
  s.periods = 1;
  s.period_s = 1.0;
  s.period_jitter = 0.0;
  const DanceFile file = WriteDance("short", s);
  const testing::CliRun run = RunChorosCli({"segment", file.path});
  EXPECT_EQ(run.exit_code, 1);
  ASSERT_EQ(file.frames, 30);
  EXPECT_EQ(run.err,
            file.path +
                ": error: the clip is too short: 30 frames (1 s) cannot hold two periods of "
                "at least 0.8 s\n");
}

}  // namespace
}  // namespace choros
