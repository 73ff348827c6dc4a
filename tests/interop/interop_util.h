// Helpers of the interop tests: running external tools (node, blender) and temp folders.
#pragma once

#include <string>
#include <vector>

#include "tests/cli/cli_runner.h"  // RunProcess, ProcessRun

namespace choros::testing {

// A fresh empty folder, unique per process and `name` (safe under ctest -j).
std::string MakeUniqueTempDir(const std::string& name);

std::string ReadTextFile(const std::string& path);

// Paths of the external tools found at configure time; empty when missing.
std::string NodeExecutable();
std::string BlenderExecutable();
// tests/interop/validator/validate.js, and whether its node_modules were installed.
std::string ValidatorScript();
bool ValidatorInstalled();

}  // namespace choros::testing
