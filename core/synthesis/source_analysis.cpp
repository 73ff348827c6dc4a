#include "core/synthesis/source_analysis.h"

#include <algorithm>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/synthesis/channel_layout.h"
#include "core/synthesis/metrics.h"

namespace choros {

namespace {

std::array<double, 2> Fingerprint(const Clip& take) {
  return {take.values.sum(), take.values.squaredNorm()};
}

}  // namespace

bool SourceAnalysis::Fits(const std::vector<Clip>& takes, int up) const {
  if (up != up_axis || takes.size() != frame_counts.size()) return false;
  for (size_t t = 0; t < takes.size(); ++t) {
    if (takes[t].frame_count() != frame_counts[t] || Fingerprint(takes[t]) != fingerprints[t]) {
      return false;
    }
  }
  return true;
}

std::shared_ptr<const SourceAnalysis> AnalyzeSources(const std::vector<Clip>& takes, int up_axis) {
  auto out = std::make_shared<SourceAnalysis>();
  out->up_axis = up_axis;
  ContactSettings contact_settings;
  contact_settings.up_axis = up_axis;
  std::vector<double> joint_accelerations, pose_accelerations;
  std::array<Eigen::Vector3d, 2> knee_sums{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const std::array<LegChain, 2> legs =
      takes.empty() ? std::array<LegChain, 2>{} : FindLegs(takes.front().skeleton);
  WorldPose pose;
  for (const Clip& take : takes) {
    out->frame_counts.push_back(take.frame_count());
    out->fingerprints.push_back(Fingerprint(take));
    const int n = take.frame_count(), joints = take.skeleton.joint_count();
    const int root = MotionRootJoint(take);
    Eigen::MatrixXd world(n, 3 * joints);
    Eigen::MatrixXd& aligned = out->aligned_poses.emplace_back(n, 3 * joints);
    for (int f = 0; f < n; ++f) {
      ComputeWorldPose(take.skeleton, take.values.row(f), pose);
      const Eigen::Matrix3d unturn = AxisRotation(up_axis, -Heading(pose.rotations[root], up_axis));
      for (int j = 0; j < joints; ++j) {
        world.block<1, 3>(f, 3 * j) = pose.positions.col(j).transpose();
        aligned.block<1, 3>(f, 3 * j) =
            j < root
                ? Eigen::RowVector3d::Zero()
                : Eigen::RowVector3d(
                      (unturn * (pose.positions.col(j) - pose.positions.col(root))).transpose());
      }
      for (int s = 0; s < 2; ++s) {
        const LegChain& leg = legs[static_cast<size_t>(s)];
        if (!leg.valid()) continue;
        const Eigen::Vector3d thigh = pose.positions.col(leg.knee) - pose.positions.col(leg.hip);
        const Eigen::Vector3d shin = pose.positions.col(leg.ankle) - pose.positions.col(leg.knee);
        const Eigen::Vector3d normal = thigh.cross(shin);
        // Clearly bent knees only (over ~20 degrees).
        if (normal.norm() < 0.35 * thigh.norm() * shin.norm()) continue;
        knee_sums[static_cast<size_t>(s)] +=
            pose.rotations[static_cast<size_t>(leg.hip)].transpose() * normal.normalized();
      }
    }
    // Accelerations: root-relative in world axes for the recording's percentiles, heading-aligned
    // for the rough-frame flags (what the cut search compares).
    const double fps2 = take.frame_rate_hz * take.frame_rate_hz;
    std::vector<double> aligned_acceleration(static_cast<size_t>(n), 0.0);
    for (int f = 1; f + 1 < n; ++f) {
      Eigen::Matrix3Xd a(3, joints);
      for (int j = 0; j < joints; ++j) {
        const auto rel = [&](int g) {
          return Eigen::Vector3d(world.block<1, 3>(g, 3 * j).transpose() -
                                 world.block<1, 3>(g, 3 * root).transpose());
        };
        a.col(j) = rel(f + 1) - 2.0 * rel(f) + rel(f - 1);
      }
      joint_accelerations.push_back(a.colwise().norm().maxCoeff() * fps2);
      pose_accelerations.push_back(a.norm() * fps2);
      aligned_acceleration[static_cast<size_t>(f)] =
          (aligned.row(f + 1) - 2.0 * aligned.row(f) + aligned.row(f - 1)).norm();
    }
    const double limit = Quantile(aligned_acceleration, 0.98);
    std::vector<std::uint8_t>& rough = out->rough.emplace_back(static_cast<size_t>(n), 0);
    for (int f = 0; f < n; ++f)
      rough[static_cast<size_t>(f)] = aligned_acceleration[static_cast<size_t>(f)] > limit;
    out->contacts.push_back(DetectFootContacts(take, world, contact_settings));
  }
  out->joint_acceleration = Quantile(std::move(joint_accelerations), 0.995);
  out->pose_acceleration = Quantile(std::move(pose_accelerations), 0.995);
  for (int s = 0; s < 2; ++s) {
    const Eigen::Vector3d& sum = knee_sums[static_cast<size_t>(s)];
    out->knee_axes[static_cast<size_t>(s)] =
        sum.norm() > 1e-9 ? Eigen::Vector3d(sum.normalized()) : Eigen::Vector3d::Zero();
  }
  return out;
}

}  // namespace choros
