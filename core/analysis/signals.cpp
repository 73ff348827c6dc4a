#include "core/analysis/signals.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <string>

#include "core/analysis/periodicity.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"

namespace choros {

Status SignalSettings::Validate(int clip_channel_count) const {
  if (!channel_weights.empty() && static_cast<int>(channel_weights.size()) != clip_channel_count) {
    return MakeError("channel weights: expected " + std::to_string(clip_channel_count) +
                     " values (one per channel), got " + std::to_string(channel_weights.size()));
  }
  for (size_t i = 0; i < channel_weights.size(); ++i) {
    if (!std::isfinite(channel_weights[i]) || channel_weights[i] < 0.0) {
      return MakeError("channel weights: weight of channel " + std::to_string(i) +
                       " must be finite and >= 0");
    }
  }
  if (!std::isfinite(periodic_min_period_s) || !std::isfinite(periodic_max_period_s) ||
      periodic_min_period_s <= 0.0 || periodic_min_period_s >= periodic_max_period_s) {
    return MakeError(
        "periodicity band: the min period must be > 0 s and shorter than the max period");
  }
  if (up_axis < 0 || up_axis > 2) {
    return MakeError("up axis must be 0 (X), 1 (Y) or 2 (Z), got " + std::to_string(up_axis));
  }
  return Status::Ok();
}

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

int RotationChannelCount(const Joint& joint) {
  return static_cast<int>(std::count_if(joint.channels.begin(), joint.channels.end(), IsRotation));
}

// Local rotation of a joint from its rotation channels only (scale channels ignored).
Eigen::Quaterniond LocalRotation(const Joint& joint, const Clip& clip, Eigen::Index frame) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  for (size_t c = 0; c < joint.channels.size(); ++c) {
    if (!IsRotation(joint.channels[c])) continue;
    m = m * AxisRotation(ChannelAxis(joint.channels[c]),
                         clip.values(frame, joint.first_channel + static_cast<Eigen::Index>(c)));
  }
  return Eigen::Quaterniond(m);
}

// Removes the twist about `axis` (world) from q: q = twist * swing, returns swing. The twist is the
// normalised projection (w, (v . axis) axis); when it vanishes (a rotation by 180 degrees about a
// horizontal axis) the heading is undefined and q is returned unchanged.
Eigen::Quaterniond RemoveTwist(const Eigen::Quaterniond& q, int axis) {
  Eigen::Quaterniond twist(q.w(), 0.0, 0.0, 0.0);
  twist.coeffs()[axis] = q.coeffs()[axis];  // coeffs() is (x, y, z, w)
  const double norm = twist.norm();
  if (!(norm > 1e-9)) return q;
  twist.coeffs() /= norm;
  return twist.conjugate() * q;
}

// Chordal mean of unit quaternions (each aligned to the hemisphere of the first), refined by two
// Karcher (geodesic mean) steps.
Eigen::Quaterniond MeanRotation(const std::vector<Eigen::Quaterniond>& qs) {
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (const Eigen::Quaterniond& q : qs) {
    sum += q.coeffs().dot(qs.front().coeffs()) < 0.0 ? Eigen::Vector4d(-q.coeffs())
                                                     : Eigen::Vector4d(q.coeffs());
  }
  Eigen::Quaterniond mean = sum.norm() > 1e-12 ? Eigen::Quaterniond(sum / sum.norm()) : qs.front();
  for (int iteration = 0; iteration < 2; ++iteration) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    for (const Eigen::Quaterniond& q : qs) step += QuaternionLog(mean.conjugate() * q);
    step /= static_cast<double>(qs.size());
    const double angle = step.norm();
    if (!(angle > 1e-12)) break;
    mean = mean * Eigen::Quaterniond(Eigen::AngleAxisd(angle, step / angle));
    mean.normalize();
  }
  return mean;
}

// The log map branch v + 2 pi k v^ (k in -1, 0, 1) closest to `previous`: a rotation that passes
// through 180 degrees from the mean keeps a continuous series.
Eigen::Vector3d NearestLogBranch(const Eigen::Vector3d& v, const Eigen::Vector3d& previous) {
  const double angle = v.norm();
  if (!(angle > 1e-12)) return v;
  const Eigen::Vector3d unit = v / angle;
  Eigen::Vector3d best = v;
  for (int k : {-1, 1}) {
    const Eigen::Vector3d candidate = v + 2.0 * std::numbers::pi * k * unit;
    if ((candidate - previous).squaredNorm() < (best - previous).squaredNorm()) best = candidate;
  }
  return best;
}

Result<Eigen::MatrixXd> RotationLogSignal(const Clip& clip, const SignalSettings& settings) {
  const Skeleton& skeleton = clip.skeleton;
  const Eigen::Index n = clip.values.rows();
  const int columns = SignalColumnCount(skeleton, SignalRepresentation::kRotationLog);
  Eigen::MatrixXd signal(n, columns);
  const std::vector<int> body_roots = BodyRootJoints(clip);
  std::vector<Eigen::Quaterniond> series(static_cast<size_t>(n));
  Eigen::Index out = 0;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    if (RotationChannelCount(joint) == 0) continue;
    const bool body_root = std::find(body_roots.begin(), body_roots.end(), j) != body_roots.end();
    // A body root's ancestors are constant: their frame-0 world rotation is its parent frame.
    Eigen::Quaterniond parent = Eigen::Quaterniond::Identity();
    if (body_root) {
      for (int a = joint.parent; a >= 0; a = skeleton.joints[static_cast<size_t>(a)].parent) {
        parent = LocalRotation(skeleton.joints[static_cast<size_t>(a)], clip, 0) * parent;
      }
    }
    for (Eigen::Index t = 0; t < n; ++t) {
      Eigen::Quaterniond q = LocalRotation(joint, clip, t);
      if (body_root && settings.detrend_root_orientation)
        q = RemoveTwist(parent * q, settings.up_axis);
      series[static_cast<size_t>(t)] = q.normalized();
    }
    const Eigen::Quaterniond mean_inverse = MeanRotation(series).conjugate();
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (Eigen::Index t = 0; t < n; ++t) {
      const Eigen::Vector3d v =
          NearestLogBranch(QuaternionLog(mean_inverse * series[static_cast<size_t>(t)]), previous);
      signal.block<1, 3>(t, out) = (v * kRadToDeg).transpose();
      previous = v;
    }
    if (!settings.channel_weights.empty()) {
      double mean_weight = 0.0;
      Eigen::Vector3d weight = Eigen::Vector3d::Constant(-1.0);
      int rotations = 0;
      for (size_t c = 0; c < joint.channels.size(); ++c) {
        if (!IsRotation(joint.channels[c])) continue;
        const double w = settings.channel_weights[static_cast<size_t>(joint.first_channel) + c];
        weight[ChannelAxis(joint.channels[c])] = w;
        mean_weight += w;
        ++rotations;
      }
      mean_weight /= rotations;
      for (int a = 0; a < 3; ++a)
        signal.col(out + a) *= std::sqrt(weight[a] >= 0.0 ? weight[a] : mean_weight);
    }
    out += 3;
  }
  return signal;
}

}  // namespace

Eigen::Vector3d QuaternionLog(const Eigen::Quaterniond& q) {
  Eigen::Quaterniond u = q.normalized();
  if (u.w() < 0.0) u.coeffs() = -u.coeffs();
  const Eigen::Vector3d v = u.vec();
  const double s = v.norm();
  if (!(s > 1e-12)) return 2.0 * v;  // first order near the identity
  return (2.0 * std::atan2(s, u.w()) / s) * v;
}

int SignalColumnCount(const Skeleton& skeleton, SignalRepresentation representation) {
  if (representation == SignalRepresentation::kEulerAngles) {
    return static_cast<int>(SegmentationColumns(skeleton).size());
  }
  int count = 0;
  for (const Joint& joint : skeleton.joints) count += RotationChannelCount(joint) > 0 ? 3 : 0;
  return count;
}

std::vector<int> BodyRootJoints(const Clip& clip) {
  const Skeleton& skeleton = clip.skeleton;
  std::vector<int> roots;
  std::vector<bool> static_chain(static_cast<size_t>(skeleton.joint_count()), false);
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    const bool ancestors_static =
        joint.parent < 0 || static_chain[static_cast<size_t>(joint.parent)];
    bool varies = false;
    for (size_t c = 0; c < joint.channels.size() && !varies; ++c) {
      if (!IsRotation(joint.channels[c])) continue;
      const auto column = clip.values.col(joint.first_channel + static_cast<Eigen::Index>(c));
      varies = column.maxCoeff() - column.minCoeff() > 1e-9;
    }
    static_chain[static_cast<size_t>(j)] = ancestors_static && !varies;
    if (ancestors_static && varies) roots.push_back(j);
  }
  return roots;
}

Eigen::MatrixXd FootHeights(const Clip& clip, FootJoints feet, int up_axis, int decimation) {
  const int f = std::max(1, decimation);
  const int rows = clip.frame_count() / f;
  Eigen::MatrixXd heights = Eigen::MatrixXd::Zero(rows, 2);
  WorldPose pose;
  for (int r = 0; r < rows; ++r) {
    for (int k = 0; k < f; ++k) {
      ComputeWorldPose(clip.skeleton, clip.values.row(static_cast<Eigen::Index>(r) * f + k), pose);
      heights(r, 0) += pose.positions(up_axis, feet.left) / f;
      heights(r, 1) += pose.positions(up_axis, feet.right) / f;
    }
  }
  return heights;
}

MotionSpan FindMotionSpan(const Eigen::Ref<const Eigen::MatrixXd>& signal, double rate_hz,
                          double speed_fraction, double min_run_s) {
  const int n = static_cast<int>(signal.rows());
  const MotionSpan whole{0, n};
  if (n < 2 || !(speed_fraction > 0.0) || !(rate_hz > 0.0)) return whole;
  std::vector<double> speed(static_cast<size_t>(n));
  for (int t = 0; t + 1 < n; ++t)
    speed[static_cast<size_t>(t)] = (signal.row(t + 1) - signal.row(t)).norm();
  speed[static_cast<size_t>(n - 1)] = speed[static_cast<size_t>(n - 2)];
  // Centred moving mean over 0.5 s through a prefix sum.
  const int half = std::max(0, static_cast<int>(std::lround(0.25 * rate_hz)));
  std::vector<double> prefix(static_cast<size_t>(n + 1), 0.0);
  for (int t = 0; t < n; ++t)
    prefix[static_cast<size_t>(t + 1)] =
        prefix[static_cast<size_t>(t)] + speed[static_cast<size_t>(t)];
  std::vector<double> smooth(static_cast<size_t>(n));
  for (int t = 0; t < n; ++t) {
    const int lo = std::max(0, t - half), hi = std::min(n, t + half + 1);
    smooth[static_cast<size_t>(t)] =
        (prefix[static_cast<size_t>(hi)] - prefix[static_cast<size_t>(lo)]) / (hi - lo);
  }
  std::vector<double> sorted = smooth;
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  const double threshold = speed_fraction * sorted[static_cast<size_t>(n / 2)];
  if (!(threshold > 0.0) || !std::isfinite(threshold)) return whole;
  const int run = std::max(1, static_cast<int>(std::lround(min_run_s * rate_hz)));
  MotionSpan span{-1, -1};
  for (int t = 0, length = 0; t < n && span.begin < 0; ++t) {
    length = smooth[static_cast<size_t>(t)] >= threshold ? length + 1 : 0;
    if (length >= run) span.begin = t - run + 1;
  }
  for (int t = n - 1, length = 0; t >= 0 && span.end < 0; --t) {
    length = smooth[static_cast<size_t>(t)] >= threshold ? length + 1 : 0;
    if (length >= run) span.end = t + run;
  }
  if (span.begin < 0 || span.end <= span.begin) return whole;
  return span;
}

MotionSpan WithoutEndJumps(const Eigen::Ref<const Eigen::MatrixXd>& signal, double rate_hz) {
  const int n = static_cast<int>(signal.rows());
  MotionSpan span{0, n};
  if (n < 3 || !(rate_hz > 0.0)) return span;
  std::vector<double> speed(static_cast<size_t>(n - 1));
  for (int t = 0; t + 1 < n; ++t)
    speed[static_cast<size_t>(t)] = (signal.row(t + 1) - signal.row(t)).norm();
  std::vector<double> sorted = speed;
  std::nth_element(sorted.begin(), sorted.begin() + (n - 1) / 2, sorted.end());
  const double jump = 10.0 * sorted[static_cast<size_t>((n - 1) / 2)];
  if (!(jump > 0.0) || !std::isfinite(jump)) return span;
  const int reach = std::max(1, static_cast<int>(std::lround(0.25 * rate_hz)));
  for (int t = 0; t < std::min(reach, n - 2); ++t) {
    if (speed[static_cast<size_t>(t)] > jump) span.begin = t + 1;
  }
  for (int t = n - 2; t >= std::max(span.begin + 1, n - 1 - reach); --t) {
    if (speed[static_cast<size_t>(t)] > jump) span.end = t + 1;
  }
  return span;
}

std::vector<int> SegmentationColumns(const Skeleton& skeleton) {
  std::vector<int> columns;
  for (const Joint& joint : skeleton.joints) {
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      if (IsRotation(joint.channels[c]))
        columns.push_back(joint.first_channel + static_cast<int>(c));
    }
  }
  return columns;
}

int RepairEulerFlips(Eigen::Ref<Eigen::VectorXd> a, Eigen::Ref<Eigen::VectorXd> b,
                     Eigen::Ref<Eigen::VectorXd> c) {
  const Eigen::Index n = a.size();
  int flips = 0;
  bool flipped = false;  // branch of the previous repaired frame relative to the raw data
  for (Eigen::Index t = 1; t < n; ++t) {
    const double pa = a[t - 1], pb = b[t - 1], pc = c[t - 1];
    const double ra = NearestAlias(a[t], pa), rb = NearestAlias(b[t], pb),
                 rc = NearestAlias(c[t], pc);
    const double fa = NearestAlias(a[t] + 180.0, pa), fb = NearestAlias(180.0 - b[t], pb),
                 fc = NearestAlias(c[t] + 180.0, pc);
    const double raw_max = std::max({std::abs(ra - pa), std::abs(rb - pb), std::abs(rc - pc)});
    const double raw_sum = std::abs(ra - pa) + std::abs(rb - pb) + std::abs(rc - pc);
    const double flip_sum = std::abs(fa - pa) + std::abs(fb - pb) + std::abs(fc - pc);
    const bool use_flip = raw_max > 90.0 && flip_sum < raw_sum;
    if (use_flip) {
      a[t] = fa;
      b[t] = fb;
      c[t] = fc;
    } else {
      a[t] = ra;
      b[t] = rb;
      c[t] = rc;
    }
    // A frame is "flipped" when it uses the other branch than the raw data's; count changes.
    if (use_flip != flipped) ++flips;
    flipped = use_flip;
  }
  return flips;
}

namespace {

Result<Eigen::MatrixXd> EulerSignal(const Clip& clip, const SignalSettings& settings) {
  const std::vector<int> columns = SegmentationColumns(clip.skeleton);
  const Eigen::Index n = clip.values.rows();
  Eigen::MatrixXd signal(n, static_cast<Eigen::Index>(columns.size()));
  for (size_t i = 0; i < columns.size(); ++i)
    signal.col(static_cast<Eigen::Index>(i)) = clip.values.col(columns[i]);

  // Per joint: repair flips on a full Euler triple, otherwise unwrap each channel.
  Eigen::Index out = 0;
  for (int j = 0; j < clip.skeleton.joint_count(); ++j) {
    const Joint& joint = clip.skeleton.joints[static_cast<size_t>(j)];
    int rotations = 0;
    for (Channel ch : joint.channels) rotations += IsRotation(ch) ? 1 : 0;
    if (rotations == 0) continue;
    const std::vector<int> axes = clip.skeleton.RotationAxes(j);
    const bool distinct = rotations == 3 && axes.size() == 3 && axes[0] != axes[1] &&
                          axes[1] != axes[2] && axes[0] != axes[2];
    if (distinct) {
      RepairEulerFlips(signal.col(out), signal.col(out + 1), signal.col(out + 2));
    } else {
      for (int r = 0; r < rotations; ++r) UnwrapDegrees(signal.col(out + r));
    }
    if (j == 0 && settings.detrend_root_orientation && n >= 2) {
      // Least-squares line over t = 0..n-1 per root rotation channel.
      const double t_mean = 0.5 * static_cast<double>(n - 1);
      double t_var = 0.0;
      for (Eigen::Index t = 0; t < n; ++t) t_var += (t - t_mean) * (t - t_mean);
      for (int r = 0; r < rotations; ++r) {
        Eigen::Ref<Eigen::VectorXd> col = signal.col(out + r);
        const double mean = col.mean();
        double cov = 0.0;
        for (Eigen::Index t = 0; t < n; ++t) cov += (t - t_mean) * (col[t] - mean);
        const double slope = cov / t_var;
        for (Eigen::Index t = 0; t < n; ++t) col[t] -= mean + slope * (t - t_mean);
      }
    }
    out += rotations;
  }
  if (!settings.channel_weights.empty()) {
    for (size_t i = 0; i < columns.size(); ++i) {
      signal.col(static_cast<Eigen::Index>(i)) *=
          std::sqrt(settings.channel_weights[static_cast<size_t>(columns[i])]);
    }
  }
  return signal;
}

// Signal columns of each joint, in joint order: {first column, count} (count 0 without rotations).
std::vector<std::pair<int, int>> JointColumnBlocks(const Skeleton& skeleton,
                                                   SignalRepresentation representation) {
  std::vector<std::pair<int, int>> blocks;
  int column = 0;
  for (const Joint& joint : skeleton.joints) {
    const int rotations = RotationChannelCount(joint);
    const int count =
        rotations == 0 ? 0 : (representation == SignalRepresentation::kEulerAngles ? rotations : 3);
    blocks.emplace_back(column, count);
    column += count;
  }
  return blocks;
}

}  // namespace

std::vector<double> JointPeriodicity(const Clip& clip, const Eigen::MatrixXd& signal,
                                     const SignalSettings& settings) {
  // Scores are computed at about 30 fps (box-averaged), like the segmentation analyses the clip.
  const int factor = std::max(1, static_cast<int>(std::floor(clip.frame_rate_hz / 30.0 + 1e-6)));
  const double rate_hz = clip.frame_rate_hz / factor;
  const Eigen::Index rows = signal.rows() / factor;
  Eigen::MatrixXd reduced(rows, signal.cols());
  for (Eigen::Index r = 0; r < rows; ++r)
    reduced.row(r) = signal.middleRows(r * factor, factor).colwise().mean();
  reduced = internal::VelocityForPeriodicity(reduced, rate_hz);
  const int min_lag =
      std::max(1, static_cast<int>(std::ceil(settings.periodic_min_period_s * rate_hz)));
  const int max_lag =
      std::min(static_cast<int>(rows) / 2,
               static_cast<int>(std::floor(settings.periodic_max_period_s * rate_hz)));
  const int highpass = static_cast<int>(std::lround(settings.periodic_max_period_s * rate_hz));
  const std::vector<std::pair<int, int>> blocks =
      JointColumnBlocks(clip.skeleton, settings.representation);
  std::vector<double> scores(blocks.size(), 0.0);
  if (max_lag < min_lag + 1) return scores;
  for (size_t j = 0; j < blocks.size(); ++j) {
    if (blocks[j].second == 0) continue;
    const std::vector<double> r = internal::Autocorrelation(
        reduced.middleCols(blocks[j].first, blocks[j].second), max_lag + 1, highpass);
    double best = 0.0;
    for (int lag : internal::AutocorrelationPeaks(r, min_lag, max_lag))
      best = std::max(best, r[static_cast<size_t>(lag)]);
    scores[j] = std::clamp(best, 0.0, 1.0);
  }
  return scores;
}

Result<Eigen::MatrixXd> PrepareSegmentationSignal(const Clip& clip,
                                                  const SignalSettings& settings) {
  if (Status s = clip.Validate(); !s) return s.error();
  if (Status s = settings.Validate(clip.channel_count()); !s) return s.error();
  if (SegmentationColumns(clip.skeleton).empty())
    return MakeError("the clip has no rotation channels to segment");
  Result<Eigen::MatrixXd> signal = settings.representation == SignalRepresentation::kEulerAngles
                                       ? EulerSignal(clip, settings)
                                       : RotationLogSignal(clip, settings);
  if (!signal || !settings.periodicity_weights) return signal;
  const std::vector<double> scores = JointPeriodicity(clip, *signal, settings);
  const std::vector<std::pair<int, int>> blocks =
      JointColumnBlocks(clip.skeleton, settings.representation);
  // A clip too short for the band (every score 0) keeps its plain signal.
  if (*std::max_element(scores.begin(), scores.end()) <= 0.0) return signal;
  for (size_t j = 0; j < blocks.size(); ++j) {
    if (blocks[j].second > 0)
      signal->middleCols(blocks[j].first, blocks[j].second) *= 0.5 + 0.5 * scores[j];
  }
  return signal;
}

}  // namespace choros
