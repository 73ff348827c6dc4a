#include "core/motion/rotation.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace choros {
namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
}  // namespace

Eigen::Matrix3d AxisRotation(int axis, double degrees) {
  const double r = degrees * kDegToRad;
  const double c = std::cos(r), s = std::sin(r);
  Eigen::Matrix3d m;
  switch (axis) {
    case 0:
      m << 1, 0, 0, 0, c, -s, 0, s, c;
      break;
    case 1:
      m << c, 0, s, 0, 1, 0, -s, 0, c;
      break;
    default:
      m << c, -s, 0, s, c, 0, 0, 0, 1;
      break;
  }
  return m;
}

Eigen::Matrix3d EulerToMatrix(std::span<const int> axes, std::span<const double> degrees) {
  assert(axes.size() == degrees.size());
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  for (size_t i = 0; i < axes.size(); ++i) m = m * AxisRotation(axes[i], degrees[i]);
  return m;
}

Eigen::Matrix3d EulerToMatrix(const EulerAxes& axes, const Eigen::Vector3d& degrees) {
  return AxisRotation(axes[0], degrees[0]) * AxisRotation(axes[1], degrees[1]) *
         AxisRotation(axes[2], degrees[2]);
}

double NearestAlias(double degrees, double reference) {
  return degrees - 360.0 * std::round((degrees - reference) / 360.0);
}

Eigen::Vector3d MatrixToEuler(const EulerAxes& axes, const Eigen::Matrix3d& r,
                              const Eigen::Vector3d& near_degrees) {
  const int a = axes[0], b = axes[1], c = axes[2];
  assert(a != b && b != c && a != c);
  // s = +1 when (a, b, c) is a cyclic permutation of (X, Y, Z).
  const double s = ((b - a + 3) % 3 == 1) ? 1.0 : -1.0;
  const double sin_beta = std::clamp(s * r(a, c), -1.0, 1.0);
  Eigen::Vector3d first;
  if (std::abs(sin_beta) > 1.0 - 1e-12) {
    // Gimbal lock: alpha and gamma share one degree of freedom; keep gamma from the reference.
    const double beta = std::asin(sin_beta);
    const double gamma = near_degrees[2] * kDegToRad;
    const Eigen::Matrix3d ra =
        r * AxisRotation(c, -near_degrees[2]) * AxisRotation(b, -beta * kRadToDeg);
    const double sin_alpha = s > 0 ? ra(c, b) : ra(b, c);
    const double alpha = std::atan2(sin_alpha, ra(b, b));
    first = Eigen::Vector3d(alpha, beta, gamma) * kRadToDeg;
    first[0] = NearestAlias(first[0], near_degrees[0]);
    return first;
  }
  const double beta = std::asin(sin_beta);
  const double alpha = std::atan2(-s * r(b, c), r(c, c));
  const double gamma = std::atan2(-s * r(a, b), r(a, a));
  first = Eigen::Vector3d(alpha, beta, gamma) * kRadToDeg;
  Eigen::Vector3d second(first[0] + 180.0, 180.0 - first[1], first[2] + 180.0);
  for (int i = 0; i < 3; ++i) {
    first[i] = NearestAlias(first[i], near_degrees[i]);
    second[i] = NearestAlias(second[i], near_degrees[i]);
  }
  return (first - near_degrees).squaredNorm() <= (second - near_degrees).squaredNorm() ? first
                                                                                       : second;
}

void UnwrapDegrees(Eigen::Ref<Eigen::VectorXd> series) {
  for (Eigen::Index i = 1; i < series.size(); ++i)
    series[i] = NearestAlias(series[i], series[i - 1]);
}

}  // namespace choros
