// Consistency figures of a segmentation of a real capture, measured in spaces that do not depend on
// the segmentation signal (forward-kinematics positions and foot heights), so that two signal
// representations can be compared on equal terms.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "core/analysis/segmentation.h"
#include "core/motion/kinematics.h"

namespace choros::testing {

struct SegmentationFigures {
  int periods = 0;
  double nominal_period_s = 0.0;  // P^
  double mean_length_s = 0.0;     // mean of the p period lengths
  double length_cv = 0.0;         // std / mean of the period lengths
  // Mean distance of the period-start poses to their centroid over the same for every frame of the
  // segmented span (root-relative joint positions with the heading removed): 0 = identical starts,
  // about 1 = starts at random places of the cycle.
  double pose_ratio = 0.0;
  // The same ratio for the feet only: heights above the lowest point of the clip and vertical
  // velocities of both feet, each normalised by its standard deviation over the span.
  double feet_ratio = 0.0;
  // Step-cycle phase at each period start: phase of the analytic signal of h = left foot height -
  // right foot height (band 0.25-2.5 Hz). phase_concentration = |mean exp(i phase)|, 1 = every
  // period starts at the same point of the step cycle, ~0 = anywhere (or alternating feet).
  double phase_concentration = 0.0;
  std::string
      lower_foot;  // per period start: L or R = that foot lower, = when level (|h| < 0.2 std)
};

// Mean distance of the rows `frames` of `features` to their centroid.
inline double Spread(const Eigen::MatrixXd& features, const std::vector<int>& frames) {
  Eigen::RowVectorXd centre = Eigen::RowVectorXd::Zero(features.cols());
  for (int f : frames) centre += features.row(f) / static_cast<double>(frames.size());
  double d = 0.0;
  for (int f : frames) d += (features.row(f) - centre).norm() / static_cast<double>(frames.size());
  return d;
}

// Phase (radians) of the analytic signal of x band-limited to [lo_hz, hi_hz] (plain DFT: clips are
// short).
inline std::vector<double> AnalyticPhase(const Eigen::VectorXd& x, double rate_hz, double lo_hz,
                                         double hi_hz) {
  const int n = static_cast<int>(x.size());
  const double mean = x.mean();
  std::vector<std::complex<double>> spectrum(static_cast<size_t>(n));
  std::vector<std::complex<double>> twiddle(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k)
    twiddle[static_cast<size_t>(k)] = std::polar(1.0, -2.0 * std::numbers::pi * k / n);
  for (int k = 1; k < n / 2; ++k) {
    const double hz = k * rate_hz / n;
    if (hz < lo_hz || hz > hi_hz) continue;
    std::complex<double> sum = 0.0;
    for (int t = 0; t < n; ++t)
      sum += (x[t] - mean) * twiddle[static_cast<size_t>((1LL * k * t) % n)];
    spectrum[static_cast<size_t>(k)] = 2.0 * sum;  // positive frequencies only: analytic signal
  }
  std::vector<double> phase(static_cast<size_t>(n));
  for (int t = 0; t < n; ++t) {
    std::complex<double> z = 0.0;
    for (int k = 1; k < n / 2; ++k) {
      if (spectrum[static_cast<size_t>(k)] == 0.0) continue;
      z += spectrum[static_cast<size_t>(k)] *
           std::conj(twiddle[static_cast<size_t>((1LL * k * t) % n)]);
    }
    phase[static_cast<size_t>(t)] = std::arg(z);
  }
  return phase;
}

inline SegmentationFigures MeasureSegmentation(const Clip& clip, const Segmentation& s,
                                               int up_axis = 1) {
  SegmentationFigures out;
  const double fps = clip.frame_rate_hz;
  out.periods = s.periods;
  out.nominal_period_s = s.nominal_period_frames / fps;
  std::vector<double> lengths;
  for (size_t k = 0; k + 1 < s.boundaries.size(); ++k)
    lengths.push_back(s.boundaries[k + 1] - s.boundaries[k]);
  double mean = 0.0, var = 0.0;
  for (double l : lengths) mean += l / static_cast<double>(lengths.size());
  for (double l : lengths) var += (l - mean) * (l - mean) / static_cast<double>(lengths.size());
  out.mean_length_s = mean / fps;
  out.length_cv = std::sqrt(var) / mean;

  const int n = clip.frame_count();
  const int joints = clip.skeleton.joint_count();
  const std::vector<int> roots = BodyRootJoints(clip);
  const int body_root = roots.empty() ? 0 : roots.front();
  Eigen::MatrixXd positions(n, 3 * joints);
  WorldPose pose;
  for (int t = 0; t < n; ++t) {
    ComputeWorldPose(clip.skeleton, clip.values.row(t), pose);
    Eigen::Quaterniond q(pose.rotations[static_cast<size_t>(body_root)]);
    const double heading = 2.0 * std::atan2(q.coeffs()[up_axis], q.w());
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    axis[up_axis] = 1.0;
    const Eigen::Matrix3d unturn = Eigen::AngleAxisd(-heading, axis).toRotationMatrix();
    const Eigen::Vector3d origin = pose.positions.col(body_root);
    for (int j = 0; j < joints; ++j) {
      // Joints before the body root (its static ancestors, a rig root at the origin) would carry
      // the travel.
      const bool ancestor = j < body_root;
      positions.block<1, 3>(t, 3 * j) =
          ancestor ? Eigen::RowVector3d::Zero()
                   : (unturn * (pose.positions.col(j) - origin)).transpose().eval();
    }
  }
  std::vector<int> starts(s.boundaries.begin(), s.boundaries.end() - 1), span;
  for (int f = s.boundaries.front(); f < s.boundaries.back(); ++f) span.push_back(f);
  out.pose_ratio = Spread(positions, starts) / Spread(positions, span);

  const FootJoints foot_joints = FindFootJoints(clip.skeleton);
  if (!foot_joints.found()) return out;
  const int left = foot_joints.left, right = foot_joints.right;
  Eigen::MatrixXd feet(n, 4);
  for (int t = 0; t < n; ++t) {
    // Heights from the world positions: body root height + root-relative height.
    ComputeWorldPose(clip.skeleton, clip.values.row(t), pose);
    feet(t, 0) = pose.positions(up_axis, left);
    feet(t, 1) = pose.positions(up_axis, right);
  }
  for (int c = 0; c < 2; ++c) {
    for (int t = 0; t < n; ++t) {
      const int a = std::max(0, t - 1), b = std::min(n - 1, t + 1);
      feet(t, 2 + c) = (feet(b, c) - feet(a, c)) / std::max(1, b - a) * fps;
    }
  }
  const Eigen::VectorXd h = feet.col(0) - feet.col(1);
  const double h_std = std::sqrt((h.array() - h.mean()).square().mean());
  for (int c = 0; c < 4; ++c) {
    const double m = feet.col(c).mean();
    const double sd = std::sqrt((feet.col(c).array() - m).square().mean());
    feet.col(c) = (feet.col(c).array() - m) / std::max(sd, 1e-12);
  }
  out.feet_ratio = Spread(feet, starts) / Spread(feet, span);
  const std::vector<double> phase = AnalyticPhase(h, fps, 0.25, 2.5);
  std::complex<double> resultant = 0.0;
  for (int f : starts) {
    resultant +=
        std::polar(1.0, phase[static_cast<size_t>(f)]) / static_cast<double>(starts.size());
    const double centred = h[f] - h.mean();
    out.lower_foot += std::abs(centred) < 0.2 * h_std ? '=' : (centred < 0.0 ? 'L' : 'R');
  }
  out.phase_concentration = std::abs(resultant);
  return out;
}

}  // namespace choros::testing
