// What choros-cli writes: never over one of its inputs, every output path checked before the work,
// the replaced file intact when the write is interrupted (Ctrl-C, SIGTERM, a dead writer's
// temporary files), a .gltf and its .bin read only as the pair they were written as.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "core/base/file_util.h"
#include "tests/cli/cli_runner.h"
#include "tests/support/tiny_bvh.h"

namespace choros::testing {
namespace {

std::string WriteSample(const std::string& dir, const std::string& name = "take.bvh") {
  const std::string path = dir + "/" + name;
  const CliRun run = RunChorosCli({"sample", path, "--periods", "8", "--seed", "4"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return path;
}

std::string Bytes(const std::string& path) {
  Result<std::string> bytes = ReadFileBytes(path);
  return bytes.ok() ? *bytes : std::string();
}

int TemporaryFiles(const std::string& dir) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    count += e.path().filename().string().find(".tmp") != std::string::npos;
  }
  return count;
}

// Starts choros-cli with `args`; waits until a temporary file appears in `dir` (the final write
// has begun), sends `signal_number` and returns the exit code (128 + signal when killed).
int InterruptDuringTheWrite(const std::vector<std::string>& args, const std::string& dir,
                            int signal_number, bool* caught_the_write) {
  const std::string program = std::string(CHOROS_BINARY_DIR) + "/bin/choros-cli";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  *caught_the_write = false;
  int status = 0;
  for (int i = 0; i < 600000; ++i) {  // up to 60 s
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    if (TemporaryFiles(dir) > 0) {
      ::kill(pid, signal_number);
      *caught_the_write = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST(CliOutputs, ConvertRefusesToWriteOverItsInputByAnyName) {
  const std::string dir = MakeTempDir("outputs_convert_same");
  const std::string take = WriteSample(dir);
  const std::string before = Bytes(take);
  std::filesystem::create_hard_link(take, dir + "/hard.bvh");
  std::filesystem::create_symlink(take, dir + "/soft.bvh");
  for (const std::string& out : {take, dir + "/./take.bvh", dir + "/hard.bvh", dir + "/soft.bvh"}) {
    const CliRun run = RunChorosCli({"convert", take, out});
    EXPECT_EQ(run.exit_code, 1) << out;
    EXPECT_EQ(run.err, out + ": error: the output is the input " + take +
                           " (the same file); writing it would destroy the input, so write it "
                           "elsewhere\n");
  }
  EXPECT_EQ(Bytes(take), before);
  // A .gltf written over its own input pair is refused too (the .bin is an input).
  ASSERT_EQ(RunChorosCli({"convert", take, dir + "/pair.gltf"}).exit_code, 0);
  const CliRun run = RunChorosCli({"convert", dir + "/pair.gltf", dir + "/pair.gltf"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("the output is the input"), std::string::npos) << run.err;
  std::filesystem::remove_all(dir);
}

TEST(CliOutputs, SynthRefusesADanceOrReportOverAnInput) {
  const std::string dir = MakeTempDir("outputs_synth_same");
  const std::string take = WriteSample(dir);
  const std::string before = Bytes(take);
  CliRun run = RunChorosCli({"synth", take, "-o", take});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, take + ": error: the dance is the input " + take +
                         " (the same file); writing it would destroy the input, so write it "
                         "elsewhere\n");
  run = RunChorosCli({"synth", take, "-o", dir + "/dance.bvh", "--report", take});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, take + ": error: the report is the input " + take +
                         " (the same file); writing it would destroy the input, so write it "
                         "elsewhere\n");
  run = RunChorosCli({"synth", take, "-o", dir + "/dance.bvh", "--report", dir + "/dance.bvh"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, dir +
                         "/dance.bvh: error: the report and the dance are the same file; give "
                         "them different names\n");
  EXPECT_EQ(Bytes(take), before);
  EXPECT_FALSE(std::filesystem::exists(dir + "/dance.bvh"));
  std::filesystem::remove_all(dir);
}

// Every output path is checked before the dance is made: a report in a missing folder no longer
// fails after the dance was written.
TEST(CliOutputs, AnUnwritableReportIsRefusedBeforeTheDanceIsWritten) {
  const std::string dir = MakeTempDir("outputs_report_dir");
  const std::string take = WriteSample(dir);
  CliRun run =
      RunChorosCli({"synth", take, "-o", dir + "/dance.bvh", "--report", dir + "/nodir/r.json"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, dir + "/nodir/r.json: error: cannot write the report: the folder '" + dir +
                         "/nodir' does not exist\n");
  EXPECT_FALSE(std::filesystem::exists(dir + "/dance.bvh"));
  run = RunChorosCli({"synth", take, "-o", dir + "/dance.xyz"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(
      run.err.rfind(dir + "/dance.xyz: error: unsupported format: cannot save '.xyz' files", 0), 0u)
      << run.err;
  run = RunChorosCli({"sample", dir + "/s.bvh", "--periods", "2"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::filesystem::create_directory(dir + "/blocked.truth.json");  // the truth file's path
  run = RunChorosCli({"sample", dir + "/blocked.bvh", "--periods", "2"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            dir + "/blocked.truth.json: error: cannot write the truth file: it is a folder\n");
  EXPECT_FALSE(std::filesystem::exists(dir + "/blocked.bvh"));
  std::filesystem::remove_all(dir);
}

// A replaced file keeps its permissions.
TEST(CliOutputs, AReplacedDanceKeepsItsPermissions) {
  const std::string dir = MakeTempDir("outputs_mode");
  const std::string take = WriteSample(dir);
  const std::string dance = dir + "/dance.bvh";
  ASSERT_EQ(RunChorosCli({"synth", take, "-o", dance, "--frames", "100"}).exit_code, 0);
  ASSERT_EQ(::chmod(dance.c_str(), 0600), 0);
  ASSERT_EQ(RunChorosCli({"synth", take, "-o", dance, "--frames", "120"}).exit_code, 0);
  struct stat info {};
  ASSERT_EQ(::stat(dance.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0600u);
  std::filesystem::remove_all(dir);
}

// SIGTERM or Ctrl-C during the final write: the old file stays, no temporary file is left, Ctrl-C
// exits 130 and SIGTERM ends the process by its signal.
TEST(CliOutputs, AnInterruptedWriteLeavesTheOldFileAndNoTemporaryFile) {
  const std::string dir = MakeTempDir("outputs_interrupt");
  // 2 million frames of one 6-channel joint: read in a moment, about 110 MB to write.
  const std::string in = dir + "/long.bvh";
  {
    std::ofstream file(in, std::ios::binary);
    constexpr int kFrames = 2000000;
    TinyBvh header;  // the rows follow
    header.chain.clear();
    header.end_site = {0, 10, 0};
    header.frames.clear();
    header.frames_line = "Frames: " + std::to_string(kFrames);
    file << TinyBvhText(header);
    const std::string rows = [] {
      std::string text;
      for (int i = 0; i < 1000; ++i) text += "1 2 3 4 5 6\n";
      return text;
    }();
    for (int i = 0; i < kFrames / 1000; ++i) file << rows;
  }
  const std::string out = dir + "/out.bvh";
  ASSERT_EQ(RunChorosCli({"convert", WriteSample(dir), out}).exit_code, 0);
  const std::string before = Bytes(out);
  for (const int signal_number : {SIGTERM, SIGINT}) {
    bool caught = false;
    const int code = InterruptDuringTheWrite({"convert", in, out}, dir, signal_number, &caught);
    if (!caught) {
      GTEST_SKIP() << "the write ended before the signal could be sent";
    }
    EXPECT_EQ(code, signal_number == SIGINT ? 130 : 128 + SIGTERM);
    EXPECT_EQ(TemporaryFiles(dir), 0) << "signal " << signal_number;
    EXPECT_EQ(Bytes(out), before) << "signal " << signal_number;
  }
  std::filesystem::remove_all(dir);
}

// A .gltf beside a .bin of another write (a rewrite split by kill -9, a copied file) is refused
// by info and convert, naming the .bin, instead of being read as the wrong numbers.
TEST(CliOutputs, AGltfWithAnotherWritesBinIsRefused) {
  const std::string dir = MakeTempDir("outputs_gltf_pair");
  const std::string take = WriteSample(dir);
  ASSERT_EQ(RunChorosCli({"convert", take, dir + "/a.gltf"}).exit_code, 0);
  ASSERT_EQ(RunChorosCli({"convert", take, dir + "/b.gltf", "--scale", "0.02"}).exit_code, 0);
  ASSERT_EQ(RunChorosCli({"info", dir + "/a.gltf"}).exit_code, 0);
  // Same length, other bytes: only the checksum tells them apart.
  ASSERT_EQ(std::filesystem::file_size(dir + "/a.bin"), std::filesystem::file_size(dir + "/b.bin"));
  std::filesystem::copy_file(dir + "/b.bin", dir + "/a.bin",
                             std::filesystem::copy_options::overwrite_existing);
  CliRun run = RunChorosCli({"info", dir + "/a.gltf"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, dir +
                         "/a.bin: error: the buffer file's bytes are not the ones a.gltf was "
                         "written with (buffers[0].extras.choros_fnv1a64); the .gltf and the "
                         ".bin are not one pair (an interrupted write, or one of them replaced)\n");
  // Another length: byteLength alone tells (also for files another tool wrote).
  std::filesystem::resize_file(dir + "/a.bin", 100);
  run = RunChorosCli({"convert", dir + "/a.gltf", dir + "/out.bvh"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(dir + "/a.bin: error: the buffer file has 100 bytes but a.gltf declares "),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.bvh"));
  std::filesystem::remove(dir + "/a.bin");
  run = RunChorosCli({"info", dir + "/a.gltf"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, dir +
                         "/a.bin: error: cannot open the buffer file of a.gltf: No such file or "
                         "directory\n");
  std::filesystem::remove_all(dir);
}

}  // namespace choros::testing
