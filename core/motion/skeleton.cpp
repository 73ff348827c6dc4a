#include "core/motion/skeleton.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

namespace choros {
namespace {
constexpr std::array<std::string_view, 9> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                           "Xrotation", "Yrotation", "Zrotation",
                                                           "Xscale",    "Yscale",    "Zscale"};

bool EqualsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}
}  // namespace

std::string_view ChannelName(Channel channel) {
  return kChannelNames[static_cast<size_t>(channel)];
}

std::optional<Channel> ParseChannel(std::string_view token) {
  for (size_t i = 0; i < kChannelNames.size(); ++i) {
    if (EqualsIgnoreCase(token, kChannelNames[i])) return static_cast<Channel>(i);
  }
  return std::nullopt;
}

int Skeleton::channel_count() const {
  int count = 0;
  for (const Joint& j : joints) count += static_cast<int>(j.channels.size());
  return count;
}

int Skeleton::animated_joint_count() const {
  return static_cast<int>(
      std::count_if(joints.begin(), joints.end(), [](const Joint& j) { return !j.end_site; }));
}

int Skeleton::FindJoint(std::string_view name) const {
  for (int i = 0; i < joint_count(); ++i) {
    if (joints[static_cast<size_t>(i)].name == name) return i;
  }
  return -1;
}

std::vector<int> Skeleton::Children(int joint) const {
  std::vector<int> children;
  for (int i = joint + 1; i < joint_count(); ++i) {
    if (joints[static_cast<size_t>(i)].parent == joint) children.push_back(i);
  }
  return children;
}

std::vector<int> Skeleton::RotationAxes(int joint) const {
  std::vector<int> axes;
  for (Channel c : joints[static_cast<size_t>(joint)].channels) {
    if (IsRotation(c)) axes.push_back(ChannelAxis(c));
  }
  return axes;
}

std::string Skeleton::RotationOrderLabel(int joint) const {
  std::string label;
  for (int axis : RotationAxes(joint)) label += static_cast<char>('X' + axis);
  return label;
}

int Skeleton::ChannelColumn(int joint, Channel channel) const {
  const Joint& j = joints[static_cast<size_t>(joint)];
  for (size_t i = 0; i < j.channels.size(); ++i) {
    if (j.channels[i] == channel) return j.first_channel + static_cast<int>(i);
  }
  return -1;
}

void Skeleton::AssignChannelColumns() {
  int column = 0;
  for (Joint& j : joints) {
    j.first_channel = column;
    column += static_cast<int>(j.channels.size());
  }
}

Status Skeleton::Validate() const {
  if (joints.empty()) return MakeError("skeleton has no joints");
  if (joints[0].parent != -1) return MakeError("the first joint must be the root");
  int column = 0;
  for (int i = 0; i < joint_count(); ++i) {
    const Joint& j = joints[static_cast<size_t>(i)];
    if (j.name.empty()) return MakeError("joint " + std::to_string(i) + " has no name");
    if (i > 0 && (j.parent < 0 || j.parent >= i))
      return MakeError("joint '" + j.name + "' has an invalid parent");
    if (!j.offset.allFinite()) return MakeError("joint '" + j.name + "' has a non-finite offset");
    if (j.end_site && !j.channels.empty())
      return MakeError("End Site '" + j.name + "' has channels");
    if (j.end_site && i > 0 && joints[static_cast<size_t>(j.parent)].end_site)
      return MakeError("End Site '" + j.name + "' has an End Site parent");
    if (j.first_channel != column)
      return MakeError("joint '" + j.name + "' has inconsistent channel columns");
    column += static_cast<int>(j.channels.size());
  }
  return Status::Ok();
}

double RestPoseExtent(const Skeleton& skeleton) {
  if (skeleton.joints.empty()) return 0.0;
  std::vector<Eigen::Vector3d> world(skeleton.joints.size());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY),
                  hi = Eigen::Vector3d::Constant(-INFINITY);
  for (size_t i = 0; i < skeleton.joints.size(); ++i) {
    const Joint& j = skeleton.joints[i];
    world[i] = j.parent < 0 ? Eigen::Vector3d::Zero()
                            : Eigen::Vector3d(world[static_cast<size_t>(j.parent)] + j.offset);
    lo = lo.cwiseMin(world[i]);
    hi = hi.cwiseMax(world[i]);
  }
  return (hi - lo).maxCoeff();
}

LengthUnitGuess GuessLengthUnit(const Skeleton& skeleton) {
  const double extent = RestPoseExtent(skeleton);
  LengthUnitGuess guess;
  if (extent < 4.0) {
    guess = {"m", 1.0, false};
  } else if (extent < 45.0) {
    guess = {"CMU units", 2.54 / 45.0, false};
  } else if (extent < 95.0) {
    guess = {"inches", 0.0254, false};
  } else if (extent < 450.0) {
    guess = {"cm", 0.01, false};
  } else {
    guess = {"mm", 0.001, false};
  }
  const double height_m = extent * guess.metres_per_unit;
  guess.plausible = height_m >= 0.5 && height_m <= 3.0;
  return guess;
}

Status CompareSkeletons(const Skeleton& a, const Skeleton& b, double relative_tolerance) {
  if (a.joint_count() != b.joint_count()) {
    return MakeError("joint count differs (" + std::to_string(a.joint_count()) + " vs " +
                     std::to_string(b.joint_count()) + ")");
  }
  const double tolerance = relative_tolerance * std::max(RestPoseExtent(a), 1e-9);
  for (size_t i = 0; i < a.joints.size(); ++i) {
    const Joint& ja = a.joints[i];
    const Joint& jb = b.joints[i];
    const std::string where = "joint " + std::to_string(i) + " ('" + ja.name + "')";
    if (ja.name != jb.name)
      return MakeError(where + " is named '" + jb.name + "' in the other skeleton");
    if (ja.parent != jb.parent) return MakeError(where + " has a different parent");
    if (ja.end_site != jb.end_site)
      return MakeError(where + " is an End Site in only one skeleton");
    if (ja.channels != jb.channels) return MakeError(where + " has different channels");
    if ((ja.offset - jb.offset).norm() > tolerance) {
      std::ostringstream s;
      s << where << " has a different offset (" << ja.offset.transpose() << " vs "
        << jb.offset.transpose() << ")";
      return MakeError(s.str());
    }
  }
  return Status::Ok();
}

}  // namespace choros
