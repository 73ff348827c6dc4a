#include "core/motion/rotation.h"

#include <gtest/gtest.h>

#include <random>

namespace choros {

TEST(Rotation, EulerRoundTripsForEveryOrderAndStaysNearReference) {
  const std::array<EulerAxes, 6> orders = {EulerAxes{0, 1, 2}, EulerAxes{0, 2, 1},
                                           EulerAxes{1, 0, 2}, EulerAxes{1, 2, 0},
                                           EulerAxes{2, 0, 1}, EulerAxes{2, 1, 0}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-179.0, 179.0);
  for (const EulerAxes& axes : orders) {
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::Vector3d e(angle(rng), angle(rng) * 0.49, angle(rng));
      const Eigen::Matrix3d m = EulerToMatrix(axes, e);
      const Eigen::Vector3d back = MatrixToEuler(axes, m, e + Eigen::Vector3d(3, -2, 1));
      EXPECT_LT((back - e).norm(), 1e-7) << axes[0] << axes[1] << axes[2];
      const Eigen::Vector3d any = MatrixToEuler(axes, m);
      EXPECT_LT((EulerToMatrix(axes, any) - m).norm(), 1e-9);
    }
  }
}

TEST(Rotation, PicksAliasClosestToPreviousFrame) {
  const EulerAxes zxy{2, 0, 1};
  const Eigen::Vector3d e(350.0, 10.0, -370.0);
  const Eigen::Vector3d back = MatrixToEuler(zxy, EulerToMatrix(zxy, e), e);
  EXPECT_LT((back - e).norm(), 1e-7);
}

TEST(Rotation, GimbalLockKeepsRotation) {
  const EulerAxes xyz{0, 1, 2};
  const Eigen::Vector3d e(30.0, 90.0, 20.0);
  const Eigen::Matrix3d m = EulerToMatrix(xyz, e);
  const Eigen::Vector3d back = MatrixToEuler(xyz, m, Eigen::Vector3d(0, 90, 20));
  EXPECT_LT((EulerToMatrix(xyz, back) - m).norm(), 1e-9);
  EXPECT_NEAR(back[2], 20.0, 1e-9);
}

TEST(Rotation, UnwrapRemovesFullTurns) {
  Eigen::VectorXd s(5);
  s << 170, 179, -179, -170, 175;
  UnwrapDegrees(s);
  EXPECT_DOUBLE_EQ(s[2], 181.0);
  EXPECT_DOUBLE_EQ(s[3], 190.0);
  EXPECT_DOUBLE_EQ(s[4], 175.0);
}

}  // namespace choros
