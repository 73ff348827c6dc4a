#include "core/base/file_util.h"

#include <gtest/gtest.h>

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

}  // namespace choros
