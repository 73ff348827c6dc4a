// A fresh folder for one test's files. Gtest-free.
#pragma once

#include <filesystem>
#include <string>

namespace choros::testing {

// An empty folder choros_test_<name> under the system temp folder (what an earlier run left there
// is removed first). ctest runs the test programs in parallel: give each test a name no other test
// uses (each file prefixes its own).
inline std::string MakeTempDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("choros_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace choros::testing
