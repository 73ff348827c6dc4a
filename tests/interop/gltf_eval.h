// A minimal independent glTF reader for tests: parses .glb / .gltf + .bin with nlohmann::json and
// evaluates node world positions at one keyframe of an animation, so exports can be checked against
// our forward kinematics without trusting the writer's own code.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace choros::testing {

struct GltfDocument {
  nlohmann::json json;
  std::string bin;  // buffer 0
};

// Empty json on failure, with `error` set.
GltfDocument LoadGltfDocument(const std::string& path, std::string& error);

// Float accessor values, tightly packed (count * components).
std::vector<float> ReadFloatAccessor(const GltfDocument& doc, int accessor);

// World positions (3 x node count) with every animated node at key `key` of `animation`
// (samplers must share their keys' times, as ours do); unanimated properties keep their defaults.
Eigen::Matrix3Xd EvaluateNodeWorldPositions(const GltfDocument& doc, int animation, int key);

}  // namespace choros::testing
