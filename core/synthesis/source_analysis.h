// What synthesis needs to know about the recorded takes, whatever the walk: foot contacts, the
// recording's accelerations, the poses the cut search compares, the knees' bending axes. It depends
// only on the takes and the up axis, so an editor keeps it across edits of the graph or the walk
// (Dance::sources) instead of running forward kinematics over the takes again.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/motion/clip.h"
#include "core/synthesis/contacts.h"

namespace choros {

struct SourceAnalysis {
  int up_axis = 1;
  // Per take, to tell whether the analysis fits other takes: frame count and a fingerprint of the
  // values (their sum and sum of squares).
  std::vector<int> frame_counts;
  std::vector<std::array<double, 2>> fingerprints;
  std::vector<FootContacts> contacts;  // per take
  // 99.5th percentiles over the takes of the root-relative acceleration per frame (skeleton units
  // / s^2): of the largest joint, and of the whole pose (norm over all joints).
  double joint_acceleration = 0.0;
  double pose_acceleration = 0.0;
  // Per take: root-relative joint positions with the root's heading removed (frames x 3 joints;
  // joints above the motion root zero), and whether a frame's pose acceleration is above the
  // take's 98th percentile (a glitch or a sudden move).
  std::vector<Eigen::MatrixXd> aligned_poses;
  std::vector<std::vector<std::uint8_t>> rough;
  // Each knee's bending axis in its upper leg's frame (zero when unknown), left and right.
  std::array<Eigen::Vector3d, 2> knee_axes{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

  // True when this analysis was made of takes with the same frame counts and values, and `up`.
  [[nodiscard]] bool Fits(const std::vector<Clip>& takes, int up) const;
};

// Takes must share one skeleton (as in a PatternSet).
std::shared_ptr<const SourceAnalysis> AnalyzeSources(const std::vector<Clip>& takes, int up_axis);

}  // namespace choros
