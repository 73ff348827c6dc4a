#include "core/synthesis/loop.h"

#include <cmath>
#include <string>

#include "core/base/limits.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/synthesis/channel_layout.h"

namespace choros {

Eigen::Vector3d LoopDisplacement::Apply(const Eigen::Vector3d& x, int up_axis, int times) const {
  Eigen::Vector3d out = x;
  const Eigen::Matrix3d turn = AxisRotation(up_axis, heading_deg);
  for (int i = 0; i < times; ++i) out = pivot + translation + turn * (out - pivot);
  return out;
}

LoopDisplacement MeasureLoopDisplacement(const Clip& clip, int first, int next, int up_axis) {
  LoopDisplacement d;
  d.root_joint = MotionRootJoint(clip);
  WorldPose a, b;
  ComputeWorldPose(clip.skeleton, clip.values.row(first), a);
  ComputeWorldPose(clip.skeleton, clip.values.row(next), b);
  const size_t root = static_cast<size_t>(d.root_joint);
  d.pivot = a.positions.col(d.root_joint);
  d.translation = b.positions.col(d.root_joint) - d.pivot;
  d.translation[up_axis] = 0.0;
  d.heading_deg =
      NearestAlias(Heading(b.rotations[root], up_axis) - Heading(a.rotations[root], up_axis), 0.0);
  if (d.heading_deg <= -180.0) d.heading_deg += 360.0;
  return d;
}

Result<Clip> RepeatLoop(const Clip& loop, const LoopDisplacement& displacement, int times,
                        int up_axis) {
  if (times < 1) return MakeError("a loop is played at least once");
  const int n = loop.frame_count();
  if (Status s =
          CheckClipSize(static_cast<double>(n) * times, loop.channel_count(), "the repeated loop");
      !s.ok()) {
    return s.error();
  }
  const Skeleton& skeleton = loop.skeleton;
  const int root_index = displacement.root_joint;
  if (root_index < 0 || root_index >= skeleton.joint_count()) {
    return MakeError("the loop's root joint " + std::to_string(root_index) + " does not exist");
  }
  const Joint& root = skeleton.joints[static_cast<size_t>(root_index)];
  const JointRotations layout = RotationLayout(skeleton)[static_cast<size_t>(root_index)];
  const int h1 = (up_axis + 1) % 3, h2 = (up_axis + 2) % 3;
  std::array<int, 3> position_column{-1, -1, -1};
  int first_rotation = -1;
  for (size_t i = 0; i < root.channels.size(); ++i) {
    const int column = root.first_channel + static_cast<int>(i);
    if (IsPosition(root.channels[i])) position_column[ChannelAxis(root.channels[i])] = column;
    if (IsRotation(root.channels[i]) && first_rotation < 0) first_rotation = column;
  }
  // One rotation channel, about the up axis: the turn adds to it.
  const bool single_turn =
      layout.columns.size() == 1 &&
      root.channels[static_cast<size_t>(first_rotation - root.first_channel)] ==
          static_cast<Channel>(static_cast<int>(Channel::kXrotation) + up_axis);
  const bool moves =
      times > 1 && (displacement.translation.norm() > 0.0 || displacement.heading_deg != 0.0);
  if (moves && (position_column[h1] < 0 || position_column[h2] < 0)) {
    return MakeError("joint '" + root.name +
                     "' has no horizontal position channels to carry the loop's travel");
  }
  if (moves && !layout.euler_triple && !single_turn) {
    return MakeError("the rotation channels of joint '" + root.name +
                     "' cannot carry the loop's turn");
  }
  Clip out = loop;
  out.values.resize(static_cast<Eigen::Index>(n) * times, loop.channel_count());
  const Eigen::Matrix3d turn = AxisRotation(up_axis, displacement.heading_deg);
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // repetition i: turn^i
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();         // x -> rotation x + shift
  Eigen::Vector3d near = Eigen::Vector3d::Zero();
  WorldPose pose;
  for (int i = 0; i < times; ++i) {
    for (int f = 0; f < n; ++f) {
      const Eigen::Index row = static_cast<Eigen::Index>(i) * n + f;
      out.values.row(row) = loop.values.row(f);
      if (i == 0 || !moves) continue;
      ComputeWorldPose(skeleton, loop.values.row(f), pose);
      // The root's parent (a static floor root, or none) maps local to world.
      Eigen::Matrix3d parent_rotation = Eigen::Matrix3d::Identity();
      Eigen::Vector3d parent_position = Eigen::Vector3d::Zero();
      if (root.parent >= 0) {
        parent_rotation = pose.rotations[static_cast<size_t>(root.parent)];
        parent_position = pose.positions.col(root.parent);
      }
      const Eigen::Vector3d world = rotation * pose.positions.col(root_index) + shift;
      const Eigen::Vector3d local = parent_rotation.transpose() * (world - parent_position);
      for (int a = 0; a < 3; ++a) {
        if (position_column[a] >= 0) out.values(row, position_column[a]) = local[a];
      }
      if (single_turn) {
        out.values(row, first_rotation) += displacement.heading_deg * i;
        continue;
      }
      const Eigen::Matrix3d local_rotation =
          parent_rotation.transpose() * rotation * pose.rotations[static_cast<size_t>(root_index)];
      const Eigen::Vector3d angles = MatrixToEuler(layout.axes, local_rotation, near);
      for (int a = 0; a < 3; ++a)
        out.values(row, layout.columns[static_cast<size_t>(a)]) = angles[a];
      near = angles;
    }
    if (i == 0 && moves) {
      for (int a = 0; a < 3 && layout.euler_triple; ++a) {
        near[a] = loop.values(n - 1, layout.columns[static_cast<size_t>(a)]);
      }
    }
    // Next repetition: x -> pivot + translation + turn (previous(x) - pivot).
    shift = displacement.pivot + displacement.translation + turn * (shift - displacement.pivot);
    rotation = turn * rotation;
  }
  return out;
}

}  // namespace choros
