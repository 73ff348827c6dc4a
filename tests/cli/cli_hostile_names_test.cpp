// choros-cli on names that are not UTF-8 (file names and BVH joint names are bytes, JSON is UTF-8)
// and on files that are not regular files, run as a child process.
#include <gtest/gtest.h>
#include <sndfile.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/cli_runner.h"

namespace choros::testing {
namespace {

const std::string kLatin1 = "caf\xE9";            // "café" in Latin-1: not UTF-8
const std::string kReplaced = "caf\xEF\xBF\xBD";  // what JSON shows instead (U+FFFD)

// Root (6 channels) -> one joint named `joint_name` -> End Site, 3 frames at 30 fps.
std::string WriteTinyBvh(const std::string& path, const std::string& joint_name) {
  std::ofstream(path, std::ios::binary)
      << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n"
         "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         "  JOINT "
      << joint_name
      << "\n  {\n    OFFSET 0 150 0\n    CHANNELS 3 Zrotation Xrotation "
         "Yrotation\n    End Site\n    {\n      OFFSET 0 20 0\n    }\n  }\n}\nMOTION\nFrames: 3\n"
         "Frame Time: 0.0333333\n"
         "0 90 0 0 0 0 10 0 0\n1 90 0 5 0 0 20 0 0\n2 90 0 9 0 0 30 0 0\n";
  return path;
}

std::string WriteClicks(const std::string& path, double bpm, double duration_s) {
  const int rate = 22050;
  std::vector<float> samples(static_cast<size_t>(duration_s * rate), 0.0f);
  for (double t = 0.5; t < duration_s; t += 60.0 / bpm) {
    const auto start = static_cast<size_t>(std::lround(t * rate));
    for (size_t i = 0; i < 220 && start + i < samples.size(); ++i) {
      samples[start + i] = static_cast<float>(0.5 * std::exp(-static_cast<double>(i) / 60.0) *
                                              std::sin(0.285 * static_cast<double>(i)));
    }
  }
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* file = sf_open(path.c_str(), SFM_WRITE, &info);
  sf_writef_float(file, samples.data(), static_cast<sf_count_t>(samples.size()));
  sf_close(file);
  return path;
}

TEST(CliHostileNames, InfoJsonShowsANonUtf8FileAndJointName) {
  const std::string dir = MakeTempDir("cli_latin1_info");
  const std::string path = WriteTinyBvh(dir + "/" + kLatin1 + ".bvh", kLatin1);
  const CliRun run = RunChorosCli({"info", path, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["file"], dir + "/" + kReplaced + ".bvh");
  EXPECT_EQ(j["joint_names"], nlohmann::json::array({"Hips", kReplaced}));
}

TEST(CliHostileNames, ConvertToGlbNamesTheJointWhoseNameIsNotUtf8) {
  const std::string dir = MakeTempDir("cli_latin1_convert");
  const std::string path = WriteTinyBvh(dir + "/take.bvh", kLatin1);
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

  const std::string music = WriteClicks(dir + "/" + kLatin1 + ".wav", 120.0, 20.0);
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
