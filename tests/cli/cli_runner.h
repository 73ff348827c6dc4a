// Runs child processes (the built choros-cli, or external tools such as node and blender) and
// captures their exit code, stdout and stderr. Shared by the CLI and interop tests.
#pragma once

#include <string>
#include <vector>

#include "tests/support/shared_data.h"  // SharedDataPath, SharedDataAvailable
#include "tests/support/temp_dir.h"     // MakeTempDir

namespace choros::testing {

struct ProcessRun {
  int exit_code = -1;  // 128 + signal when killed by a signal, 127 when it could not be started
  std::string out;
  std::string err;
};
using CliRun = ProcessRun;

// Runs `program` (a path, or a name looked up in PATH) with `args` passed verbatim (no shell);
// stdin is /dev/null.
ProcessRun RunProcess(const std::string& program, const std::vector<std::string>& args);

// RunProcess on the built choros-cli.
CliRun RunChorosCli(const std::vector<std::string>& args);

}  // namespace choros::testing
