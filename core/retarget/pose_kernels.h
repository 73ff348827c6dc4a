// The per-frame arithmetic of retargeting, specialised once per skeleton so that a frame costs
// little more than its sines, cosines and arc tangents: forward kinematics of a clip's skeleton
// and the Euler decomposition of a local rotation in the character clips' Z X Y order. Both give
// what core/motion's general ComputeWorldPose and MatrixToEuler give, to rounding.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/motion/skeleton.h"

namespace choros::retarget_internal {

// Forward kinematics of one skeleton. Each world rotation is the parent's multiplied by one axis
// rotation per rotation channel (12 multiplications each, the frame's sines and cosines computed
// together beforehand; joints with scale channels take core/motion's general path). Not for use
// by two threads at once.
class SkeletonPoser {
 public:
  explicit SkeletonPoser(const Skeleton& skeleton);

  [[nodiscard]] int channel_count() const { return channel_count_; }
  // Gathers frame f of a column-major frames x channels matrix into `frame` (one contiguous row).
  void GatherFrame(const Eigen::MatrixXd& values, int f, std::vector<double>& frame) const;
  // World rotations and positions (3 x joints) of one frame of channel values.
  void Pose(const double* frame, std::vector<Eigen::Matrix3d>& rotations,
            Eigen::Matrix3Xd& positions) const;

 private:
  struct JointPlan {
    int parent = -1;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    int rotation_count = 0;
    std::array<int, 3> rotation_axis{};
    std::array<int, 3> rotation_column{};
    std::array<int, 3> position_column{-1, -1, -1};  // per axis X, Y, Z
    bool general = false;                            // scale channels: core/motion's path
  };
  const Skeleton* skeleton_;
  std::vector<JointPlan> joints_;
  int channel_count_ = 0;
  // Scratch of Pose: the sines and cosines of every channel of the frame (so one poser serves one
  // thread).
  mutable std::vector<double> sines_;
  mutable std::vector<double> cosines_;
};

// Arc tangent and arc sine to within a few units in the last place of std::atan2 and std::asin
// (Cephes' rational approximation of atan on [0, 0.66] after range reduction), without the
// rounding-mode save and restore of the C library's; zeros, infinities and NaN go to the library.
double FastAtan2(double y, double x);
double FastAsin(double x);
// Sine and cosine of an angle in degrees: reduced exactly to within 45 degrees of a multiple of 90
// (so sin(180) is 0), then Cephes' polynomials; beyond 1e15 degrees the library's.
void SinCosDegrees(double degrees, double& sine, double& cosine);
// The same for `count` angles at once (vectorised), with the same values.
void SinCosDegrees(const double* degrees, int count, double* sines, double* cosines);

// MatrixToEuler({2, 0, 1}, parent^T * world, near_degrees): the Z X Y angles of a joint's rotation
// relative to its parent, the solution nearest the previous frame's.
Eigen::Vector3d LocalEulerZxy(const Eigen::Matrix3d& parent, const Eigen::Matrix3d& world,
                              const Eigen::Vector3d& near_degrees);
// The same for a root (the rotation itself).
Eigen::Vector3d EulerZxy(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& near_degrees);

// Many joints' LocalEulerZxy (EulerZxy for a null parent) at once, the arc tangents and arc sines
// two at a time where the processor has SSE2, with the same values: each `euler` holds the
// previous frame's angles (the `near_degrees`) in and this frame's out. `scratch` is reused.
struct ZxyJob {
  const Eigen::Matrix3d* parent = nullptr;
  const Eigen::Matrix3d* world = nullptr;
  Eigen::Vector3d* euler = nullptr;
};
void ManyEulerZxy(const std::vector<ZxyJob>& jobs, std::vector<double>& scratch);

}  // namespace choros::retarget_internal
