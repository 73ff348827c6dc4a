// Where the tests and benchmarks find ../shared/data (the real takes, songs and characters): the
// CHOROS_SHARED_DIR that CMake defines for every test program and the benchmarks. Tests that use
// it skip (GTEST_SKIP) when SharedDataAvailable() is false. Gtest-free.
#pragma once

#include <filesystem>
#include <string>

namespace choros::testing {

// CHOROS_SHARED_DIR "/data/" + relative (the folder itself, with a trailing '/', for "").
inline std::string SharedDataPath(const std::string& relative = "") {
  return std::string(CHOROS_SHARED_DIR) + "/data/" + relative;
}

inline bool SharedDataAvailable() { return std::filesystem::is_directory(SharedDataPath()); }

}  // namespace choros::testing
