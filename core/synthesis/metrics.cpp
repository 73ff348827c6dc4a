#include "core/synthesis/metrics.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/motion/kinematics.h"

namespace choros {
namespace {

Eigen::VectorXd RootRelative(const Clip& clip, int frame, WorldPose& pose) {
  ComputeWorldPose(clip.skeleton, clip.values.row(frame), pose);
  const Eigen::Matrix3Xd relative = pose.positions.colwise() - pose.positions.col(0);
  return Eigen::Map<const Eigen::VectorXd>(relative.data(), relative.size());
}

}  // namespace

std::vector<double> PoseSpeeds(const Clip& clip) {
  std::vector<double> speeds;
  if (clip.frame_count() < 2) return speeds;
  speeds.reserve(static_cast<size_t>(clip.frame_count() - 1));
  WorldPose pose;
  Eigen::VectorXd previous = RootRelative(clip, 0, pose);
  for (int f = 1; f < clip.frame_count(); ++f) {
    Eigen::VectorXd current = RootRelative(clip, f, pose);
    speeds.push_back((current - previous).norm());
    previous = std::move(current);
  }
  return speeds;
}

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const size_t rank = std::min(
      values.size() - 1,
      static_cast<size_t>(std::ceil(q * static_cast<double>(values.size()))) - (q > 0.0 ? 1 : 0));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank),
                   values.end());
  return values[rank];
}

DanceMetrics ComputeMetrics(const PatternSet& patterns, const std::vector<bool>& excluded,
                            const std::vector<int>& walk, const Clip& output,
                            const std::vector<int>& seams, double filter_rms_deg) {
  DanceMetrics metrics;
  metrics.filter_rms_deg = filter_rms_deg;
  int active = 0;
  for (int u = 0; u < patterns.size(); ++u) {
    active += (u < static_cast<int>(excluded.size()) && excluded[u]) ? 0 : 1;
  }
  const std::set<int> used(walk.begin(), walk.end());
  metrics.coverage = active > 0 ? static_cast<double>(used.size()) / active : 0.0;
  if (walk.size() > 1) {
    int novel = 0;
    for (size_t i = 1; i < walk.size(); ++i)
      novel += patterns.IsRecordedSuccessor(walk[i - 1], walk[i]) ? 0 : 1;
    metrics.novelty = static_cast<double>(novel) / static_cast<double>(walk.size() - 1);
  }
  std::vector<double> source_speeds;
  for (const Clip& take : patterns.takes) {
    const std::vector<double> s = PoseSpeeds(take);
    source_speeds.insert(source_speeds.end(), s.begin(), s.end());
  }
  const double reference = Quantile(std::move(source_speeds), 0.99);
  if (reference > 0.0) {
    WorldPose pose;
    for (int seam : seams) {
      if (seam < 1 || seam >= output.frame_count()) continue;
      const double jump =
          (RootRelative(output, seam, pose) - RootRelative(output, seam - 1, pose)).norm();
      metrics.seam_smoothness = std::max(metrics.seam_smoothness, jump / reference);
    }
  }
  return metrics;
}

}  // namespace choros
