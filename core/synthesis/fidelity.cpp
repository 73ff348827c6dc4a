#include "core/synthesis/fidelity.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "core/motion/kinematics.h"
#include "core/motion/legs.h"
#include "core/synthesis/channel_layout.h"
#include "core/synthesis/metrics.h"

namespace choros {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

int FindHead(const Skeleton& skeleton) {
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    std::string name = joint.name;
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!joint.end_site && name.find("head") != std::string::npos) return j;
  }
  return skeleton.joint_count() - 1;
}

// Per-frame kinematic features of a clip.
struct Features {
  Eigen::MatrixXd relative;  // frames x 3J: root-relative, world axes
  Eigen::MatrixXd aligned;   // frames x 3J: root-relative, heading removed
  Eigen::MatrixXd ankles;    // frames x 6: world positions of both ankles
  Eigen::VectorXd lean_deg;
  Eigen::MatrixXd knee_deg;             // frames x 2: knee interior angle
  std::vector<double> vertical_extent;  // per frame: highest minus lowest joint (world, up axis)
};

Features Measure(const Clip& clip, int up, int root_joint, int head,
                 const std::array<LegChain, 2>& legs) {
  const int n = clip.frame_count(), joints = clip.skeleton.joint_count();
  Features out;
  out.relative.resize(n, 3 * joints);
  out.aligned.resize(n, 3 * joints);
  out.ankles = Eigen::MatrixXd::Zero(n, 6);
  out.lean_deg.resize(n);
  out.vertical_extent.resize(static_cast<size_t>(n));
  out.knee_deg = Eigen::MatrixXd::Zero(n, 2);
  WorldPose pose;
  for (int f = 0; f < n; ++f) {
    ComputeWorldPose(clip.skeleton, clip.values.row(f), pose);
    const Eigen::Vector3d root = pose.positions.col(root_joint);
    const Eigen::Matrix3d unturn = AxisRotation(up, -Heading(pose.rotations[root_joint], up));
    // Joints above the motion root (a static floor root) stay behind as the body travels.
    for (int j = 0; j < joints; ++j) {
      const Eigen::Vector3d r =
          j < root_joint ? Eigen::Vector3d::Zero() : Eigen::Vector3d(pose.positions.col(j) - root);
      out.relative.block<1, 3>(f, 3 * j) = r.transpose();
      out.aligned.block<1, 3>(f, 3 * j) = (unturn * r).transpose();
    }
    const Eigen::Vector3d spine = pose.positions.col(head) - root;
    out.vertical_extent[static_cast<size_t>(f)] =
        pose.positions.row(up).maxCoeff() - pose.positions.row(up).minCoeff();
    out.lean_deg[f] = spine.norm() > 0.0
                          ? std::acos(std::clamp(spine[up] / spine.norm(), -1.0, 1.0)) * kRadToDeg
                          : 0.0;
    for (int s = 0; s < 2; ++s) {
      const LegChain& leg = legs[static_cast<size_t>(s)];
      if (!leg.valid()) continue;
      out.ankles.block<1, 3>(f, 3 * s) = pose.positions.col(leg.ankle).transpose();
      const Eigen::Vector3d a = pose.positions.col(leg.hip) - pose.positions.col(leg.knee);
      const Eigen::Vector3d b = pose.positions.col(leg.ankle) - pose.positions.col(leg.knee);
      if (a.norm() > 0.0 && b.norm() > 0.0) {
        out.knee_deg(f, s) =
            std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)) * kRadToDeg;
      }
    }
  }
  return out;
}

// Largest per-joint norm of a 3J row.
double LargestJoint(const Eigen::Ref<const Eigen::RowVectorXd>& row) {
  double largest = 0.0;
  for (Eigen::Index j = 0; j + 2 < row.size(); j += 3) {
    largest = std::max(largest, row.segment<3>(j).norm());
  }
  return largest;
}

// Speed (frame f to f + 1) and acceleration (at f) series of the largest joint, per second.
void Derivatives(const Eigen::MatrixXd& relative, double fps, std::vector<double>& speed,
                 std::vector<double>& acceleration) {
  const Eigen::Index n = relative.rows();
  speed.assign(static_cast<size_t>(std::max<Eigen::Index>(0, n - 1)), 0.0);
  acceleration.assign(static_cast<size_t>(n), 0.0);
  for (Eigen::Index f = 0; f + 1 < n; ++f) {
    speed[static_cast<size_t>(f)] = LargestJoint(relative.row(f + 1) - relative.row(f)) * fps;
  }
  for (Eigen::Index f = 1; f + 1 < n; ++f) {
    acceleration[static_cast<size_t>(f)] =
        LargestJoint(relative.row(f + 1) - 2.0 * relative.row(f) + relative.row(f - 1)) * fps * fps;
  }
}

struct FloorStats {
  double sliding_sum = 0.0;
  long long on_floor = 0;
  long long counted = 0;
  void Add(double speed, bool on) {
    ++counted;
    if (!on) return;
    ++on_floor;
    sliding_sum += speed;
  }
  [[nodiscard]] double MeanSliding() const { return on_floor > 0 ? sliding_sum / on_floor : 0.0; }
  [[nodiscard]] double Share() const {
    return counted > 0 ? static_cast<double>(on_floor) / counted : 0.0;
  }
};

double Ratio(double a, double b) { return b > 0.0 ? a / b : 0.0; }

}  // namespace

int FidelityReport::WorstSeam() const {
  int worst = -1;
  double score = -1.0;
  for (size_t i = 0; i < seams.size(); ++i) {
    if (!seams[i].cut) continue;
    const double s = std::max(seams[i].pose_jump_ratio, seams[i].peak_acceleration_ratio);
    if (s > score) {
      score = s;
      worst = static_cast<int>(i);
    }
  }
  return worst;
}

FidelityReport MeasureFidelity(const std::vector<Clip>& takes,
                               const std::vector<SourceSpan>& entries, const Clip& dance,
                               const std::vector<int>& seams, const FidelitySettings& settings) {
  FidelityReport report;
  if (takes.empty() || entries.empty() || dance.frame_count() < 3) return report;
  const int up = settings.up_axis, h1 = (up + 1) % 3, h2 = (up + 2) % 3;
  const Skeleton& skeleton = dance.skeleton;
  const int head = FindHead(skeleton);
  const int root_joint = MotionRootJoint(takes.front());
  const std::array<LegChain, 2> legs = FindLegs(skeleton);
  const double fps = dance.frame_rate_hz;

  // The recording.
  std::vector<Features> sources;
  std::vector<double> speeds, accelerations, knee_speeds;
  std::array<std::vector<double>, 2> ankle_heights;
  for (const Clip& take : takes) {
    sources.push_back(Measure(take, up, root_joint, head, legs));
    std::vector<double> s, a;
    Derivatives(sources.back().relative, fps, s, a);
    sources.back().relative.resize(0, 0);  // only the dance's is read again
    speeds.insert(speeds.end(), s.begin(), s.end());
    accelerations.insert(accelerations.end(), a.begin() + 1, a.end() - 1);
    for (int k = 0; k < 2; ++k) {
      for (Eigen::Index f = 0; f < sources.back().ankles.rows(); ++f) {
        ankle_heights[static_cast<size_t>(k)].push_back(sources.back().ankles(f, 3 * k + up));
        if (f > 0) {
          knee_speeds.push_back(
              std::abs(sources.back().knee_deg(f, k) - sources.back().knee_deg(f - 1, k)) * fps);
        }
      }
    }
  }
  // As BodyHeight: the median vertical extent of the first take.
  const double body_height = Quantile(sources.front().vertical_extent, 0.5);
  const double band = settings.floor_band_fraction * body_height;
  std::array<double, 2> floor{0.0, 0.0};
  for (int k = 0; k < 2; ++k) floor[k] = Quantile(ankle_heights[static_cast<size_t>(k)], 0.01);
  // Feet on the floor over frames [begin, end) (end clamped to the last speed).
  const auto floor_stats = [&](const Eigen::MatrixXd& ankles, FloorStats& stats, Eigen::Index begin,
                               Eigen::Index end) {
    for (Eigen::Index f = begin; f < std::min(end, ankles.rows() - 1); ++f) {
      for (int k = 0; k < 2; ++k) {
        if (!legs[static_cast<size_t>(k)].valid()) continue;
        const double speed = std::hypot(ankles(f + 1, 3 * k + h1) - ankles(f, 3 * k + h1),
                                        ankles(f + 1, 3 * k + h2) - ankles(f, 3 * k + h2)) *
                             fps;
        stats.Add(speed, ankles(f, 3 * k + up) <= floor[static_cast<size_t>(k)] + band);
      }
    }
  };
  const double speed_p = Quantile(speeds, 0.995);
  const double acceleration_p = Quantile(accelerations, 0.995);
  const double knee_p = Quantile(knee_speeds, 0.995);

  // The dance.
  const Features out = Measure(dance, up, root_joint, head, legs);
  const int n = dance.frame_count();
  std::vector<double> out_speeds, out_accelerations;
  Derivatives(out.relative, fps, out_speeds, out_accelerations);
  const int near = static_cast<int>(std::lround(settings.near_seam_s * fps));
  const int far = static_cast<int>(std::lround(settings.far_from_seam_s * fps));
  // Whether the walk entry starting at output frame `seam` continues the previous one in the
  // recording (a recorded successor, not resampled): no cut there.
  const auto continues = [&](int seam) {
    auto it = std::lower_bound(entries.begin(), entries.end(), seam,
                               [](const SourceSpan& s, int f) { return s.output_begin < f; });
    if (it == entries.begin() || it == entries.end() || it->output_begin != seam) return false;
    return ContinuesRecording(*(it - 1), *it);
  };
  std::vector<int> distance(static_cast<size_t>(n), n);  // frames to the nearest cut
  for (int seam : seams) {
    if (continues(seam)) continue;
    for (int f = std::max(0, seam - far - 1); f < std::min(n, seam + far + 1); ++f) {
      const int d = f < seam ? seam - 1 - f : f - seam;
      distance[static_cast<size_t>(f)] = std::min(distance[static_cast<size_t>(f)], d);
    }
  }
  std::vector<double> moved, moved_far, lean;
  // The feet of the source frames the dance copies, frame for frame: the dance plays some
  // patterns more often than the take does, and none of its standing lead-in or tail.
  FloorStats source_floor;
  size_t span_index = 0;
  for (int f = 0; f < n; ++f) {
    while (span_index + 1 < entries.size() && entries[span_index + 1].output_begin <= f)
      ++span_index;
    const SourceSpan& span = entries[span_index];
    const Features& source = sources[static_cast<size_t>(span.take)];
    const int g = SourceFrameOf(span, f);
    const double m = LargestJoint(out.aligned.row(f) - source.aligned.row(g)) / body_height * 100.0;
    moved.push_back(m);
    if (distance[static_cast<size_t>(f)] > far) moved_far.push_back(m);
    lean.push_back(std::abs(out.lean_deg[f] - source.lean_deg[g]));
    if (f + 1 < n) floor_stats(source.ankles, source_floor, g, g + 1);
  }
  report.joints_moved_pct = Quantile(moved, 0.5);
  report.joints_moved_far_pct = Quantile(moved_far, 0.95);
  report.lean_change_deg = Quantile(lean, 0.5);
  report.lean_change_p95_deg = Quantile(lean, 0.95);
  FloorStats dance_floor;
  floor_stats(out.ankles, dance_floor, 0, n);
  report.foot_sliding_ratio = Ratio(dance_floor.MeanSliding(), source_floor.MeanSliding());
  report.planted_ratio = Ratio(dance_floor.Share(), source_floor.Share());

  std::vector<double> near_speeds, near_accelerations, near_knees;
  for (int f = 1; f + 1 < n; ++f) {
    if (distance[static_cast<size_t>(f)] > near) continue;
    near_speeds.push_back(out_speeds[static_cast<size_t>(f)]);
    near_accelerations.push_back(out_accelerations[static_cast<size_t>(f)]);
    for (int k = 0; k < 2; ++k) {
      near_knees.push_back(std::abs(out.knee_deg(f + 1, k) - out.knee_deg(f, k)) * fps);
    }
  }
  report.seam_speed_ratio = Ratio(Quantile(near_speeds, 0.995), speed_p);
  report.seam_acceleration_ratio = Ratio(Quantile(near_accelerations, 0.995), acceleration_p);
  report.knee_speed_ratio = Ratio(Quantile(near_knees, 0.995), knee_p);

  for (int seam : seams) {
    if (seam < 1 || seam >= n) continue;
    SeamQuality q;
    q.frame = seam;
    q.cut = !continues(seam);
    q.pose_jump_ratio = Ratio(out_speeds[static_cast<size_t>(seam - 1)], speed_p);
    const int begin = std::max(1, seam - near), end = std::min(n - 1, seam + near);
    for (int f = begin; f < end; ++f) {
      q.peak_acceleration_ratio =
          std::max(q.peak_acceleration_ratio,
                   Ratio(out_accelerations[static_cast<size_t>(f)], acceleration_p));
    }
    FloorStats local;
    floor_stats(out.ankles, local, begin, end);
    q.foot_sliding_ratio = Ratio(local.MeanSliding(), source_floor.MeanSliding());
    report.seams.push_back(q);
  }
  return report;
}

}  // namespace choros
