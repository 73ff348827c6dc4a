// A character's copy with other rest rotations but the same world rest pose, for the retargeting
// tests: retargeting onto it must move every joint as onto the original. Gtest-free.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/retarget/character.h"

namespace choros::testing {

// Weights in [-1, 1) from splitmix64, the same on every platform.
inline double SplitMixWeight(std::uint64_t& state) {
  state += 0x9e3779b97f4a7c15ull;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
}

// `plain` with a random rest rotation on every joint (splitmix64 from `seed`) and the rest
// translations and rest_world matrices that keep each joint's world rest position.
inline Character RestRotatedCopy(const Character& plain, std::uint64_t seed = 7) {
  Character turned = plain;
  std::uint64_t state = seed;
  std::vector<Eigen::Matrix3d> world(turned.joints.size());
  for (int j = 0; j < turned.joint_count(); ++j) {
    CharacterJoint& joint = turned.joints[static_cast<size_t>(j)];
    const double w = SplitMixWeight(state), x = SplitMixWeight(state), y = SplitMixWeight(state),
                 z = SplitMixWeight(state);
    joint.rest_rotation = Eigen::Quaterniond(w, x, y, z).normalized();
    const Eigen::Matrix3d parent =
        joint.parent < 0 ? Eigen::Matrix3d::Identity() : world[static_cast<size_t>(joint.parent)];
    world[static_cast<size_t>(j)] = parent * joint.rest_rotation.toRotationMatrix();
    const Eigen::Vector3d parent_position =
        joint.parent < 0 ? Eigen::Vector3d::Zero() : plain.RestPosition(joint.parent);
    joint.rest_translation = parent.transpose() * (plain.RestPosition(j) - parent_position);
    Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
    local.block<3, 3>(0, 0) = joint.rest_rotation.toRotationMatrix();
    local.block<3, 1>(0, 3) = joint.rest_translation;
    joint.rest_world =
        (joint.parent < 0 ? Eigen::Matrix4d::Identity()
                          : turned.joints[static_cast<size_t>(joint.parent)].rest_world) *
        local;
  }
  return turned;
}

}  // namespace choros::testing
