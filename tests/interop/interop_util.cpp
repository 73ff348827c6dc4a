#include "interop_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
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
std::string AssimpExecutable() { return FoundOrEmpty(CHOROS_ASSIMP_EXECUTABLE); }
std::string ValidatorScript() { return std::string(CHOROS_INTEROP_DIR) + "/validator/validate.js"; }
bool ValidatorInstalled() {
  return std::filesystem::exists(std::string(CHOROS_INTEROP_DIR) +
                                 "/validator/node_modules/gltf-validator/package.json");
}

void ExpectGltfValidatorAccepts(const std::string& path) {
  const std::string node = NodeExecutable();
  ASSERT_FALSE(node.empty()) << "node was not found at configure time: install Debian 'nodejs' and "
                                "re-run cmake";
  ASSERT_TRUE(ValidatorInstalled())
      << "the glTF validator is not installed: run `npm ci --prefix tests/interop/validator`";
  const ProcessRun run = RunProcess(node, {ValidatorScript(), path});
  ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 1) << "validator crashed: " << run.err;
  nlohmann::json report;
  try {
    report = nlohmann::json::parse(run.out);
  } catch (const std::exception& e) {
    FAIL() << "validator output is not JSON (" << e.what() << "): " << run.out << run.err;
  }
  const nlohmann::json& issues = report["issues"];
  EXPECT_EQ(issues["numErrors"], 0) << path << "\n" << issues.dump(1);
  EXPECT_EQ(issues["numWarnings"], 0) << path << "\n" << issues.dump(1);
  for (const nlohmann::json& message : issues["messages"]) {
    const int severity = message["severity"];  // 0 error, 1 warning, 2 info, 3 hint
    if (severity <= 2) {
      EXPECT_EQ(message["code"], "UNUSED_OBJECT") << path << ": " << message.dump();
    }
  }
  EXPECT_EQ(run.exit_code, 0) << run.out;
}

nlohmann::json DumpJointsInBlender(const std::string& path, double frame_rate_hz,
                                   const std::vector<int>& frames) {
  const std::string blender = BlenderExecutable();
  EXPECT_FALSE(blender.empty())
      << "blender was not found at configure time: install Debian 'blender' "
         "(3.4) and re-run cmake";
  if (blender.empty()) return {};
  const std::string out = path + ".blender.json";
  std::vector<std::string> args = {"-b",
                                   "--factory-startup",
                                   "--python-exit-code",
                                   "1",
                                   "--python",
                                   std::string(CHOROS_INTEROP_DIR) + "/blender/dump_joints.py",
                                   "--",
                                   path,
                                   out,
                                   std::to_string(frame_rate_hz)};
  for (int f : frames) args.push_back(std::to_string(f));
  const ProcessRun run = RunProcess(blender, args);
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  try {
    return nlohmann::json::parse(ReadTextFile(out));
  } catch (const std::exception& e) {
    ADD_FAILURE() << "no Blender result for " << path << " (" << e.what() << "):\n"
                  << run.out << run.err;
    return {};
  }
}

Clip SwingingClip(const Character& character, int frames) {
  const Clip rest = CharacterRestClip(character, 30.0);
  Clip clip = rest;
  clip.values = rest.values.replicate(frames, 1);
  const double height = CharacterHeight(character);
  for (int j = 0; j < character.joint_count(); ++j) {
    if (j > 0 && !character.joints[static_cast<size_t>(j)].deforming) continue;
    const int column = clip.skeleton.ChannelColumn(j, Channel::kXrotation);
    if (column < 0) continue;
    for (int f = 0; f < frames; ++f) {
      clip.values(f, column) += 25.0 * std::sin(2.0 * M_PI * f / frames + j);
    }
  }
  const int x = clip.skeleton.ChannelColumn(0, Channel::kXposition);
  for (int f = 0; f < frames; ++f) clip.values(f, x) += 0.5 * height * f / frames;
  return clip;
}

double CharacterHeight(const Character& character) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int j = 0; j < character.joint_count(); ++j) {
    lo = lo.cwiseMin(character.RestPosition(j));
    hi = hi.cwiseMax(character.RestPosition(j));
  }
  return (hi - lo).maxCoeff();
}

}  // namespace choros::testing
