#include "core/synthesis/transitions.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/synthesis/channel_layout.h"

namespace choros {
namespace {

Eigen::Vector3d Log(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q);
  return aa.axis() * aa.angle();
}

Eigen::Quaterniond Exp(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

// The four frames around a cut, for one scalar or rotation quantity: u's last and next, v's
// previous and first. Gives the midpoint offset D and the velocity difference dV.
struct Disagreement {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
};

Disagreement ScalarDisagreement(double u_last, double u_next, double v_prev, double v_first) {
  Disagreement out;
  out.d[0] = 0.5 * (v_prev + v_first) - 0.5 * (u_last + u_next);
  out.dv[0] = (v_first - v_prev) - (u_next - u_last);
  return out;
}

Disagreement RotationDisagreement(const Eigen::Quaterniond& u_last, Eigen::Quaterniond u_next,
                                  Eigen::Quaterniond v_prev, Eigen::Quaterniond v_first) {
  if (u_last.dot(u_next) < 0.0) u_next.coeffs() *= -1.0;
  if (u_next.dot(v_prev) < 0.0) v_prev.coeffs() *= -1.0;
  if (v_prev.dot(v_first) < 0.0) v_first.coeffs() *= -1.0;
  const Eigen::Quaterniond mid_u = u_last.slerp(0.5, u_next);
  const Eigen::Quaterniond mid_v = v_prev.slerp(0.5, v_first);
  Disagreement out;
  out.d = Log(mid_v * mid_u.conjugate());
  out.dv = Log(v_first * v_prev.conjugate()) - Log(u_next * u_last.conjugate());
  return out;
}

// Offset at output frame f of a seam whose first incoming frame is `seam`.
Eigen::Vector3d OffsetAt(const Disagreement& g, int seam, int f, int half_width) {
  const bool outgoing = f < seam;
  const double s = std::abs((f + 0.5) - seam) / half_width;
  if (s >= 1.0) return Eigen::Vector3d::Zero();
  const double value = TransitionValueWeight(s), slope = TransitionSlopeWeight(s);
  return (outgoing ? 0.5 : -0.5) * value * g.d - 0.5 * half_width * slope * g.dv;
}

// Rotation of the root split into heading (degrees about up) and tilt.
struct HeadingTilt {
  double heading = 0.0;
  Eigen::Quaterniond tilt = Eigen::Quaterniond::Identity();
};

HeadingTilt SplitHeading(const Eigen::Matrix3d& r, int up) {
  HeadingTilt out;
  out.heading = Heading(r, up);
  out.tilt = Eigen::Quaterniond(AxisRotation(up, -out.heading) * r);
  return out;
}

}  // namespace

double TransitionValueWeight(double s) {
  if (s <= 0.0) return 1.0;
  if (s >= 1.0) return 0.0;
  return 1.0 - s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

double TransitionSlopeWeight(double s) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  return s - s * s * s * (6.0 - 8.0 * s + 3.0 * s * s);
}

Status TransitionSettings::Validate() const {
  if (!std::isfinite(max_half_width_s) || max_half_width_s < 0.0 ||
      !std::isfinite(min_half_width_s) || min_half_width_s < 0.0) {
    return MakeError("the transition length must be 0 seconds or more");
  }
  if (!std::isfinite(acceleration_budget) || acceleration_budget < 0.0 ||
      !std::isfinite(pose_acceleration_budget) || pose_acceleration_budget < 0.0) {
    return MakeError("the transition acceleration budget must be 0 or more");
  }
  if (up_axis < 0 || up_axis > 2) return MakeError("the up axis must be 0 (X), 1 (Y) or 2 (Z)");
  return Status::Ok();
}

namespace {

// The gap a transition has to absorb, root-relative: at the cut's midpoint (skeleton units) and in
// velocity (units per frame), of the largest joint and of the whole pose (norm over all joints).
struct PoseGaps {
  double joint = 0.0, joint_velocity = 0.0, pose = 0.0, pose_velocity = 0.0;
};

PoseGaps MeasureGaps(const Skeleton& skeleton, int root, const Eigen::RowVectorXd& u_last,
                     const Eigen::RowVectorXd& u_next, const Eigen::RowVectorXd& v_prev,
                     const Eigen::RowVectorXd& v_first) {
  WorldPose pose;
  const auto relative = [&](const Eigen::RowVectorXd& row) {
    ComputeWorldPose(skeleton, row, pose);
    return Eigen::Matrix3Xd(pose.positions.colwise() - pose.positions.col(root));
  };
  const Eigen::Matrix3Xd a = relative(u_last), b = relative(u_next);
  const Eigen::Matrix3Xd c = relative(v_prev), d = relative(v_first);
  const Eigen::Matrix3Xd gap = 0.5 * (c + d) - 0.5 * (a + b);
  const Eigen::Matrix3Xd velocity_gap = (d - c) - (b - a);
  return {gap.colwise().norm().maxCoeff(), velocity_gap.colwise().norm().maxCoeff(), gap.norm(),
          velocity_gap.norm()};
}

}  // namespace

Result<std::vector<int>> ApplySeamTransitions(Clip& clip, const std::vector<SeamFrames>& seams,
                                              const TransitionSettings& settings) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  const int up_axis = settings.up_axis;
  const int n = clip.frame_count();
  const int channels = clip.channel_count();
  for (size_t i = 0; i < seams.size(); ++i) {
    const SeamFrames& seam = seams[i];
    if (seam.frame <= 0 || seam.frame >= n || (i > 0 && seam.frame <= seams[i - 1].frame)) {
      return MakeError("seam " + std::to_string(i) + " at frame " + std::to_string(seam.frame) +
                       " is not inside the dance or not after the previous seam");
    }
    if (seam.outgoing_next.size() != channels || seam.incoming_previous.size() != channels) {
      return MakeError("seam " + std::to_string(i) + " has frames of the wrong channel count");
    }
  }
  const Skeleton& skeleton = clip.skeleton;
  const std::vector<JointRotations> layout = RotationLayout(skeleton);
  const int root_joint = MotionRootJoint(clip);
  Eigen::MatrixXd& values = clip.values;
  const double fps = clip.frame_rate_hz;
  const int longest = static_cast<int>(std::lround(settings.max_half_width_s * fps));
  const int shortest =
      std::min(longest, static_cast<int>(std::lround(settings.min_half_width_s * fps)));
  std::vector<int> widths(seams.size(), 0);
  for (size_t i = 0; i < seams.size(); ++i) {
    const SeamFrames& seam = seams[i];
    const int s = seam.frame;
    const Eigen::RowVectorXd u_last = values.row(s - 1), v_first = values.row(s);
    const Eigen::RowVectorXd& u_next = seam.outgoing_next;
    const Eigen::RowVectorXd& v_prev = seam.incoming_previous;
    const int before = s - (i > 0 ? seams[i - 1].frame : 0);
    const int after = (i + 1 < seams.size() ? seams[i + 1].frame : n) - s;
    int w = longest;
    if (settings.acceleration_budget > 0.0 || settings.pose_acceleration_budget > 0.0) {
      // Peak accelerations of the offsets' value and slope parts: 5.77 (D / 2) / T^2 and
      // 2.89 (dV / 2) / T, T the half width in seconds.
      const PoseGaps gaps = MeasureGaps(skeleton, root_joint, u_last, u_next, v_prev, v_first);
      const auto added = [&](double gap, double velocity_gap, double t) {
        return 2.89 * gap / (t * t) + 1.44 * velocity_gap * fps / t;
      };
      for (w = std::max(1, shortest); w < longest; ++w) {
        const double t = w / fps;
        const bool joint_ok =
            settings.acceleration_budget <= 0.0 ||
            added(gaps.joint, gaps.joint_velocity, t) <= settings.acceleration_budget;
        const bool pose_ok =
            settings.pose_acceleration_budget <= 0.0 ||
            added(gaps.pose, gaps.pose_velocity, t) <= settings.pose_acceleration_budget;
        if (joint_ok && pose_ok) break;
      }
    }
    w = std::max(0, std::min({w, before / 2, after / 2}));
    widths[i] = w;
    if (w < 1) continue;
    const int begin = s - w, end = s + w;
    // Original rows of the window: every joint is corrected from them, in any order.
    const Eigen::MatrixXd original = values.middleRows(begin, end - begin);
    for (size_t j = 0; j < skeleton.joints.size(); ++j) {
      const Joint& joint = skeleton.joints[j];
      if (joint.channels.empty()) continue;
      const JointRotations& rotations = layout[j];
      // Per-channel corrections: positions always, rotations unless a full Euler triple.
      for (size_t c = 0; c < joint.channels.size(); ++c) {
        const Channel channel = joint.channels[c];
        if (IsScale(channel) || (IsRotation(channel) && rotations.euler_triple)) continue;
        const int col = joint.first_channel + static_cast<int>(c);
        double ul = u_last[col], un = u_next[col], vp = v_prev[col], vf = v_first[col];
        if (IsRotation(channel)) {
          un = NearestAlias(un, ul);
          vp = NearestAlias(vp, un);
          vf = NearestAlias(vf, vp);
        }
        const Disagreement g = ScalarDisagreement(ul, un, vp, vf);
        for (int f = begin; f < end; ++f) values(f, col) += OffsetAt(g, s, f, w)[0];
      }
      if (!rotations.euler_triple) continue;
      const auto rotation_of = [&](const auto& row) { return JointLocalRotation(joint, row); };
      const Eigen::Matrix3d r_ul = rotation_of(u_last), r_un = rotation_of(u_next);
      const Eigen::Matrix3d r_vp = rotation_of(v_prev), r_vf = rotation_of(v_first);
      const bool root = static_cast<int>(j) == root_joint;
      Disagreement heading, rotation;
      if (root) {
        const HeadingTilt a = SplitHeading(r_ul, up_axis), b = SplitHeading(r_un, up_axis);
        const HeadingTilt c = SplitHeading(r_vp, up_axis), d = SplitHeading(r_vf, up_axis);
        const double hb = NearestAlias(b.heading, a.heading);
        const double hc = NearestAlias(c.heading, hb);
        const double hd = NearestAlias(d.heading, hc);
        heading = ScalarDisagreement(a.heading, hb, hc, hd);
        rotation = RotationDisagreement(a.tilt, b.tilt, c.tilt, d.tilt);
      } else {
        rotation = RotationDisagreement(Eigen::Quaterniond(r_ul), Eigen::Quaterniond(r_un),
                                        Eigen::Quaterniond(r_vp), Eigen::Quaterniond(r_vf));
      }
      Eigen::Vector3d near(values(std::max(0, begin - 1), rotations.columns[0]),
                           values(std::max(0, begin - 1), rotations.columns[1]),
                           values(std::max(0, begin - 1), rotations.columns[2]));
      for (int f = begin; f < end; ++f) {
        const Eigen::Matrix3d r = rotation_of(original.row(f - begin));
        Eigen::Matrix3d corrected;
        if (root) {
          const HeadingTilt split = SplitHeading(r, up_axis);
          const double h = split.heading + OffsetAt(heading, s, f, w)[0];
          corrected = AxisRotation(up_axis, h) *
                      (Exp(OffsetAt(rotation, s, f, w)) * split.tilt).toRotationMatrix();
        } else {
          corrected = (Exp(OffsetAt(rotation, s, f, w)) * Eigen::Quaterniond(r)).toRotationMatrix();
        }
        const Eigen::Vector3d own(original(f - begin, rotations.columns[0]),
                                  original(f - begin, rotations.columns[1]),
                                  original(f - begin, rotations.columns[2]));
        // Closest to the joint's own angles (continuous with the untouched frames around).
        const Eigen::Vector3d euler =
            MatrixToEuler(rotations.axes, corrected, f == begin ? own : near);
        for (int k = 0; k < 3; ++k) values(f, rotations.columns[k]) = euler[k];
        near = euler;
      }
    }
  }
  return widths;
}

}  // namespace choros
