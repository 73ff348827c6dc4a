#include "core/retarget/retarget.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/retarget/character_internal.h"
#include "core/retarget/pose_kernels.h"
#include "core/synthesis/foot_lock.h"

namespace choros {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Everything about a (source, character, map) triple that does not change from frame to frame.
struct Plan {
  RigView source_rig;
  RigView target_rig;
  HumanoidRoles roles;         // the character's
  std::vector<int> src_of;     // per character joint: the mapped source joint, -1
  std::vector<int> next;       // per character joint: the mapped joint its bone points to, -1
  std::vector<bool> measured;  // the bone has a length of its own on the character
  std::vector<Eigen::Matrix3d> rest_rotation;  // character scene-space rest rotations
  std::vector<Eigen::Matrix3d> offset_align;   // Q = A * rest rotation, per mapped joint
  std::vector<Eigen::Vector3d> bone_local;     // the rest bone in the joint's own frame
  std::vector<Eigen::Matrix3d> rest_local;     // parent^T * joint, rest
  Skeleton clip_skeleton;
  int hips = -1;  // character
  int source_hips = -1;
  std::array<int, 2> source_feet{-1, -1};
  std::array<int, 2> source_toes{-1, -1};
  double scale = 1.0;
  double source_leg = 0.0;
  double target_leg = 0.0;
  double target_floor = 0.0;        // lowest rest foot point, up coordinate
  double target_ankle_level = 0.0;  // planted ankle height, up coordinate
  double source_floor = 0.0;        // the source's floor, up coordinate
  bool scaled_floor = false;        // the character's floor is the source's, scaled (SetFloors)
  // Lowest ankle and toe of each source leg over the take, above its floor (toe: 0 without one).
  std::array<double, 2> source_ankle_low{0.0, 0.0};
  std::array<double, 2> source_toe_low{0.0, 0.0};
  int up = 1;
};

Eigen::Matrix3d MinimalRotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  if (from.norm() < 1e-12 || to.norm() < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::Quaterniond::FromTwoVectors(from, to).toRotationMatrix();
}

// Orthonormal frame of a primary direction and a secondary one (made perpendicular).
Eigen::Matrix3d TwoVectorFrame(const Eigen::Vector3d& primary, const Eigen::Vector3d& secondary) {
  const Eigen::Vector3d x = primary.normalized();
  const Eigen::Vector3d z = x.cross(secondary).normalized();
  Eigen::Matrix3d f;
  f.col(0) = x;
  f.col(1) = z.cross(x);
  f.col(2) = z;
  return f;
}

double LegLength(const Eigen::Matrix3Xd& rest, const Limb& leg) {
  return (rest.col(leg.lower) - rest.col(leg.upper)).norm() +
         (rest.col(leg.end) - rest.col(leg.lower)).norm();
}

// Lowest rest point of a joint's subtree (End Sites and non-deforming joints included), along up.
double LowestBelow(const RigView& rig, int joint) {
  double low = rig.rest_positions(rig.up_axis, joint);
  for (int j = joint + 1; j < rig.size(); ++j) {
    for (int a = rig.parents[static_cast<size_t>(j)]; a >= 0;
         a = rig.parents[static_cast<size_t>(a)]) {
      if (a == joint) {
        low = std::min(low, rig.rest_positions(rig.up_axis, j));
        break;
      }
    }
  }
  return low;
}

// The world rotation of mapped joint j from one source pose (world rotations and positions):
// W_source A W_rest, swung onto the source's bone.
Eigen::Quaterniond MappedRotation(const Plan& plan,
                                  const std::vector<Eigen::Matrix3d>& source_rotations,
                                  const Eigen::Matrix3Xd& source_positions, size_t j) {
  const int sj = plan.src_of[j];
  const Eigen::Matrix3d r = source_rotations[static_cast<size_t>(sj)] * plan.offset_align[j];
  const int c = plan.next[j];
  if (c < 0) return Eigen::Quaterniond(r);
  const Eigen::Vector3d from = r * plan.bone_local[j];
  const Eigen::Vector3d to =
      source_positions.col(plan.src_of[static_cast<size_t>(c)]) - source_positions.col(sj);
  // Eigen's Quaternion::FromTwoVectors(from, to) with the same operations, but each norm taken
  // once (it takes them again to normalise), and its nearly opposite case left to it.
  const double from_norm = from.norm();
  const double to_norm = to.norm();
  if (from_norm < 1e-12 || to_norm < 1e-12) return Eigen::Quaterniond(r);
  const Eigen::Vector3d v0 = from / from_norm;
  const Eigen::Vector3d v1 = to / to_norm;
  const double cosine = v1.dot(v0);
  if (cosine < -1.0 + Eigen::NumTraits<double>::dummy_precision())
    return Eigen::Quaterniond::FromTwoVectors(from, to) * Eigen::Quaterniond(r);
  const double s = std::sqrt((1.0 + cosine) * 2.0);
  const double inverse_s = 1.0 / s;
  Eigen::Quaterniond swing;
  swing.vec() = v0.cross(v1) * inverse_s;
  swing.w() = s * 0.5;
  return swing * Eigen::Quaterniond(r);
}

// Every mapped joint's world rotation (MappedRotation) into `world`.
void MappedRotations(const Plan& plan, const std::vector<Eigen::Matrix3d>& source_rotations,
                     const Eigen::Matrix3Xd& source_positions,
                     std::vector<Eigen::Matrix3d>& world) {
  for (size_t j = 0; j < plan.src_of.size(); ++j) {
    if (plan.src_of[j] >= 0)
      world[j] = MappedRotation(plan, source_rotations, source_positions, j).toRotationMatrix();
  }
}

// Unmapped joints' rotations from their parents, then positions down the hierarchy with the hips
// at `hips_position` (a root above the hips stays at rest), for `joints` (ascending, each one's
// parent listed before it or unchanged since it was last propagated).
void Propagate(const Plan& plan, const Character& character, const Eigen::Vector3d& hips_position,
               const std::vector<int>& joints, std::vector<Eigen::Matrix3d>& world,
               Eigen::Matrix3Xd& positions) {
  for (const int j : joints) {
    const int parent = character.joints[static_cast<size_t>(j)].parent;
    if (plan.src_of[static_cast<size_t>(j)] < 0) {
      world[static_cast<size_t>(j)] =
          parent < 0 ? plan.rest_rotation[0]
                     : Eigen::Matrix3d(world[static_cast<size_t>(parent)] *
                                       plan.rest_local[static_cast<size_t>(j)]);
    }
    if (j == plan.hips) {
      positions.col(j) = hips_position;
    } else if (parent < 0) {
      positions.col(j) = character.RestPosition(j);
    } else {
      positions.col(j) =
          positions.col(parent) + world[static_cast<size_t>(parent)] *
                                      plan.clip_skeleton.joints[static_cast<size_t>(j)].offset;
    }
  }
}

// Every joint of the character, in order.
std::vector<int> AllJoints(const Character& character) {
  std::vector<int> joints(static_cast<size_t>(character.joint_count()));
  for (int j = 0; j < character.joint_count(); ++j) joints[static_cast<size_t>(j)] = j;
  return joints;
}

// The joints on the paths from the root to `ends` (ancestors or self), ascending.
std::vector<int> JointsAbove(const Character& character, const std::vector<int>& ends) {
  std::vector<bool> in(static_cast<size_t>(character.joint_count()), false);
  for (int e : ends) {
    for (int a = e; a >= 0; a = character.joints[static_cast<size_t>(a)].parent)
      in[static_cast<size_t>(a)] = true;
  }
  std::vector<int> joints;
  for (int j = 0; j < character.joint_count(); ++j) {
    if (in[static_cast<size_t>(j)]) joints.push_back(j);
  }
  return joints;
}

// The joints in the subtrees of `tops` (self included), ascending.
std::vector<int> JointsBelow(const Character& character, const std::vector<int>& tops) {
  std::vector<bool> in(static_cast<size_t>(character.joint_count()), false);
  std::vector<int> joints;
  for (int j = 0; j < character.joint_count(); ++j) {
    const int parent = character.joints[static_cast<size_t>(j)].parent;
    in[static_cast<size_t>(j)] = std::find(tops.begin(), tops.end(), j) != tops.end() ||
                                 (parent >= 0 && in[static_cast<size_t>(parent)]);
    if (in[static_cast<size_t>(j)]) joints.push_back(j);
  }
  return joints;
}

// The structure of the retargeting: roles, the mapped joints and their rest alignment (needs no
// motion). CalibratePlan adds the scale and the floors.
Result<Plan> MakePlanStructure(const Clip& source, const Character& character,
                               const JointMap& map) {
  Plan plan;
  plan.source_rig = MakeRigView(source.skeleton, source.name.empty() ? "source" : source.name);
  plan.target_rig = MakeRigView(character);
  const std::string& file = character.source_path;
  if (character.up_axis != 1) {
    return MakeFileError(
        file, 0, 0, "the character's scene space is not +Y up (only Y-up scenes are supported)");
  }
  if (Status s = CheckJointMap(map, plan.source_rig, plan.target_rig, "joint map"); !s)
    return s.error();
  Result<HumanoidRoles> roles = FindHumanoidRoles(plan.target_rig);
  if (!roles.ok()) return roles.error();
  plan.roles = *roles;
  plan.up = character.up_axis;
  const int n = character.joint_count();
  plan.src_of.assign(static_cast<size_t>(n), -1);
  for (const JointPair& p : map.pairs) {
    plan.src_of[static_cast<size_t>(character.FindJoint(p.target))] =
        source.skeleton.FindJoint(p.source);
  }
  auto src = [&](int t) { return t < 0 ? -1 : plan.src_of[static_cast<size_t>(t)]; };
  plan.hips = plan.roles.hips;
  plan.source_hips = src(plan.hips);
  if (plan.source_hips < 0) {
    return MakeFileError(file, 0, 0,
                         "the hips '" + character.joints[static_cast<size_t>(plan.hips)].name +
                             "' are not mapped to a source joint");
  }
  for (int s = 0; s < 2; ++s) {
    const Limb& leg = plan.roles.legs[static_cast<size_t>(s)];
    if (src(leg.upper) < 0 || src(leg.lower) < 0 || src(leg.end) < 0) {
      return MakeFileError(file, 0, 0,
                           std::string("the ") + (s == 0 ? "left" : "right") +
                               " leg (thigh, shin, foot) is not mapped to source joints");
    }
    plan.source_feet[static_cast<size_t>(s)] = src(leg.end);
    plan.source_toes[static_cast<size_t>(s)] = src(leg.tip);
  }
  // Rest rotations and the bones.
  plan.rest_rotation.resize(static_cast<size_t>(n));
  plan.rest_local.resize(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) {
    plan.rest_rotation[static_cast<size_t>(j)] =
        retarget_internal::PureRotation(character.joints[static_cast<size_t>(j)].rest_world);
    const int parent = character.joints[static_cast<size_t>(j)].parent;
    plan.rest_local[static_cast<size_t>(j)] =
        parent < 0 ? plan.rest_rotation[0]
                   : Eigen::Matrix3d(plan.rest_rotation[static_cast<size_t>(parent)].transpose() *
                                     plan.rest_rotation[static_cast<size_t>(j)]);
  }
  // The next mapped joint of every mapped joint: the nearest mapped descendants, preferring one on
  // the body's centre line (the spine from the hips, the neck from the chest).
  plan.next.assign(static_cast<size_t>(n), -1);
  for (int j = 0; j < n; ++j) {
    if (src(j) < 0) continue;
    int a = character.joints[static_cast<size_t>(j)].parent;
    while (a >= 0 && src(a) < 0) a = character.joints[static_cast<size_t>(a)].parent;
    if (a < 0) continue;
    const std::string role = plan.roles.RoleOf(j);
    const bool centre = role == "spine" || role == "chest" || role == "neck" || role == "head";
    const int current = plan.next[static_cast<size_t>(a)];
    const std::string current_role = plan.roles.RoleOf(current);
    const bool current_centre = current_role == "spine" || current_role == "chest" ||
                                current_role == "neck" || current_role == "head";
    if (current < 0 || (centre && !current_centre)) plan.next[static_cast<size_t>(a)] = j;
  }
  const Eigen::Matrix3Xd& sr = plan.source_rig.rest_positions;
  const Eigen::Matrix3Xd& tr = plan.target_rig.rest_positions;
  // A bone too short to have a direction on either rig (cgspeed's zero offsets) reaches on to the
  // next mapped joint below.
  auto extent = [](const Eigen::Matrix3Xd& p) {
    return (p.rowwise().maxCoeff() - p.rowwise().minCoeff()).maxCoeff();
  };
  const double tiny_source = 1e-4 * extent(sr);
  const double tiny_target = 1e-4 * extent(tr);
  plan.measured.assign(static_cast<size_t>(n), true);
  for (int j = n - 1; j >= 0; --j) {
    int c = plan.next[static_cast<size_t>(j)];
    // A joint at the same place as the joint its bone goes to (cgspeed's Hips and LowerBack) has
    // no bone of its own to measure; the bone continues below.
    if (c >= 0 && (tr.col(c) - tr.col(j)).norm() < tiny_target)
      plan.measured[static_cast<size_t>(j)] = false;
    while (c >= 0 && ((tr.col(c) - tr.col(j)).norm() < tiny_target ||
                      (sr.col(src(c)) - sr.col(src(j))).norm() < tiny_source)) {
      c = plan.next[static_cast<size_t>(c)];
    }
    plan.next[static_cast<size_t>(j)] = c;
  }
  // Rest alignment A per mapped joint.
  std::vector<Eigen::Matrix3d> align(static_cast<size_t>(n), Eigen::Matrix3d::Identity());
  std::vector<bool> has_align(static_cast<size_t>(n), false);
  const int chest = plan.roles.spine.empty() ? -1 : plan.roles.spine.back();
  for (int j = 0; j < n; ++j) {
    if (src(j) < 0) continue;
    const int c = plan.next[static_cast<size_t>(j)];
    if (c < 0) {
      int a = character.joints[static_cast<size_t>(j)].parent;
      while (a >= 0 && !has_align[static_cast<size_t>(a)])
        a = character.joints[static_cast<size_t>(a)].parent;
      if (a >= 0) align[static_cast<size_t>(j)] = align[static_cast<size_t>(a)];
      has_align[static_cast<size_t>(j)] = true;
      continue;
    }
    const Eigen::Vector3d tb = tr.col(c) - tr.col(j);
    const Eigen::Vector3d sb = sr.col(src(c)) - sr.col(src(j));
    // Left-right pair hanging from this joint: the thighs from the hips, the arms from the chest.
    int left = -1;
    int right = -1;
    if (j == plan.hips) {
      left = plan.roles.legs[0].upper;
      right = plan.roles.legs[1].upper;
    } else if (j == chest) {
      left = plan.roles.arms[0].upper;
      right = plan.roles.arms[1].upper;
    }
    const double across_target =
        src(left) >= 0 && src(right) >= 0 ? (tr.col(left) - tr.col(right)).cross(tb).norm() : 0.0;
    const double across_source = src(left) >= 0 && src(right) >= 0
                                     ? (sr.col(src(left)) - sr.col(src(right))).cross(sb).norm()
                                     : 0.0;
    if (across_target > 1e-6 * tb.squaredNorm() && across_source > 1e-6 * sb.squaredNorm()) {
      const Eigen::Matrix3d ft = TwoVectorFrame(tb, tr.col(left) - tr.col(right));
      const Eigen::Matrix3d fs = TwoVectorFrame(sb, sr.col(src(left)) - sr.col(src(right)));
      align[static_cast<size_t>(j)] = fs * ft.transpose();
    } else {
      align[static_cast<size_t>(j)] = MinimalRotation(tb, sb);
    }
    has_align[static_cast<size_t>(j)] = true;
  }
  plan.offset_align.resize(static_cast<size_t>(n));
  plan.bone_local.assign(static_cast<size_t>(n), Eigen::Vector3d::Zero());
  for (int j = 0; j < n; ++j) {
    plan.offset_align[static_cast<size_t>(j)] =
        align[static_cast<size_t>(j)] * plan.rest_rotation[static_cast<size_t>(j)];
    const int c = plan.next[static_cast<size_t>(j)];
    if (c >= 0)
      plan.bone_local[static_cast<size_t>(j)] =
          plan.rest_rotation[static_cast<size_t>(j)].transpose() * (tr.col(c) - tr.col(j));
  }
  return plan;
}

// Scale and floors from the source's motion (`source_world`: WorldPositions(source)).
Status CalibratePlan(Plan& plan, const Clip& source, const Character& character,
                     const Eigen::MatrixXd& source_world) {
  const std::string& file = character.source_path;
  const int n = character.joint_count();
  const Eigen::Matrix3Xd& sr = plan.source_rig.rest_positions;
  const Eigen::Matrix3Xd& tr = plan.target_rig.rest_positions;
  auto src = [&](int t) { return t < 0 ? -1 : plan.src_of[static_cast<size_t>(t)]; };
  std::array<Limb, 2> source_legs;
  for (int s = 0; s < 2; ++s) {
    const Limb& leg = plan.roles.legs[static_cast<size_t>(s)];
    source_legs[static_cast<size_t>(s)] = {-1, src(leg.upper), src(leg.lower), src(leg.end),
                                           src(leg.tip)};
  }
  plan.source_leg = 0.5 * (LegLength(sr, source_legs[0]) + LegLength(sr, source_legs[1]));
  plan.target_leg = 0.5 * (LegLength(tr, plan.roles.legs[0]) + LegLength(tr, plan.roles.legs[1]));
  const std::vector<int> moving = plan.hips == 0 ? std::vector<int>{} : std::vector<int>{plan.hips};
  plan.clip_skeleton = CharacterClipSkeleton(character, moving);
  // The scale is the ratio of the hips' height above the ankles with the legs straight, which
  // counts the short hip bones some rigs have between the hips and the thighs (cgspeed's
  // LHipJoint) as part of the leg. It is measured on the source's straightest frame (99th
  // percentile of that height over the take) and on the character posed like it, because a rest
  // pose need not stand (the Bandai captures' zero pose lies along +X).
  const int frames = static_cast<int>(source_world.rows());
  std::vector<std::pair<double, int>> heights;
  for (int f = 0; f < frames; ++f) {
    double h = 0.0;
    for (int foot : plan.source_feet) {
      h += 0.5 *
           (source_world(f, 3 * plan.source_hips + plan.up) - source_world(f, 3 * foot + plan.up));
    }
    heights.push_back({h, f});
  }
  std::sort(heights.begin(), heights.end());
  const auto [source_height, straight_frame] = heights[(heights.size() - 1) * 99 / 100];
  WorldPose straight;
  ComputeWorldPose(source.skeleton, source.values.row(straight_frame), straight);
  std::vector<Eigen::Matrix3d> world(static_cast<size_t>(n), Eigen::Matrix3d::Identity());
  Eigen::Matrix3Xd posed(3, n);
  MappedRotations(plan, straight.rotations, straight.positions, world);
  Propagate(plan, character, Eigen::Vector3d::Zero(), AllJoints(character), world, posed);
  const std::array<int, 2> feet = {plan.roles.legs[0].end, plan.roles.legs[1].end};
  const double ankle_height = 0.5 * (posed(plan.up, feet[0]) + posed(plan.up, feet[1]));
  const double target_height = posed(plan.up, plan.hips) - ankle_height;
  if (!(plan.source_leg > 1e-9) || !(plan.target_leg > 1e-9) || !(source_height > 1e-9) ||
      !(target_height > 1e-9)) {
    return MakeFileError(file, 0, 0,
                         "the legs have no length (or the feet are not below the hips)");
  }
  plan.scale = target_height / source_height;
  // The character's floor: its rest pose's lowest foot point when the rest pose stands (glTF, FBX
  // and DAE characters stand on their ground; their planted ankles are as high above it as in the
  // straight pose). A BVH skeleton's rest pose hangs from its root's offset, and a rest pose that
  // does not stand says nothing about the floor: there the source's floor and planted ankle level
  // are scaled (SetFloors), so a skeleton onto itself is the identity.
  double posed_sole = std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j) {
    for (int a = j; a >= 0; a = character.joints[static_cast<size_t>(a)].parent) {
      if (a == feet[0] || a == feet[1]) {
        posed_sole = std::min(posed_sole, posed(plan.up, j));
        break;
      }
    }
  }
  const bool rest_stands =
      tr(plan.up, plan.hips) - 0.5 * (tr(plan.up, feet[0]) + tr(plan.up, feet[1])) >
      0.5 * plan.target_leg;
  plan.scaled_floor = !rest_stands || character.format == CharacterFormat::kBvh;
  plan.target_floor =
      std::min(LowestBelow(plan.target_rig, feet[0]), LowestBelow(plan.target_rig, feet[1]));
  plan.target_ankle_level = plan.target_floor + (ankle_height - posed_sole);
  // The source's floor: where its feet go (the 1st percentile over the take of its lowest foot
  // joint, End Sites included; a BVH rest pose is relative to its root's offset, not the floor).
  std::vector<int> source_foot_joints;
  for (int j = 0; j < source.skeleton.joint_count(); ++j) {
    for (int a = j; a >= 0; a = source.skeleton.joints[static_cast<size_t>(a)].parent) {
      if (a == plan.source_feet[0] || a == plan.source_feet[1]) {
        source_foot_joints.push_back(j);
        break;
      }
    }
  }
  {
    std::vector<double> lows(static_cast<size_t>(frames));
    for (int f = 0; f < frames; ++f) {
      double low = std::numeric_limits<double>::infinity();
      for (int j : source_foot_joints) low = std::min(low, source_world(f, 3 * j + plan.up));
      lows[static_cast<size_t>(f)] = low;
    }
    std::sort(lows.begin(), lows.end());
    plan.source_floor = lows[static_cast<size_t>(frames - 1) / 100];
  }
  for (int s = 0; s < 2; ++s) {
    const int ankle = plan.source_feet[static_cast<size_t>(s)];
    const int toe = plan.source_toes[static_cast<size_t>(s)];
    double ankle_low = std::numeric_limits<double>::infinity();
    double toe_low = toe >= 0 ? std::numeric_limits<double>::infinity() : 0.0;
    for (int f = 0; f < frames; ++f) {
      ankle_low = std::min(ankle_low, source_world(f, 3 * ankle + plan.up) - plan.source_floor);
      if (toe >= 0)
        toe_low = std::min(toe_low, source_world(f, 3 * toe + plan.up) - plan.source_floor);
    }
    plan.source_ankle_low[static_cast<size_t>(s)] = ankle_low;
    plan.source_toe_low[static_cast<size_t>(s)] = toe_low;
  }
  return Status::Ok();
}

Result<Plan> MakePlan(const Clip& source, const Character& character, const JointMap& map,
                      const Eigen::MatrixXd& source_world) {
  Result<Plan> plan = MakePlanStructure(source, character, map);
  if (!plan.ok()) return plan;
  if (Status s = CalibratePlan(*plan, source, character, source_world); !s) return s.error();
  return plan;
}

// Planted ankle level of the source: its contacts' floor, else the 2nd percentile of the ankles.
double SourceAnkleLevel(const Eigen::MatrixXd& world, const Plan& plan,
                        const FootContacts& contacts) {
  if (contacts.found(0) && contacts.found(1))
    return 0.5 * (contacts.floor_height[0] + contacts.floor_height[1]);
  std::vector<double> heights;
  for (int f = 0; f < world.rows(); ++f) {
    for (int foot : plan.source_feet) heights.push_back(world(f, 3 * foot + plan.up));
  }
  std::sort(heights.begin(), heights.end());
  return heights[heights.size() / 50];
}

// The character's floor and planted ankle level where they come from the source's.
void SetFloors(Plan& plan, double source_ankle_level) {
  if (!plan.scaled_floor) return;
  plan.target_floor = plan.scale * plan.source_floor;
  plan.target_ankle_level = plan.scale * source_ankle_level;
}

// Weight of a foot's lock at every frame: 1 inside a contact run, fading to 0 over `ramp` frames;
// and the held place per frame (the run's mean of `targets`; only its horizontal part is used).
void LockTargets(const std::vector<std::uint8_t>& planted, int ramp,
                 const std::vector<Eigen::Vector3d>& targets, std::vector<double>& weight,
                 std::vector<Eigen::Vector3d>& held, int& runs) {
  const int frames = static_cast<int>(targets.size());
  weight.assign(static_cast<size_t>(frames), 0.0);
  held = targets;
  int f = 0;
  while (f < frames) {
    if (planted.empty() || !planted[static_cast<size_t>(f)]) {
      ++f;
      continue;
    }
    int e = f;
    while (e < frames && planted[static_cast<size_t>(e)]) ++e;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int k = f; k < e; ++k) mean += targets[static_cast<size_t>(k)];
    mean /= static_cast<double>(e - f);
    ++runs;
    for (int k = std::max(0, f - ramp); k < std::min(frames, e + ramp); ++k) {
      const int distance = k < f ? f - k : (k >= e ? k - e + 1 : 0);
      const double w = ramp > 0 ? std::max(0.0, 1.0 - static_cast<double>(distance) / (ramp + 1))
                                : (distance == 0 ? 1.0 : 0.0);
      // Smoothstep, so the lock eases in and out.
      const double eased = w * w * (3.0 - 2.0 * w);
      if (eased <= weight[static_cast<size_t>(k)]) continue;
      weight[static_cast<size_t>(k)] = eased;
      held[static_cast<size_t>(k)] = mean;
    }
    f = e;
  }
}

}  // namespace

Status RetargetSettings::Validate() const {
  if (!std::isfinite(ramp_s) || ramp_s < 0.0 || ramp_s > 2.0) {
    return MakeError("retarget ramp_s must lie in 0..2 seconds");
  }
  return contacts.Validate();
}

Result<RetargetResult> Retarget(const Clip& source, const Character& character, const JointMap& map,
                                const RetargetSettings& settings, const TaskContext& task) {
  if (Status s = settings.Validate(); !s) return s.error();
  if (Status s = source.Validate(); !s) return s.error();
  if (Status s = character.Validate(); !s) return s.error();
  Result<Plan> planned = MakePlanStructure(source, character, map);
  if (!planned.ok()) return planned.error();
  Plan& plan = *planned;
  const int n = character.joint_count();
  const int frames = source.frame_count();
  const int up = plan.up;
  std::array<int, 2> source_thigh{};
  std::array<int, 2> source_shin{};
  for (int s = 0; s < 2; ++s) {
    const Limb& leg = plan.roles.legs[static_cast<size_t>(s)];
    source_thigh[static_cast<size_t>(s)] = plan.src_of[static_cast<size_t>(leg.upper)];
    source_shin[static_cast<size_t>(s)] = plan.src_of[static_cast<size_t>(leg.lower)];
  }
  // Knee axes of the source legs in their thigh frames, from the most bent of 200 frames.
  std::array<Eigen::Vector3d, 2> knee_axis_local = {Eigen::Vector3d::UnitX(),
                                                    Eigen::Vector3d::UnitX()};
  WorldPose pose;
  {
    std::array<double, 2> best{-1.0, -1.0};
    const int step = std::max(1, frames / 200);
    for (int f = 0; f < frames; f += step) {
      ComputeWorldPose(source.skeleton, source.values.row(f), pose);
      for (int s = 0; s < 2; ++s) {
        const int hip = source_thigh[static_cast<size_t>(s)];
        const int knee = source_shin[static_cast<size_t>(s)];
        const int ankle = plan.source_feet[static_cast<size_t>(s)];
        const Eigen::Vector3d axis =
            (pose.positions.col(knee) - pose.positions.col(hip))
                .cross(pose.positions.col(ankle) - pose.positions.col(knee));
        if (axis.norm() > best[static_cast<size_t>(s)]) {
          best[static_cast<size_t>(s)] = axis.norm();
          knee_axis_local[static_cast<size_t>(s)] =
              pose.rotations[static_cast<size_t>(hip)].transpose() * axis.normalized();
        }
      }
    }
  }
  // One forward kinematics pass over the source: its world positions, and what both passes below
  // need of its rotations (the mapped joints' world rotations, the knee axes), kept as
  // quaternions.
  std::vector<int> mapped;
  for (int j = 0; j < n; ++j) {
    if (plan.src_of[static_cast<size_t>(j)] >= 0) mapped.push_back(j);
  }
  const size_t mapped_count = mapped.size();
  Eigen::MatrixXd source_world(frames, 3 * source.skeleton.joint_count());
  std::vector<Eigen::Quaterniond> mapped_rotations(static_cast<size_t>(frames) * mapped_count);
  std::array<std::vector<Eigen::Vector3d>, 2> knee_axes;
  for (auto& axes : knee_axes) axes.resize(static_cast<size_t>(frames));
  {
    // Each frame gathered into one contiguous row (the values are column-major), posed by a
    // forward kinematics specialised to the skeleton.
    const retarget_internal::SkeletonPoser poser(source.skeleton);
    std::vector<double> row;
    for (int f = 0; f < frames; ++f) {
      if ((f & 1023) == 0 && task.Cancelled()) return CancelledError();
      poser.GatherFrame(source.values, f, row);
      poser.Pose(row.data(), pose.rotations, pose.positions);
      for (int j = 0; j < source.skeleton.joint_count(); ++j) {
        source_world.block<1, 3>(f, 3 * j) = pose.positions.col(j).transpose();
      }
      for (size_t k = 0; k < mapped_count; ++k) {
        mapped_rotations[static_cast<size_t>(f) * mapped_count + k] =
            MappedRotation(plan, pose.rotations, pose.positions, static_cast<size_t>(mapped[k]));
      }
      for (int s = 0; s < 2; ++s) {
        knee_axes[static_cast<size_t>(s)][static_cast<size_t>(f)] =
            pose.rotations[static_cast<size_t>(source_thigh[static_cast<size_t>(s)])] *
            knee_axis_local[static_cast<size_t>(s)];
      }
    }
  }
  if (Status s = CalibratePlan(plan, source, character, source_world); !s) return s.error();
  const FootContacts contacts = DetectFootContacts(source, source_world, settings.contacts);
  const double ankle_level = SourceAnkleLevel(source_world, plan, contacts);
  SetFloors(plan, ankle_level);

  // Source point -> character point: scaled about the scene origin across (the stride and the
  // place on the floor) and about the planted ankle levels up, so planted ankles land at the
  // character's planted ankle height whatever the feet's proportions.
  auto map_point = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    Eigen::Vector3d out = plan.scale * p;
    out[up] = plan.target_ankle_level + plan.scale * (p[up] - ankle_level);
    return out;
  };

  RetargetReport report;
  report.scale = plan.scale;
  report.mapped_joints = static_cast<int>(map.pairs.size());
  RetargetResult result;
  result.clip.skeleton = plan.clip_skeleton;
  result.clip.frame_rate_hz = source.frame_rate_hz;
  result.clip.name = source.name;
  // Not zeroed: pass 2 writes every channel (each joint's rotations, constant or per frame, and
  // its positions; see the channel slots below).
  result.clip.values.resize(frames, result.clip.skeleton.channel_count());
  const Skeleton& out = result.clip.skeleton;
  std::vector<Eigen::Matrix3d> world(static_cast<size_t>(n));
  Eigen::Matrix3Xd positions(3, n);
  std::vector<Eigen::Vector3d> previous_euler(static_cast<size_t>(n), Eigen::Vector3d::Zero());
  const EulerAxes zxy = {2, 0, 1};
  auto source_at = [&](int f, int j) -> Eigen::Vector3d {
    return source_world.block<1, 3>(f, 3 * j).transpose();
  };

  // What each pass poses: pass 1 only the joints down to the ankles; pass 2 every joint, then
  // again the legs after the IK and the feet after raising a toe.
  const std::vector<int> all_joints = AllJoints(character);
  const std::vector<int> to_ankles =
      JointsAbove(character, {plan.roles.legs[0].end, plan.roles.legs[1].end});
  const std::vector<int> legs_below =
      JointsBelow(character, {plan.roles.legs[0].upper, plan.roles.legs[1].upper});
  const std::vector<int> feet_below =
      JointsBelow(character, {plan.roles.legs[0].end, plan.roles.legs[1].end});
  std::vector<size_t> mapped_to_ankles;  // indices into `mapped`
  for (size_t k = 0; k < mapped_count; ++k) {
    if (std::binary_search(to_ankles.begin(), to_ankles.end(), mapped[k]))
      mapped_to_ankles.push_back(k);
  }
  std::vector<size_t> every_mapped(mapped_count);
  for (size_t k = 0; k < mapped_count; ++k) every_mapped[k] = k;

  // The pose of frame f from the bone directions alone (no IK) for `joints` (`mapped_used`: the
  // mapped ones among them); returns the hips' place.
  auto direction_pose = [&](int f, const Eigen::Vector3d& shift,
                            const std::vector<size_t>& mapped_used,
                            const std::vector<int>& joints) -> Eigen::Vector3d {
    for (const size_t k : mapped_used) {
      world[static_cast<size_t>(mapped[k])] =
          mapped_rotations[static_cast<size_t>(f) * mapped_count + k].toRotationMatrix();
    }
    Eigen::Vector3d hips_position = map_point(source_at(f, plan.source_hips));
    hips_position += shift;
    Propagate(plan, character, hips_position, joints, world, positions);
    return hips_position;
  };

  // Pass 1: where the ankles land from the directions alone; the locks hold them over contacts.
  std::array<std::vector<Eigen::Vector3d>, 2> fk_ankle;
  std::array<std::vector<double>, 2> mapped_height;
  for (int s = 0; s < 2; ++s) {
    fk_ankle[static_cast<size_t>(s)].resize(static_cast<size_t>(frames));
    mapped_height[static_cast<size_t>(s)].resize(static_cast<size_t>(frames));
  }
  for (int f = 0; f < frames; ++f) {
    if ((f & 255) == 0) {
      if (task.Cancelled()) return CancelledError();
      task.Report(0.5 * f / frames);
    }
    direction_pose(f, Eigen::Vector3d::Zero(), mapped_to_ankles, to_ankles);
    for (int s = 0; s < 2; ++s) {
      fk_ankle[static_cast<size_t>(s)][static_cast<size_t>(f)] =
          positions.col(plan.roles.legs[static_cast<size_t>(s)].end);
      mapped_height[static_cast<size_t>(s)][static_cast<size_t>(f)] =
          map_point(source_at(f, plan.source_feet[static_cast<size_t>(s)]))[up];
    }
  }
  const int ramp = static_cast<int>(std::lround(settings.ramp_s * source.frame_rate_hz));
  // Floor limits: an ankle stays above half its planted height and a toe above the floor, unless
  // the source's own go lower (scaled).
  std::array<double, 2> lowest_ankle{};
  std::array<double, 2> lowest_toe{};
  for (int s = 0; s < 2; ++s) {
    // As far below the character's floor as the source's lowest ankle and toe go below its own
    // (scaled), and no further.
    lowest_ankle[static_cast<size_t>(s)] =
        plan.target_floor + std::min(0.5 * (plan.target_ankle_level - plan.target_floor),
                                     plan.scale * plan.source_ankle_low[static_cast<size_t>(s)]);
    lowest_toe[static_cast<size_t>(s)] =
        plan.target_floor + std::min(0.0, plan.scale * plan.source_toe_low[static_cast<size_t>(s)]);
  }
  std::array<std::vector<double>, 2> lock_weight;
  std::array<std::vector<Eigen::Vector3d>, 2> held;
  for (int s = 0; s < 2; ++s) {
    const std::vector<std::uint8_t> planted = settings.plant_feet && contacts.found(s)
                                                  ? contacts.planted[static_cast<size_t>(s)]
                                                  : std::vector<std::uint8_t>{};
    LockTargets(planted, ramp, fk_ankle[static_cast<size_t>(s)],
                lock_weight[static_cast<size_t>(s)], held[static_cast<size_t>(s)],
                report.locked_runs);
  }

  // The hips' place: where the proportions differ (KayKit's thighs are 1.5 shins, the CMU
  // dancers' 0.8) the same bone directions put the ankles elsewhere than the source's scaled
  // ankles. The hips are moved by the difference for the planted feet (up: to the scaled source
  // height; across: to the held place of the contact; the mean where both are planted),
  // interpolated between contacts and smoothed over the ramp, so the supporting foot stands still
  // on the floor without bending the legs away from the source's directions.
  std::vector<Eigen::Vector3d> lift(static_cast<size_t>(frames), Eigen::Vector3d::Zero());
  {
    std::vector<Eigen::Vector3d> known(static_cast<size_t>(frames), Eigen::Vector3d::Zero());
    std::vector<bool> has(static_cast<size_t>(frames), false);
    for (int f = 0; f < frames; ++f) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int count = 0;
      for (int s = 0; s < 2; ++s) {
        if (!contacts.found(s) || !contacts.planted[static_cast<size_t>(s)][static_cast<size_t>(f)])
          continue;
        const Eigen::Vector3d& fk = fk_ankle[static_cast<size_t>(s)][static_cast<size_t>(f)];
        Eigen::Vector3d d =
            settings.plant_feet
                ? Eigen::Vector3d(held[static_cast<size_t>(s)][static_cast<size_t>(f)] - fk)
                : Eigen::Vector3d::Zero();
        d[up] = mapped_height[static_cast<size_t>(s)][static_cast<size_t>(f)] - fk[up];
        sum += d;
        ++count;
      }
      if (count > 0) {
        known[static_cast<size_t>(f)] = sum / count;
        has[static_cast<size_t>(f)] = true;
      }
    }
    int last = -1;
    for (int f = 0; f <= frames; ++f) {
      if (f < frames && !has[static_cast<size_t>(f)]) continue;
      // Frames (last, f) have no contact: linear between the neighbouring known values.
      for (int k = last + 1; k < f; ++k) {
        if (last >= 0 && f < frames) {
          const double t = static_cast<double>(k - last) / static_cast<double>(f - last);
          lift[static_cast<size_t>(k)] =
              (1.0 - t) * known[static_cast<size_t>(last)] + t * known[static_cast<size_t>(f)];
        } else if (last >= 0) {
          lift[static_cast<size_t>(k)] = known[static_cast<size_t>(last)];
        } else if (f < frames) {
          lift[static_cast<size_t>(k)] = known[static_cast<size_t>(f)];
        }
      }
      if (f < frames) lift[static_cast<size_t>(f)] = known[static_cast<size_t>(f)];
      last = f;
    }
    if (ramp > 0) {
      std::vector<Eigen::Vector3d> smooth(lift.size());
      for (int f = 0; f < frames; ++f) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int count = 0;
        for (int k = std::max(0, f - ramp); k <= std::min(frames - 1, f + ramp); ++k, ++count)
          sum += lift[static_cast<size_t>(k)];
        smooth[static_cast<size_t>(f)] = sum / count;
      }
      lift = std::move(smooth);
    }
  }

  // Where each joint's channels go. An unmapped joint keeps its rest rotation relative to its
  // parent (Propagate), so its rotation channels are the same on every frame: those of the first
  // frame (not of the rest rotation itself, whose half turns can come out as -180 where a posed
  // frame gives +180 by rounding).
  struct ChannelSlot {
    int joint = -1;
    int rotation = -1;  // Zrotation column when it changes from frame to frame
    int position = -1;  // Xposition column
  };
  std::vector<ChannelSlot> moving_slots;
  std::vector<ChannelSlot> resting_slots;  // their rotations: from the first frame
  for (int j = 0; j < n; ++j) {
    const Joint& joint = out.joints[static_cast<size_t>(j)];
    if (joint.end_site) continue;
    const int rz = out.ChannelColumn(j, Channel::kZrotation);
    if (plan.src_of[static_cast<size_t>(j)] < 0) resting_slots.push_back({j, rz, -1});
    const ChannelSlot slot{j, plan.src_of[static_cast<size_t>(j)] >= 0 ? rz : -1,
                           out.ChannelColumn(j, Channel::kXposition)};
    if (slot.rotation >= 0 || slot.position >= 0) moving_slots.push_back(slot);
  }

  // The Euler decompositions of the moving rotations, all of a frame's at once.
  std::vector<retarget_internal::ZxyJob> euler_jobs;
  for (const ChannelSlot& slot : moving_slots) {
    if (slot.rotation < 0) continue;
    const int parent = out.joints[static_cast<size_t>(slot.joint)].parent;
    euler_jobs.push_back({parent < 0 ? nullptr : &world[static_cast<size_t>(parent)],
                          &world[static_cast<size_t>(slot.joint)],
                          &previous_euler[static_cast<size_t>(slot.joint)]});
  }
  std::vector<double> euler_scratch;

  // Pass 2: the same poses with the legs solved onto the held ankles.
  for (int f = 0; f < frames; ++f) {
    if ((f & 255) == 0) {
      if (task.Cancelled()) return CancelledError();
      task.Report(0.5 + 0.5 * f / frames);
    }
    const Eigen::Vector3d hips_position =
        direction_pose(f, lift[static_cast<size_t>(f)], every_mapped, all_joints);
    bool solved = false;
    for (int s = 0; s < 2; ++s) {
      const Limb& leg = plan.roles.legs[static_cast<size_t>(s)];
      const double w = lock_weight[static_cast<size_t>(s)][static_cast<size_t>(f)];
      const Eigen::Vector3d ankle = positions.col(leg.end);
      Eigen::Vector3d target =
          (1.0 - w) * ankle + w * held[static_cast<size_t>(s)][static_cast<size_t>(f)];
      target[up] = std::max(ankle[up], lowest_ankle[static_cast<size_t>(s)]);
      if ((target - ankle).norm() < 1e-9 * plan.target_leg) continue;
      const Eigen::Vector3d& axis = knee_axes[static_cast<size_t>(s)][static_cast<size_t>(f)];
      const TwoBoneSolution solution =
          SolveTwoBone(positions.col(leg.upper), positions.col(leg.lower), ankle, target, axis);
      report.unreachable_frames += solution.reached ? 0 : 1;
      world[static_cast<size_t>(leg.upper)] =
          solution.hip_delta * world[static_cast<size_t>(leg.upper)];
      world[static_cast<size_t>(leg.lower)] =
          solution.hip_delta * solution.knee_delta * world[static_cast<size_t>(leg.lower)];
      solved = true;
    }
    if (solved) Propagate(plan, character, hips_position, legs_below, world, positions);
    // A toe below the floor (a foot longer than the source's, pointing down) is raised to it by
    // turning the foot about the ankle: the foot flattens, the legs keep their directions.
    bool turned = false;
    for (int s = 0; s < 2; ++s) {
      const Limb& leg = plan.roles.legs[static_cast<size_t>(s)];
      const double floor = lowest_toe[static_cast<size_t>(s)];
      if (leg.tip < 0 || positions(up, leg.tip) >= floor) continue;
      const Eigen::Vector3d foot = positions.col(leg.tip) - positions.col(leg.end);
      const double length = foot.norm();
      const double drop = floor - positions(up, leg.end);  // wanted foot[up]
      if (length < 1e-12 || std::abs(drop) > length) continue;
      Eigen::Vector3d across = foot;
      across[up] = 0.0;
      if (across.norm() < 1e-12) continue;
      Eigen::Vector3d wanted = across.normalized() * std::sqrt(length * length - drop * drop);
      wanted[up] = drop;
      world[static_cast<size_t>(leg.end)] =
          MinimalRotation(foot, wanted) * world[static_cast<size_t>(leg.end)];
      turned = true;
    }
    if (turned) Propagate(plan, character, hips_position, feet_below, world, positions);
    // Channels: the rotations of the mapped joints (the others are constant), the positions.
    if (f == 0) {
      for (const ChannelSlot& slot : resting_slots) {
        const int parent = out.joints[static_cast<size_t>(slot.joint)].parent;
        const Eigen::Matrix3d local =
            parent < 0 ? world[static_cast<size_t>(slot.joint)]
                       : Eigen::Matrix3d(world[static_cast<size_t>(parent)].transpose() *
                                         world[static_cast<size_t>(slot.joint)]);
        const Eigen::Vector3d euler = MatrixToEuler(zxy, local);
        for (int k = 0; k < 3; ++k) result.clip.values.col(slot.rotation + k).setConstant(euler[k]);
      }
    }
    retarget_internal::ManyEulerZxy(euler_jobs, euler_scratch);
    for (const ChannelSlot& slot : moving_slots) {
      const int j = slot.joint;
      const int parent = out.joints[static_cast<size_t>(j)].parent;
      if (slot.rotation >= 0) {
        const Eigen::Vector3d& euler = previous_euler[static_cast<size_t>(j)];
        for (int k = 0; k < 3; ++k) result.clip.values(f, slot.rotation + k) = euler[k];
      }
      if (slot.position >= 0) {
        const Eigen::Vector3d t =
            parent < 0 ? Eigen::Vector3d(positions.col(j))
                       : Eigen::Vector3d(world[static_cast<size_t>(parent)].transpose() *
                                         (positions.col(j) - positions.col(parent)));
        for (int k = 0; k < 3; ++k) result.clip.values(f, slot.position + k) = t[k];
      }
    }
  }
  if (plan.roles.by_name) {
    report.notes.push_back("character roles found by name");
  } else {
    report.notes.push_back("character roles found from the skeleton's structure");
  }
  task.Report(1.0);
  result.report = std::move(report);
  return result;
}

Result<RetargetQuality> MeasureRetarget(const Clip& source, const Character& character,
                                        const JointMap& map, const Clip& retargeted,
                                        const RetargetSettings& settings) {
  const Eigen::MatrixXd sw = WorldPositions(source);
  Result<Plan> planned = MakePlan(source, character, map, sw);
  if (!planned.ok()) return planned.error();
  Plan& plan = *planned;
  if (retargeted.frame_count() != source.frame_count()) {
    return MakeError("the retargeted clip has " + std::to_string(retargeted.frame_count()) +
                     " frames, the source " + std::to_string(source.frame_count()));
  }
  const int n = character.joint_count();
  const int frames = source.frame_count();
  const int up = plan.up;
  const Eigen::MatrixXd tw = WorldPositions(retargeted);
  auto sp = [&](int f, int j) -> Eigen::Vector3d { return sw.block<1, 3>(f, 3 * j).transpose(); };
  auto tp = [&](int f, int j) -> Eigen::Vector3d { return tw.block<1, 3>(f, 3 * j).transpose(); };
  RetargetQuality q;
  std::vector<double> all;
  auto percentile = [](std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1,
                      static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5))];
  };
  for (int j = 0; j < n; ++j) {
    const int c = plan.next[static_cast<size_t>(j)];
    const int sj = plan.src_of[static_cast<size_t>(j)];
    if (c < 0 || sj < 0 || !plan.measured[static_cast<size_t>(j)]) continue;
    const int sc = plan.src_of[static_cast<size_t>(c)];
    std::vector<double> angles(static_cast<size_t>(frames));
    for (int f = 0; f < frames; ++f) {
      const Eigen::Vector3d a = tp(f, c) - tp(f, j);
      const Eigen::Vector3d b = sp(f, sc) - sp(f, sj);
      const double cosine = std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0);
      angles[static_cast<size_t>(f)] = std::acos(cosine) * kRadToDeg;
    }
    q.bones.push_back({character.joints[static_cast<size_t>(j)].name, percentile(angles, 0.5),
                       percentile(angles, 0.95)});
    all.insert(all.end(), angles.begin(), angles.end());
  }
  q.direction_median_deg = percentile(all, 0.5);
  q.direction_p95_deg = percentile(all, 0.95);
  q.direction_max_deg = all.empty() ? 0.0 : *std::max_element(all.begin(), all.end());
  // Sliding over the source's planted frames.
  const FootContacts contacts = DetectFootContacts(source, sw, settings.contacts);
  SetFloors(plan, SourceAnkleLevel(sw, plan, contacts));
  double source_speed = 0.0;
  double target_speed = 0.0;
  int planted_frames = 0;
  for (int s = 0; s < 2; ++s) {
    if (!contacts.found(s)) continue;
    const int sf = plan.source_feet[static_cast<size_t>(s)];
    const int tf = plan.roles.legs[static_cast<size_t>(s)].end;
    for (int f = 1; f < frames; ++f) {
      if (!contacts.planted[static_cast<size_t>(s)][static_cast<size_t>(f)] ||
          !contacts.planted[static_cast<size_t>(s)][static_cast<size_t>(f - 1)]) {
        continue;
      }
      Eigen::Vector3d ds = sp(f, sf) - sp(f - 1, sf);
      Eigen::Vector3d dt = tp(f, tf) - tp(f - 1, tf);
      ds[up] = 0.0;
      dt[up] = 0.0;
      source_speed += ds.norm();
      target_speed += dt.norm();
      ++planted_frames;
    }
  }
  if (planted_frames > 0) {
    const double per_second = source.frame_rate_hz / planted_frames;
    q.source_sliding = source_speed * per_second / plan.source_leg;
    q.target_sliding = target_speed * per_second / plan.target_leg;
    q.sliding_ratio = q.source_sliding > 0.0 ? q.target_sliding / q.source_sliding : 0.0;
  }
  // Lowest feet, each above its own floor (Plan: the rest pose's lowest foot point where the rest
  // pose stands, else where the feet go).
  const double source_floor = plan.source_floor;
  q.source_lowest_foot = std::numeric_limits<double>::infinity();
  q.target_lowest_foot = std::numeric_limits<double>::infinity();
  for (int s = 0; s < 2; ++s) {
    const Limb& leg = plan.roles.legs[static_cast<size_t>(s)];
    for (int f = 0; f < frames; ++f) {
      for (int tj : {leg.end, leg.tip}) {
        if (tj < 0) continue;
        q.target_lowest_foot =
            std::min(q.target_lowest_foot, (tp(f, tj)[up] - plan.target_floor) / plan.target_leg);
        const int sj = plan.src_of[static_cast<size_t>(tj)];
        if (sj >= 0)
          q.source_lowest_foot =
              std::min(q.source_lowest_foot, (sp(f, sj)[up] - source_floor) / plan.source_leg);
      }
    }
  }
  return q;
}

}  // namespace choros
