#include "core/base/file_util.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <utime.h>

#include <atomic>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <thread>

#include "tests/support/temp_dir.h"

namespace choros {

TEST(FileUtil, AtomicWriteReplacesAndReadsBack) {
  const auto dir = std::filesystem::temp_directory_path() / "choros_file_util_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "out.txt").string();
  ASSERT_TRUE(WriteFileAtomically(path, "first").ok());
  ASSERT_TRUE(WriteFileAtomically(path, "second").ok());
  Result<std::string> back = ReadFileBytes(path);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, "second");
  int leftovers = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    leftovers += e.path().filename() != "out.txt";
  EXPECT_EQ(leftovers, 0);
  std::filesystem::remove_all(dir);
}

TEST(FileUtil, ReportsMissingAndOversizedFiles) {
  Result<std::string> missing = ReadFileBytes("/nonexistent/x.bvh");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().file, "/nonexistent/x.bvh");
  EXPECT_NE(missing.error().message.find("cannot open"), std::string::npos);
  const auto path = std::filesystem::temp_directory_path() / "choros_big.txt";
  ASSERT_TRUE(WriteFileAtomically(path.string(), std::string(100, 'x')).ok());
  Result<std::string> big = ReadFileBytes(path.string(), 10);
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error().message.find("too large"), std::string::npos);
  EXPECT_EQ(FileExtension("a/b/C.BVH"), "bvh");
  EXPECT_EQ(FileExtension("noext"), "");
}

// A FIFO would block the open until a writer appears and /dev/zero would never end: both are
// refused before they are opened, as is a directory.
TEST(FileUtil, RefusesFifosDevicesAndDirectories) {
  const auto dir = std::filesystem::temp_directory_path() / "choros_file_util_special";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string fifo = (dir / "take.bvh").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  Result<std::string> read = ReadFileBytes(fifo);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().Format(),
            fifo + ": cannot open file: it is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(CheckRegularFile(fifo, "audio file").error().message,
            "cannot open audio file: it is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(ReadFileBytes("/dev/zero").error().Format(),
            "/dev/zero: cannot open file: it is a device, not a regular file");
  EXPECT_EQ(ReadFileBytes(dir.string()).error().Format(),
            dir.string() + ": cannot open file: it is a directory");
  EXPECT_EQ(CheckRegularFile("/nonexistent/x.bvh").error().message,
            "cannot open file: No such file or directory");
  std::filesystem::remove_all(dir);
}

namespace {

std::filesystem::path FreshDir(const std::string& name) {
  return choros::testing::MakeTempDir("file_util_" + name);
}

int CountTemporaryFiles(const std::filesystem::path& dir) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    count += e.path().filename().string().find(".tmp") != std::string::npos;
  }
  return count;
}

}  // namespace

// A replaced file keeps its permission bits: a private 0600 file stays private.
TEST(FileUtil, AtomicWriteKeepsTheReplacedFilesPermissions) {
  const auto dir = FreshDir("mode");
  const std::string path = (dir / "private.json").string();
  ASSERT_TRUE(WriteFileAtomically(path, "first").ok());
  ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
  ASSERT_TRUE(WriteFileAtomically(path, "second").ok());
  struct stat info {};
  ASSERT_EQ(::stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0600u);
  EXPECT_EQ(ReadFileBytes(path).value(), "second");
  // Through a symlink the file it points at is replaced; the link stays a link.
  const std::string link = (dir / "link.json").string();
  std::filesystem::create_symlink(path, link);
  ASSERT_TRUE(WriteFileAtomically(link, "third").ok());
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(ReadFileBytes(path).value(), "third");
  std::filesystem::remove_all(dir);
}

// A cancelled write (Ctrl-C) leaves the old file and no temporary file behind.
TEST(FileUtil, CancelledAtomicWriteLeavesTheOldFile) {
  const auto dir = FreshDir("cancel");
  const std::string path = (dir / "dance.bvh").string();
  ASSERT_TRUE(WriteFileAtomically(path, "old").ok());
  std::atomic<bool> cancel{true};
  const Status s = WriteFileAtomically(path, std::string(3 << 20, 'x'), TaskContext(&cancel, {}));
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(IsCancelledError(s.error()));
  EXPECT_EQ(ReadFileBytes(path).value(), "old");
  EXPECT_EQ(CountTemporaryFiles(dir), 0);
  std::filesystem::remove_all(dir);
}

// Two files replaced together: when the second cannot be written, the first is not replaced.
TEST(FileUtil, APairIsReplacedOnlyWhenBothCanBeWritten) {
  const auto dir = FreshDir("pair");
  const std::string bin = (dir / "walk.bin").string();
  const std::string gltf = (dir / "walk.gltf").string();
  ASSERT_TRUE(WriteFilesAtomically({{bin, "old bin"}, {gltf, "old gltf"}}).ok());
  const Status s = WriteFilesAtomically({{bin, "new bin"}, {(dir / "no/walk.gltf").string(), "x"}});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(ReadFileBytes(bin).value(), "old bin");
  EXPECT_EQ(ReadFileBytes(gltf).value(), "old gltf");
  EXPECT_EQ(CountTemporaryFiles(dir), 0);
  std::filesystem::remove_all(dir);
}

// After a kill -9 the next write of the same file removes the temporary file the dead writer left
// (its process id is in the name); one of a running process stays.
TEST(FileUtil, AtomicWriteRemovesTheTemporaryFilesOfDeadWriters) {
  const auto dir = FreshDir("stale");
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);  // a process id that no longer runs
  const auto stale = dir / (".dance.bvh.tmp-" + std::to_string(child) + "-123456");
  const auto running = dir / (".dance.bvh.tmp-" + std::to_string(::getppid()) + "-654321");
  const auto other = dir / (".other.bvh.tmp-" + std::to_string(child) + "-111111");
  for (const auto& p : {stale, running, other}) {
    ASSERT_TRUE(WriteFileAtomically(p.string(), "partial").ok());
    const std::time_t old = std::time(nullptr) - 3600;
    const struct utimbuf times { old, old };
    ASSERT_EQ(::utime(p.c_str(), &times), 0);
  }
  ASSERT_TRUE(WriteFileAtomically((dir / "dance.bvh").string(), "dance").ok());
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(running));
  EXPECT_TRUE(std::filesystem::exists(other));
  std::filesystem::remove_all(dir);
}

// While a write is in progress, RemovePendingTemporaryFiles (what choros-cli's SIGTERM handler
// calls) removes its temporary file; the write then fails and the old file stays.
TEST(FileUtil, PendingTemporaryFilesCanBeRemovedMidWrite) {
  const auto dir = FreshDir("pending");
  const std::string path = (dir / "dance.bvh").string();
  ASSERT_TRUE(WriteFileAtomically(path, "old").ok());
  std::atomic<bool> cancel{false};
  std::atomic<bool> removed{false};
  Status written = Status::Ok();
  std::thread writer([&] {
    written =
        WriteFileAtomically(path, std::string(size_t{64} << 20, 'x'), TaskContext(&cancel, {}));
  });
  // Wait until the temporary file exists, then remove it as the signal handler would.
  for (int i = 0; i < 20000 && !removed; ++i) {
    if (CountTemporaryFiles(dir) > 0) {
      RemovePendingTemporaryFiles();
      removed = true;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  writer.join();
  ASSERT_TRUE(removed.load());
  EXPECT_FALSE(written.ok());
  EXPECT_EQ(ReadFileBytes(path).value(), "old");
  EXPECT_EQ(CountTemporaryFiles(dir), 0);
  std::filesystem::remove_all(dir);
}

// Outputs are checked before any work: a missing folder, a folder as the output, an output that
// is an input by any other name (hard link, symlink, ./), and two outputs that are one file.
TEST(FileUtil, CheckOutputFilesRefusesBadAndSelfOverwritingOutputs) {
  const auto dir = FreshDir("outputs");
  const std::string take = (dir / "take.bvh").string();
  ASSERT_TRUE(WriteFileAtomically(take, "take").ok());
  const std::string hard = (dir / "hard.bvh").string();
  const std::string soft = (dir / "soft.bvh").string();
  std::filesystem::create_hard_link(take, hard);
  std::filesystem::create_symlink(take, soft);
  const std::string d = dir.string();
  EXPECT_TRUE(
      CheckOutputFiles({{d + "/dance.bvh", "dance"}, {d + "/r.json", "report"}}, {take}).ok());
  EXPECT_EQ(
      CheckOutputFiles({{d + "/nodir/r.json", "report"}}, {}).error().Format(),
      d + "/nodir/r.json: cannot write the report: the folder '" + d + "/nodir' does not exist");
  EXPECT_EQ(CheckOutputFiles({{d, "dance"}}, {}).error().Format(),
            d + ": cannot write the dance: it is a folder");
  for (const std::string& same : {take, hard, soft, d + "/./take.bvh"}) {
    EXPECT_EQ(CheckOutputFiles({{same, "dance"}}, {take}).error().Format(),
              same + ": the dance is the input " + take +
                  " (the same file); writing it would destroy the input, so write it elsewhere");
  }
  EXPECT_EQ(CheckOutputFiles({{d + "/a.json", "dance"}, {d + "/./a.json", "report"}}, {})
                .error()
                .Format(),
            d + "/./a.json: the report and the dance are the same file; give them different names");
  EXPECT_TRUE(SameFile(take, hard));
  EXPECT_FALSE(SameFile(take, d + "/missing.bvh"));
  std::filesystem::remove_all(dir);
}

}  // namespace choros
