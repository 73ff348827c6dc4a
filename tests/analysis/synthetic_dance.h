// Header-only generator of synthetic periodic dances with known period boundaries, for the analysis
// tests and the segmentation benchmark. Every figure variant starts and ends in the same pose; the
// periods are time-warped copies with jitter, plus noise, a standing lead-in, mixed Euler orders
// and a root yaw that turns and wraps at +-180.
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/motion/clip.h"

namespace choros::testing {

struct SyntheticDanceSettings {
  unsigned seed = 1;
  int periods = 12;
  double frame_rate_hz = 30.0;
  double period_s = 1.5;
  double period_jitter = 0.05;  // max relative deviation of each period length
  double noise_deg = 0.5;       // Gaussian std-dev on every rotation channel
  int variant_count = 4;
  int joint_count = 12;    // non-root joints (3 rotation channels each)
  double lead_in_s = 0.0;  // standing in the start pose
  double tail_s = 0.0;     // standing in the end pose after the last period
  bool mixed_rotation_orders = true;
  double turn_deg_per_period = 30.0;
};

struct SyntheticDance {
  Clip clip;
  std::vector<int> boundaries;  // true boundaries: period starts + end of the dance
};

inline SyntheticDance MakeSyntheticDance(const SyntheticDanceSettings& s) {
  std::mt19937 rng(s.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const std::vector<std::vector<Channel>> orders = {
      {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation},
      {Channel::kXrotation, Channel::kYrotation, Channel::kZrotation},
      {Channel::kYrotation, Channel::kZrotation, Channel::kXrotation},
      {Channel::kZrotation, Channel::kYrotation, Channel::kXrotation}};
  SyntheticDance dance;
  Skeleton& skeleton = dance.clip.skeleton;
  Joint root;
  root.name = "Hips";
  root.channels = {Channel::kXposition, Channel::kYposition, Channel::kZposition,
                   Channel::kZrotation, Channel::kYrotation, Channel::kXrotation};
  skeleton.joints.push_back(root);
  for (int j = 0; j < s.joint_count; ++j) {
    Joint joint;
    joint.name = "J" + std::to_string(j);
    // Chains of three joints hanging off the root (parents precede children, End Site per chain).
    joint.parent = j % 3 == 0 ? 0 : static_cast<int>(skeleton.joints.size()) - 1;
    joint.offset = Eigen::Vector3d(0, 10, 0);
    joint.channels =
        s.mixed_rotation_orders ? orders[static_cast<size_t>(j) % orders.size()] : orders[0];
    skeleton.joints.push_back(joint);
    if (j % 3 == 2) {
      Joint end;
      end.name = joint.name + "_end";
      end.parent = static_cast<int>(skeleton.joints.size()) - 1;
      end.offset = Eigen::Vector3d(0, 5, 0);
      end.end_site = true;
      skeleton.joints.push_back(end);
    }
  }
  skeleton.AssignChannelColumns();
  const int channels = skeleton.channel_count();
  const int rotation_channels = 3 * s.joint_count + 3;
  // Pose at phase phi in [0, 1] of figure f for rotation channel r: a shared base cycle plus a
  // variant term that vanishes with its slope at phi = 0 and 1 (every figure starts and ends in the
  // same pose).
  std::vector<double> amp1(static_cast<size_t>(rotation_channels)), ph1(amp1.size()),
      amp2(amp1.size()), ph2(amp1.size()), offset(amp1.size());
  for (size_t r = 0; r < amp1.size(); ++r) {
    amp1[r] = 15.0 + 20.0 * std::abs(unit(rng));
    ph1[r] = std::numbers::pi * unit(rng);
    amp2[r] = 10.0 * std::abs(unit(rng));
    ph2[r] = std::numbers::pi * unit(rng);
    offset[r] = 20.0 * unit(rng);
  }
  std::vector<std::vector<double>> variant(static_cast<size_t>(s.variant_count),
                                           std::vector<double>(amp1.size() * 2));
  for (int f = 1; f < s.variant_count; ++f) {
    for (double& v : variant[static_cast<size_t>(f)]) v = 8.0 * unit(rng);
  }
  const auto pose = [&](int f, size_t r, double phi) {
    const double two_pi = 2.0 * std::numbers::pi;
    double v = offset[r] + amp1[r] * (std::sin(two_pi * phi + ph1[r]) - std::sin(ph1[r])) +
               amp2[r] * (std::sin(2 * two_pi * phi + ph2[r]) - std::sin(ph2[r]));
    // Figures differ in the middle (a kick, a dip) and agree in pose and velocity at the ends.
    const double bump = std::pow(std::sin(std::numbers::pi * phi), 2);
    v += bump * (variant[static_cast<size_t>(f)][2 * r] +
                 variant[static_cast<size_t>(f)][2 * r + 1] * std::sin(2 * std::numbers::pi * phi));
    return v;
  };
  const double period_frames = s.period_s * s.frame_rate_hz;
  const int lead = static_cast<int>(std::lround(s.lead_in_s * s.frame_rate_hz));
  std::vector<int> lengths;
  for (int k = 0; k < s.periods; ++k) {
    lengths.push_back(
        static_cast<int>(std::lround(period_frames * (1.0 + s.period_jitter * unit(rng)))));
  }
  const int tail = static_cast<int>(std::lround(s.tail_s * s.frame_rate_hz));
  int n = lead + tail;
  for (int len : lengths) n += len;
  dance.clip.values = Eigen::MatrixXd::Zero(n, channels);
  dance.clip.frame_rate_hz = s.frame_rate_hz;
  dance.clip.name = "synthetic";
  std::vector<int> figures;
  for (int k = 0; k < s.periods; ++k)
    figures.push_back(static_cast<int>(rng() % static_cast<unsigned>(s.variant_count)));
  int frame = 0;
  double yaw = 170.0;
  for (int t = 0; t < lead; ++t, ++frame) {
    for (size_t r = 0; r < amp1.size(); ++r)
      dance.clip.values(frame, 3 + static_cast<int>(r)) = pose(0, r, 0.0);
    dance.clip.values(frame, 1) = 90.0;
    dance.clip.values(frame, 4) += yaw;
  }
  for (int k = 0; k < s.periods; ++k) {
    dance.boundaries.push_back(frame);
    const int len = lengths[static_cast<size_t>(k)];
    for (int t = 0; t < len; ++t, ++frame) {
      const double phi = static_cast<double>(t) / len;
      for (size_t r = 0; r < amp1.size(); ++r) {
        dance.clip.values(frame, 3 + static_cast<int>(r)) =
            pose(figures[static_cast<size_t>(k)], r, phi);
      }
      // Root: travel forward, yaw turning by turn_deg_per_period (column 4 is the root Yrotation).
      dance.clip.values(frame, 0) = 0.1 * frame;
      dance.clip.values(frame, 1) = 90.0;
      dance.clip.values(frame, 2) = 0.05 * frame;
      dance.clip.values(frame, 4) += yaw + s.turn_deg_per_period * phi;
    }
    yaw += s.turn_deg_per_period;
  }
  dance.boundaries.push_back(frame);
  for (int t = 0; t < tail; ++t, ++frame) {
    for (size_t r = 0; r < amp1.size(); ++r) {
      dance.clip.values(frame, 3 + static_cast<int>(r)) = pose(figures.back(), r, 1.0);
    }
    dance.clip.values(frame, 0) = 0.1 * (frame - t);
    dance.clip.values(frame, 1) = 90.0;
    dance.clip.values(frame, 2) = 0.05 * (frame - t);
    dance.clip.values(frame, 4) += yaw;
  }
  for (int t = 0; t < n; ++t) {
    for (int r = 0; r < rotation_channels; ++r)
      dance.clip.values(t, 3 + r) += s.noise_deg * gauss(rng);
    // Wrap every rotation channel to (-180, 180], as a file would store it.
    for (int r = 3; r < channels; ++r) {
      double& v = dance.clip.values(t, r);
      v = std::remainder(v, 360.0);
    }
  }
  return dance;
}

// Four 0.9 s periods of a 4-joint dance between 1.44 s of standing and 1.08 s of standing: small
// enough for brute force (about 230 frames at 30 fps), with a lead-in and tail that free start
// trims beyond its L_max windows.
inline SyntheticDance SmallDanceWithLeadInAndTail(unsigned seed) {
  SyntheticDanceSettings s;
  s.seed = seed;
  s.periods = 4;
  s.period_s = 0.9;
  s.noise_deg = 0.5;
  s.joint_count = 4;
  s.period_jitter = 0.08;
  s.lead_in_s = 1.6 * s.period_s;
  s.tail_s = 1.2 * s.period_s;
  return MakeSyntheticDance(s);
}

}  // namespace choros::testing
