#include "core/synthesis/foot_lock.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/synthesis/channel_layout.h"

namespace choros {
namespace {

// The walk entry an output frame belongs to (entries sorted by output_begin).
const SourceSpan& SpanOf(const std::vector<SourceSpan>& entries, int frame) {
  auto it = std::upper_bound(entries.begin(), entries.end(), frame,
                             [](int f, const SourceSpan& s) { return f < s.output_begin; });
  return it == entries.begin() ? entries.front() : *(it - 1);
}

// Share of a leg's length beyond which the hips are carried towards a held foot (a knee at about
// 174 degrees): closer to full extension the knee angle turns too fast with the distance.
constexpr double kCarryReach = 0.998;

double SmoothStep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// The joints from the root down to `joint`, in that order.
std::vector<int> ChainTo(const Skeleton& skeleton, int joint) {
  std::vector<int> chain;
  for (int j = joint; j >= 0; j = skeleton.joints[static_cast<size_t>(j)].parent)
    chain.push_back(j);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// Forward kinematics of the joints of `chain` only (ChainTo); the other entries of `pose` are
// left as they were. A leg is a handful of joints of a whole skeleton.
void ChainPose(const Skeleton& skeleton, const std::vector<int>& chain, const FrameRef& frame,
               WorldPose& pose) {
  const size_t n = skeleton.joints.size();
  if (pose.rotations.size() != n) pose.rotations.assign(n, Eigen::Matrix3d::Identity());
  if (pose.positions.cols() != static_cast<Eigen::Index>(n)) {
    pose.positions = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(n));
  }
  for (int j : chain) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    const Eigen::Matrix3d local_r = JointLocalRotation(joint, frame);
    const Eigen::Vector3d local_t = JointLocalTranslation(joint, frame);
    if (joint.parent < 0) {
      pose.rotations[static_cast<size_t>(j)] = local_r;
      pose.positions.col(j) = local_t;
    } else {
      const size_t parent = static_cast<size_t>(joint.parent);
      pose.rotations[static_cast<size_t>(j)] = pose.rotations[parent] * local_r;
      pose.positions.col(j) = pose.positions.col(joint.parent) + pose.rotations[parent] * local_t;
    }
  }
}

void WriteEuler(Eigen::MatrixXd& values, int frame, const JointRotations& joint,
                const Eigen::Matrix3d& local) {
  const Eigen::Vector3d near(values(frame, joint.columns[0]), values(frame, joint.columns[1]),
                             values(frame, joint.columns[2]));
  const Eigen::Vector3d euler = MatrixToEuler(joint.axes, local, near);
  for (int k = 0; k < 3; ++k) values(frame, joint.columns[k]) = euler[k];
}

}  // namespace

Status FootLockSettings::Validate() const {
  if (up_axis < 0 || up_axis > 2) return MakeError("the up axis must be 0 (X), 1 (Y) or 2 (Z)");
  if (!std::isfinite(ramp_s) || ramp_s < 0.0) {
    return MakeError("the foot lock ramp must be 0 seconds or more");
  }
  return Status::Ok();
}

std::vector<std::uint8_t> DanceContacts(const std::vector<SourceSpan>& entries,
                                        const std::vector<FootContacts>& contacts, int foot,
                                        int frame_count) {
  std::vector<std::uint8_t> planted;
  for (const FootContacts& c : contacts) {
    if (!c.found(foot)) return planted;
  }
  if (entries.empty()) return planted;
  planted.assign(static_cast<size_t>(frame_count), 0);
  for (const SourceSpan& span : entries) {
    const std::vector<std::uint8_t>& source =
        contacts[static_cast<size_t>(span.take)].planted[static_cast<size_t>(foot)];
    const int end = std::min(frame_count, span.output_begin + span.output_frames);
    for (int f = span.output_begin; f < end; ++f) {
      planted[static_cast<size_t>(f)] = source[static_cast<size_t>(SourceFrameOf(span, f))];
    }
  }
  return planted;
}

TwoBoneSolution SolveTwoBone(const Eigen::Vector3d& hip, const Eigen::Vector3d& knee,
                             const Eigen::Vector3d& ankle, const Eigen::Vector3d& target,
                             const Eigen::Vector3d& knee_axis) {
  TwoBoneSolution out;
  const Eigen::Vector3d thigh = knee - hip, shin = ankle - knee;
  const double a = thigh.norm(), b = shin.norm();
  if (a < 1e-9 || b < 1e-9) return out;
  const double wanted = (target - hip).norm();
  const double longest = (a + b) * (1.0 - 1e-4), shortest = std::abs(a - b) * (1.0 + 1e-4) + 1e-9;
  out.reached = wanted <= longest && wanted >= shortest;
  const double c = std::clamp(wanted, shortest, longest);
  // The bend plane: the knee's axis made perpendicular to the thigh (the current plane when the
  // axis is degenerate). Bending is measured about it, so a nearly straight knee never flips to
  // bend backwards.
  const Eigen::Vector3d along = thigh / a;
  Eigen::Vector3d normal = knee_axis - knee_axis.dot(along) * along;
  if (normal.norm() < 1e-6) normal = thigh.cross(shin);
  if (normal.norm() < 1e-12) return out;
  normal.normalize();
  const Eigen::Vector3d shin_dir = shin / b;
  const double bend = std::atan2(along.cross(shin_dir).dot(normal), along.dot(shin_dir));
  const double interior = std::acos(std::clamp((a * a + b * b - c * c) / (2.0 * a * b), -1.0, 1.0));
  out.knee_delta = Eigen::AngleAxisd((M_PI - interior) - bend, normal).toRotationMatrix();
  const Eigen::Vector3d reach = thigh + out.knee_delta * shin;
  const Eigen::Vector3d to_target = target - hip;
  if (to_target.norm() > 1e-12 && reach.norm() > 1e-12) {
    out.hip_delta = Eigen::Quaterniond::FromTwoVectors(reach, to_target).toRotationMatrix();
  }
  return out;
}

Result<FootLockReport> LockFeet(Clip& clip, const std::vector<SourceSpan>& entries,
                                const std::vector<Clip>& takes,
                                const std::vector<FootContacts>& contacts,
                                const std::vector<std::uint8_t>& changed,
                                const FootLockSettings& settings,
                                const std::array<Eigen::Vector3d, 2>& knee_axis) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  const int n = clip.frame_count();
  if (static_cast<int>(changed.size()) != n) {
    return MakeError("the changed-frame mask must have one entry per frame");
  }
  if (contacts.size() != takes.size()) return MakeError("foot contacts are needed for every take");
  FootLockReport report;
  if (entries.empty() || contacts.empty()) return report;
  const Skeleton& skeleton = clip.skeleton;
  const std::vector<JointRotations> layout = RotationLayout(skeleton);
  const int up = settings.up_axis;
  const int ramp = static_cast<int>(std::lround(settings.ramp_s * clip.frame_rate_hz));
  WorldPose pose;
  struct Lock {
    int frame = 0;
    int foot = 0;
    Eigen::Vector3d target;
    double weight = 0.0;
  };
  std::vector<Lock> locks;
  // Per foot and frame, the summed lock weights of the runs reaching it, and their weighted
  // corrections: inside a run the foot goes to the hold (weighted holds, and the weight of the
  // run frames to subtract the foot's own position later); on a ramp outside the run the foot
  // keeps its own motion and takes on the run's correction at its nearest frame, so a swinging
  // foot is not dragged to the floor spot before it lands. Where the ramps of two runs overlap
  // the correction moves smoothly from one to the other.
  std::array<std::vector<double>, 2> weight_sum, inside_weight;
  std::array<std::vector<Eigen::Vector3d>, 2> hold_sum, offset_sum;
  std::array<LegChain, 2> legs;
  std::array<std::vector<int>, 2> chains;  // root to ankle, per foot
  for (int foot = 0; foot < 2; ++foot) {
    const LegChain leg = contacts.front().legs[static_cast<size_t>(foot)];
    if (!leg.valid()) continue;
    if (!layout[leg.hip].euler_triple || !layout[leg.knee].euler_triple ||
        !layout[leg.ankle].euler_triple) {
      continue;
    }
    const std::vector<std::uint8_t> planted = DanceContacts(entries, contacts, foot, n);
    if (planted.empty()) continue;
    legs[static_cast<size_t>(foot)] = leg;
    chains[static_cast<size_t>(foot)] = ChainTo(skeleton, leg.ankle);
    weight_sum[static_cast<size_t>(foot)].assign(static_cast<size_t>(n), 0.0);
    inside_weight[static_cast<size_t>(foot)].assign(static_cast<size_t>(n), 0.0);
    hold_sum[static_cast<size_t>(foot)].assign(static_cast<size_t>(n), Eigen::Vector3d::Zero());
    offset_sum[static_cast<size_t>(foot)].assign(static_cast<size_t>(n), Eigen::Vector3d::Zero());
    for (int a = 0; a < n;) {
      if (!planted[static_cast<size_t>(a)]) {
        ++a;
        continue;
      }
      int b = a;
      while (b < n && planted[static_cast<size_t>(b)]) ++b;
      bool touched = false, any_unchanged = false;
      for (int f = a; f < b; ++f) {
        touched = touched || changed[static_cast<size_t>(f)];
        any_unchanged = any_unchanged || !changed[static_cast<size_t>(f)];
      }
      if (!touched) {
        a = b;
        continue;
      }
      // The correction is taken on while the foot is still in the air: the frames just before
      // the run (after it) where the foot is already (still) on the floor get all of it, so it
      // does not slide there.
      const auto on_floor = [&](int f) {
        const SourceSpan& span = SpanOf(entries, f);
        const FootContacts& c = contacts[static_cast<size_t>(span.take)];
        return c.heights[static_cast<size_t>(foot)][static_cast<size_t>(SourceFrameOf(span, f))] <=
               c.floor_height[static_cast<size_t>(foot)] + c.floor_band;
      };
      int landed = a, lifted = b;
      while (landed > std::max(0, a - ramp) && on_floor(landed - 1)) --landed;
      while (lifted < std::min(n, b + ramp) && on_floor(lifted)) ++lifted;
      const int begin = std::max(0, landed - ramp), end = std::min(n, lifted + ramp);
      // Lock weight inside the run: 1 on changed frames, fading over the ramp into the unchanged
      // ones (far from a change the run stays the recording).
      std::vector<int> to_change(static_cast<size_t>(b - a), n);
      for (int f = a, last = -n; f < b; ++f) {
        if (changed[static_cast<size_t>(f)]) last = f;
        to_change[static_cast<size_t>(f - a)] = f - last;
      }
      for (int f = b - 1, next = 2 * n; f >= a; --f) {
        if (changed[static_cast<size_t>(f)]) next = f;
        int& d = to_change[static_cast<size_t>(f - a)];
        d = std::min(d, next - f);
      }
      const auto run_weight = [&](int f) {
        return SmoothStep(1.0 -
                          static_cast<double>(to_change[static_cast<size_t>(f - a)]) / (ramp + 1));
      };
      // Where the foot is held: horizontally the mean of the unchanged frames next to the changes
      // (else of the whole run), vertically the mean height the source frames give the planted
      // foot (the source is discontinuous at a seam; the hold must not be).
      Eigen::Vector3d hold = Eigen::Vector3d::Zero();
      int counted = 0;
      double height = 0.0;
      for (int f = a; f < b; ++f) {
        const SourceSpan& span = SpanOf(entries, f);
        height +=
            contacts[static_cast<size_t>(span.take)]
                .heights[static_cast<size_t>(foot)][static_cast<size_t>(SourceFrameOf(span, f))] /
            (b - a);
        const int d = to_change[static_cast<size_t>(f - a)];
        if (any_unchanged && (d == 0 || d > ramp)) continue;
        ChainPose(skeleton, chains[static_cast<size_t>(foot)], clip.values.row(f), pose);
        hold += pose.positions.col(leg.ankle);
        ++counted;
      }
      hold /= std::max(1, counted);
      hold[up] = height;
      const auto ankle_at = [&](int f) {
        ChainPose(skeleton, chains[static_cast<size_t>(foot)], clip.values.row(f), pose);
        return Eigen::Vector3d(pose.positions.col(leg.ankle));
      };
      const Eigen::Vector3d landing = hold - ankle_at(a), lifting = hold - ankle_at(b - 1);
      for (int f = begin; f < end; ++f) {
        const size_t i = static_cast<size_t>(f);
        double w = 0.0;
        if (f < a) {
          w = run_weight(a) *
              SmoothStep(1.0 - static_cast<double>(std::max(0, landed - f)) / (ramp + 1));
          offset_sum[static_cast<size_t>(foot)][i] += w * landing;
        } else if (f >= b) {
          w = run_weight(b - 1) *
              SmoothStep(1.0 - static_cast<double>(std::max(0, f - lifted + 1)) / (ramp + 1));
          offset_sum[static_cast<size_t>(foot)][i] += w * lifting;
        } else {
          w = run_weight(f);
          hold_sum[static_cast<size_t>(foot)][i] += w * hold;
          inside_weight[static_cast<size_t>(foot)][i] += w;
        }
        weight_sum[static_cast<size_t>(foot)][i] += w;
      }
      ++report.locked_runs;
      a = b;
    }
  }
  for (int foot = 0; foot < 2; ++foot) {
    if (weight_sum[static_cast<size_t>(foot)].empty()) continue;
    const LegChain& leg = legs[static_cast<size_t>(foot)];
    for (int f = 0; f < n; ++f) {
      const size_t i = static_cast<size_t>(f);
      const double w = weight_sum[static_cast<size_t>(foot)][i];
      if (w <= 0.0) continue;
      ChainPose(skeleton, chains[static_cast<size_t>(foot)], clip.values.row(f), pose);
      const Eigen::Vector3d ankle = pose.positions.col(leg.ankle);
      const Eigen::Vector3d offset = (hold_sum[static_cast<size_t>(foot)][i] -
                                      inside_weight[static_cast<size_t>(foot)][i] * ankle +
                                      offset_sum[static_cast<size_t>(foot)][i]) /
                                     w;
      const Eigen::Vector3d target = ankle + std::min(1.0, w) * offset;
      if ((target - ankle).norm() > 1e-9) locks.push_back({f, foot, target, w});
    }
  }
  // Carry the hips where a held foot is out of the leg's reach: the root moves towards the
  // target by the excess, spread smoothly over the ramp so the body does not jerk.
  const Joint& root = skeleton.joints[static_cast<size_t>(MotionRootJoint(takes.front()))];
  std::array<int, 3> root_position{-1, -1, -1};
  for (size_t c = 0; c < root.channels.size(); ++c) {
    if (IsPosition(root.channels[c])) {
      root_position[ChannelAxis(root.channels[c])] = root.first_channel + static_cast<int>(c);
    }
  }
  std::vector<Eigen::Vector3d> need(static_cast<size_t>(n), Eigen::Vector3d::Zero());
  std::vector<int> needing;
  for (const Lock& lock : locks) {
    const LegChain& leg = legs[static_cast<size_t>(lock.foot)];
    ChainPose(skeleton, chains[static_cast<size_t>(lock.foot)], clip.values.row(lock.frame), pose);
    const Eigen::Vector3d hip = pose.positions.col(leg.hip);
    const double reach =
        kCarryReach * ((pose.positions.col(leg.knee) - hip).norm() +
                       (pose.positions.col(leg.ankle) - pose.positions.col(leg.knee)).norm());
    const Eigen::Vector3d to_target = lock.target - hip;
    const double distance = to_target.norm();
    if (distance <= reach || distance < 1e-12) continue;
    const Eigen::Vector3d excess = (distance - reach) / distance * to_target;
    Eigen::Vector3d& slot = need[static_cast<size_t>(lock.frame)];
    if (slot.isZero()) needing.push_back(lock.frame);
    if (excess.norm() > slot.norm()) slot = excess;
  }
  if (!needing.empty()) {
    // Dilate (the largest need within the ramp), then average twice over half the ramp: a smooth
    // carry that still covers every frame's need.
    std::vector<Eigen::Vector3d> dilated(static_cast<size_t>(n), Eigen::Vector3d::Zero());
    for (int g : needing) {
      const Eigen::Vector3d& e = need[static_cast<size_t>(g)];
      for (int f = std::max(0, g - ramp); f < std::min(n, g + ramp + 1); ++f) {
        Eigen::Vector3d& d = dilated[static_cast<size_t>(f)];
        if (e.norm() > d.norm()) d = e;
      }
    }
    const int half = std::max(1, ramp / 2);
    std::vector<Eigen::Vector3d> carry = dilated;
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<Eigen::Vector3d> prefix(static_cast<size_t>(n + 1), Eigen::Vector3d::Zero());
      for (int f = 0; f < n; ++f)
        prefix[static_cast<size_t>(f + 1)] =
            prefix[static_cast<size_t>(f)] + carry[static_cast<size_t>(f)];
      for (int f = 0; f < n; ++f) {
        const int lo = std::max(0, f - half), hi = std::min(n, f + half + 1);
        carry[static_cast<size_t>(f)] =
            (prefix[static_cast<size_t>(hi)] - prefix[static_cast<size_t>(lo)]) / (2 * half + 1);
      }
    }
    for (int f = 0; f < n; ++f) {
      for (int axis = 0; axis < 3; ++axis) {
        if (root_position[axis] >= 0)
          clip.values(f, root_position[axis]) += carry[static_cast<size_t>(f)][axis];
      }
    }
  }
  // Solve the legs.
  for (const Lock& lock : locks) {
    const LegChain& leg = legs[static_cast<size_t>(lock.foot)];
    const int f = lock.frame;
    ChainPose(skeleton, chains[static_cast<size_t>(lock.foot)], clip.values.row(f), pose);
    const Eigen::Vector3d hip = pose.positions.col(leg.hip);
    const Eigen::Vector3d knee = pose.positions.col(leg.knee);
    const Eigen::Vector3d ankle = pose.positions.col(leg.ankle);
    const TwoBoneSolution solution = SolveTwoBone(
        hip, knee, ankle, lock.target,
        pose.rotations[static_cast<size_t>(leg.hip)] * knee_axis[static_cast<size_t>(lock.foot)]);
    report.unreachable_frames += solution.reached ? 0 : 1;
    ++report.locked_frames;
    const int hip_parent = skeleton.joints[static_cast<size_t>(leg.hip)].parent;
    const Eigen::Matrix3d parent = hip_parent >= 0 ? pose.rotations[static_cast<size_t>(hip_parent)]
                                                   : Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d thigh = solution.hip_delta * pose.rotations[leg.hip];
    const Eigen::Matrix3d shin =
        solution.hip_delta * solution.knee_delta * pose.rotations[leg.knee];
    const Eigen::Matrix3d foot_world = pose.rotations[leg.ankle];
    WriteEuler(clip.values, f, layout[leg.hip], parent.transpose() * thigh);
    WriteEuler(clip.values, f, layout[leg.knee], thigh.transpose() * shin);
    WriteEuler(clip.values, f, layout[leg.ankle], shin.transpose() * foot_world);
  }
  return report;
}

}  // namespace choros
