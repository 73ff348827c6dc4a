// Helpers of the interop tests: running external tools (node, blender) and temp folders.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/retarget/character.h"
#include "tests/cli/cli_runner.h"  // RunProcess, ProcessRun

namespace choros::testing {

// A fresh empty folder, unique per process and `name` (safe under ctest -j).
std::string MakeUniqueTempDir(const std::string& name);

std::string ReadTextFile(const std::string& path);

// Paths of the external tools found at configure time; empty when missing.
std::string NodeExecutable();
std::string BlenderExecutable();
std::string AssimpExecutable();  // the `assimp` command-line tool (assimp-utils)
// tests/interop/validator/validate.js, and whether its node_modules were installed.
std::string ValidatorScript();
bool ValidatorInstalled();

// Runs the Khronos validator (tests/interop/validator) on a .glb/.gltf; adds a test failure for
// any error or warning, and for any info other than UNUSED_OBJECT.
void ExpectGltfValidatorAccepts(const std::string& path);

// Runs blender/dump_joints.py on `path` (see that script for the JSON); an empty json (and a test
// failure) when Blender is missing or fails. `frames` are 0-based frames of the file.
nlohmann::json DumpJointsInBlender(const std::string& path, double frame_rate_hz,
                                   const std::vector<int>& frames);

// The rest pose with every deforming joint swinging about its X channel (25 degrees) and the root
// travelling half the character's height along X: `frames` frames at 30 Hz on the character's
// skeleton, as retargeting makes.
Clip SwingingClip(const Character& character, int frames);

// The largest extent of a character's rest joint positions (its height, for standing characters).
double CharacterHeight(const Character& character);

// glTF / our +Y up world to Blender's +Z up world.
inline Eigen::Vector3d ToBlender(const Eigen::Vector3d& y_up) {
  return {y_up.x(), -y_up.z(), y_up.y()};
}
inline Eigen::Vector3d JsonVector(const nlohmann::json& v) {
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

}  // namespace choros::testing
