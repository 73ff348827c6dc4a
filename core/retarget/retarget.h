// Retargeting a dance onto a character, keeping the dance: every mapped bone points where the
// source's bone points, the body is scaled by leg length, and the feet stay planted.
//
// How (per frame, in scene space; the source is Y-up like every BVH and Assimp import, and the
// character's scene space is its file's world, so CesiumMan's Z-up armature under its `matrix`
// nodes needs nothing special):
//  - Rest alignment: for every mapped character joint, the rotation A taking its rest bone (to its
//    next mapped joint down the chain) onto the source's rest bone (the source's rest pose is its
//    channels at zero: a BVH T-pose). The hips and the chest align two directions (up the spine and
//    across to the left limb), so the heading follows. A T-pose source onto an A-pose character
//    works because A is per bone. Joints without a next mapped joint (hands, head, toes) take
//    their parent's A.
//  - Motion: the world rotation of a mapped joint is W_source(t) A W_rest, then swung so that its
//    bone points exactly along the source's bone at t (the source bone may span joints that the
//    character lacks: a three-joint spine onto two). Unmapped joints (fingers, IK and control
//    bones) keep their rest rotation relative to their parent.
//  - Scale s = character leg length / source leg length (thigh + shin, rest pose). The hips move by
//    s times the source's hips from where the character stands at rest (stride and root height
//    scaled); heights are measured from the planted ankle level, so the character's planted feet
//    are at its rest ankle height.
//  - Feet: the ankles are solved with two-bone IK (core/synthesis/foot_lock.h SolveTwoBone, the
//    knee bending about the source's own knee axis) onto s times the source's ankles; over every
//    foot contact of the source (core/synthesis/contacts.h) the target is held at one horizontal
//    place, fading in and out over `ramp_s`; no ankle goes below the floor (the character's rest
//    foot level). The feet keep their world rotation.
// The result is a Clip on CharacterClipSkeleton(character, {hips}) (see character.h for how its
// channels relate to the character's rest rotations).
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"
#include "core/retarget/character.h"
#include "core/retarget/joint_map.h"
#include "core/synthesis/contacts.h"

namespace choros {

struct RetargetSettings {
  bool plant_feet = true;  // hold the feet over the source's contacts (else only follow the ankles)
  double ramp_s = 0.12;    // fade of a foot lock before and after its contact, seconds
  ContactSettings contacts;  // foot contacts of the source (its up axis is the source's)
  [[nodiscard]] Status Validate() const;
};

struct RetargetReport {
  double scale = 1.0;  // character leg length / source leg length
  int mapped_joints = 0;
  int locked_runs = 0;         // contact runs held in place
  int unreachable_frames = 0;  // (frame, foot) pairs whose ankle target was beyond the leg
  std::vector<std::string> notes;
};

struct RetargetResult {
  Clip clip;
  RetargetReport report;
};

// Errors name the file and the problem: a map naming joints that do not exist, hips or legs that
// are not mapped, a source whose legs cannot be found, a cancelled task.
Result<RetargetResult> Retarget(const Clip& source, const Character& character, const JointMap& map,
                                const RetargetSettings& settings = {},
                                const TaskContext& task = {});

// How well a retargeted clip keeps the source.
struct BoneDirectionError {
  std::string target;  // the bone's upper joint on the character
  double median_deg = 0.0;
  double p95_deg = 0.0;
};
struct RetargetQuality {
  // Angle between each mapped character bone and the source's bone, over bones x frames.
  double direction_median_deg = 0.0;
  double direction_p95_deg = 0.0;
  double direction_max_deg = 0.0;
  std::vector<BoneDirectionError> bones;
  // Mean horizontal ankle speed over the source's planted frames, in leg lengths per second.
  double source_sliding = 0.0;
  double target_sliding = 0.0;
  double sliding_ratio = 0.0;  // target over source (0 when the source never plants a foot)
  // Lowest ankle and toe height above the floor over the clip, in leg lengths (negative: below).
  double source_lowest_foot = 0.0;
  double target_lowest_foot = 0.0;
};
Result<RetargetQuality> MeasureRetarget(const Clip& source, const Character& character,
                                        const JointMap& map, const Clip& retargeted,
                                        const RetargetSettings& settings = {});

}  // namespace choros
