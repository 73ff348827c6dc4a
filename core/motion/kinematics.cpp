#include "core/motion/kinematics.h"

#include <algorithm>

#include "core/motion/rotation.h"

namespace choros {

Eigen::Matrix3d JointLocalRotation(const Joint& joint, const FrameRef& frame) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  for (size_t i = 0; i < joint.channels.size(); ++i) {
    const Channel c = joint.channels[i];
    const double v = frame[joint.first_channel + static_cast<Eigen::Index>(i)];
    if (IsRotation(c)) {
      m = m * AxisRotation(ChannelAxis(c), v);
    } else if (IsScale(c)) {
      Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
      s(ChannelAxis(c), ChannelAxis(c)) = v;
      m = m * s;
    }
  }
  return m;
}

Eigen::Vector3d JointLocalTranslation(const Joint& joint, const FrameRef& frame) {
  Eigen::Vector3d t = joint.offset;
  for (size_t i = 0; i < joint.channels.size(); ++i) {
    const Channel c = joint.channels[i];
    if (IsPosition(c))
      t[ChannelAxis(c)] = frame[joint.first_channel + static_cast<Eigen::Index>(i)];
  }
  return t;
}

void ComputeWorldPose(const Skeleton& skeleton, const FrameRef& frame, WorldPose& pose) {
  const size_t n = skeleton.joints.size();
  pose.rotations.resize(n);
  pose.positions.resize(3, static_cast<Eigen::Index>(n));
  for (size_t i = 0; i < n; ++i) {
    const Joint& j = skeleton.joints[i];
    const Eigen::Matrix3d local_r = JointLocalRotation(j, frame);
    const Eigen::Vector3d local_t = JointLocalTranslation(j, frame);
    if (j.parent < 0) {
      pose.rotations[i] = local_r;
      pose.positions.col(static_cast<Eigen::Index>(i)) = local_t;
    } else {
      const size_t p = static_cast<size_t>(j.parent);
      pose.rotations[i] = pose.rotations[p] * local_r;
      pose.positions.col(static_cast<Eigen::Index>(i)) =
          pose.positions.col(static_cast<Eigen::Index>(p)) + pose.rotations[p] * local_t;
    }
  }
}

Eigen::MatrixXd WorldPositions(const Clip& clip, FrameRange range) {
  const Eigen::Index joints = clip.skeleton.joint_count();
  Eigen::MatrixXd out(range.size(), 3 * joints);
  WorldPose pose;
  for (int f = range.begin; f < range.end; ++f) {
    ComputeWorldPose(clip.skeleton, clip.values.row(f), pose);
    for (Eigen::Index j = 0; j < joints; ++j)
      out.block<1, 3>(f - range.begin, 3 * j) = pose.positions.col(j).transpose();
  }
  return out;
}

int MotionRootJoint(const Clip& clip) {
  const Skeleton& skeleton = clip.skeleton;
  int root = 0;
  while (root < skeleton.joint_count()) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(root)];
    bool constant = clip.frame_count() > 0;
    for (size_t c = 0; c < joint.channels.size() && constant; ++c) {
      const Eigen::VectorXd column = clip.values.col(joint.first_channel + static_cast<int>(c));
      constant = column.maxCoeff() - column.minCoeff() <= 1e-9;
    }
    if (!constant) return root;
    int animated_child = -1, children = 0;
    for (int child : skeleton.Children(root)) {
      if (skeleton.joints[static_cast<size_t>(child)].end_site) continue;
      ++children;
      animated_child = child;
    }
    if (children != 1) return root;
    const Joint& child = skeleton.joints[static_cast<size_t>(animated_child)];
    if (std::none_of(child.channels.begin(), child.channels.end(), IsPosition)) return root;
    root = animated_child;
  }
  return 0;
}

Eigen::Matrix3Xd WorldPositionsAt(const Clip& clip, int frame) {
  WorldPose pose;
  ComputeWorldPose(clip.skeleton, clip.values.row(frame), pose);
  return pose.positions;
}

}  // namespace choros
