// Foot locking (after Kovar, Schreiner and Gleicher, "Footskate cleanup for motion capture
// editing", 2002): the foot contacts of the source, carried to the dance through the frames it
// copies, are restored after the transitions moved the legs and hips.
//
// A contact run of the dance that overlaps a changed frame (a transition window, or every frame
// when the whole dance was denoised) is locked: its ankle is held at one horizontal place (the
// mean over the run's unchanged frames, or over the whole run when every frame changed) at the
// source's own height, and the lock fades in and out over `ramp_s` beyond the run. The leg is
// solved with analytic two-bone IK that keeps the knee in its own bend plane; the foot keeps its
// world orientation. Runs wholly in unchanged frames are the recording and are left alone.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"
#include "core/synthesis/assembly.h"
#include "core/synthesis/contacts.h"

namespace choros {

struct FootLockSettings {
  double ramp_s = 0.12;  // fade of the lock before and after a contact run
  int up_axis = 1;
  [[nodiscard]] Status Validate() const;
};

struct FootLockReport {
  int locked_runs = 0;         // contact runs held in place
  int locked_frames = 0;       // frames whose legs were solved (runs plus ramps)
  int unreachable_frames = 0;  // frames where a target lay beyond the leg's reach
};

// Per output frame, whether foot `foot` (0 left, 1 right) is planted in the source frame it was
// copied from. Empty when the takes have no contacts for that foot.
std::vector<std::uint8_t> DanceContacts(const std::vector<SourceSpan>& entries,
                                        const std::vector<FootContacts>& contacts, int foot,
                                        int frame_count);

// Locks the feet of `clip` (the assembled dance) in place. `changed` marks the output frames the
// stitching changed (size frame count); `knee_axes` are SourceAnalysis::knee_axes.
Result<FootLockReport> LockFeet(Clip& clip, const std::vector<SourceSpan>& entries,
                                const std::vector<Clip>& takes,
                                const std::vector<FootContacts>& contacts,
                                const std::vector<std::uint8_t>& changed,
                                const FootLockSettings& settings,
                                const std::array<Eigen::Vector3d, 2>& knee_axes);

// Two-bone IK: world rotations of the upper and lower leg that put the ankle at `target` (as close
// as the bone lengths allow). The knee bends about `knee_axis` (world; made perpendicular to the
// thigh), the way it bends anatomically, so a straight knee cannot flip; the hip then turns the
// leg onto the target. Returns the rotation applied about the hip and the one about the knee,
// both in world space; `reached` false when the target was out of reach (the leg is stretched
// towards it).
struct TwoBoneSolution {
  Eigen::Matrix3d hip_delta = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d knee_delta = Eigen::Matrix3d::Identity();
  bool reached = true;
};
TwoBoneSolution SolveTwoBone(const Eigen::Vector3d& hip, const Eigen::Vector3d& knee,
                             const Eigen::Vector3d& ankle, const Eigen::Vector3d& target,
                             const Eigen::Vector3d& knee_axis);

}  // namespace choros
