#include "interop_util.h"

#include <fcntl.h>
#include <sys/wait.h>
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

ProcessRun RunProcess(const std::string& program, const std::vector<std::string>& args) {
  const std::string dir = MakeUniqueTempDir("process");
  const std::string out_path = dir + "/out", err_path = dir + "/err";
  ProcessRun run;
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execvp(program.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = ReadTextFile(out_path);
  run.err = ReadTextFile(err_path);
  std::filesystem::remove_all(dir);
  return run;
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
