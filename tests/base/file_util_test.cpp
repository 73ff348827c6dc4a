#include "core/base/file_util.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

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
  for (const auto& e : std::filesystem::directory_iterator(dir)) leftovers += e.path().filename() != "out.txt";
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

}  // namespace choros
