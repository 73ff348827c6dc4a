// The sample dancer's skeleton (about 170 cm, Y up, facing +Z, left = +X, T-pose rest) and a
// solver that turns body targets (pelvis, feet, hands, head) into local joint rotations.
// Internal to the sample module.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/motion/skeleton.h"

namespace choros::sample {

inline constexpr int kLeft = 0;
inline constexpr int kRight = 1;

// Height of the ankle joint above the ground when the foot is flat; the toe joints then sit
// kToeHeightCm above it.
inline constexpr double kAnkleHeightCm = 8.0;
inline constexpr double kToeHeightCm = 1.5;

struct SampleRig {
  Skeleton skeleton;
  int hips = 0, spine = 0, spine1 = 0, neck = 0, head = 0;
  std::array<int, 2> shoulder{}, arm{}, forearm{}, hand{};
  std::array<int, 2> upleg{}, leg{}, foot{}, toe{};
};

// Root channels "Xposition Yposition Zposition Zrotation Xrotation Yrotation"; other joints ZXY,
// or a deterministic mix of the six orders when `mixed_rotation_orders`.
SampleRig MakeSampleRig(bool mixed_rotation_orders);

// World-space goals for one frame. Rotations map joint-local axes to world axes.
struct BodyTargets {
  Eigen::Vector3d hips_position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d hips_rotation = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d spine_local = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d spine1_local = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d head_world = Eigen::Matrix3d::Identity();
  std::array<Eigen::Vector3d, 2> ankle{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Matrix3d, 2> foot_world{Eigen::Matrix3d::Identity(),
                                            Eigen::Matrix3d::Identity()};
  std::array<Eigen::Matrix3d, 2> toe_world{Eigen::Matrix3d::Identity(),
                                           Eigen::Matrix3d::Identity()};
  std::array<Eigen::Vector3d, 2> knee_pole{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};
  // Arms in the chest (Spine1) frame, relative to the upper-arm joint.
  std::array<Eigen::Matrix3d, 2> shoulder_local{Eigen::Matrix3d::Identity(),
                                                Eigen::Matrix3d::Identity()};
  std::array<Eigen::Vector3d, 2> wrist_in_chest{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> elbow_pole_in_chest{-Eigen::Vector3d::UnitY(),
                                                     -Eigen::Vector3d::UnitY()};
  std::array<Eigen::Matrix3d, 2> hand_local{Eigen::Matrix3d::Identity(),
                                            Eigen::Matrix3d::Identity()};
};

// Local rotation of every joint (identity for End Sites), analytic two-bone IK for legs and arms.
// Targets out of reach are approached as closely as the limbs allow.
std::vector<Eigen::Matrix3d> SolveBody(const SampleRig& rig, const BodyTargets& targets);

// Upper-arm joint position relative to Spine1 in the rest pose (for building arm targets).
Eigen::Vector3d RestOffsetFromChest(const SampleRig& rig, int joint);

}  // namespace choros::sample
