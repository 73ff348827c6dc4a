// Helpers shared by the sample dance tests.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>

#include "core/motion/kinematics.h"
#include "core/sample/sample_dance.h"

namespace choros::testing {

inline SampleDance Generate(const SampleDanceSettings& settings) {
  Result<SampleDance> dance = GenerateSampleDance(settings);
  EXPECT_TRUE(dance.ok()) << (dance.ok() ? "" : dance.error().message);
  return dance.ok() ? std::move(dance).value() : SampleDance{};
}

inline SampleDanceSettings Clean() {
  SampleDanceSettings settings;
  settings.noise_deg = 0;
  return settings;
}

inline int Joint(const SampleDance& dance, const std::string& name) {
  const int j = dance.clip.skeleton.FindJoint(name);
  EXPECT_GE(j, 0) << name;
  return j;
}

// World position of joint `j` at `frame` from the all-frames FK matrix.
inline Eigen::Vector3d At(const Eigen::MatrixXd& world, int frame, int j) {
  return world.block<1, 3>(frame, 3 * j).transpose();
}

inline int PeriodEnd(const SampleDance& dance, size_t k) {
  return k + 1 < dance.period_starts.size() ? dance.period_starts[k + 1] : dance.dance_end_frame;
}

}  // namespace choros::testing
