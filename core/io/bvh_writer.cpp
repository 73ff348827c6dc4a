#include "core/io/bvh_writer.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "core/base/file_util.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"

namespace choros {
namespace {

// Axis order given to joints whose own rotation channels are not three distinct axes.
constexpr EulerAxes kDefaultAxes = {2, 0, 1};  // Z X Y, the most common BVH order
constexpr double kConstantRelativeTolerance = 1e-9;

Channel RotationChannel(int axis) {
  return static_cast<Channel>(static_cast<int>(Channel::kXrotation) + axis);
}
Channel PositionChannel(int axis) {
  return static_cast<Channel>(static_cast<int>(Channel::kXposition) + axis);
}

bool ColumnIsConstant(const Eigen::MatrixXd& values, int column, double tolerance) {
  const double first = values(0, column);
  return (values.col(column).array() - first).abs().maxCoeff() <= tolerance;
}

// Three distinct rotation axes in channel order, if the joint has exactly those.
std::optional<EulerAxes> OwnEulerAxes(const Joint& joint) {
  EulerAxes axes{};
  int count = 0;
  for (Channel c : joint.channels) {
    if (!IsRotation(c)) continue;
    if (count == 3) return std::nullopt;
    axes[static_cast<size_t>(count++)] = ChannelAxis(c);
  }
  if (count != 3 || axes[0] == axes[1] || axes[1] == axes[2] || axes[0] == axes[2])
    return std::nullopt;
  return axes;
}

// Uniform constant scale of a joint (1 without scale channels); nullopt if it cannot be folded.
std::optional<double> UniformScale(const Clip& clip, int joint_index) {
  const Joint& joint = clip.skeleton.joints[static_cast<size_t>(joint_index)];
  std::array<double, 3> axis_scale = {1.0, 1.0, 1.0};
  for (size_t i = 0; i < joint.channels.size(); ++i) {
    if (!IsScale(joint.channels[i])) continue;
    const int column = joint.first_channel + static_cast<int>(i);
    const double first = clip.values(0, column);
    if (!ColumnIsConstant(clip.values, column, kConstantRelativeTolerance * std::abs(first)))
      return std::nullopt;
    axis_scale[static_cast<size_t>(ChannelAxis(joint.channels[i]))] *= first;
  }
  const double s = axis_scale[0];
  const double tolerance = kConstantRelativeTolerance * std::abs(s);
  if (std::abs(axis_scale[1] - s) > tolerance || std::abs(axis_scale[2] - s) > tolerance)
    return std::nullopt;
  if (!(s > 0.0)) return std::nullopt;  // a mirror or collapse is not a rotation either
  return s;
}

Status CheckWritableName(const std::string& name) {
  const bool bad_char = name.find_first_of("\r\n{}") != std::string::npos;
  const bool padded = !name.empty() && (name.front() == ' ' || name.front() == '\t' ||
                                        name.back() == ' ' || name.back() == '\t');
  if (bad_char || padded) {
    return MakeError("joint name '" + name +
                     "' cannot be written to BVH (line breaks, braces and surrounding spaces would "
                     "not read back)");
  }
  return Status::Ok();
}

// Fixed-point text of `value` (never scientific); -0 is written as 0.
void AppendNumber(std::string& out, double value, int decimals) {
  char buffer[400];
  const std::to_chars_result r =
      decimals < 0 ? std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed)
                   : std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed,
                                   decimals);
  const char* begin = buffer;
  if (buffer[0] == '-' &&
      std::all_of(buffer + 1, r.ptr, [](char c) { return c == '0' || c == '.'; })) {
    ++begin;
  }
  out.append(begin, static_cast<size_t>(r.ptr - begin));
}

std::string FormatFrameTime(double frame_time_s) {
  // Enough decimals for 9 significant digits, at least 10; trailing zeros trimmed down to 7.
  const int magnitude = static_cast<int>(std::floor(std::log10(frame_time_s)));
  const int decimals = std::clamp(9 - magnitude, 10, 30);
  std::string text;
  AppendNumber(text, frame_time_s, decimals);
  const size_t dot = text.find('.');
  while (text.size() > dot + 8 && text.back() == '0') text.pop_back();
  return text;
}

std::vector<int> DepthFirstOrder(const Skeleton& skeleton) {
  std::vector<std::vector<int>> children(skeleton.joints.size());
  for (int j = 1; j < skeleton.joint_count(); ++j) {
    children[static_cast<size_t>(skeleton.joints[static_cast<size_t>(j)].parent)].push_back(j);
  }
  std::vector<int> order;
  order.reserve(skeleton.joints.size());
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const int j = stack.back();
    stack.pop_back();
    order.push_back(j);
    const std::vector<int>& c = children[static_cast<size_t>(j)];
    stack.insert(stack.end(), c.rbegin(), c.rend());
  }
  return order;
}

void Indent(std::string& out, int depth) { out.append(static_cast<size_t>(depth), '\t'); }

void AppendOffset(std::string& out, const Eigen::Vector3d& offset, int depth, int decimals) {
  Indent(out, depth);
  out += "OFFSET";
  for (int axis = 0; axis < 3; ++axis) {
    out += ' ';
    AppendNumber(out, offset[axis], decimals);
  }
  out += '\n';
}

}  // namespace

Status BvhWriteOptions::Validate() const {
  if (decimals < -1 || decimals > 15)
    return MakeError("BVH decimals must be -1 (shortest) or 0 to 15");
  if (scale && !(std::isfinite(*scale) && *scale > 0))
    return MakeError("scale must be a positive number");
  return Status::Ok();
}

Result<ProfileClip> ToBvhWriterProfile(const Clip& clip) {
  if (Status s = clip.Validate(); !s) return s.error();
  const Skeleton& in = clip.skeleton;
  const Eigen::Index frames = clip.values.rows();
  const double length_tolerance = kConstantRelativeTolerance * std::max(RestPoseExtent(in), 1.0);

  // Length factor of each joint's translation: the product of its ancestors' uniform scales.
  std::vector<double> length_factor(in.joints.size(), 1.0);
  std::vector<double> own_scale(in.joints.size(), 1.0);
  for (int j = 0; j < in.joint_count(); ++j) {
    const Joint& joint = in.joints[static_cast<size_t>(j)];
    if (Status s = CheckWritableName(joint.name); !joint.end_site && !s) return s.error();
    const std::optional<double> scale = UniformScale(clip, j);
    if (!scale) {
      return MakeError("joint '" + joint.name +
                       "' has animated or non-uniform scale, which BVH rotations cannot express");
    }
    own_scale[static_cast<size_t>(j)] = *scale;
    if (joint.parent >= 0) {
      const auto p = static_cast<size_t>(joint.parent);
      length_factor[static_cast<size_t>(j)] = length_factor[p] * own_scale[p];
    }
  }

  ProfileClip result;
  Skeleton& out = result.clip.skeleton;
  out.joints.reserve(in.joints.size());
  // Output columns are filled from these per-joint blocks once the layout is known.
  std::vector<Eigen::MatrixXd> blocks;
  for (int j = 0; j < in.joint_count(); ++j) {
    const Joint& joint = in.joints[static_cast<size_t>(j)];
    const double factor = length_factor[static_cast<size_t>(j)];
    Joint written;
    written.name = joint.name;
    written.parent = joint.parent;
    written.end_site = joint.end_site;
    written.offset = joint.offset * factor;
    if (joint.end_site) {
      out.joints.push_back(std::move(written));
      continue;
    }
    // Translation: positions kept for the root and for non-root joints whose positions move.
    std::array<int, 3> position_column = {-1, -1, -1};
    bool positions_move = false;
    for (size_t i = 0; i < joint.channels.size(); ++i) {
      if (!IsPosition(joint.channels[i])) continue;
      const int column = joint.first_channel + static_cast<int>(i);
      position_column[static_cast<size_t>(ChannelAxis(joint.channels[i]))] = column;
      positions_move = positions_move || !ColumnIsConstant(clip.values, column, length_tolerance);
    }
    const bool keep_positions = joint.parent < 0 || positions_move;
    Eigen::MatrixXd block(frames, keep_positions ? 6 : 3);
    int next = 0;
    if (keep_positions) {
      for (int axis = 0; axis < 3; ++axis) {
        written.channels.push_back(PositionChannel(axis));
        const int column = position_column[static_cast<size_t>(axis)];
        if (column >= 0) {
          block.col(next++) = clip.values.col(column) * factor;
        } else {
          block.col(next++).setConstant(written.offset[axis]);
        }
      }
      if (joint.parent >= 0) {
        result.notes.push_back("joint '" + joint.name +
                               "' keeps its animated position channels (6 channels)");
      }
    } else {
      for (int axis = 0; axis < 3; ++axis) {
        const int column = position_column[static_cast<size_t>(axis)];
        if (column >= 0) written.offset[axis] = clip.values(0, column) * factor;
      }
    }
    // Rotation: the joint's own three axes verbatim, else decomposed into Z X Y.
    if (const std::optional<EulerAxes> axes = OwnEulerAxes(joint)) {
      for (size_t i = 0; i < joint.channels.size(); ++i) {
        if (!IsRotation(joint.channels[i])) continue;
        written.channels.push_back(joint.channels[i]);
        block.col(next++) = clip.values.col(joint.first_channel + static_cast<int>(i));
      }
    } else {
      for (int axis : kDefaultAxes) written.channels.push_back(RotationChannel(axis));
      Joint rotations_only = joint;
      rotations_only.channels.clear();
      std::vector<int> source_columns;
      for (size_t i = 0; i < joint.channels.size(); ++i) {
        if (!IsRotation(joint.channels[i])) continue;
        rotations_only.channels.push_back(joint.channels[i]);
        source_columns.push_back(joint.first_channel + static_cast<int>(i));
      }
      Eigen::Vector3d previous = Eigen::Vector3d::Zero();
      Eigen::RowVectorXd local(static_cast<Eigen::Index>(source_columns.size()));
      rotations_only.first_channel = 0;
      for (Eigen::Index f = 0; f < frames; ++f) {
        for (size_t k = 0; k < source_columns.size(); ++k) {
          local[static_cast<Eigen::Index>(k)] = clip.values(f, source_columns[k]);
        }
        const Eigen::Matrix3d rotation = JointLocalRotation(rotations_only, local);
        const Eigen::Vector3d angles = MatrixToEuler(kDefaultAxes, rotation, previous);
        block.block<1, 3>(f, next) = angles.transpose();
        previous = angles;
      }
      next += 3;
    }
    out.joints.push_back(std::move(written));
    blocks.push_back(std::move(block));
  }
  out.AssignChannelColumns();
  result.clip.values.resize(frames, out.channel_count());
  size_t block_index = 0;
  for (const Joint& joint : out.joints) {
    if (joint.end_site) continue;
    const Eigen::MatrixXd& block = blocks[block_index++];
    result.clip.values.middleCols(joint.first_channel, block.cols()) = block;
  }
  result.clip.frame_rate_hz = clip.frame_rate_hz;
  result.clip.name = clip.name;
  return result;
}

Result<std::string> FormatBvh(const Clip& clip, const BvhWriteOptions& options,
                              const TaskContext& task) {
  if (Status s = options.Validate(); !s) return s.error();
  Result<ProfileClip> profile = ToBvhWriterProfile(clip);
  if (!profile.ok()) return profile.error();
  Clip& c = profile->clip;
  if (options.scale) {
    for (Joint& joint : c.skeleton.joints) {
      joint.offset *= *options.scale;
      for (size_t i = 0; i < joint.channels.size(); ++i) {
        if (IsPosition(joint.channels[i]))
          c.values.col(joint.first_channel + static_cast<int>(i)) *= *options.scale;
      }
    }
  }
  const Skeleton& skeleton = c.skeleton;
  const int decimals = options.decimals;
  std::string out;
  const size_t value_chars = static_cast<size_t>(decimals < 0 ? 20 : decimals + 6);
  out.reserve(4096 + static_cast<size_t>(c.values.size()) * value_chars);
  out += "HIERARCHY\n";
  // BVH nests children inside their parent, so joints are written depth-first; a Skeleton only
  // promises parent < index, so its own order may differ (the motion columns follow the written
  // order).
  const std::vector<int> order = DepthFirstOrder(skeleton);
  std::vector<int> open;  // joints whose '}' is pending
  for (int j : order) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    while (!open.empty() && open.back() != joint.parent) {
      open.pop_back();
      Indent(out, static_cast<int>(open.size()));
      out += "}\n";
    }
    const int depth = static_cast<int>(open.size());
    Indent(out, depth);
    if (joint.end_site) {
      out += "End Site\n";
    } else {
      out += joint.parent < 0 ? "ROOT " : "JOINT ";
      out += joint.name;
      out += '\n';
    }
    Indent(out, depth);
    out += "{\n";
    AppendOffset(out, joint.offset, depth + 1, decimals);
    if (!joint.end_site) {
      Indent(out, depth + 1);
      out += "CHANNELS ";
      out += std::to_string(joint.channels.size());
      for (Channel ch : joint.channels) {
        out += ' ';
        out += ChannelName(ch);
      }
      out += '\n';
    }
    open.push_back(j);
  }
  while (!open.empty()) {
    open.pop_back();
    Indent(out, static_cast<int>(open.size()));
    out += "}\n";
  }
  out += "MOTION\nFrames: ";
  out += std::to_string(c.frame_count());
  out += "\nFrame Time: ";
  out += FormatFrameTime(1.0 / c.frame_rate_hz);
  out += '\n';
  std::vector<Eigen::Index> columns;  // in written order
  columns.reserve(static_cast<size_t>(c.values.cols()));
  for (int j : order) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    for (size_t i = 0; i < joint.channels.size(); ++i)
      columns.push_back(joint.first_channel + static_cast<Eigen::Index>(i));
  }
  for (Eigen::Index f = 0; f < c.values.rows(); ++f) {
    if (f % 4096 == 0 && task.Cancelled()) return CancelledError();
    for (size_t k = 0; k < columns.size(); ++k) {
      if (k > 0) out += ' ';
      AppendNumber(out, c.values(f, columns[k]), decimals);
    }
    out += '\n';
  }
  return out;
}

Status WriteBvhFile(const std::string& path, const Clip& clip, const BvhWriteOptions& options,
                    const TaskContext& task) {
  Result<std::string> text = FormatBvh(clip, options, task);
  if (!text.ok()) {
    if (IsCancelledError(text.error())) return text.error();
    return MakeFileError(path, 0, 0, text.error().message);
  }
  return WriteFileAtomically(path, *text, task);
}

}  // namespace choros
