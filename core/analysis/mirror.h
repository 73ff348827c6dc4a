// Left/right mirror test of a periodic motion [ours, issue "mirror rule"]: many dances alternate
// sides (a salsa basic steps forward with the left foot on 1 and back with the right on 5), so the
// motion repeats after half a figure up to a left/right swap. The autocorrelation then peaks at the
// half figure; this module tells the half (a mirror image) from the full left-right cycle.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/analysis/signals.h"
#include "core/motion/skeleton.h"

namespace choros {

enum class JointSide { kCenter, kLeft, kRight };

// Side of a joint from its name (a Qt-free twin of the viewport's colouring rule). Namespaces such
// as "mixamorig:" or "Armature|" are dropped; then "left"/"right" anywhere (any case), an
// "L"/"R"/"l"/"r" followed by a capital ("LHipJoint", "RFemur" of CMU, "lThigh", "rShldr" of Poser
// rigs), an "l_"/"L."/"r_"/"R." prefix or a "_l"/".L"/"_r"/".R" suffix.
JointSide SideOfJointName(const std::string& name);

// The name with its namespace and side marker removed, lower case ("mixamorig:LeftUpLeg" ->
// "upleg", "RFemur" -> "femur", "foot_l" -> "foot"): a left and a right joint with the same key
// are each other's mirror.
std::string MirrorKey(const std::string& name);

// Paired columns of a kRotationLog segmentation signal (SignalColumnCount layout: three columns per
// joint with rotation channels). For a mirror about the sagittal plane a rotation log (a pseudo
// vector) keeps its component about the lateral axis and flips the two others, so the mirror image
// of the right column c is right_sign * x_c. Empty for kEulerAngles or a skeleton without pairs.
struct MirrorChannels {
  std::vector<int> left_columns;
  std::vector<int> right_columns;
  std::vector<double> right_signs;  // +1 (lateral axis) or -1, parallel to the above
  int lateral_axis = 0;             // skeleton axis joining the paired joints at rest
  [[nodiscard]] bool empty() const { return left_columns.empty(); }
};

// Joints paired by MirrorKey (one left and one right joint per key, both with rotation channels);
// the lateral axis is the dominant axis of the rest-pose vectors from right to left joint.
MirrorChannels MirrorSignalChannels(const Skeleton& skeleton, SignalRepresentation representation);

namespace internal {

// Antisymmetric part L - M R (one column per pair) and symmetric part L + M R of `signal`, M the
// mirror (right_signs). If the motion at lag P is the mirror of itself (L(t + P) = M R(t)), the
// antisymmetric part changes sign after P and the symmetric part repeats.
Eigen::MatrixXd AntisymmetricPart(const Eigen::Ref<const Eigen::MatrixXd>& signal,
                                  const MirrorChannels& mirror);
Eigen::MatrixXd SymmetricPart(const Eigen::Ref<const Eigen::MatrixXd>& signal,
                              const MirrorChannels& mirror);

}  // namespace internal
}  // namespace choros
