#include "core/analysis/mirror.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "core/motion/clip.h"

namespace choros {
namespace {

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string WithoutNamespace(const std::string& name) {
  const size_t cut = name.find_last_of(":|");
  return cut == std::string::npos ? name : name.substr(cut + 1);
}

bool IsUpper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }

}  // namespace

JointSide SideOfJointName(const std::string& name) {
  const std::string base = WithoutNamespace(name);
  const std::string lower = Lower(base);
  if (lower.find("left") != std::string::npos) return JointSide::kLeft;
  if (lower.find("right") != std::string::npos) return JointSide::kRight;
  if (base.size() < 2) return JointSide::kCenter;
  // "LHipJoint", "RFemur" (CMU), "lThigh", "rShldr" (Poser/DAZ): a side letter, then a capital.
  if ((base[0] == 'L' || base[0] == 'l') && IsUpper(base[1])) return JointSide::kLeft;
  if ((base[0] == 'R' || base[0] == 'r') && IsUpper(base[1])) return JointSide::kRight;
  const bool prefix_separator = base[1] == '_' || base[1] == '.';
  if (prefix_separator && lower[0] == 'l') return JointSide::kLeft;
  if (prefix_separator && lower[0] == 'r') return JointSide::kRight;
  const char last = lower.back();
  const char separator = lower[lower.size() - 2];
  const bool suffix_separator = separator == '_' || separator == '.';
  if (suffix_separator && last == 'l') return JointSide::kLeft;
  if (suffix_separator && last == 'r') return JointSide::kRight;
  return JointSide::kCenter;
}

std::string MirrorKey(const std::string& name) {
  const std::string base = WithoutNamespace(name);
  std::string lower = Lower(base);
  for (const char* word : {"left", "right"}) {
    if (const size_t at = lower.find(word); at != std::string::npos) {
      return lower.erase(at, std::string(word).size());
    }
  }
  if (base.size() < 2) return lower;
  if ((lower[0] == 'l' || lower[0] == 'r') && IsUpper(base[1])) return lower.substr(1);
  if (base[1] == '_' || base[1] == '.') return lower.substr(2);
  const char separator = lower[lower.size() - 2];
  if (separator == '_' || separator == '.') return lower.substr(0, lower.size() - 2);
  return lower;
}

MirrorChannels MirrorSignalChannels(const Skeleton& skeleton, SignalRepresentation representation) {
  MirrorChannels mirror;
  if (representation != SignalRepresentation::kRotationLog) return mirror;
  const int count = skeleton.joint_count();
  std::vector<int> first_column(static_cast<size_t>(count), -1);
  std::vector<Eigen::Vector3d> rest(static_cast<size_t>(count), Eigen::Vector3d::Zero());
  int column = 0;
  for (int j = 0; j < count; ++j) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    rest[static_cast<size_t>(j)] =
        joint.offset +
        (joint.parent >= 0 ? rest[static_cast<size_t>(joint.parent)] : Eigen::Vector3d::Zero());
    if (std::any_of(joint.channels.begin(), joint.channels.end(), IsRotation)) {
      first_column[static_cast<size_t>(j)] = column;
      column += 3;
    }
  }
  // key -> {left joints, right joints}
  std::map<std::string, std::pair<std::vector<int>, std::vector<int>>> sides;
  for (int j = 0; j < count; ++j) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    if (joint.end_site || first_column[static_cast<size_t>(j)] < 0) continue;
    const JointSide side = SideOfJointName(joint.name);
    if (side == JointSide::kCenter) continue;
    auto& entry = sides[MirrorKey(joint.name)];
    (side == JointSide::kLeft ? entry.first : entry.second).push_back(j);
  }
  std::vector<std::pair<int, int>> pairs;
  Eigen::Vector3d spread = Eigen::Vector3d::Zero();
  for (const auto& [key, joints] : sides) {
    if (joints.first.size() != 1 || joints.second.size() != 1) continue;  // ambiguous or unpaired
    const int left = joints.first.front(), right = joints.second.front();
    pairs.emplace_back(left, right);
    spread += (rest[static_cast<size_t>(left)] - rest[static_cast<size_t>(right)]).cwiseAbs();
  }
  if (pairs.empty()) return mirror;
  spread.maxCoeff(&mirror.lateral_axis);
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [left, right] : pairs) {
    for (int a = 0; a < 3; ++a) {
      mirror.left_columns.push_back(first_column[static_cast<size_t>(left)] + a);
      mirror.right_columns.push_back(first_column[static_cast<size_t>(right)] + a);
      mirror.right_signs.push_back(a == mirror.lateral_axis ? 1.0 : -1.0);
    }
  }
  return mirror;
}

namespace internal {
namespace {

Eigen::MatrixXd MirrorCombination(const Eigen::Ref<const Eigen::MatrixXd>& signal,
                                  const MirrorChannels& mirror, double right_factor) {
  const Eigen::Index pairs = static_cast<Eigen::Index>(mirror.left_columns.size());
  Eigen::MatrixXd out(signal.rows(), pairs);
  for (Eigen::Index i = 0; i < pairs; ++i) {
    const size_t k = static_cast<size_t>(i);
    out.col(i) = signal.col(mirror.left_columns[k]) +
                 (right_factor * mirror.right_signs[k]) * signal.col(mirror.right_columns[k]);
  }
  return out;
}

}  // namespace

Eigen::MatrixXd AntisymmetricPart(const Eigen::Ref<const Eigen::MatrixXd>& signal,
                                  const MirrorChannels& mirror) {
  return MirrorCombination(signal, mirror, -1.0);
}

Eigen::MatrixXd SymmetricPart(const Eigen::Ref<const Eigen::MatrixXd>& signal,
                              const MirrorChannels& mirror) {
  return MirrorCombination(signal, mirror, 1.0);
}

}  // namespace internal
}  // namespace choros
