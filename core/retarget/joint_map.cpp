#include "core/retarget/joint_map.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "core/base/file_util.h"
#include "core/motion/kinematics.h"

namespace choros {
namespace {

enum class Part {
  kNone,
  kHips,
  kHead,
  kShoulder,
  kUpperArm,
  kForearm,
  kHand,
  kThigh,
  kShin,
  kFoot,
  kToe
};
enum Side { kCenter = -1, kLeft = 0, kRight = 1 };

// Words of a joint name: the part after the last ':' (mixamorig:), split at separators, at
// lower-to-upper case changes and before an upper-case letter followed by a lower-case one
// (LHipJoint -> L Hip Joint), and between letters and digits; lower-cased.
std::vector<std::string> NameWords(const std::string& full) {
  const size_t colon = full.rfind(':');
  const std::string name = colon == std::string::npos ? full : full.substr(colon + 1);
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) words.push_back(word);
    word.clear();
  };
  for (size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    if (!word.empty()) {
      const unsigned char prev = static_cast<unsigned char>(name[i - 1]);
      const bool next_lower =
          i + 1 < name.size() && std::islower(static_cast<unsigned char>(name[i + 1]));
      if ((std::isupper(c) && std::islower(prev)) ||
          (std::isupper(c) && std::isupper(prev) && next_lower) ||
          (std::isdigit(c) != 0) != (std::isdigit(prev) != 0)) {
        flush();
      }
    }
    word += static_cast<char>(std::tolower(c));
  }
  flush();
  return words;
}

struct NameClass {
  Part part = Part::kNone;
  int side = kCenter;
};

bool Has(const std::vector<std::string>& words, const char* w) {
  return std::find(words.begin(), words.end(), w) != words.end();
}

NameClass ClassifyName(const std::string& name) {
  std::vector<std::string> words = NameWords(name);
  NameClass out;
  std::vector<std::string> rest;
  for (const std::string& w : words) {
    if (w == "l" || w == "left") {
      out.side = kLeft;
    } else if (w == "r" || w == "right") {
      out.side = kRight;
    } else if (w.size() > 4 && w.rfind("left", 0) == 0) {  // "leftarm"
      out.side = kLeft;
      rest.push_back(w.substr(4));
    } else if (w.size() > 5 && w.rfind("right", 0) == 0) {
      out.side = kRight;
      rest.push_back(w.substr(5));
    } else if (std::isdigit(static_cast<unsigned char>(w[0])) == 0) {
      rest.push_back(w);
    }
  }
  // IK targets, controls, twist and helper bones, fingers and props are never body roles.
  for (const char* word :
       {"ik", "fk", "end", "nub", "site", "top", "mch", "org", "mesh", "eye", "jaw"}) {
    if (Has(rest, word)) return {};
  }
  std::string joined;
  for (const std::string& w : rest) joined += w;
  if (joined.empty()) return {};
  for (const char* part :
       {"control", "ctrl", "pole", "target", "roll", "slot", "twist", "thumb", "index", "middle",
        "ring", "pinky", "finger", "weapon", "prop", "tongue"}) {
    if (joined.find(part) != std::string::npos) return {};
  }
  auto contains = [&](const char* s) { return joined.find(s) != std::string::npos; };
  if (out.side == kCenter) {
    if (joined == "hips" || joined == "hip" || joined == "pelvis" || joined == "defhips")
      out.part = Part::kHips;
    if (joined == "head") out.part = Part::kHead;
    return out;
  }
  if (contains("upleg") || contains("thigh") || contains("upperleg") || joined == "legupper") {
    out.part = Part::kThigh;
  } else if (contains("shin") || contains("calf") || contains("lowerleg") || contains("knee") ||
             joined == "leg" || joined == "leglower") {
    out.part = Part::kShin;
  } else if (contains("foot") || contains("ankle")) {
    out.part = Part::kFoot;
  } else if (contains("toe") || contains("ball")) {
    out.part = Part::kToe;
  } else if (contains("shoulder") || contains("clavicle") || contains("collar")) {
    out.part = Part::kShoulder;
  } else if (contains("upperarm") || contains("shldr") || joined == "arm" || joined == "armupper") {
    out.part = Part::kUpperArm;
  } else if (contains("forearm") || contains("lowerarm") || contains("elbow") ||
             joined == "armlower") {
    out.part = Part::kForearm;
  } else if (contains("hand") || contains("wrist")) {
    out.part = Part::kHand;
  }
  // "wrist" and "hand" both name the hand; where a rig has both (KayKit: wrist.l -> hand.l) the
  // higher one in the hierarchy is taken (FindByName picks the shallowest).
  return out;
}

std::vector<int> Depths(const RigView& rig) {
  std::vector<int> depth(static_cast<size_t>(rig.size()), 0);
  for (int j = 0; j < rig.size(); ++j) {
    const int p = rig.parents[static_cast<size_t>(j)];
    if (p >= 0) depth[static_cast<size_t>(j)] = depth[static_cast<size_t>(p)] + 1;
  }
  return depth;
}

bool IsAncestor(const RigView& rig, int ancestor, int joint) {
  for (int j = joint; j >= 0; j = rig.parents[static_cast<size_t>(j)]) {
    if (j == ancestor) return true;
  }
  return false;
}

// Path from `from` (exclusive) down to `to` (inclusive); empty when `to` is not below `from`.
std::vector<int> PathDown(const RigView& rig, int from, int to) {
  std::vector<int> path;
  for (int j = to; j >= 0 && j != from; j = rig.parents[static_cast<size_t>(j)]) path.push_back(j);
  if (!IsAncestor(rig, from, to) || from == to) return {};
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<std::vector<int>> UsableChildren(const RigView& rig) {
  std::vector<std::vector<int>> children(static_cast<size_t>(rig.size()));
  for (int j = 0; j < rig.size(); ++j) {
    const int p = rig.parents[static_cast<size_t>(j)];
    if (p >= 0 && rig.usable[static_cast<size_t>(j)]) children[static_cast<size_t>(p)].push_back(j);
  }
  return children;
}

Result<HumanoidRoles> RolesByName(const RigView& rig) {
  HumanoidRoles roles;
  const std::vector<int> depth = Depths(rig);
  std::map<std::pair<Part, int>, int> best;
  for (int j = 0; j < rig.size(); ++j) {
    if (!rig.usable[static_cast<size_t>(j)]) continue;
    const NameClass c = ClassifyName(rig.names[static_cast<size_t>(j)]);
    if (c.part == Part::kNone) continue;
    auto [it, inserted] = best.emplace(std::make_pair(c.part, c.side), j);
    if (!inserted && depth[static_cast<size_t>(j)] < depth[static_cast<size_t>(it->second)])
      it->second = j;
  }
  auto get = [&](Part p, int side) {
    auto it = best.find({p, side});
    return it == best.end() ? -1 : it->second;
  };
  roles.hips = get(Part::kHips, kCenter);
  roles.head = get(Part::kHead, kCenter);
  for (int s = 0; s < 2; ++s) {
    Limb& leg = roles.legs[static_cast<size_t>(s)];
    leg.upper = get(Part::kThigh, s);
    leg.lower = get(Part::kShin, s);
    leg.end = get(Part::kFoot, s);
    leg.tip = get(Part::kToe, s);
    Limb& arm = roles.arms[static_cast<size_t>(s)];
    arm.root = get(Part::kShoulder, s);
    arm.upper = get(Part::kUpperArm, s);
    arm.lower = get(Part::kForearm, s);
    arm.end = get(Part::kHand, s);
    // A chain must run down the hierarchy: thigh above shin above foot above toe.
    auto chain_ok = [&](const Limb& l) {
      return l.found() && IsAncestor(rig, l.upper, l.lower) && IsAncestor(rig, l.lower, l.end) &&
             l.upper != l.lower && l.lower != l.end;
    };
    if (!chain_ok(leg)) leg = {};
    if (leg.tip >= 0 && !IsAncestor(rig, leg.end, leg.tip)) leg.tip = -1;
    if (!chain_ok(arm)) arm = {};
    if (arm.root >= 0 && !IsAncestor(rig, arm.root, arm.upper)) arm.root = -1;
  }
  if (!roles.legs[0].found() || !roles.legs[1].found())
    return MakeFileError(rig.file, 0, 0, "legs not named");
  if (roles.hips < 0 || !IsAncestor(rig, roles.hips, roles.legs[0].upper) ||
      !IsAncestor(rig, roles.hips, roles.legs[1].upper)) {
    // The hips are where the legs meet.
    std::vector<int> a = PathDown(rig, -1, roles.legs[0].upper);
    int common = -1;
    for (int j : a) {
      if (IsAncestor(rig, j, roles.legs[1].upper)) common = j;
    }
    roles.hips = common;
  }
  if (roles.hips < 0) return MakeFileError(rig.file, 0, 0, "the legs do not meet at a hip joint");
  return roles;
}

// Walks down single-child chains from `start` to the first joint with no or several usable
// children.
std::vector<int> SingleChain(const std::vector<std::vector<int>>& children, int start) {
  std::vector<int> chain = {start};
  while (children[static_cast<size_t>(chain.back())].size() == 1) {
    chain.push_back(children[static_cast<size_t>(chain.back())][0]);
  }
  return chain;
}

// In a chain of joints, the index i whose two bones i -> i+1 -> i+2 are together the longest (the
// thigh and shin of a leg, the upper arm and forearm of an arm); -1 for fewer than three joints.
int LongestPair(const RigView& rig, const std::vector<int>& chain) {
  int best = -1;
  double best_length = -1.0;
  for (size_t i = 0; i + 2 < chain.size(); ++i) {
    const double length =
        (rig.rest_positions.col(chain[i + 1]) - rig.rest_positions.col(chain[i])).norm() +
        (rig.rest_positions.col(chain[i + 2]) - rig.rest_positions.col(chain[i + 1])).norm();
    if (length > best_length * (1.0 + 1e-9)) {
      best_length = length;
      best = static_cast<int>(i);
    }
  }
  return best;
}

Result<HumanoidRoles> RolesByStructure(const RigView& rig) {
  HumanoidRoles roles;
  roles.by_name = false;
  const int up = rig.up_axis;
  const std::vector<std::vector<int>> children = UsableChildren(rig);
  auto height = [&](int j) { return rig.rest_positions(up, j); };
  // Lowest point of every subtree.
  std::vector<int> lowest(static_cast<size_t>(rig.size()), -1);
  for (int j = rig.size() - 1; j >= 0; --j) {
    if (!rig.usable[static_cast<size_t>(j)]) continue;
    int low = j;
    for (int c : children[static_cast<size_t>(j)]) {
      if (height(lowest[static_cast<size_t>(c)]) < height(low))
        low = lowest[static_cast<size_t>(c)];
    }
    lowest[static_cast<size_t>(j)] = low;
  }
  // The hips: the deepest joint with two child branches that both reach far below it (legs), so
  // that the body's lowest points hang from it.
  const double extent =
      (rig.rest_positions.rowwise().maxCoeff() - rig.rest_positions.rowwise().minCoeff())
          .maxCoeff();
  int hips = -1;
  std::array<int, 2> leg_roots{-1, -1};
  for (int j = 0; j < rig.size(); ++j) {
    if (!rig.usable[static_cast<size_t>(j)]) continue;
    std::vector<int> down;
    for (int c : children[static_cast<size_t>(j)]) {
      if (height(j) - height(lowest[static_cast<size_t>(c)]) > 0.25 * extent) down.push_back(c);
    }
    if (down.size() == 2) {
      hips = j;
      leg_roots = {down[0], down[1]};
      break;  // parents precede children: the first such joint is the highest
    }
  }
  if (hips < 0)
    return MakeFileError(rig.file, 0, 0,
                         "cannot find the legs: no joint has two chains reaching the floor");
  roles.hips = hips;
  // Head: the highest point of the remaining branches.
  int head_branch = -1;
  for (int c : children[static_cast<size_t>(hips)]) {
    if (c == leg_roots[0] || c == leg_roots[1]) continue;
    if (head_branch < 0 || height(c) > height(head_branch)) head_branch = c;
  }
  if (head_branch < 0) return MakeFileError(rig.file, 0, 0, "cannot find the spine above the hips");
  int head = head_branch;
  for (int j = 0; j < rig.size(); ++j) {
    if (rig.usable[static_cast<size_t>(j)] && IsAncestor(rig, head_branch, j) &&
        height(j) > height(head))
      head = j;
  }
  roles.head = head;
  // Chest: the last joint on the path to the head with more than one usable child.
  const std::vector<int> to_head = PathDown(rig, hips, head);
  int chest = -1;
  for (int j : to_head) {
    if (children[static_cast<size_t>(j)].size() >= 3) chest = j;
  }
  // Legs: single chains down from each leg root; the last joint pointing more forward than down
  // is the toe.
  std::array<std::vector<int>, 2> leg_chains;
  for (int s = 0; s < 2; ++s)
    leg_chains[static_cast<size_t>(s)] = SingleChain(children, leg_roots[static_cast<size_t>(s)]);
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  std::array<Limb, 2> legs;
  for (int s = 0; s < 2; ++s) {
    const std::vector<int>& c = leg_chains[static_cast<size_t>(s)];
    const int i = LongestPair(rig, c);
    if (i < 0)
      return MakeFileError(rig.file, 0, 0,
                           "cannot find the legs: a leg chain has fewer than three joints");
    const size_t k = static_cast<size_t>(i);
    Limb& leg = legs[static_cast<size_t>(s)];
    leg = {-1, c[k], c[k + 1], c[k + 2], k + 3 < c.size() ? c[k + 3] : -1};
    if (leg.tip >= 0) {
      Eigen::Vector3d h = rig.rest_positions.col(leg.tip) - rig.rest_positions.col(leg.end);
      h[up] = 0.0;
      forward += h;
    }
  }
  // Arms: the chest's other branches, the two reaching farthest sideways.
  std::vector<std::pair<double, std::vector<int>>> arm_chains;
  if (chest >= 0) {
    for (int c : children[static_cast<size_t>(chest)]) {
      if (std::find(to_head.begin(), to_head.end(), c) != to_head.end()) continue;
      std::vector<int> chain = SingleChain(children, c);
      Eigen::Vector3d reach = rig.rest_positions.col(chain.back()) - rig.rest_positions.col(chest);
      reach[up] = 0.0;
      arm_chains.push_back({reach.norm(), chain});
    }
    std::sort(arm_chains.begin(), arm_chains.end(),
              [](const auto& a, const auto& b) { return a.first > b.first; });
  }
  if (forward.norm() < 1e-9) {
    // No toes: glTF's convention, +Z forward.
    forward = Eigen::Vector3d::Zero();
    forward[(up + 1) % 3] = 1.0;  // Y up: +Z
  }
  Eigen::Vector3d up_vector = Eigen::Vector3d::Zero();
  up_vector[up] = 1.0;
  const Eigen::Vector3d left = up_vector.cross(forward.normalized());
  auto is_left = [&](int j) {
    return (rig.rest_positions.col(j) - rig.rest_positions.col(hips)).dot(left) > 0.0;
  };
  const bool first_left = is_left(legs[0].end);
  roles.legs[0] = first_left ? legs[0] : legs[1];
  roles.legs[1] = first_left ? legs[1] : legs[0];
  if (arm_chains.size() >= 2) {
    std::array<Limb, 2> arms;
    for (int s = 0; s < 2; ++s) {
      const std::vector<int>& c = arm_chains[static_cast<size_t>(s)].second;
      const int i = LongestPair(rig, c);
      if (i < 0) continue;
      const size_t k = static_cast<size_t>(i);
      arms[static_cast<size_t>(s)] = {k > 0 ? c[k - 1] : -1, c[k], c[k + 1], c[k + 2], -1};
    }
    const bool arm_left = arms[0].found() && is_left(arms[0].end);
    roles.arms[0] = arm_left ? arms[0] : arms[1];
    roles.arms[1] = arm_left ? arms[1] : arms[0];
  }
  return roles;
}

// Spine (hips to chest) and neck (chest to head) of roles whose limbs and head are known.
void FillSpine(const RigView& rig, HumanoidRoles& roles) {
  roles.spine.clear();
  roles.neck.clear();
  if (roles.hips < 0) return;
  int chest = -1;
  for (const Limb& arm : roles.arms) {
    const int top = arm.root >= 0 ? arm.root : arm.upper;
    if (top < 0) continue;
    const int parent = rig.parents[static_cast<size_t>(top)];
    if (parent >= 0 && IsAncestor(rig, roles.hips, parent) && parent != roles.hips) chest = parent;
  }
  if (roles.head < 0) return;
  const std::vector<int> to_head = PathDown(rig, roles.hips, roles.head);
  if (to_head.empty()) return;
  bool above_chest = chest < 0;
  for (size_t i = 0; i + 1 < to_head.size(); ++i) {
    const int j = to_head[i];
    if (!rig.usable[static_cast<size_t>(j)]) continue;
    if (above_chest) {
      roles.neck.push_back(j);
    } else {
      roles.spine.push_back(j);
    }
    if (j == chest) above_chest = true;
  }
  if (chest < 0 && !roles.neck.empty()) {
    // No arms: every joint below the head but the last counts as spine.
    roles.spine.assign(roles.neck.begin(), roles.neck.end() - 1);
    roles.neck.erase(roles.neck.begin(), roles.neck.end() - 1);
  }
}

std::string SideSuffix(int s) { return s == 0 ? ".l" : ".r"; }

}  // namespace

std::string HumanoidRoles::RoleOf(int joint) const {
  if (joint < 0) return "";
  if (joint == hips) return "hips";
  if (joint == head) return "head";
  for (size_t i = 0; i < spine.size(); ++i) {
    if (spine[i] == joint) return i + 1 == spine.size() ? "chest" : "spine";
  }
  for (int n : neck) {
    if (n == joint) return "neck";
  }
  for (int s = 0; s < 2; ++s) {
    const Limb& arm = arms[static_cast<size_t>(s)];
    const Limb& leg = legs[static_cast<size_t>(s)];
    const std::string side = SideSuffix(s);
    if (joint == arm.root) return "shoulder" + side;
    if (joint == arm.upper) return "upperarm" + side;
    if (joint == arm.lower) return "forearm" + side;
    if (joint == arm.end) return "hand" + side;
    if (joint == leg.upper) return "thigh" + side;
    if (joint == leg.lower) return "shin" + side;
    if (joint == leg.end) return "foot" + side;
    if (joint == leg.tip) return "toe" + side;
  }
  return "";
}

RigView MakeRigView(const Skeleton& skeleton, std::string file, int up_axis) {
  RigView rig;
  rig.file = std::move(file);
  rig.up_axis = up_axis;
  Clip rest;
  rest.skeleton = skeleton;
  // The rest pose: rotations zero, position channels holding their OFFSET (joints with position
  // channels everywhere, as in the Bandai captures, would otherwise collapse onto their parents).
  rest.values = Eigen::MatrixXd::Zero(1, skeleton.channel_count());
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    for (size_t k = 0; k < joint.channels.size(); ++k) {
      if (IsPosition(joint.channels[k])) {
        rest.values(0, joint.first_channel + static_cast<int>(k)) =
            joint.offset[ChannelAxis(joint.channels[k])];
      }
    }
  }
  rig.rest_positions = WorldPositionsAt(rest, 0);
  for (const Joint& joint : skeleton.joints) {
    rig.names.push_back(joint.name);
    rig.parents.push_back(joint.parent);
    rig.usable.push_back(!joint.end_site);
  }
  return rig;
}

RigView MakeRigView(const Character& character) {
  RigView rig;
  rig.file = character.source_path;
  rig.up_axis = character.up_axis;
  rig.rest_positions.resize(3, character.joint_count());
  for (int j = 0; j < character.joint_count(); ++j) {
    const CharacterJoint& joint = character.joints[static_cast<size_t>(j)];
    rig.names.push_back(joint.name);
    rig.parents.push_back(joint.parent);
    rig.usable.push_back(joint.deforming && !joint.end_site);
    rig.rest_positions.col(j) = character.RestPosition(j);
  }
  return rig;
}

Result<HumanoidRoles> FindHumanoidRoles(const RigView& rig) {
  if (rig.size() == 0) return MakeFileError(rig.file, 0, 0, "the skeleton has no joints");
  Result<HumanoidRoles> roles = RolesByName(rig);
  if (!roles.ok()) {
    roles = RolesByStructure(rig);
    if (!roles.ok()) return roles;
  }
  if (roles->head < 0) {
    // Named legs but no named head: the highest joint above the hips that is not in an arm.
    int head = -1;
    for (int j = 0; j < rig.size(); ++j) {
      if (!rig.usable[static_cast<size_t>(j)] || j == roles->hips ||
          !IsAncestor(rig, roles->hips, j))
        continue;
      bool limb = false;
      for (const Limb& l : roles->arms)
        limb = limb || (l.upper >= 0 && IsAncestor(rig, l.upper, j));
      for (const Limb& l : roles->legs)
        limb = limb || (l.upper >= 0 && IsAncestor(rig, l.upper, j));
      if (!limb &&
          (head < 0 || rig.rest_positions(rig.up_axis, j) > rig.rest_positions(rig.up_axis, head)))
        head = j;
    }
    roles->head = head;
  }
  if (roles->head < 0) return MakeFileError(rig.file, 0, 0, "cannot find the head above the hips");
  FillSpine(rig, *roles);
  return roles;
}

Result<JointMap> AutoMapJoints(const RigView& source, const RigView& target) {
  Result<HumanoidRoles> s = FindHumanoidRoles(source);
  if (!s.ok()) return s.error();
  Result<HumanoidRoles> t = FindHumanoidRoles(target);
  if (!t.ok()) return t.error();
  JointMap map;
  std::set<int> mapped;
  auto add = [&](int sj, int tj, const std::string& role) {
    if (sj < 0 || tj < 0 || mapped.count(tj) != 0) return;
    mapped.insert(tj);
    map.pairs.push_back(
        {source.names[static_cast<size_t>(sj)], target.names[static_cast<size_t>(tj)], role});
  };
  add(s->hips, t->hips, "hips");
  // Chains by relative position: target joint i of n takes the source joint nearest to i/(n-1).
  // A source joint is used once: the lower target joints that would share it stay unmapped, so the
  // bone above them stays rigid and points exactly where the source's does.
  auto chain = [&](const std::vector<int>& sc, const std::vector<int>& tc,
                   const HumanoidRoles& roles) {
    if (sc.empty()) return;
    size_t used = sc.size();
    for (size_t i = 0; i < tc.size(); ++i) {
      const double at =
          tc.size() == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(tc.size() - 1);
      const size_t k = static_cast<size_t>(std::lround(at * static_cast<double>(sc.size() - 1)));
      if (k == used) continue;
      used = k;
      add(sc[k], tc[i], roles.RoleOf(tc[i]));
    }
  };
  chain(s->spine, t->spine, *t);
  chain(s->neck, t->neck, *t);
  add(s->head, t->head, "head");
  for (int side = 0; side < 2; ++side) {
    const std::string suffix = SideSuffix(side);
    const Limb& sa = s->arms[static_cast<size_t>(side)];
    const Limb& ta = t->arms[static_cast<size_t>(side)];
    add(sa.root, ta.root, "shoulder" + suffix);
    add(sa.upper, ta.upper, "upperarm" + suffix);
    add(sa.lower, ta.lower, "forearm" + suffix);
    add(sa.end, ta.end, "hand" + suffix);
    const Limb& sl = s->legs[static_cast<size_t>(side)];
    const Limb& tl = t->legs[static_cast<size_t>(side)];
    add(sl.upper, tl.upper, "thigh" + suffix);
    add(sl.lower, tl.lower, "shin" + suffix);
    add(sl.end, tl.end, "foot" + suffix);
    int source_toe = sl.tip;
    if (source_toe < 0 && sl.end >= 0) {
      // A source foot that ends in an End Site (CMU/Second Life lFoot) still says where its toes
      // point: the End Site stands in for the toe.
      for (int j = sl.end + 1; j < source.size(); ++j) {
        if (source.parents[static_cast<size_t>(j)] == sl.end &&
            !source.usable[static_cast<size_t>(j)]) {
          source_toe = j;
          break;
        }
      }
    }
    add(source_toe, tl.tip, "toe" + suffix);
  }
  for (int j = 0; j < target.size(); ++j) {
    if (target.usable[static_cast<size_t>(j)] && mapped.count(j) == 0) {
      map.unmapped_targets.push_back(target.names[static_cast<size_t>(j)]);
    }
  }
  return map;
}

Status CheckJointMap(const JointMap& map, const RigView& source, const RigView& target,
                     const std::string& file) {
  std::set<std::string> targets;
  auto find = [](const RigView& rig, const std::string& name) {
    return std::find(rig.names.begin(), rig.names.end(), name) != rig.names.end();
  };
  for (size_t i = 0; i < map.pairs.size(); ++i) {
    const JointPair& p = map.pairs[i];
    const std::string entry = "joints[" + std::to_string(i) + "]: ";
    if (!find(source, p.source)) {
      return MakeFileError(
          file, 0, 0, entry + "source joint '" + p.source + "' does not exist in " + source.file);
    }
    if (!find(target, p.target)) {
      return MakeFileError(
          file, 0, 0, entry + "target joint '" + p.target + "' does not exist in " + target.file);
    }
    if (!targets.insert(p.target).second) {
      return MakeFileError(file, 0, 0, entry + "target joint '" + p.target + "' is mapped twice");
    }
  }
  return Status::Ok();
}

std::string JointMapJson(const JointMap& map) {
  nlohmann::json out;
  out["choros_joint_map"] = 1;
  nlohmann::json joints = nlohmann::json::array();
  for (const JointPair& p : map.pairs) {
    nlohmann::json j = {{"source", p.source}, {"target", p.target}};
    if (!p.role.empty()) j["role"] = p.role;
    joints.push_back(std::move(j));
  }
  out["joints"] = std::move(joints);
  out["unmapped_targets"] = map.unmapped_targets;
  return out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

Result<JointMap> ParseJointMap(std::string_view text, const std::string& file,
                               const std::string& key_prefix) {
  nlohmann::json doc = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (doc.is_discarded()) return MakeFileError(file, 0, 0, "not valid JSON");
  if (!doc.is_object() || !doc.contains("joints") || !doc["joints"].is_array()) {
    if (key_prefix.empty()) {
      return MakeFileError(file, 0, 0, "expected an object with a \"joints\" array");
    }
    return MakeFileError(file, 0, 0,
                         "'" + key_prefix.substr(0, key_prefix.size() - 1) +
                             "' must be an object with a \"joints\" array");
  }
  JointMap map;
  const nlohmann::json& joints = doc["joints"];
  for (size_t i = 0; i < joints.size(); ++i) {
    const nlohmann::json& j = joints[i];
    const std::string entry = key_prefix + "joints[" + std::to_string(i) + "]: ";
    if (!j.is_object() || !j.contains("source") || !j.contains("target") ||
        !j["source"].is_string() || !j["target"].is_string()) {
      return MakeFileError(file, 0, 0, entry + "expected {\"source\": NAME, \"target\": NAME}");
    }
    JointPair p{j["source"].get<std::string>(), j["target"].get<std::string>(), ""};
    if (j.contains("role") && j["role"].is_string()) p.role = j["role"].get<std::string>();
    map.pairs.push_back(std::move(p));
  }
  return map;
}

void ListUnmappedTargets(JointMap& map, const RigView& target) {
  std::set<std::string> mapped;
  for (const JointPair& p : map.pairs) mapped.insert(p.target);
  map.unmapped_targets.clear();
  for (int j = 0; j < target.size(); ++j) {
    if (target.usable[static_cast<size_t>(j)] &&
        mapped.count(target.names[static_cast<size_t>(j)]) == 0) {
      map.unmapped_targets.push_back(target.names[static_cast<size_t>(j)]);
    }
  }
}

namespace {

// The role the target's structure gives each joint ("" where none, or when roles cannot be found).
std::vector<std::string> TargetRoles(const RigView& target) {
  std::vector<std::string> roles(static_cast<size_t>(target.size()));
  Result<HumanoidRoles> found = FindHumanoidRoles(target);
  if (!found.ok()) return roles;
  for (int j = 0; j < target.size(); ++j) roles[static_cast<size_t>(j)] = found->RoleOf(j);
  return roles;
}

}  // namespace

std::vector<JointMapRow> JointMapTable(const JointMap& map, const RigView& target) {
  const std::vector<std::string> roles = TargetRoles(target);
  std::vector<JointMapRow> rows;
  for (int j = 0; j < target.size(); ++j) {
    if (!target.usable[static_cast<size_t>(j)]) continue;
    JointMapRow row{target.names[static_cast<size_t>(j)], roles[static_cast<size_t>(j)], ""};
    for (const JointPair& p : map.pairs) {
      if (p.target != row.target) continue;
      row.source = p.source;
      if (!p.role.empty()) row.role = p.role;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

JointMap WithJointPair(const JointMap& map, const std::string& target, const std::string& source,
                       const RigView& target_rig) {
  JointMap out;
  std::string role;
  for (const JointPair& p : map.pairs) {
    if (p.target == target) {
      role = p.role;
      continue;
    }
    out.pairs.push_back(p);
  }
  if (!source.empty()) {
    if (role.empty()) {
      const auto at = std::find(target_rig.names.begin(), target_rig.names.end(), target);
      if (at != target_rig.names.end()) {
        role = TargetRoles(target_rig)[static_cast<size_t>(at - target_rig.names.begin())];
      }
    }
    // In the target's joint order, so a map edited back to what it was reads the same.
    const auto position = [&](const std::string& name) {
      return std::find(target_rig.names.begin(), target_rig.names.end(), name) -
             target_rig.names.begin();
    };
    const auto before = std::find_if(out.pairs.begin(), out.pairs.end(), [&](const JointPair& p) {
      return position(p.target) > position(target);
    });
    out.pairs.insert(before, JointPair{source, target, role});
  }
  ListUnmappedTargets(out, target_rig);
  return out;
}

Result<JointMap> ReadJointMap(const std::string& path, const RigView& source,
                              const RigView& target) {
  Result<std::string> bytes = ReadFileBytes(path, 64ull << 20);
  if (!bytes.ok()) return bytes.error();
  Result<JointMap> map = ParseJointMap(*bytes, path);
  if (!map.ok()) return map.error();
  if (Status s = CheckJointMap(*map, source, target, path); !s) return s.error();
  ListUnmappedTargets(*map, target);
  return map;
}

Status WriteJointMap(const std::string& path, const JointMap& map) {
  return WriteFileAtomically(path, JointMapJson(map));
}

}  // namespace choros
