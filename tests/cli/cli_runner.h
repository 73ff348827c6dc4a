// Runs the built choros-cli as a child process and captures its exit code, stdout and stderr.
#pragma once

#include <string>
#include <vector>

namespace choros::testing {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Arguments are passed verbatim (no shell); `stdin` is /dev/null.
CliRun RunChorosCli(const std::vector<std::string>& args);

// A fresh empty folder under the system temp dir for one test.
std::string MakeTempDir(const std::string& name);

std::string SharedDataPath(const std::string& relative);  // CHOROS_SHARED_DIR "/data/" + relative
bool SharedDataAvailable();

}  // namespace choros::testing
