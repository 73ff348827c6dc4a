// choros-cli on names that are not UTF-8 (file names and BVH joint names are bytes, JSON is UTF-8)
// and on files that are not regular files, run as a child process.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/cli_runner.h"
#include "tests/support/tiny_bvh.h"
#include "tests/tempo/click_track.h"

namespace choros::testing {
namespace {

const std::string kLatin1 = "caf\xE9";            // "café" in Latin-1: not UTF-8
const std::string kReplaced = "caf\xEF\xBF\xBD";  // what JSON shows instead (U+FFFD)

// Hips (6 channels) -> one joint named `joint_name` -> End Site, 3 frames at 30 fps.
std::string WriteTinyTake(const std::string& path, const std::string& joint_name) {
  TinyBvh bvh;
  bvh.chain[0].name = joint_name;
  return WriteTinyBvh(path, bvh);
}

TEST(CliHostileNames, InfoJsonShowsANonUtf8FileAndJointName) {
  const std::string dir = MakeTempDir("cli_latin1_info");
  const std::string path = WriteTinyTake(dir + "/" + kLatin1 + ".bvh", kLatin1);
  const CliRun run = RunChorosCli({"info", path, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["file"], dir + "/" + kReplaced + ".bvh");
  EXPECT_EQ(j["joint_names"], nlohmann::json::array({"Hips", kReplaced}));
}

TEST(CliHostileNames, ConvertToGlbNamesTheJointWhoseNameIsNotUtf8) {
  const std::string dir = MakeTempDir("cli_latin1_convert");
  const std::string path = WriteTinyTake(dir + "/take.bvh", kLatin1);
  const CliRun run = RunChorosCli({"convert", path, dir + "/take.glb"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, dir + "/take.glb: error: the name of joint 1 '" + kReplaced +
                         "' is not valid UTF-8, which glTF requires (rename it)\n");
}

TEST(CliHostileNames, SegmentAndTempoJsonAndTheSynthReportAcceptNonUtf8FileNames) {
  const std::string dir = MakeTempDir("cli_latin1_segment");
  const std::string take = dir + "/" + kLatin1 + ".bvh";
  CliRun run = RunChorosCli({"sample", take, "--periods", "8", "--seed", "4"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  run = RunChorosCli({"segment", take, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(nlohmann::json::accept(run.out)) << run.out;

  const std::string music = dir + "/" + kLatin1 + ".wav";
  ASSERT_TRUE(tempo::testing::WriteClickTrackWav(music, {}));  // 120 bpm for 20 s
  run = RunChorosCli({"tempo", music, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(nlohmann::json::accept(run.out)) << run.out;

  run = RunChorosCli({"synth", take, "-o", dir + "/out.bvh", "--seconds", "10", "--music", music,
                      "--report", dir + "/report.json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::ifstream in(dir + "/report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_NE(report.dump().find(kReplaced + ".wav"), std::string::npos) << report.dump();
}

TEST(CliHostileNames, AFifoIsRefusedAtOnce) {
  const std::string dir = MakeTempDir("cli_fifo");
  for (const char* name : {"f.bvh", "f.fbx", "f.choros", "f.ogg"}) {
    const std::string fifo = dir + "/" + name;
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const bool music = std::string(name) == "f.ogg";
    const CliRun run = RunChorosCli(music ? std::vector<std::string>{"tempo", fifo}
                                          : std::vector<std::string>{"segment", fifo});
    EXPECT_EQ(run.exit_code, 1) << name;
    EXPECT_EQ(run.err, fifo + ": error: cannot open " + (music ? "audio file" : "file") +
                           ": it is a FIFO (named pipe), not a regular file\n");
  }
}

}  // namespace
}  // namespace choros::testing
