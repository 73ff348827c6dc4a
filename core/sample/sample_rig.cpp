#include "core/sample/sample_rig.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

namespace choros::sample {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

std::vector<Channel> RotationChannels(const char* order) {
  std::vector<Channel> channels;
  for (const char* c = order; *c != '\0'; ++c) {
    channels.push_back(*c == 'X' ? Channel::kXrotation
                                 : (*c == 'Y' ? Channel::kYrotation : Channel::kZrotation));
  }
  return channels;
}

class RigBuilder {
 public:
  explicit RigBuilder(bool mixed) : mixed_(mixed) {}

  int Add(const std::string& name, int parent, const Vector3d& offset) {
    Joint joint;
    joint.name = name;
    joint.parent = parent;
    joint.offset = offset;
    if (parent < 0) {
      joint.channels = {Channel::kXposition, Channel::kYposition, Channel::kZposition};
      for (Channel c : RotationChannels("ZXY")) joint.channels.push_back(c);
    } else {
      // Converted files mix orders; the cycle avoids putting every joint in the same one.
      static constexpr const char* kOrders[] = {"XYZ", "YZX", "ZYX", "XZY", "YXZ", "ZXY"};
      joint.channels = RotationChannels(mixed_ ? kOrders[animated_ % 6] : "ZXY");
    }
    ++animated_;
    skeleton_.joints.push_back(joint);
    return static_cast<int>(skeleton_.joints.size()) - 1;
  }

  void AddEndSite(int parent, const Vector3d& offset) {
    Joint joint;
    joint.name = skeleton_.joints[static_cast<size_t>(parent)].name + "_end";
    joint.parent = parent;
    joint.offset = offset;
    joint.end_site = true;
    skeleton_.joints.push_back(joint);
  }

  Skeleton Finish() {
    skeleton_.AssignChannelColumns();
    return std::move(skeleton_);
  }

 private:
  bool mixed_;
  int animated_ = 0;
  Skeleton skeleton_;
};

// Orthonormal frame: first column along `a`, second along `b` made orthogonal to `a`.
Matrix3d Frame(const Vector3d& a, const Vector3d& b) {
  const Vector3d x = a.normalized();
  Vector3d y = b - b.dot(x) * x;
  if (y.norm() < 1e-9) y = x.unitOrthogonal();
  y.normalize();
  Matrix3d frame;
  frame.col(0) = x;
  frame.col(1) = y;
  frame.col(2) = x.cross(y);
  return frame;
}

struct TwoBoneSolution {
  Matrix3d upper_world;
  Matrix3d lower_world;
};

// Places the middle joint in the plane of (base, target, pole) on the pole side, then rotates both
// bones so their rest directions point along the solved bones and their rest "front" (the side the
// middle joint bends towards, perpendicular to the rest bones) follows the pole: a pure hinge.
TwoBoneSolution SolveTwoBone(const Vector3d& base, const Vector3d& target, const Vector3d& pole,
                             const Vector3d& upper_rest, const Vector3d& lower_rest,
                             const Vector3d& front_rest) {
  const double l1 = upper_rest.norm();
  const double l2 = lower_rest.norm();
  Vector3d to_target = target - base;
  double reach = to_target.norm();
  const Vector3d along =
      reach > 1e-9 ? Vector3d(to_target / reach) : Vector3d(upper_rest.normalized());
  reach = std::clamp(reach, std::abs(l1 - l2) + 1e-3, (l1 + l2) * 0.9995);
  Vector3d side = pole - pole.dot(along) * along;
  if (side.norm() < 1e-9) side = along.unitOrthogonal();
  side.normalize();
  const double cos_a =
      std::clamp((l1 * l1 + reach * reach - l2 * l2) / (2 * l1 * reach), -1.0, 1.0);
  const double sin_a = std::sqrt(1 - cos_a * cos_a);
  const Vector3d middle = base + l1 * (cos_a * along + sin_a * side);
  const Vector3d end = base + reach * along;
  const Vector3d hinge = along.cross(side);
  const Vector3d upper_dir = (middle - base) / l1;
  const Vector3d lower_dir = (end - middle) / l2;
  const Matrix3d rest_upper = Frame(upper_rest, front_rest);
  const Matrix3d rest_lower = Frame(lower_rest, front_rest);
  return {Frame(upper_dir, hinge.cross(upper_dir)) * rest_upper.transpose(),
          Frame(lower_dir, hinge.cross(lower_dir)) * rest_lower.transpose()};
}

Vector3d Offset(const SampleRig& rig, int joint) {
  return rig.skeleton.joints[static_cast<size_t>(joint)].offset;
}

}  // namespace

SampleRig MakeSampleRig(bool mixed_rotation_orders) {
  RigBuilder b(mixed_rotation_orders);
  SampleRig rig;
  rig.hips = b.Add("Hips", -1, Vector3d::Zero());
  rig.spine = b.Add("Spine", rig.hips, {0, 8, -1});
  rig.spine1 = b.Add("Spine1", rig.spine, {0, 13, 0});
  rig.neck = b.Add("Neck", rig.spine1, {0, 24, 1});
  rig.head = b.Add("Head", rig.neck, {0, 10, 1});
  b.AddEndSite(rig.head, {0, 18, 0});
  const char* sides[2] = {"Left", "Right"};
  for (int s = 0; s < 2; ++s) {
    const double x = s == kLeft ? 1.0 : -1.0;
    const std::string side = sides[s];
    rig.shoulder[s] = b.Add(side + "Shoulder", rig.spine1, {3 * x, 20, 0});
    rig.arm[s] = b.Add(side + "Arm", rig.shoulder[s], {14 * x, 0, 0});
    rig.forearm[s] = b.Add(side + "ForeArm", rig.arm[s], {28 * x, 0, 0});
    rig.hand[s] = b.Add(side + "Hand", rig.forearm[s], {25 * x, 0, 0});
    b.AddEndSite(rig.hand[s], {9 * x, 0, 0});
  }
  for (int s = 0; s < 2; ++s) {
    const double x = s == kLeft ? 1.0 : -1.0;
    const std::string side = sides[s];
    rig.upleg[s] = b.Add(side + "UpLeg", rig.hips, {9 * x, -6, 0});
    rig.leg[s] = b.Add(side + "Leg", rig.upleg[s], {0, -40, 0});
    rig.foot[s] = b.Add(side + "Foot", rig.leg[s], {0, -41, 0});
    rig.toe[s] = b.Add(side + "ToeBase", rig.foot[s], {0, -(kAnkleHeightCm - kToeHeightCm), 12});
    b.AddEndSite(rig.toe[s], {0, 0, 7});
  }
  rig.skeleton = b.Finish();
  return rig;
}

Eigen::Vector3d RestOffsetFromChest(const SampleRig& rig, int joint) {
  Vector3d offset = Vector3d::Zero();
  for (int j = joint; j != rig.spine1 && j >= 0;
       j = rig.skeleton.joints[static_cast<size_t>(j)].parent) {
    offset += Offset(rig, j);
  }
  return offset;
}

std::vector<Eigen::Matrix3d> SolveBody(const SampleRig& rig, const BodyTargets& t) {
  std::vector<Matrix3d> local(rig.skeleton.joints.size(), Matrix3d::Identity());
  local[static_cast<size_t>(rig.hips)] = t.hips_rotation;
  local[static_cast<size_t>(rig.spine)] = t.spine_local;
  local[static_cast<size_t>(rig.spine1)] = t.spine1_local;
  const Matrix3d spine_world = t.hips_rotation * t.spine_local;
  const Matrix3d chest_world = spine_world * t.spine1_local;
  const Vector3d spine_pos = t.hips_position + t.hips_rotation * Offset(rig, rig.spine);
  const Vector3d chest_pos = spine_pos + spine_world * Offset(rig, rig.spine1);

  // Neck and head share the turn from the chest to the head goal.
  const Eigen::Quaterniond total(chest_world.transpose() * t.head_world);
  const Matrix3d neck_local =
      Eigen::Quaterniond::Identity().slerp(0.5, total).normalized().toRotationMatrix();
  local[static_cast<size_t>(rig.neck)] = neck_local;
  local[static_cast<size_t>(rig.head)] = neck_local.transpose() * total.toRotationMatrix();

  for (int s = 0; s < 2; ++s) {
    const size_t us = static_cast<size_t>(s);
    // Legs.
    const Vector3d hip = t.hips_position + t.hips_rotation * Offset(rig, rig.upleg[us]);
    const TwoBoneSolution leg =
        SolveTwoBone(hip, t.ankle[us], t.knee_pole[us], Offset(rig, rig.leg[us]),
                     Offset(rig, rig.foot[us]), Vector3d::UnitZ());
    local[static_cast<size_t>(rig.upleg[us])] = t.hips_rotation.transpose() * leg.upper_world;
    local[static_cast<size_t>(rig.leg[us])] = leg.upper_world.transpose() * leg.lower_world;
    local[static_cast<size_t>(rig.foot[us])] = leg.lower_world.transpose() * t.foot_world[us];
    local[static_cast<size_t>(rig.toe[us])] = t.foot_world[us].transpose() * t.toe_world[us];

    // Arms.
    const Matrix3d shoulder_world = chest_world * t.shoulder_local[us];
    const Vector3d shoulder_pos = chest_pos + chest_world * Offset(rig, rig.shoulder[us]);
    const Vector3d arm_pos = shoulder_pos + shoulder_world * Offset(rig, rig.arm[us]);
    const TwoBoneSolution arm =
        SolveTwoBone(arm_pos, arm_pos + chest_world * t.wrist_in_chest[us],
                     chest_world * t.elbow_pole_in_chest[us], Offset(rig, rig.forearm[us]),
                     Offset(rig, rig.hand[us]), -Vector3d::UnitZ());
    local[static_cast<size_t>(rig.shoulder[us])] = t.shoulder_local[us];
    local[static_cast<size_t>(rig.arm[us])] = shoulder_world.transpose() * arm.upper_world;
    local[static_cast<size_t>(rig.forearm[us])] = arm.upper_world.transpose() * arm.lower_world;
    local[static_cast<size_t>(rig.hand[us])] = t.hand_local[us];
  }
  return local;
}

}  // namespace choros::sample
