// Skeleton: a joint hierarchy with per-joint channel layouts, as declared in a BVH HIERARCHY.
//
// Validity rules (Skeleton::Validate checks them):
//  - joints[0] is the root (parent -1); every other joint's parent precedes it (parent < index).
//  - End Sites are leaves with no channels; they are kept so writers can reproduce them.
//  - first_channel of every joint equals the number of channels declared before it, so a joint's
//    channels occupy the contiguous columns [first_channel, first_channel + channels.size()) of a
//    clip.
//  - Offsets are finite; names are non-empty (End Sites are named "<parent>_end" unless given one).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace choros {

enum class Channel : std::uint8_t {
  kXposition,
  kYposition,
  kZposition,
  kXrotation,
  kYrotation,
  kZrotation,
  kXscale,
  kYscale,
  kZscale,
};

// "Xposition", "Zrotation", ... exactly as BVH spells them.
std::string_view ChannelName(Channel channel);
// Case-insensitive parse of a BVH channel token.
std::optional<Channel> ParseChannel(std::string_view token);
inline bool IsPosition(Channel c) { return c <= Channel::kZposition; }
inline bool IsRotation(Channel c) { return c >= Channel::kXrotation && c <= Channel::kZrotation; }
inline bool IsScale(Channel c) { return c >= Channel::kXscale; }
// 0 = X, 1 = Y, 2 = Z.
inline int ChannelAxis(Channel c) { return static_cast<int>(c) % 3; }

struct Joint {
  std::string name;
  int parent = -1;                                   // index into Skeleton::joints; -1 for the root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // from the parent, in skeleton units
  std::vector<Channel> channels;                     // in file order
  int first_channel = 0;  // column of channels[0] in a clip's value matrix
  bool end_site = false;
};

struct Skeleton {
  std::vector<Joint> joints;

  [[nodiscard]] int joint_count() const { return static_cast<int>(joints.size()); }
  [[nodiscard]] int channel_count() const;
  // Joints that are not End Sites.
  [[nodiscard]] int animated_joint_count() const;
  [[nodiscard]] int FindJoint(std::string_view name) const;  // -1 when absent
  [[nodiscard]] std::vector<int> Children(int joint) const;
  // Rotation axes of a joint in channel order, e.g. {2, 0, 1} for "Zrotation Xrotation Yrotation".
  [[nodiscard]] std::vector<int> RotationAxes(int joint) const;
  // "ZXY" style label of a joint's rotation order ("" without rotation channels).
  [[nodiscard]] std::string RotationOrderLabel(int joint) const;
  // Column of the given channel of a joint, or -1 when the joint does not have it.
  [[nodiscard]] int ChannelColumn(int joint, Channel channel) const;

  // Re-derives first_channel from the channel lists (call after editing channels).
  void AssignChannelColumns();
  [[nodiscard]] Status Validate() const;
};

// Largest extent of the rest pose (offsets only) bounding box: the skeleton's "height" in its own
// units, whatever its up axis. Used for unit guessing and for relative tolerances.
double RestPoseExtent(const Skeleton& skeleton);

// The length unit of a human skeleton, guessed from its rest-pose extent. Every extent maps to a
// unit (exporters need a scale); `plausible` says whether the resulting height is a human one
// (0.5 to 3 m including a T-pose arm span), so reports can say "unknown" when it is not.
//   extent < 4         -> metres
//   4 <= extent < 45   -> CMU units (2.54 / 45 m, the ASF unit; cgspeed files are ~30 tall)
//   45 <= extent < 95  -> inches
//   95 <= extent < 450 -> centimetres
//   otherwise          -> millimetres
struct LengthUnitGuess {
  const char* name = "m";  // "m", "CMU units", "inches", "cm" or "mm"
  double metres_per_unit = 1.0;
  bool plausible = false;
};
LengthUnitGuess GuessLengthUnit(const Skeleton& skeleton);

// Two skeletons describe the same rig (names, parents, channel layouts, offsets within `tolerance`
// relative to the extent). On mismatch the error names the first difference.
Status CompareSkeletons(const Skeleton& a, const Skeleton& b, double relative_tolerance = 1e-3);

}  // namespace choros
