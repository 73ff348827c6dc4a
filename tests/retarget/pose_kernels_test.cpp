// The retargeter's per-frame arithmetic against core/motion's general code and the C library:
// forward kinematics of every channel order, the Z X Y decomposition near and in gimbal lock, and
// the arc tangent and arc sine over their whole ranges.
#include "core/retarget/pose_kernels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"

namespace choros::retarget_internal {
namespace {

TEST(PoseKernels, Atan2MatchesTheLibrary) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(-30.0, 30.0);
  double worst = 0.0;
  for (int i = 0; i < 2000000; ++i) {
    const double y = unit(random) * std::pow(2.0, i % 2 == 0 ? 0.0 : exponent(random));
    const double x = unit(random) * std::pow(2.0, i % 3 == 0 ? 0.0 : exponent(random));
    worst = std::max(worst, std::abs(FastAtan2(y, x) - std::atan2(y, x)));
  }
  EXPECT_LE(worst, 2e-15);
  // The edges of the range reductions and of the quadrants, and the library's special cases.
  for (double r : {0.66, std::nextafter(0.66, 1.0), 2.41421356237309504880, 2.4142135623730954, 1.0,
                   1e-300, 1e300}) {
    for (double sy : {1.0, -1.0}) {
      for (double sx : {1.0, -1.0}) {
        EXPECT_NEAR(FastAtan2(sy * r, sx), std::atan2(sy * r, sx), 1e-15)
            << r << " " << sy << " " << sx;
      }
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (double y : {0.0, -0.0, 1.0, -1.0, inf, -inf}) {
    for (double x : {0.0, -0.0, 1.0, -1.0, inf, -inf}) {
      EXPECT_EQ(FastAtan2(y, x), std::atan2(y, x)) << y << " " << x;
      EXPECT_EQ(std::signbit(FastAtan2(y, x)), std::signbit(std::atan2(y, x))) << y << " " << x;
    }
  }
  EXPECT_TRUE(std::isnan(FastAtan2(std::nan(""), 1.0)));
}

TEST(PoseKernels, AsinMatchesTheLibrary) {
  std::mt19937_64 random(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 2000000; ++i) {
    // Half the samples crowd towards +-1, where asin is steepest.
    const double u = unit(random);
    const double x = i % 2 == 0 ? u : std::copysign(1.0 - std::pow(std::abs(u), 8.0) * 1e-3, u);
    worst = std::max(worst, std::abs(FastAsin(x) - std::asin(x)));
  }
  EXPECT_LE(worst, 2e-15);
  for (double x : {0.0, -0.0, 0.7, std::nextafter(0.7, 1.0), 1.0, -1.0}) {
    EXPECT_NEAR(FastAsin(x), std::asin(x), 1e-15) << x;
    EXPECT_EQ(std::signbit(FastAsin(x)), std::signbit(std::asin(x))) << x;
  }
  EXPECT_TRUE(std::isnan(FastAsin(1.5)));
}

TEST(PoseKernels, SinCosDegreesMatchesTheLibrary) {
  std::mt19937_64 random(15);
  std::uniform_real_distribution<double> angle(-3600.0, 3600.0);
  double worst = 0.0;
  for (int i = 0; i < 2000000; ++i) {
    const double degrees = i % 4 == 0 ? angle(random) * 1e-6 : angle(random);
    double s = 0.0, c = 0.0;
    SinCosDegrees(degrees, s, c);
    // The library's argument degrees * pi / 180 is itself rounded, by up to 2e-18 per degree.
    const double r = degrees * M_PI / 180.0;
    const double allowed = 2e-16 + 4e-18 * std::abs(degrees);
    worst =
        std::max(worst, std::max(std::abs(s - std::sin(r)), std::abs(c - std::cos(r))) / allowed);
  }
  EXPECT_LE(worst, 1.0);
  // Quarter turns are exact, and the reduction's boundaries are continuous.
  for (int k = -8; k <= 8; ++k) {
    double s = 0.0, c = 0.0;
    SinCosDegrees(90.0 * k, s, c);
    EXPECT_EQ(std::abs(s), (k % 2 == 0) ? 0.0 : 1.0) << k;
    EXPECT_EQ(std::abs(c), (k % 2 == 0) ? 1.0 : 0.0) << k;
    for (double edge : {-45.0, 45.0}) {
      const double d = 90.0 * k + edge;
      double s1 = 0.0, c1 = 0.0, s2 = 0.0, c2 = 0.0;
      SinCosDegrees(std::nextafter(d, -1e9), s1, c1);
      SinCosDegrees(std::nextafter(d, 1e9), s2, c2);
      EXPECT_NEAR(s1, std::sin(d * M_PI / 180.0), 4e-15) << d;  // one ulp of d is 2e-15 rad
      EXPECT_NEAR(s2, std::sin(d * M_PI / 180.0), 4e-15) << d;
      EXPECT_NEAR(c1, std::cos(d * M_PI / 180.0), 4e-15) << d;
      EXPECT_NEAR(c2, std::cos(d * M_PI / 180.0), 4e-15) << d;
    }
  }
  double s = 0.0, c = 0.0;
  SinCosDegrees(std::nan(""), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

TEST(PoseKernels, SinCosDegreesOfManyAnglesMatchesOneAtATime) {
  // Random angles, quarter turns, the halfway angles between them and their neighbours, huge
  // ones, infinities and NaN (the library's).
  std::mt19937_64 random(16);
  std::uniform_real_distribution<double> angle(-3600.0, 3600.0);
  std::vector<double> degrees;
  for (int i = 0; i < 200000; ++i)
    degrees.push_back(i % 4 == 0 ? angle(random) * 1e-6 : angle(random));
  for (int k = -8; k <= 8; ++k) {
    for (double d : {90.0 * k, 90.0 * k + 45.0}) {
      degrees.push_back(d);
      degrees.push_back(std::nextafter(d, -1e9));
      degrees.push_back(std::nextafter(d, 1e9));
    }
  }
  for (double d : {0.0, -0.0, 9.9e14, -9.9e14, 1e15, -3e17, std::numeric_limits<double>::infinity(),
                   std::nan("")}) {
    degrees.push_back(d);
  }
  const int count = static_cast<int>(degrees.size());
  std::vector<double> sines(degrees.size()), cosines(degrees.size());
  SinCosDegrees(degrees.data(), count, sines.data(), cosines.data());
  for (size_t i = 0; i < degrees.size(); ++i) {
    double s = 0.0, c = 0.0;
    SinCosDegrees(degrees[i], s, c);
    if (std::isnan(s)) {
      EXPECT_TRUE(std::isnan(sines[i]) && std::isnan(cosines[i])) << degrees[i];
      continue;
    }
    EXPECT_EQ(sines[i], s) << degrees[i];
    EXPECT_EQ(cosines[i], c) << degrees[i];
    EXPECT_EQ(std::signbit(sines[i]), std::signbit(s)) << degrees[i];
    EXPECT_EQ(std::signbit(cosines[i]), std::signbit(c)) << degrees[i];
  }
}

TEST(PoseKernels, EulerZxyMatchesMatrixToEuler) {
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> angle(-720.0, 720.0);
  const EulerAxes zxy = {2, 0, 1};
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    Eigen::Vector3d degrees(angle(random), angle(random), angle(random));
    if (i % 10 == 0)
      degrees[1] = (i % 20 == 0 ? 90.0 : -90.0) + (i % 30 == 0 ? 0.0 : 1e-5 * angle(random));
    const Eigen::Matrix3d parent =
        EulerToMatrix(zxy, Eigen::Vector3d(angle(random), angle(random), angle(random)));
    const Eigen::Matrix3d world = parent * EulerToMatrix(zxy, degrees);
    // The previous frame: near the answer or anywhere.
    const Eigen::Vector3d near = i % 2 == 0
                                     ? Eigen::Vector3d(degrees + Eigen::Vector3d::Constant(3.0))
                                     : Eigen::Vector3d(angle(random), angle(random), angle(random));
    const Eigen::Vector3d expected = MatrixToEuler(zxy, parent.transpose() * world, near);
    const Eigen::Vector3d local = LocalEulerZxy(parent, world, near);
    const Eigen::Vector3d root = EulerZxy(world, near);
    const Eigen::Vector3d root_expected = MatrixToEuler(zxy, world, near);
    // Away from gimbal lock the two agree to rounding; near it the arc sine of a sine close to 1
    // is steep, and in it both are one of its solutions, as exact as MatrixToEuler's.
    const double cos_beta = std::abs(std::cos(degrees[1] * M_PI / 180.0));
    const double tolerance = cos_beta < 1e-4 ? 1e-5 : 1e-9;
    worst = std::max(worst, (local - expected).cwiseAbs().maxCoeff() / (tolerance / 1e-9));
    EXPECT_LT((local - expected).cwiseAbs().maxCoeff(), tolerance) << i;
    EXPECT_LT((root - root_expected).cwiseAbs().maxCoeff(), tolerance) << i;
    EXPECT_LT((EulerToMatrix(zxy, local) - parent.transpose() * world).cwiseAbs().maxCoeff(),
              cos_beta > 1e-2 ? 1e-9 : 1e-5)
        << i;
  }
  std::printf(
      "largest difference from MatrixToEuler (scaled to 1e-9 away from gimbal lock): %.3g deg\n",
      worst);
}

TEST(PoseKernels, ManyEulerZxyMatchesOneAtATime) {
  // Batches of every size up to 9 (odd ones end with a single joint), of local and root
  // rotations: random ones, ones about single axes (elements exactly 0, where the arc tangent is
  // the library's), in and near gimbal lock, and previous frames near the answer or anywhere.
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> angle(-720.0, 720.0);
  const EulerAxes zxy = {2, 0, 1};
  std::vector<double> scratch;
  int compared = 0;
  for (int round = 0; round < 4000; ++round) {
    const size_t count = static_cast<size_t>(round % 10);
    std::vector<Eigen::Matrix3d> parents(count), worlds(count);
    std::vector<Eigen::Vector3d> nears(count), batch(count);
    std::vector<ZxyJob> jobs(count);
    for (size_t k = 0; k < count; ++k) {
      Eigen::Vector3d degrees(angle(random), angle(random), angle(random));
      const int kind = static_cast<int>((static_cast<size_t>(round) + k) % 5);
      if (kind == 1) degrees = Eigen::Vector3d(0.0, 0.0, degrees[2]);
      if (kind == 2) degrees = Eigen::Vector3d(degrees[0], 0.0, 0.0);
      if (kind == 3) degrees[1] = (k % 2 == 0 ? 90.0 : -90.0) + (round % 3 == 0 ? 0.0 : 1e-7);
      parents[k] = EulerToMatrix(zxy, Eigen::Vector3d(angle(random), angle(random), 0.0));
      worlds[k] = parents[k] * EulerToMatrix(zxy, degrees);
      nears[k] = k % 2 == 0 ? Eigen::Vector3d(degrees + Eigen::Vector3d::Constant(3.0))
                            : Eigen::Vector3d(angle(random), angle(random), angle(random));
      batch[k] = nears[k];
      const bool root = (static_cast<size_t>(round) + k) % 3 == 0;
      jobs[k] = {root ? nullptr : &parents[k], &worlds[k], &batch[k]};
    }
    ManyEulerZxy(jobs, scratch);
    for (size_t k = 0; k < count; ++k) {
      const Eigen::Vector3d one = jobs[k].parent == nullptr
                                      ? EulerZxy(worlds[k], nears[k])
                                      : LocalEulerZxy(parents[k], worlds[k], nears[k]);
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(batch[k][i], one[i]) << round << " " << k << " " << i;
        EXPECT_EQ(std::signbit(batch[k][i]), std::signbit(one[i])) << round << " " << k << " " << i;
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 18000);
}

TEST(PoseKernels, PoserMatchesComputeWorldPose) {
  // Every rotation order, position channels on the root and a child, a scale channel (the general
  // path), an End Site.
  Skeleton skeleton;
  const std::vector<std::vector<Channel>> orders = {
      {Channel::kXposition, Channel::kYposition, Channel::kZposition, Channel::kZrotation,
       Channel::kXrotation, Channel::kYrotation},
      {Channel::kXrotation, Channel::kYrotation, Channel::kZrotation},
      {Channel::kYrotation, Channel::kZrotation, Channel::kXrotation},
      {Channel::kZposition, Channel::kXposition, Channel::kYrotation, Channel::kXrotation,
       Channel::kZrotation},
      {Channel::kXrotation, Channel::kZrotation},
      {Channel::kZrotation, Channel::kXscale, Channel::kYrotation},
      {}};
  for (size_t j = 0; j < orders.size(); ++j) {
    Joint joint;
    joint.name = "j" + std::to_string(j);
    joint.parent = static_cast<int>(j) - 1;
    joint.offset =
        Eigen::Vector3d(1.0 + static_cast<double>(j), 2.0, -0.5 * static_cast<double>(j));
    joint.channels = orders[j];
    joint.end_site = orders[j].empty();
    skeleton.joints.push_back(joint);
  }
  skeleton.AssignChannelColumns();
  const SkeletonPoser poser(skeleton);
  ASSERT_EQ(poser.channel_count(), skeleton.channel_count());
  std::mt19937_64 random(14);
  std::uniform_real_distribution<double> value(-400.0, 400.0);
  Eigen::MatrixXd values(50, skeleton.channel_count());
  for (Eigen::Index i = 0; i < values.size(); ++i) values.data()[i] = value(random);
  WorldPose expected;
  std::vector<double> row;
  std::vector<Eigen::Matrix3d> rotations;
  Eigen::Matrix3Xd positions;
  for (int f = 0; f < values.rows(); ++f) {
    ComputeWorldPose(skeleton, values.row(f), expected);
    poser.GatherFrame(values, f, row);
    poser.Pose(row.data(), rotations, positions);
    ASSERT_EQ(rotations.size(), skeleton.joints.size());
    EXPECT_LT((positions - expected.positions).cwiseAbs().maxCoeff(), 1e-9) << f;
    for (size_t j = 0; j < rotations.size(); ++j) {
      EXPECT_LT((rotations[j] - expected.rotations[j]).cwiseAbs().maxCoeff(), 1e-12 * 400.0)
          << f << " " << j;
    }
  }
}

}  // namespace
}  // namespace choros::retarget_internal
