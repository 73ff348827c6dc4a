// Joint mapping from a dance's skeleton to a character's, through a canonical humanoid role set:
// hips, the spine chain (hips to chest), the neck chain, head, and per side shoulder, upper arm,
// forearm, hand, thigh, shin, foot, toe.
//
// Roles are found by name first, for the common conventions (Mixamo `mixamorig:LeftUpLeg`, Unreal
// `thigh_l`/`calf_l`/`clavicle_l`, Rigify/Blender `thigh.L`/`upper_arm.L`, KayKit `upperleg.l`,
// CMU/Second Life `lThigh`/`lShldr`/`lCollar`, Bandai `UpperLeg_L`, cgspeed `LeftUpLeg`), and by
// structure where names say nothing: the legs are the two chains from a common joint (the hips)
// to the lowest points of the rest pose, the head chain goes to the highest point, the arms are the
// two other branches of the chest; left and right come from geometry (left = up x forward, forward
// the way the toes point). The spine and neck chains are always found structurally (hips -> chest
// -> head) and mapped onto each other by their position along the chain, so a three-joint spine
// maps onto a two-joint one. Only joints that deform (Character::deforming) take part on the
// character side; IK and control bones are left alone.
//
// JSON mapping file (read by the CLI's --map, written by --write-map):
//   {"choros_joint_map": 1,
//    "joints": [{"source": "hip", "target": "Skeleton_torso_joint_1", "role": "hips"}, ...]}
// "role" is optional in a file read back (it is taken from the character's own roles where the
// target has one). A source or target joint that does not exist is an error naming the file, the
// entry and the joint; a target mapped twice too.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/motion/skeleton.h"
#include "core/retarget/character.h"

namespace choros {

// A skeleton as the mapper sees it: names, parents, rest positions in scene space, which joints
// may take part, and the up axis.
struct RigView {
  std::vector<std::string> names;
  std::vector<int> parents;
  Eigen::Matrix3Xd rest_positions;
  std::vector<bool> usable;  // not an End Site; on a character, deforming
  int up_axis = 1;
  std::string file;  // for messages

  [[nodiscard]] int size() const { return static_cast<int>(names.size()); }
};
RigView MakeRigView(const Skeleton& skeleton, std::string file, int up_axis = 1);
RigView MakeRigView(const Character& character);

// One limb: for an arm shoulder (clavicle), upper arm, forearm, hand; for a leg -, thigh, shin,
// foot, toe. -1 where absent.
struct Limb {
  int root = -1;   // shoulder / (none for legs)
  int upper = -1;  // upper arm / thigh
  int lower = -1;  // forearm / shin
  int end = -1;    // hand / foot
  int tip = -1;    // - / toe
  [[nodiscard]] bool found() const { return upper >= 0 && lower >= 0 && end >= 0; }
};

struct HumanoidRoles {
  int hips = -1;
  int head = -1;
  std::vector<int> spine;    // above the hips up to the chest (the joint the arms hang from)
  std::vector<int> neck;     // above the chest, below the head
  std::array<Limb, 2> arms;  // 0 left, 1 right
  std::array<Limb, 2> legs;
  bool by_name = true;  // false when the structure had to decide
  // The role of joint `j` ("hips", "spine", "chest", "neck", "head", "thigh.l", ...; "" if none).
  [[nodiscard]] std::string RoleOf(int joint) const;
};

// Roles of a rig. Errors name the file: no legs (two leg chains below a common joint), no head.
Result<HumanoidRoles> FindHumanoidRoles(const RigView& rig);

struct JointPair {
  std::string source;
  std::string target;
  std::string role;  // informative; "" when unknown
};

struct JointMap {
  std::vector<JointPair> pairs;
  // Deforming target joints that nothing maps to (fingers, twist bones, ...): they keep their rest
  // rotation relative to their parent.
  std::vector<std::string> unmapped_targets;
};

// The automatic mapping of every role found on both rigs.
Result<JointMap> AutoMapJoints(const RigView& source, const RigView& target);

// Checks a map against both rigs (every name exists, no target twice); `file` names the map.
Status CheckJointMap(const JointMap& map, const RigView& source, const RigView& target,
                     const std::string& file);

// JSON text of a map, and the map of a JSON file (checked against the rigs).
std::string JointMapJson(const JointMap& map);
// The map in JSON text of the file format, not checked against any rig (CheckJointMap) and with
// no unmapped_targets (ListUnmappedTargets). Errors name `file` and the entry, as
// `key_prefix` + "joints[i]" ("character.joint_map." for a map inside a project).
Result<JointMap> ParseJointMap(std::string_view text, const std::string& file,
                               const std::string& key_prefix = "");
// Sets map.unmapped_targets: the target's usable (deforming) joints that no pair maps to.
void ListUnmappedTargets(JointMap& map, const RigView& target);

// One row of a mapping table (the editor's joint map): a deforming target joint, its role (the
// pair's, else the one the target's structure gives it, else "") and the source joint mapped onto
// it ("" = unmapped), in the target's joint order.
struct JointMapRow {
  std::string target;
  std::string role;
  std::string source;
};
std::vector<JointMapRow> JointMapTable(const JointMap& map, const RigView& target);
// The map with `target` taken from `source` ("" = unmapped), the role kept or taken from the
// target's structure, and unmapped_targets listed again. A source already mapped elsewhere may map
// onto several targets; a target is never mapped twice.
JointMap WithJointPair(const JointMap& map, const std::string& target, const std::string& source,
                       const RigView& target_rig);
Result<JointMap> ReadJointMap(const std::string& path, const RigView& source,
                              const RigView& target);
Status WriteJointMap(const std::string& path, const JointMap& map);

}  // namespace choros
