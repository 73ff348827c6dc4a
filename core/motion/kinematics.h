// Forward kinematics: world joint transforms from a skeleton and one frame of channel values.
// World positions are in skeleton units; End Sites included (one entry per Skeleton::joints).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/motion/clip.h"

namespace choros {

// Local rotation of a joint (rotation and scale channels composed in channel order).
Eigen::Matrix3d JointLocalRotation(const Joint& joint, const FrameRef& frame);
// Local translation: the OFFSET, with each axis that has a position channel replaced by its value.
Eigen::Vector3d JointLocalTranslation(const Joint& joint, const FrameRef& frame);

struct WorldPose {
  std::vector<Eigen::Matrix3d> rotations;  // joint-to-world linear part
  Eigen::Matrix3Xd positions;              // 3 x joints
};

void ComputeWorldPose(const Skeleton& skeleton, const FrameRef& frame, WorldPose& pose);

// World positions of every joint for every frame of `range`:
// (range.size()) x (3 * joint_count), joint j at columns 3j, 3j+1, 3j+2.
Eigen::MatrixXd WorldPositions(const Clip& clip, FrameRange range);
inline Eigen::MatrixXd WorldPositions(const Clip& clip) {
  return WorldPositions(clip, clip.all_frames());
}

// The joint that carries the body through the world: the root, or, when the root's channels are
// constant over the clip and it has a single animated child with position channels (a static
// floor root above the hips, as in the Bandai Namco captures), that child, and so on down. Assembly
// carries this joint's position and heading from pattern to pattern; "root-relative" measures are
// relative to it.
int MotionRootJoint(const Clip& clip);

// World positions of one frame, 3 x joint_count.
Eigen::Matrix3Xd WorldPositionsAt(const Clip& clip, int frame);

}  // namespace choros
