#include "core/sample/sample_dance.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/base/limits.h"
#include "core/motion/rotation.h"
#include "core/sample/sample_figures.h"
#include "core/sample/sample_random.h"
#include "core/sample/sample_rig.h"

namespace choros {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using sample::kLeft;
using sample::kRight;

constexpr double kPi = std::numbers::pi;
constexpr int kMinPeriodFrames = 8;

bool InRange(double value, double lo, double hi) {
  return value >= lo && value <= hi;
}  // NaN: false

double WrapDegrees(double degrees) {
  double wrapped = std::fmod(degrees + 180.0, 360.0);
  if (wrapped <= 0) wrapped += 360.0;
  return wrapped - 180.0;  // (-180, 180]
}

Matrix3d Yaw(double degrees) { return AxisRotation(1, degrees); }

// The line of dance: a circle (or a straight line without turning) parametrised by the distance
// travelled. Figure coordinates (u along, v to the left) bend onto it, so a foot fixed in the
// figure stays fixed in the world.
class DancePath {
 public:
  explicit DancePath(double turn_deg_per_period) {
    const double turn_rad = turn_deg_per_period * kPi / 180.0;
    if (std::abs(turn_rad) > 1e-9) radius_cm_ = sample::kFigureStrideCm / turn_rad;
  }
  // Heading (yaw about +Y, degrees; 0 faces +Z) of the tangent after `s_cm`.
  [[nodiscard]] double HeadingDeg(double s_cm) const {
    return radius_cm_ == 0 ? 0.0 : s_cm / radius_cm_ * 180.0 / kPi;
  }
  [[nodiscard]] Vector3d Point(double s_cm, double v_cm, double height_cm) const {
    const double psi = HeadingDeg(s_cm) * kPi / 180.0;
    const Vector3d left(std::cos(psi), 0, -std::sin(psi));
    if (radius_cm_ == 0) return Vector3d(v_cm, height_cm, s_cm);
    // The circle is centred on the origin; the dancer starts on it at (-R, 0, 0) facing +Z.
    Vector3d p = -(radius_cm_ - v_cm) * left;
    p.y() = height_cm;
    return p;
  }

 private:
  double radius_cm_ = 0;  // signed: positive turns left (counter-clockwise from above)
};

Vector3d Forward(double yaw_deg) {
  const double a = yaw_deg * kPi / 180.0;
  return {std::sin(a), 0, std::cos(a)};
}

double SoftPlus(double x, double softness) {
  return x > 30 * softness ? x : softness * std::log1p(std::exp(x / softness));
}

std::vector<int> ChooseFigures(const SampleDanceSettings& settings, sample::SampleRandom& random) {
  std::vector<int> figures;
  const auto periods = static_cast<size_t>(settings.periods);
  // Every variant early (in order, runs of one or two), then runs of random length.
  for (int v = 0; v < settings.variant_count && figures.size() < periods; ++v) {
    const int run = 1 + random.Below(2);
    for (int r = 0; r < run && figures.size() < periods; ++r) figures.push_back(v);
  }
  while (figures.size() < periods) {
    int v = figures.back();
    if (settings.variant_count > 1 && random.Uniform() < 0.6) {
      v = (v + 1 + random.Below(settings.variant_count - 1)) % settings.variant_count;
    }
    figures.push_back(v);
  }
  return figures;
}

sample::BodyTargets MakeTargets(const sample::SampleRig& rig, const sample::FigurePose& pose,
                                const DancePath& path, double base_s_cm) {
  sample::BodyTargets t;
  const double pelvis_s = base_s_cm + pose.pelvis_u_cm;
  const double heading = path.HeadingDeg(pelvis_s);
  t.hips_rotation = Yaw(heading + pose.pelvis_yaw_deg) * AxisRotation(0, pose.pelvis_pitch_deg) *
                    AxisRotation(2, pose.pelvis_roll_deg);
  for (int s = 0; s < 2; ++s) {
    const sample::FootPose& f = pose.feet[static_cast<size_t>(s)];
    const double s_cm = base_s_cm + f.u_cm;
    const double foot_yaw = path.HeadingDeg(s_cm) + f.yaw_deg;
    t.ankle[static_cast<size_t>(s)] = path.Point(s_cm, f.v_cm, f.ankle_height_cm);
    t.foot_world[static_cast<size_t>(s)] = Yaw(foot_yaw) * AxisRotation(0, f.pitch_deg);
    t.toe_world[static_cast<size_t>(s)] = t.foot_world[static_cast<size_t>(s)];
    t.knee_pole[static_cast<size_t>(s)] =
        (Forward(foot_yaw) + Forward(heading + pose.pelvis_yaw_deg)).normalized();
  }
  // Keep both legs within reach: lower the hips smoothly where a long step would overstretch.
  const double leg_cm = (rig.skeleton.joints[static_cast<size_t>(rig.leg[0])].offset.norm() +
                         rig.skeleton.joints[static_cast<size_t>(rig.foot[0])].offset.norm()) *
                        0.985;
  Vector3d hips = path.Point(pelvis_s, pose.pelvis_v_cm, pose.hips_height_cm);
  for (int s = 0; s < 2; ++s) {
    const Vector3d hip_offset =
        t.hips_rotation *
        rig.skeleton.joints[static_cast<size_t>(rig.upleg[static_cast<size_t>(s)])].offset;
    const Vector3d to_ankle = t.ankle[static_cast<size_t>(s)] - (hips + hip_offset);
    const double horizontal = std::hypot(to_ankle.x(), to_ankle.z());
    const double vertical = std::sqrt(std::max(leg_cm * leg_cm - horizontal * horizontal, 1.0));
    const double max_hips = t.ankle[static_cast<size_t>(s)].y() + vertical - hip_offset.y();
    hips.y() -= SoftPlus(hips.y() - max_hips, 1.0);
  }
  t.hips_position = hips;

  const Matrix3d half_spine = Yaw(0.5 * pose.spine_twist_deg) *
                              AxisRotation(0, 0.5 * pose.spine_lean_deg) *
                              AxisRotation(2, 0.5 * pose.spine_side_deg);
  // The spine undoes the pelvis tilt and twist so the chest faces the line of dance.
  t.spine_local = AxisRotation(0, -pose.pelvis_pitch_deg) * half_spine;
  t.spine1_local = half_spine;
  t.head_world = Yaw(heading + pose.head_yaw_deg) * AxisRotation(0, pose.head_pitch_deg);
  for (int s = 0; s < 2; ++s) {
    const double x = s == kLeft ? 1.0 : -1.0;
    t.shoulder_local[static_cast<size_t>(s)] = AxisRotation(2, 4.0 * x);
    t.wrist_in_chest[static_cast<size_t>(s)] =
        Vector3d(30 * x, -4 + pose.hands_raise_cm, 13 + pose.hands_forward_cm);
    t.elbow_pole_in_chest[static_cast<size_t>(s)] = Vector3d(0.3 * x, -1, -0.25);
  }
  return t;
}

}  // namespace

Status SampleDanceSettings::Validate() const {
  if (periods < 1 || periods > 1000) return MakeError("periods must be between 1 and 1000");
  if (!InRange(frame_rate_hz, 1, 1000)) {
    return MakeError("frame rate must be between 1 and 1000 frames per second");
  }
  if (variant_count < 1 || variant_count > sample::kFigureVariantCount) {
    return MakeError("variant count must be between 1 and 6");
  }
  if (!InRange(period_s, 0.5, 10))
    return MakeError("period length must be between 0.5 and 10 seconds");
  if (!InRange(period_jitter, 0, 0.1)) return MakeError("period jitter must be between 0 and 0.1");
  if (!InRange(noise_deg, 0, 10)) return MakeError("noise must be between 0 and 10 degrees");
  if (!InRange(lead_in_s, 0, 60)) return MakeError("lead-in must be between 0 and 60 seconds");
  if (!InRange(turn_deg_per_period, -90, 90)) {
    return MakeError("turn per period must be between -90 and 90 degrees");
  }
  if (period_s * (1 - period_jitter) * frame_rate_hz < kMinPeriodFrames) {
    return MakeError(
        "a period must last at least 8 frames: raise the period length or the frame rate");
  }
  return Status::Ok();
}

const char* SampleFigureName(int variant) {
  static constexpr const char* kNames[] = {"basic", "cross", "kick", "grapevine", "dip", "spin"};
  return variant >= 0 && variant < sample::kFigureVariantCount ? kNames[variant] : "";
}

Result<SampleDance> GenerateSampleDance(const SampleDanceSettings& settings) {
  if (Status status = settings.Validate(); !status.ok()) return status.error();
  sample::SampleRandom random(settings.seed);
  SampleDance dance;
  dance.figure_of_period = ChooseFigures(settings, random);

  const int lead_in_frames =
      static_cast<int>(std::lround(settings.lead_in_s * settings.frame_rate_hz));
  std::vector<int> lengths;
  int frame = lead_in_frames;
  for (int k = 0; k < settings.periods; ++k) {
    const double scale = 1 + settings.period_jitter * (2 * random.Uniform() - 1);
    const int length =
        std::max(kMinPeriodFrames,
                 static_cast<int>(std::lround(settings.period_s * scale * settings.frame_rate_hz)));
    dance.period_starts.push_back(frame);
    lengths.push_back(length);
    frame += length;
  }
  dance.dance_end_frame = frame;

  const sample::SampleRig rig = sample::MakeSampleRig(settings.mixed_rotation_orders);
  Clip& clip = dance.clip;
  clip.skeleton = rig.skeleton;
  clip.frame_rate_hz = settings.frame_rate_hz;
  clip.name = "sample_syrtos";
  if (Status s = CheckClipSize(frame, clip.skeleton.channel_count(), "the sample dance"); !s.ok()) {
    return s.error();
  }
  clip.values.resize(frame, clip.skeleton.channel_count());

  const DancePath path(settings.turn_deg_per_period);
  const Skeleton& skeleton = clip.skeleton;
  std::vector<EulerAxes> axes(skeleton.joints.size());
  std::vector<Vector3d> previous(skeleton.joints.size(), Vector3d::Zero());
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const std::vector<int> a = skeleton.RotationAxes(j);
    if (a.size() == 3) axes[static_cast<size_t>(j)] = {a[0], a[1], a[2]};
  }

  int period = 0;
  for (int f = 0; f < frame; ++f) {
    while (period + 1 < settings.periods &&
           f >= dance.period_starts[static_cast<size_t>(period) + 1]) {
      ++period;
    }
    const int start = dance.period_starts[static_cast<size_t>(period)];
    const double beat =
        f < start ? 0.0 : sample::kFigureBeats * (f - start) / lengths[static_cast<size_t>(period)];
    const sample::FigurePose pose =
        sample::EvaluateFigure(dance.figure_of_period[static_cast<size_t>(period)], beat);
    const sample::BodyTargets targets =
        MakeTargets(rig, pose, path, period * sample::kFigureStrideCm);
    const std::vector<Matrix3d> local = sample::SolveBody(rig, targets);
    for (int j = 0; j < skeleton.joint_count(); ++j) {
      const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
      if (joint.end_site) continue;
      const Vector3d euler =
          MatrixToEuler(axes[static_cast<size_t>(j)], local[static_cast<size_t>(j)],
                        previous[static_cast<size_t>(j)]);
      previous[static_cast<size_t>(j)] = euler;
      int r = 0;
      for (size_t c = 0; c < joint.channels.size(); ++c) {
        const Eigen::Index column = joint.first_channel + static_cast<Eigen::Index>(c);
        const Channel channel = joint.channels[c];
        if (IsPosition(channel)) {
          clip.values(f, column) = targets.hips_position[ChannelAxis(channel)];
        } else {
          clip.values(f, column) = euler[r++];
        }
      }
    }
  }

  // Capture noise on every rotation channel, then the root yaw wrapped as files store it.
  const int yaw_column = skeleton.ChannelColumn(rig.hips, Channel::kYrotation);
  for (int f = 0; f < frame; ++f) {
    for (const Joint& joint : skeleton.joints) {
      for (size_t c = 0; c < joint.channels.size(); ++c) {
        if (!IsRotation(joint.channels[c])) continue;
        const Eigen::Index column = joint.first_channel + static_cast<Eigen::Index>(c);
        if (settings.noise_deg > 0)
          clip.values(f, column) += settings.noise_deg * random.Gaussian();
      }
    }
    clip.values(f, yaw_column) = WrapDegrees(clip.values(f, yaw_column));
  }
  if (Status status = clip.Validate(); !status.ok()) return status.error();
  return dance;
}

}  // namespace choros
