#include "core/synthesis/root_motion.h"

#include <algorithm>
#include <array>
#include <vector>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/synthesis/channel_layout.h"
#include "core/synthesis/metrics.h"

namespace choros {
namespace {

Channel PositionChannel(int axis) { return static_cast<Channel>(axis); }
Channel RotationChannel(int axis) {
  return static_cast<Channel>(static_cast<int>(Channel::kXrotation) + axis);
}

// Columns of a joint's position channels per axis (-1 where absent).
std::array<int, 3> PositionColumns(const Joint& joint) {
  std::array<int, 3> columns{-1, -1, -1};
  for (size_t i = 0; i < joint.channels.size(); ++i) {
    if (IsPosition(joint.channels[i])) {
      columns[static_cast<size_t>(ChannelAxis(joint.channels[i]))] =
          joint.first_channel + static_cast<int>(i);
    }
  }
  return columns;
}

Result<Clip> InPlace(const Clip& clip, int up) {
  const int root_index = MotionRootJoint(clip);
  const Joint& root = clip.skeleton.joints[static_cast<size_t>(root_index)];
  const std::array<int, 3> columns = PositionColumns(root);
  const int h1 = (up + 1) % 3, h2 = (up + 2) % 3;
  Clip out = clip;
  WorldPose pose;
  ComputeWorldPose(clip.skeleton, clip.values.row(0), pose);
  const Eigen::Vector3d start = pose.positions.col(root_index);
  for (int f = 0; f < clip.frame_count(); ++f) {
    ComputeWorldPose(clip.skeleton, clip.values.row(f), pose);
    Eigen::Vector3d world = pose.positions.col(root_index);
    if (world[h1] == start[h1] && world[h2] == start[h2]) continue;
    if (columns[static_cast<size_t>(h1)] < 0 && columns[static_cast<size_t>(h2)] < 0) {
      return MakeError("joint '" + root.name +
                       "' travels but has no position channels to hold it in place");
    }
    world[h1] = start[h1];
    world[h2] = start[h2];
    Eigen::Matrix3d parent_rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d parent_position = Eigen::Vector3d::Zero();
    if (root.parent >= 0) {
      parent_rotation = pose.rotations[static_cast<size_t>(root.parent)];
      parent_position = pose.positions.col(root.parent);
    }
    const Eigen::Vector3d local = parent_rotation.transpose() * (world - parent_position);
    for (int a = 0; a < 3; ++a) {
      if (columns[static_cast<size_t>(a)] >= 0)
        out.values(f, columns[static_cast<size_t>(a)]) = local[a];
    }
  }
  return out;
}

Result<Clip> RootBone(const Clip& clip, const RootMotionSettings& settings) {
  const int up = settings.up_axis;
  const Skeleton& skeleton = clip.skeleton;
  if (skeleton.FindJoint(settings.root_name) >= 0) {
    return MakeError("the skeleton already has a joint named '" + settings.root_name +
                     "'; name the root bone otherwise");
  }
  const Joint& old_root = skeleton.joints[0];
  const std::array<int, 3> old_positions = PositionColumns(old_root);
  const JointRotations old_layout = RotationLayout(skeleton)[0];
  if (old_positions[0] < 0 || old_positions[1] < 0 || old_positions[2] < 0 ||
      !old_layout.euler_triple) {
    return MakeError("joint '" + old_root.name +
                     "' needs three position channels and three rotation channels to move under "
                     "a root bone");
  }
  const int motion_root = MotionRootJoint(clip);
  Clip out;
  out.frame_rate_hz = clip.frame_rate_hz;
  out.name = clip.name;
  Joint root;
  root.name = settings.root_name;
  root.parent = -1;
  root.channels = {PositionChannel(0), PositionChannel(1), PositionChannel(2), RotationChannel(up)};
  out.skeleton.joints.push_back(root);
  for (Joint joint : skeleton.joints) {
    joint.parent += 1;  // the old root (-1) becomes the root bone's child (0)
    out.skeleton.joints.push_back(std::move(joint));
  }
  out.skeleton.AssignChannelColumns();
  const int n = clip.frame_count();
  out.values.resize(n, out.skeleton.channel_count());
  out.values.rightCols(clip.channel_count()) = clip.values;
  // The floor: the 1st percentile of each frame's lowest joint.
  std::vector<double> lowest(static_cast<size_t>(n));
  WorldPose pose;
  for (int f = 0; f < n; ++f) {
    ComputeWorldPose(skeleton, clip.values.row(f), pose);
    lowest[static_cast<size_t>(f)] = pose.positions.row(up).minCoeff();
  }
  const double floor = Quantile(lowest, 0.01);
  const int shift = 4;  // the root bone's channels come first
  Eigen::Vector3d near = Eigen::Vector3d::Zero();
  double last_heading = 0.0;
  for (int f = 0; f < n; ++f) {
    ComputeWorldPose(skeleton, clip.values.row(f), pose);
    Eigen::Vector3d position = pose.positions.col(motion_root);
    position[up] = floor;
    double heading = Heading(pose.rotations[static_cast<size_t>(motion_root)], up);
    heading = f == 0 ? heading : NearestAlias(heading, last_heading);
    last_heading = heading;
    out.values(f, 0) = position[0];
    out.values(f, 1) = position[1];
    out.values(f, 2) = position[2];
    out.values(f, 3) = heading;
    const Eigen::Matrix3d unturn = AxisRotation(up, -heading);
    const Eigen::Vector3d local = unturn * (pose.positions.col(0) - position);
    const Eigen::Matrix3d rotation = unturn * pose.rotations[0];
    for (int a = 0; a < 3; ++a)
      out.values(f, shift + old_positions[static_cast<size_t>(a)]) = local[a];
    if (f == 0) {
      for (int a = 0; a < 3; ++a)
        near[a] = clip.values(0, old_layout.columns[static_cast<size_t>(a)]);
    }
    near = MatrixToEuler(old_layout.axes, rotation, near);
    for (int a = 0; a < 3; ++a)
      out.values(f, shift + old_layout.columns[static_cast<size_t>(a)]) = near[a];
  }
  return out;
}

}  // namespace

std::string_view RootMotionName(RootMotion mode) {
  switch (mode) {
    case RootMotion::kInPlace:
      return "in-place";
    case RootMotion::kRootBone:
      return "root-bone";
    case RootMotion::kHips:
      break;
  }
  return "hips";
}

std::optional<RootMotion> ParseRootMotion(std::string_view name) {
  for (RootMotion mode : {RootMotion::kHips, RootMotion::kInPlace, RootMotion::kRootBone}) {
    if (RootMotionName(mode) == name) return mode;
  }
  return std::nullopt;
}

Status RootMotionSettings::Validate() const {
  if (up_axis < 0 || up_axis > 2) return MakeError("the up axis must be 0 (X), 1 (Y) or 2 (Z)");
  if (mode == RootMotion::kRootBone && root_name.empty()) {
    return MakeError("the root bone needs a name");
  }
  return Status::Ok();
}

Result<Clip> ApplyRootMotion(const Clip& clip, const RootMotionSettings& settings) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  if (Status s = clip.Validate(); !s.ok()) return s.error();
  switch (settings.mode) {
    case RootMotion::kInPlace:
      return InPlace(clip, settings.up_axis);
    case RootMotion::kRootBone:
      return RootBone(clip, settings);
    case RootMotion::kHips:
      break;
  }
  return clip;
}

}  // namespace choros
