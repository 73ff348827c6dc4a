// choros-cli convert, run as a child process.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.h"
#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"

namespace choros::testing {
namespace {

std::string CorpusFile(const std::string& name) {
  return std::string(CHOROS_SOURCE_DIR) + "/tests/io/corpus/" + name;
}

std::string WriteSixChannelBvh(const std::string& dir, int declared_frames = 2) {
  const std::string path = dir + "/six.bvh";
  std::ofstream(path, std::ios::binary)
      << "HIERARCHY\r\nROOT Hips\r\n{\r\n\tOFFSET 0 0 0\r\n"
         "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n"
         "\tJOINT Spine\r\n\t{\r\n\t\tOFFSET 0 10 0\r\n"
         "\t\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n"
         "\t\tEnd Site\r\n\t\t{\r\n\t\t\tOFFSET 0 5 0\r\n\t\t}\r\n\t}\r\n}\r\nMOTION\r\nFrames: "
      << declared_frames
      << "\r\nFrame Time: 0.0333333\r\n"
         "0.000000 90.000000 0.000000 0.000000 0.000000 0.000000 0.000000 10.000000 0.000000 "
         "10.000000 0.000000 0.000000\r\n"
         "1.000000 90.000000 0.000000 5.000000 0.000000 0.000000 0.000000 10.000000 0.000000 "
         "20.000000 0.000000 0.000000\r\n";
  return path;
}

TEST(CliConvert, ConvertsBvhToProfileBvhKeepingWorldPositions) {
  const std::string dir = MakeTempDir("cli_convert_ok");
  const std::string in = WriteSixChannelBvh(dir);
  const std::string out = dir + "/out.bvh";
  const CliRun run = RunChorosCli({"convert", in, out});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "wrote " + out + " (2 frames, 2 joints)\n");
  EXPECT_EQ(run.err, "");
  const Result<Clip> a = LoadClip(in);
  const Result<Clip> b = LoadClip(out);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(b->channel_count(), 9);  // constant Spine positions folded into its OFFSET
  EXPECT_LT((WorldPositions(*a) - WorldPositions(*b)).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(CliConvert, ScaleOptionScalesLengths) {
  const std::string dir = MakeTempDir("cli_convert_scale");
  const std::string out = dir + "/out.bvh";
  const CliRun run = RunChorosCli({"convert", WriteSixChannelBvh(dir), out, "--scale", "0.01"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Result<Clip> b = LoadClip(out);
  ASSERT_TRUE(b.ok());
  EXPECT_DOUBLE_EQ(b->skeleton.joints[1].offset.y(), 0.1);
}

TEST(CliConvert, PrintsWarningsAndStillConverts) {
  const std::string dir = MakeTempDir("cli_convert_warn");
  const std::string in = WriteSixChannelBvh(dir, 3);
  const CliRun run = RunChorosCli({"convert", in, dir + "/out.bvh"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err,
            in + ":17:9: warning: Frames: declares 3 frames but the file has 2 rows; using 2\n");
}

TEST(CliConvert, BadInputGivesLocatedErrorExit1AndWritesNothing) {
  const std::string dir = MakeTempDir("cli_convert_bad");
  const std::string in = CorpusFile("too_few_values.bvh");
  const CliRun run = RunChorosCli({"convert", in, dir + "/out.bvh"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, in + ":20:18: error: motion row 2 of 2 has 8 values, expected 9\n");
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.bvh"));
}

TEST(CliConvert, UnsupportedOutputFormatExits1) {
  const std::string dir = MakeTempDir("cli_convert_format");
  const CliRun run = RunChorosCli({"convert", WriteSixChannelBvh(dir), dir + "/out.xyz"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind(dir + "/out.xyz: error: unsupported format: cannot save '.xyz' files", 0),
            0u)
      << run.err;
}

TEST(CliConvert, UsageErrorsExit2AndHelpExits0) {
  EXPECT_EQ(RunChorosCli({"convert", "only-input.bvh"}).exit_code, 2);
  EXPECT_EQ(RunChorosCli({"convert", "a.bvh", "b.bvh", "--scale", "-1"}).exit_code, 2);
  const CliRun help = RunChorosCli({"convert", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--scale"), std::string::npos);
}

TEST(CliConvert, ConvertsEveryRealBvh) {
  if (!SharedDataAvailable()) GTEST_SKIP() << "no shared data";
  const std::string dir = MakeTempDir("cli_convert_real");
  for (const char* name : {"bandai-namco-motiondataset/dataset-1_run_normal_001.bvh",
                           "cmu-cgspeed-jonathanalderson/06_04.bvh"}) {
    const CliRun run = RunChorosCli({"convert", SharedDataPath(name), dir + "/out.bvh"});
    EXPECT_EQ(run.exit_code, 0) << name << ": " << run.err;
  }
}

}  // namespace
}  // namespace choros::testing
