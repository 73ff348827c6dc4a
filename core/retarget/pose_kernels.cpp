#include "core/retarget/pose_kernels.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"

namespace choros::retarget_internal {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Cephes' sine and cosine of r in [-pi/4, pi/4] (plus a hair).
double SineNearZero(double r) {
  const double z = r * r;
  return r + r * z *
                 (((((1.58962301576546568060e-10 * z - 2.50507477628578072866e-8) * z +
                     2.75573136213857245213e-6) *
                        z -
                    1.98412698295895385996e-4) *
                       z +
                   8.33333333332211858878e-3) *
                      z -
                  1.66666666666666307295e-1);
}
double CosineNearZero(double r) {
  const double z = r * r;
  return 1.0 - 0.5 * z +
         z * z *
             (((((-1.13585365213876817300e-11 * z + 2.08757008419747316778e-9) * z -
                 2.75573141792967388112e-7) *
                    z +
                2.48015872888517045348e-5) *
                   z -
               1.38888888888730564116e-3) *
                  z +
              4.16666666666665929218e-2);
}

bool InRange(double degrees) { return std::abs(degrees) < 1e15; }

// The reduction and the quadrant's swap and signs as bit masks, with no branch and no conversion
// to an integer register, so that a loop of them vectorises: the nearest quarter turn k is rounded
// by adding and subtracting 1.5 * 2^52 (exact for the |k| < 2^51 of the angles in range), whose
// sum holds k mod 4 in its lowest bits; degrees - 90 k is then exact (Sterbenz) and within 45.
void SinCosInRange(double degrees, double& sine, double& cosine) {
  constexpr double kRound = 6755399441055744.0;
  const double shifted = degrees * (1.0 / 90.0) + kRound;
  const double k = shifted - kRound;
  const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted);
  const double r = (degrees - 90.0 * k) * kDegToRad;
  const std::uint64_t s = std::bit_cast<std::uint64_t>(SineNearZero(r));
  const std::uint64_t c = std::bit_cast<std::uint64_t>(CosineNearZero(r));
  const std::uint64_t swap = std::uint64_t{0} - (quadrant & 1);  // k odd: all ones
  sine = std::bit_cast<double>(((c & swap) | (s & ~swap)) ^ ((quadrant & 2) << 62));
  cosine = std::bit_cast<double>(((s & swap) | (c & ~swap)) ^ (((quadrant + 1) & 2) << 62));
}

}  // namespace

void SinCosDegrees(double degrees, double& sine, double& cosine) {
  if (InRange(degrees)) {
    SinCosInRange(degrees, sine, cosine);
  } else {
    const double r = degrees * kDegToRad;
    sine = std::sin(r);
    cosine = std::cos(r);
  }
}

void SinCosDegrees(const double* degrees, int count, double* sines, double* cosines) {
  for (int i = 0; i < count; ++i) SinCosInRange(degrees[i], sines[i], cosines[i]);
  for (int i = 0; i < count; ++i) {
    if (!InRange(degrees[i])) SinCosDegrees(degrees[i], sines[i], cosines[i]);
  }
}

namespace {

// m = m * AxisRotation(Axis, angle) from the angle's sine and cosine, touching only the two
// columns the rotation mixes: (I, K) turned from I towards K.
template <int Axis>
void TurnAbout(Eigen::Matrix3d& m, double s, double c) {
  constexpr int i = Axis == 0 ? 1 : (Axis == 1 ? 2 : 0);
  constexpr int k = Axis == 0 ? 2 : (Axis == 1 ? 0 : 1);
  const Eigen::Vector3d a = m.col(i);
  const Eigen::Vector3d b = m.col(k);
  m.col(i) = a * c + b * s;
  m.col(k) = b * c - a * s;
}

void TurnAbout(Eigen::Matrix3d& m, int axis, double s, double c) {
  if (axis == 0) {
    TurnAbout<0>(m, s, c);
  } else if (axis == 1) {
    TurnAbout<1>(m, s, c);
  } else {
    TurnAbout<2>(m, s, c);
  }
}

// atan(x) for x in [0, 0.66].
double AtanSeries(double x) {
  const double z = x * x;
  const double p = (((-8.750608600031904122785e-01 * z - 1.615753718733365076637e+01) * z -
                     7.500855792314704667340e+01) *
                        z -
                    1.228866684490136173410e+02) *
                       z -
                   6.485021904942025371773e+01;
  const double q = ((((z + 2.485846490142306297962e+01) * z + 1.650270098316988542046e+02) * z +
                     4.328810604912902668951e+02) *
                        z +
                    4.853903996359136964868e+02) *
                       z +
                   1.945506571482613964425e+02;
  return x * (z * p / q) + x;
}

// atan(x) for x >= 0, reduced to [0, 0.66] through atan(x) = pi/2 + atan(-1/x) above tan(3 pi/8)
// and pi/4 + atan((x - 1) / (x + 1)) between: one division whichever the range, and the range
// picks operands rather than code, so that unpredictable ranges cost no mispredictions (below 0.66
// the sum is atan(x / 1) + 0 + 0, exactly AtanSeries(x)).
double AtanPositive(double x) {
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // pi/2 - double(pi/2)
  constexpr double kTan3Pi8 = 2.41421356237309504880;
  const bool high = x > kTan3Pi8;
  const bool middle = !high && x > 0.66;
  const double numerator = high ? -1.0 : (middle ? x - 1.0 : x);
  const double denominator = high ? x : (middle ? x + 1.0 : 1.0);
  const double base = high ? std::numbers::pi / 2 : (middle ? std::numbers::pi / 4 : 0.0);
  const double more = high ? kMoreBits : (middle ? 0.5 * kMoreBits : 0.0);
  return base + AtanSeries(numerator / denominator) + more;
}

// NearestAlias without the division and rounding when the angle is already within 180 degrees
// (there round() gives 0, so the result is the same).
double Alias(double degrees, double reference) {
  const double difference = degrees - reference;
  return std::abs(difference) < 180.0 ? degrees : NearestAlias(degrees, reference);
}

// MatrixToEuler for axes (Z, X, Y) outside gimbal lock from its angles alpha = atan2(-r01, r11),
// beta = asin(r21) and gamma = atan2(-r20, r22) in radians: the solution nearest the previous
// frame's.
Eigen::Vector3d NearestZxy(double alpha, double beta, double gamma,
                           const Eigen::Vector3d& near_degrees) {
  Eigen::Vector3d first = Eigen::Vector3d(alpha, beta, gamma) * kRadToDeg;
  Eigen::Vector3d second(first[0] + 180.0, 180.0 - first[1], first[2] + 180.0);
  for (int i = 0; i < 3; ++i) first[i] = Alias(first[i], near_degrees[i]);
  // The second solution is a half turn away in the first and third angles: when the first is
  // within 90 of the previous frame in both (and within 90 sqrt(2) overall, with a margin for
  // rounding), the second lies farther (its squared distance exceeds 2 * 90^2), so it need not be
  // aliased and compared.
  const Eigen::Vector3d from_near = first - near_degrees;
  if (std::abs(from_near[0]) < 90.0 && std::abs(from_near[2]) < 90.0 &&
      from_near.squaredNorm() < 16000.0) {
    return first;
  }
  for (int i = 0; i < 3; ++i) second[i] = Alias(second[i], near_degrees[i]);
  return (first - near_degrees).squaredNorm() <= (second - near_degrees).squaredNorm() ? first
                                                                                       : second;
}

// Gimbal lock, where MatrixToEuler takes its general path.
bool InGimbalLock(double r21) { return std::abs(std::clamp(r21, -1.0, 1.0)) > 1.0 - 1e-12; }

// MatrixToEuler for axes (Z, X, Y) from the five elements it reads outside gimbal lock; `gimbal`
// true asks the caller for the general path.
Eigen::Vector3d ZxyFromElements(double r21, double r01, double r11, double r20, double r22,
                                const Eigen::Vector3d& near_degrees, bool& gimbal) {
  gimbal = InGimbalLock(r21);
  if (gimbal) return Eigen::Vector3d::Zero();
  return NearestZxy(FastAtan2(-r01, r11), FastAsin(std::clamp(r21, -1.0, 1.0)),
                    FastAtan2(-r20, r22), near_degrees);
}

constexpr EulerAxes kZxy = {2, 0, 1};

// Where FastAtan2 and FastAsin hand over to the library: zeros, infinities, NaN.
bool Atan2NeedsTheLibrary(double y, double x) {
  return !(std::isfinite(x) && std::isfinite(y)) || x == 0.0 || y == 0.0;
}
// atan2 where Atan2NeedsTheLibrary: on an axis (C's exact values: +-0 or +-pi on the x axis by the
// signs, +-pi/2 on the y axis), else the library's.
double Atan2Special(double y, double x) {
  if (std::isfinite(x) && std::isfinite(y)) {
    if (y == 0.0) return std::copysign(std::signbit(x) ? std::numbers::pi : 0.0, y);
    if (x == 0.0) return std::copysign(std::numbers::pi / 2, y);
  }
  return std::atan2(y, x);
}
bool AsinNeedsTheLibrary(double x) { return !(std::abs(x) <= 1.0) || x == 0.0; }

}  // namespace

double FastAtan2(double y, double x) {
  if (Atan2NeedsTheLibrary(y, x)) return Atan2Special(y, x);
  const double ratio = y / x;
  const double q = std::copysign(AtanPositive(std::abs(ratio)), ratio);  // no sign branch
  if (x > 0.0) return q;
  return q <= 0.0 ? q + std::numbers::pi : q - std::numbers::pi;
}

double FastAsin(double x) {
  if (AsinNeedsTheLibrary(x)) return std::asin(x);
  const double a = std::abs(x);
  const double c =
      std::sqrt((1.0 - a) * (1.0 + a));  // cos(asin(a)), without 1 - a * a's cancellation
  const double r = a > 0.7 ? std::numbers::pi / 2 - AtanPositive(c / a) : AtanPositive(a / c);
  return x < 0.0 ? -r : r;
}

namespace {

#if defined(__SSE2__)
// FastAtan2 and FastAsin two at a time: the same operations in the same order on both lanes (so
// the same values), each choice a mask.
using Pair = __m128d;
Pair Both(double v) { return _mm_set1_pd(v); }
Pair Choose(Pair mask, Pair yes, Pair no) {
  return _mm_or_pd(_mm_and_pd(mask, yes), _mm_andnot_pd(mask, no));
}
Pair Magnitude(Pair v) { return _mm_andnot_pd(Both(-0.0), v); }
Pair SignOf(Pair v) { return _mm_and_pd(Both(-0.0), v); }

Pair AtanSeries(Pair x) {
  const Pair z = _mm_mul_pd(x, x);
  Pair p = _mm_sub_pd(_mm_mul_pd(Both(-8.750608600031904122785e-01), z),
                      Both(1.615753718733365076637e+01));
  p = _mm_sub_pd(_mm_mul_pd(p, z), Both(7.500855792314704667340e+01));
  p = _mm_sub_pd(_mm_mul_pd(p, z), Both(1.228866684490136173410e+02));
  p = _mm_sub_pd(_mm_mul_pd(p, z), Both(6.485021904942025371773e+01));
  Pair q = _mm_add_pd(z, Both(2.485846490142306297962e+01));
  q = _mm_add_pd(_mm_mul_pd(q, z), Both(1.650270098316988542046e+02));
  q = _mm_add_pd(_mm_mul_pd(q, z), Both(4.328810604912902668951e+02));
  q = _mm_add_pd(_mm_mul_pd(q, z), Both(4.853903996359136964868e+02));
  q = _mm_add_pd(_mm_mul_pd(q, z), Both(1.945506571482613964425e+02));
  return _mm_add_pd(_mm_mul_pd(x, _mm_div_pd(_mm_mul_pd(z, p), q)), x);
}

Pair AtanPositive(Pair x) {
  constexpr double kMoreBits = 6.123233995736765886130e-17;
  const Pair high = _mm_cmpgt_pd(x, Both(2.41421356237309504880));
  const Pair middle = _mm_andnot_pd(high, _mm_cmpgt_pd(x, Both(0.66)));
  const Pair numerator = Choose(high, Both(-1.0), Choose(middle, _mm_sub_pd(x, Both(1.0)), x));
  const Pair denominator = Choose(high, x, Choose(middle, _mm_add_pd(x, Both(1.0)), Both(1.0)));
  const Pair base = Choose(high, Both(std::numbers::pi / 2),
                           Choose(middle, Both(std::numbers::pi / 4), Both(0.0)));
  const Pair more = Choose(high, Both(kMoreBits), Choose(middle, Both(0.5 * kMoreBits), Both(0.0)));
  return _mm_add_pd(_mm_add_pd(base, AtanSeries(_mm_div_pd(numerator, denominator))), more);
}

Pair Atan2(Pair y, Pair x) {
  const Pair ratio = _mm_div_pd(y, x);
  const Pair q = _mm_or_pd(AtanPositive(Magnitude(ratio)), SignOf(ratio));
  const Pair turned = Choose(_mm_cmple_pd(q, Both(0.0)), _mm_add_pd(q, Both(std::numbers::pi)),
                             _mm_sub_pd(q, Both(std::numbers::pi)));
  return Choose(_mm_cmpgt_pd(x, Both(0.0)), q, turned);
}

Pair Asin(Pair x) {
  const Pair a = Magnitude(x);
  const Pair c = _mm_sqrt_pd(_mm_mul_pd(_mm_sub_pd(Both(1.0), a), _mm_add_pd(Both(1.0), a)));
  const Pair steep = _mm_cmpgt_pd(a, Both(0.7));
  const Pair t = AtanPositive(_mm_div_pd(Choose(steep, c, a), Choose(steep, a, c)));
  return _mm_or_pd(Choose(steep, _mm_sub_pd(Both(std::numbers::pi / 2), t), t), SignOf(x));
}
#endif

#if defined(__SSE2__)
// The sign bit set in lanes beyond `limit` in magnitude or NaN (which compares false), or zero.
Pair ZeroOrBeyond(Pair v, double limit) {
  const Pair within = _mm_cmple_pd(Magnitude(v), Both(limit));
  return _mm_or_pd(_mm_cmpeq_pd(v, Both(0.0)), _mm_andnot_pd(within, Both(-0.0)));
}
#endif

// out[k] = FastAtan2(y[k], x[k]).
void ManyAtan2(const double* y, const double* x, int count, double* out) {
  int k = 0;
#if defined(__SSE2__)
  for (; k + 2 <= count; k += 2) {
    const Pair yy = _mm_loadu_pd(y + k);
    const Pair xx = _mm_loadu_pd(x + k);
    _mm_storeu_pd(out + k, Atan2(yy, xx));
    // The library's cases (zeros, infinities, NaN), rare, one at a time.
    constexpr double kLargest = std::numeric_limits<double>::max();
    if (_mm_movemask_pd(_mm_or_pd(ZeroOrBeyond(yy, kLargest), ZeroOrBeyond(xx, kLargest))) != 0) {
      for (int i = k; i < k + 2; ++i) {
        if (Atan2NeedsTheLibrary(y[i], x[i])) out[i] = Atan2Special(y[i], x[i]);
      }
    }
  }
#endif
  for (; k < count; ++k) out[k] = FastAtan2(y[k], x[k]);
}

// out[k] = FastAsin(x[k]).
void ManyAsin(const double* x, int count, double* out) {
  int k = 0;
#if defined(__SSE2__)
  for (; k + 2 <= count; k += 2) {
    const Pair xx = _mm_loadu_pd(x + k);
    _mm_storeu_pd(out + k, Asin(xx));
    // Zero or beyond [-1, 1] (NaN included): the library's.
    if (_mm_movemask_pd(ZeroOrBeyond(xx, 1.0)) != 0) {
      for (int i = k; i < k + 2; ++i) {
        if (AsinNeedsTheLibrary(x[i])) out[i] = std::asin(x[i]);
      }
    }
  }
#endif
  for (; k < count; ++k) out[k] = FastAsin(x[k]);
}

}  // namespace

void ManyEulerZxy(const std::vector<ZxyJob>& jobs, std::vector<double>& scratch) {
  const size_t n = jobs.size();
  scratch.resize(9 * n);
  double* r21 = scratch.data();
  double* minus_r01 = r21 + n;
  double* r11 = minus_r01 + n;
  double* minus_r20 = r11 + n;
  double* r22 = minus_r20 + n;
  double* sin_beta = r22 + n;
  double* alpha = sin_beta + n;
  double* beta = alpha + n;
  double* gamma = beta + n;
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Matrix3d& world = *jobs[k].world;
    if (jobs[k].parent != nullptr) {
      // Elements (i, c) of parent^T * world: column i of the parent against column c of the joint.
      const Eigen::Matrix3d& parent = *jobs[k].parent;
      r21[k] = parent.col(2).dot(world.col(1));
      minus_r01[k] = -parent.col(0).dot(world.col(1));
      r11[k] = parent.col(1).dot(world.col(1));
      minus_r20[k] = -parent.col(2).dot(world.col(0));
      r22[k] = parent.col(2).dot(world.col(2));
    } else {
      r21[k] = world(2, 1);
      minus_r01[k] = -world(0, 1);
      r11[k] = world(1, 1);
      minus_r20[k] = -world(2, 0);
      r22[k] = world(2, 2);
    }
    sin_beta[k] = std::clamp(r21[k], -1.0, 1.0);
  }
  const int count = static_cast<int>(n);
  ManyAtan2(minus_r01, r11, count, alpha);
  ManyAsin(sin_beta, count, beta);
  ManyAtan2(minus_r20, r22, count, gamma);
  for (size_t k = 0; k < n; ++k) {
    Eigen::Vector3d& euler = *jobs[k].euler;
    if (!InGimbalLock(r21[k])) {
      euler = NearestZxy(alpha[k], beta[k], gamma[k], euler);
    } else if (jobs[k].parent != nullptr) {
      euler =
          MatrixToEuler(kZxy, Eigen::Matrix3d(jobs[k].parent->transpose() * *jobs[k].world), euler);
    } else {
      euler = MatrixToEuler(kZxy, *jobs[k].world, euler);
    }
  }
}

SkeletonPoser::SkeletonPoser(const Skeleton& skeleton) : skeleton_(&skeleton) {
  channel_count_ = skeleton.channel_count();
  joints_.resize(skeleton.joints.size());
  for (size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    JointPlan& plan = joints_[j];
    plan.parent = joint.parent;
    plan.offset = joint.offset;
    for (size_t i = 0; i < joint.channels.size(); ++i) {
      const Channel c = joint.channels[i];
      const int column = joint.first_channel + static_cast<int>(i);
      if (IsPosition(c)) {
        plan.position_column[static_cast<size_t>(ChannelAxis(c))] = column;
      } else if (IsRotation(c) && plan.rotation_count < 3) {
        plan.rotation_axis[static_cast<size_t>(plan.rotation_count)] = ChannelAxis(c);
        plan.rotation_column[static_cast<size_t>(plan.rotation_count)] = column;
        ++plan.rotation_count;
      } else {
        plan.general = true;  // a scale channel, or a fourth rotation
      }
    }
  }
}

void SkeletonPoser::GatherFrame(const Eigen::MatrixXd& values, int f,
                                std::vector<double>& frame) const {
  frame.resize(static_cast<size_t>(channel_count_));
  const double* column = values.data() + f;
  const Eigen::Index rows = values.rows();
  for (int c = 0; c < channel_count_; ++c, column += rows) frame[static_cast<size_t>(c)] = *column;
}

void SkeletonPoser::Pose(const double* frame, std::vector<Eigen::Matrix3d>& rotations,
                         Eigen::Matrix3Xd& positions) const {
  const size_t n = joints_.size();
  sines_.resize(static_cast<size_t>(channel_count_));
  cosines_.resize(static_cast<size_t>(channel_count_));
  SinCosDegrees(frame, channel_count_, sines_.data(), cosines_.data());
  rotations.resize(n);
  positions.resize(3, static_cast<Eigen::Index>(n));
  for (size_t j = 0; j < n; ++j) {
    const JointPlan& plan = joints_[j];
    Eigen::Vector3d t = plan.offset;
    for (int a = 0; a < 3; ++a) {
      if (plan.position_column[static_cast<size_t>(a)] >= 0)
        t[a] = frame[plan.position_column[static_cast<size_t>(a)]];
    }
    const Eigen::Index jj = static_cast<Eigen::Index>(j);
    Eigen::Matrix3d& world = rotations[j];
    if (plan.parent < 0) {
      world.setIdentity();
      positions.col(jj) = t;
    } else {
      const size_t p = static_cast<size_t>(plan.parent);
      world = rotations[p];
      positions.col(jj) = positions.col(static_cast<Eigen::Index>(p)) + rotations[p] * t;
    }
    if (plan.general) {
      const Eigen::Map<const Eigen::RowVectorXd> row(frame, channel_count_);
      world = world * JointLocalRotation(skeleton_->joints[j], row);
      continue;
    }
    for (int r = 0; r < plan.rotation_count; ++r) {
      const size_t column = static_cast<size_t>(plan.rotation_column[static_cast<size_t>(r)]);
      TurnAbout(world, plan.rotation_axis[static_cast<size_t>(r)], sines_[column],
                cosines_[column]);
    }
  }
}

Eigen::Vector3d LocalEulerZxy(const Eigen::Matrix3d& parent, const Eigen::Matrix3d& world,
                              const Eigen::Vector3d& near_degrees) {
  // Elements (i, k) of parent^T * world: column i of the parent against column k of the joint.
  auto element = [&](int i, int k) { return parent.col(i).dot(world.col(k)); };
  bool gimbal = false;
  const Eigen::Vector3d euler = ZxyFromElements(element(2, 1), element(0, 1), element(1, 1),
                                                element(2, 0), element(2, 2), near_degrees, gimbal);
  if (!gimbal) return euler;
  return MatrixToEuler(kZxy, Eigen::Matrix3d(parent.transpose() * world), near_degrees);
}

Eigen::Vector3d EulerZxy(const Eigen::Matrix3d& r, const Eigen::Vector3d& near_degrees) {
  bool gimbal = false;
  const Eigen::Vector3d euler =
      ZxyFromElements(r(2, 1), r(0, 1), r(1, 1), r(2, 0), r(2, 2), near_degrees, gimbal);
  return gimbal ? MatrixToEuler(kZxy, r, near_degrees) : euler;
}

}  // namespace choros::retarget_internal
