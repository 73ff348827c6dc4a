// The documented size limits (core/base/limits.h, README "Known limitations"): a dance, a sample
// or a walk pin beyond them is refused at once with a message naming the limit (exit 1), never a
// std::bad_alloc abort (exit 134), a wrapped int or gigabytes allocated first.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/base/limits.h"
#include "tests/cli/cli_runner.h"

namespace choros::testing {
namespace {

std::string WriteSample(const std::string& dir) {
  const std::string path = dir + "/take.bvh";
  const CliRun run = RunChorosCli({"sample", path, "--periods", "8", "--seed", "4"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return path;
}

std::string WriteProject(const std::string& dir, const std::string& synthesis) {
  const std::string path = dir + "/p.choros";
  std::ofstream(path)
      << R"({"format": "choros-project", "schema_version": 1, "takes": [{"path": "take.bvh"}], )"
      << R"("synthesis": )" << synthesis << "}\n";
  return path;
}

const std::string kFrameLimit = std::to_string(kMaxClipFrames);

}  // namespace

TEST(CliLimits, AnOutputLengthBeyondTheLimitIsRefusedBeforeAnything) {
  const std::string dir = MakeTempDir("limits_frames");
  const std::string take = WriteSample(dir);
  CliRun run = RunChorosCli({"synth", take, "-o", dir + "/d.bvh", "--frames", "2147483647"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(
      run.err,
      "error: --frames 2147483647: the dance would have 2147483647 frames; a clip may have at "
      "most " +
          kFrameLimit + "\n");
  const std::string project = WriteProject(dir, R"({"output_frames": 2147483647})");
  run = RunChorosCli({"synth", project, "-o", dir + "/d.bvh"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            project +
                ": error: output length: the dance would have 2147483647 frames; a clip may "
                "have at most " +
                kFrameLimit + "\n");
  // Within the frame limit but beyond the values: frames x channels of this skeleton.
  run = RunChorosCli({"synth", take, "-o", dir + "/d.bvh", "--frames", "16000000"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("error: the dance would have 16000000 frames x "), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find(" values; a clip may have at most 134217728 ("), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/d.bvh"));
  std::filesystem::remove_all(dir);
}

// --seconds is rounded as a double and checked before it becomes an int: 143165577 s at 30 fps
// used to wrap to 14 frames and 1e300 s to "no frame".
TEST(CliLimits, SecondsBeyondTheLimitAreRefusedNotWrapped) {
  const std::string dir = MakeTempDir("limits_seconds");
  const std::string take = WriteSample(dir);
  CliRun run = RunChorosCli({"synth", take, "-o", dir + "/d.bvh", "--seconds", "143165577"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "error: --seconds 143165577 at 30 fps: the dance would have 4294967310 frames; a clip "
            "may have at most " +
                kFrameLimit + "\n");
  run = RunChorosCli({"synth", take, "-o", dir + "/d.bvh", "--seconds", "1e300"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "error: --seconds 1e+300 at 30 fps: the dance would have 3e+301 frames; a clip may "
            "have at most " +
                kFrameLimit + "\n");
  run = RunChorosCli({"synth", take, "-o", dir + "/d.bvh", "--seconds", "0.001"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "error: --seconds 0.001 at 30 fps gives no frame\n");
  EXPECT_FALSE(std::filesystem::exists(dir + "/d.bvh"));
  run = RunChorosCli({"synth", take, "-o", dir + "/d.bvh", "--seconds", "10"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("(300 frames, 10.000 s)"), std::string::npos) << run.out;
  std::filesystem::remove_all(dir);
}

// A walk pin far beyond the dance (the default length, output_frames 0) is refused before
// anything is sized by its position: it used to allocate ~24 bytes plus one per pattern for every
// position, std::bad_alloc here.
TEST(CliLimits, AWalkPinBeyondTheDanceIsRefusedAtOnce) {
  const std::string dir = MakeTempDir("limits_pin");
  WriteSample(dir);
  const std::string project =
      WriteProject(dir, R"({"walk": {"pins": [{"position": 2000000000, "pattern": 1}]}})");
  const CliRun run = RunChorosCli({"synth", project, "-o", dir + "/d.bvh"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("walk pin at position 2000000000 lies beyond the output: "),
            std::string::npos)
      << run.err;
  std::filesystem::remove_all(dir);
}

// The sample's documented ranges no longer multiply into gigabytes: 1000 periods of 10 s at
// 1000 fps is refused before it is generated.
TEST(CliLimits, ASampleBeyondTheLimitIsRefusedBeforeItIsGenerated) {
  const std::string dir = MakeTempDir("limits_sample");
  const CliRun run = RunChorosCli(
      {"sample", dir + "/s.bvh", "--fps", "1000", "--periods", "1000", "--period", "10"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind("error: the sample dance would have ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find("a clip may have at most"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/s.bvh"));
  std::filesystem::remove_all(dir);
}

// 200,000 walk pins in a project: segment (which never uses them) and synth check them by sorting
// (a pairwise check took 30 s); synth then refuses a pin the walk cannot meet.
TEST(CliLimits, AProjectWithTwoHundredThousandWalkPinsIsCheckedAtOnce) {
  const std::string dir = MakeTempDir("limits_many_pins");
  WriteSample(dir);
  std::string pins;
  for (int i = 1; i <= 200000; ++i) {
    pins += (i > 1 ? ", " : "") + std::string(R"({"position": )") + std::to_string(i) +
            R"(, "pattern": 0})";
  }
  const std::string project =
      WriteProject(dir, R"({"output_frames": 300000, "walk": {"pins": [)" + pins + "]}}");
  CliRun run = RunChorosCli({"segment", project, "--json"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  run = RunChorosCli({"synth", project, "-o", dir + "/d.bvh"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("walk position"), std::string::npos) << run.err;
  std::filesystem::remove_all(dir);
}

}  // namespace choros::testing
