// Euler angles in BVH convention: channels a b c give R = R_a(alpha) R_b(beta) R_c(gamma) acting on
// column vectors. Angles in degrees. Axes 0 = X, 1 = Y, 2 = Z.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

namespace choros {

using EulerAxes = std::array<int, 3>;

Eigen::Matrix3d AxisRotation(int axis, double degrees);
// Any number of axes (0-3 for BVH): the product in order.
Eigen::Matrix3d EulerToMatrix(std::span<const int> axes, std::span<const double> degrees);
Eigen::Matrix3d EulerToMatrix(const EulerAxes& axes, const Eigen::Vector3d& degrees);

// Decomposes R for three distinct axes. Of the two exact solutions (and their 360-degree aliases)
// returns the one closest to `near_degrees`, so consecutive frames stay continuous; in gimbal lock
// the third angle is taken from `near_degrees`.
Eigen::Vector3d MatrixToEuler(const EulerAxes& axes, const Eigen::Matrix3d& rotation,
                              const Eigen::Vector3d& near_degrees = Eigen::Vector3d::Zero());

// Adds multiples of 360 to `degrees` so it lies within 180 of `reference`.
double NearestAlias(double degrees, double reference);

// Removes 360-degree jumps between consecutive samples in place.
void UnwrapDegrees(Eigen::Ref<Eigen::VectorXd> series);

}  // namespace choros
