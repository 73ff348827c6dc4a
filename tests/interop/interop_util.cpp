#include "interop_util.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace choros::testing {
namespace {

std::string FoundOrEmpty(const std::string& path) {
  if (path.empty() || path.find("NOTFOUND") != std::string::npos) return "";
  return path;
}

}  // namespace

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string MakeUniqueTempDir(const std::string& name) {
  static int counter = 0;
  const auto dir =
      std::filesystem::temp_directory_path() / ("choros_interop_" + std::to_string(::getpid()) +
                                                "_" + std::to_string(counter++) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string NodeExecutable() { return FoundOrEmpty(CHOROS_NODE_EXECUTABLE); }
std::string BlenderExecutable() { return FoundOrEmpty(CHOROS_BLENDER_EXECUTABLE); }
std::string ValidatorScript() { return std::string(CHOROS_INTEROP_DIR) + "/validator/validate.js"; }
bool ValidatorInstalled() {
  return std::filesystem::exists(std::string(CHOROS_INTEROP_DIR) +
                                 "/validator/node_modules/gltf-validator/package.json");
}

}  // namespace choros::testing
