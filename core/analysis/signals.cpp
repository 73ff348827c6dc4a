#include "core/analysis/signals.h"

#include <cmath>
#include <string>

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
  return Status::Ok();
}

std::vector<int> SegmentationColumns(const Skeleton& skeleton) {
  std::vector<int> columns;
  for (const Joint& joint : skeleton.joints) {
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      if (IsRotation(joint.channels[c])) columns.push_back(joint.first_channel + static_cast<int>(c));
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
    const double ra = NearestAlias(a[t], pa), rb = NearestAlias(b[t], pb), rc = NearestAlias(c[t], pc);
    const double fa = NearestAlias(a[t] + 180.0, pa), fb = NearestAlias(180.0 - b[t], pb),
                 fc = NearestAlias(c[t] + 180.0, pc);
    const double raw_max =
        std::max({std::abs(ra - pa), std::abs(rb - pb), std::abs(rc - pc)});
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

Result<Eigen::MatrixXd> PrepareSegmentationSignal(const Clip& clip, const SignalSettings& settings) {
  if (Status s = clip.Validate(); !s) return s.error();
  if (Status s = settings.Validate(clip.channel_count()); !s) return s.error();
  const std::vector<int> columns = SegmentationColumns(clip.skeleton);
  if (columns.empty()) return MakeError("the clip has no rotation channels to segment");
  const Eigen::Index n = clip.values.rows();
  Eigen::MatrixXd signal(n, static_cast<Eigen::Index>(columns.size()));
  for (size_t i = 0; i < columns.size(); ++i) signal.col(static_cast<Eigen::Index>(i)) = clip.values.col(columns[i]);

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
      signal.col(static_cast<Eigen::Index>(i)) *= std::sqrt(settings.channel_weights[static_cast<size_t>(columns[i])]);
    }
  }
  return signal;
}

}  // namespace choros
