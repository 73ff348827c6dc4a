#include "core/synthesis/assembly.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/synthesis/metrics.h"

namespace choros {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// How the rotation channels of one joint are made continuous with the previous output frame.
struct JointRotations {
  std::vector<int> columns;   // rotation channel columns in channel order
  bool euler_triple = false;  // three distinct axes: the flipped Euler triple is an alternative
  EulerAxes axes{0, 1, 2};
};

// Heading of a root rotation about the up axis, degrees.
double Heading(const Eigen::Matrix3d& rotation, int up_axis) {
  const Eigen::Vector3d forward = rotation.col((up_axis + 1) % 3);
  return std::atan2(forward[(up_axis + 2) % 3], forward[(up_axis + 1) % 3]) * kRadToDeg;
}

std::vector<JointRotations> RotationLayout(const Skeleton& skeleton) {
  std::vector<JointRotations> layout(skeleton.joints.size());
  for (size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    std::vector<int> axes;
    bool has_scale = false;
    for (size_t i = 0; i < joint.channels.size(); ++i) {
      if (IsRotation(joint.channels[i])) {
        layout[j].columns.push_back(joint.first_channel + static_cast<int>(i));
        axes.push_back(ChannelAxis(joint.channels[i]));
      }
      has_scale = has_scale || IsScale(joint.channels[i]);
    }
    if (axes.size() == 3 && !has_scale && axes[0] != axes[1] && axes[1] != axes[2] &&
        axes[0] != axes[2]) {
      layout[j].euler_triple = true;
      layout[j].axes = {axes[0], axes[1], axes[2]};
    }
  }
  return layout;
}

// Moves a joint's angles in `block` (whole pattern) to the representation closest to `previous`.
void MatchRotations(const JointRotations& joint, const Eigen::RowVectorXd& previous,
                    Eigen::MatrixXd& block) {
  if (joint.columns.empty()) return;
  auto shift_to = [&](std::vector<double> first, double& distance) {
    std::vector<double> shift(first.size());
    distance = 0.0;
    for (size_t i = 0; i < first.size(); ++i) {
      const double target = previous[joint.columns[i]];
      const double moved = NearestAlias(first[i], target);
      shift[i] = moved - first[i];
      distance += std::abs(moved - target);
    }
    return shift;
  };
  std::vector<double> first(joint.columns.size());
  for (size_t i = 0; i < first.size(); ++i) first[i] = block(0, joint.columns[i]);
  double direct_distance = 0.0;
  const std::vector<double> direct = shift_to(first, direct_distance);
  if (joint.euler_triple) {
    // R_a(a + 180) R_b(180 - b) R_c(c + 180) == R_a(a) R_b(b) R_c(c) for distinct axes.
    const std::vector<double> flipped{first[0] + 180.0, 180.0 - first[1], first[2] + 180.0};
    double flipped_distance = 0.0;
    const std::vector<double> shift = shift_to(flipped, flipped_distance);
    if (flipped_distance + 1e-9 < direct_distance) {
      Eigen::Ref<Eigen::VectorXd> a = block.col(joint.columns[0]);
      Eigen::Ref<Eigen::VectorXd> b = block.col(joint.columns[1]);
      Eigen::Ref<Eigen::VectorXd> c = block.col(joint.columns[2]);
      a.array() += 180.0 + shift[0];
      b = (180.0 + shift[1]) - b.array();
      c.array() += 180.0 + shift[2];
      return;
    }
  }
  for (size_t i = 0; i < direct.size(); ++i) block.col(joint.columns[i]).array() += direct[i];
}

// Splits the jump at `seam` (beyond the mean velocity of both sides) and fades each half out over
// up to `blend` frames before and after it. [seam - before, seam + after) must lie in `out`.
void BlendSeam(Eigen::MatrixXd& out, int seam, int before, int after, int blend) {
  const int k = std::min({blend, before / 2, after / 2});
  if (k < 1 || seam < 2 || seam + 1 >= out.rows()) return;
  const Eigen::RowVectorXd u_last = out.row(seam - 1), u_prev = out.row(seam - 2);
  const Eigen::RowVectorXd v_first = out.row(seam), v_next = out.row(seam + 1);
  const Eigen::RowVectorXd half_jump =
      0.5 * (v_first - u_last - 0.5 * ((u_last - u_prev) + (v_next - v_first)));
  for (int i = 0; i < k; ++i) {
    const double weight = 0.5 * (1.0 + std::cos(M_PI * i / k));
    out.row(seam - 1 - i) += weight * half_jump;
    out.row(seam + i) -= weight * half_jump;
  }
}

}  // namespace

Status AssemblySettings::Validate() const {
  if (up_axis < 0 || up_axis > 2) return MakeError("the up axis must be 0 (X), 1 (Y) or 2 (Z)");
  if (!std::isfinite(seam_blend_s) || seam_blend_s < 0.0) {
    return MakeError("the seam blend must be a duration of 0 seconds or more");
  }
  if (!std::isfinite(blend_speed_ratio) || blend_speed_ratio < 0.0) {
    return MakeError("the blend speed ratio must be 0 or more");
  }
  return Status::Ok();
}

Eigen::MatrixXd ResampleFrames(const Eigen::Ref<const Eigen::MatrixXd>& frames, int target_frames,
                               const Eigen::RowVectorXd* next_frame) {
  const Eigen::Index rows = frames.rows();
  Eigen::MatrixXd out(target_frames, frames.cols());
  for (int j = 0; j < target_frames; ++j) {
    const double t = static_cast<double>(j) * static_cast<double>(rows) / target_frames;
    const Eigen::Index i = std::min<Eigen::Index>(static_cast<Eigen::Index>(t), rows - 1);
    const double w = t - static_cast<double>(i);
    if (w <= 0.0) {
      out.row(j) = frames.row(i);
    } else if (i + 1 < rows) {
      out.row(j) = (1.0 - w) * frames.row(i) + w * frames.row(i + 1);
    } else if (next_frame != nullptr) {
      out.row(j) = (1.0 - w) * frames.row(i) + w * *next_frame;
    } else {
      out.row(j) = frames.row(i);
    }
  }
  return out;
}

Result<AssembledDance> AssembleDance(const PatternSet& patterns, const std::vector<int>& walk,
                                     int output_frames, const std::vector<int>& entry_frames,
                                     const AssemblySettings& settings, const TaskContext& task) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  if (output_frames < 1) return MakeError("the output must have at least 1 frame");
  if (walk.empty()) return MakeError("the walk is empty");
  if (patterns.takes.empty()) return MakeError("no takes given; need at least one motion clip");
  long long total = 0;
  for (size_t i = 0; i < walk.size(); ++i) {
    if (walk[i] < 0 || walk[i] >= patterns.size()) {
      return MakeError("walk entry " + std::to_string(i) + " names pattern " +
                       std::to_string(walk[i]) + ", which does not exist");
    }
    total += i < entry_frames.size() && entry_frames[i] > 0 ? entry_frames[i]
                                                            : patterns.FramesOf(walk[i]);
  }
  if (total < output_frames) {
    return MakeError("the walk covers " + std::to_string(total) + " frames but " +
                     std::to_string(output_frames) + " were asked for");
  }
  const Skeleton& skeleton = patterns.takes[0].skeleton;
  const Joint& root = skeleton.joints[0];
  const int up = settings.up_axis;
  const int h1 = (up + 1) % 3, h2 = (up + 2) % 3;
  const std::vector<JointRotations> layout = RotationLayout(skeleton);
  std::array<int, 3> root_position_column{-1, -1, -1};
  int root_up_rotation_column = -1;
  for (size_t i = 0; i < root.channels.size(); ++i) {
    const int column = root.first_channel + static_cast<int>(i);
    if (IsPosition(root.channels[i])) root_position_column[ChannelAxis(root.channels[i])] = column;
    if (IsRotation(root.channels[i]) && ChannelAxis(root.channels[i]) == up) {
      root_up_rotation_column = column;
    }
  }
  const bool root_triple = layout[0].euler_triple;

  AssembledDance dance;
  dance.clip.skeleton = skeleton;
  dance.clip.frame_rate_hz = patterns.takes[0].frame_rate_hz;
  dance.clip.name = "synthesized";
  dance.clip.values.resize(output_frames, skeleton.channel_count());
  Eigen::MatrixXd& out = dance.clip.values;

  int cursor = 0;
  int previous_rows = 0;
  const int blend_frames =
      static_cast<int>(std::lround(settings.seam_blend_s * patterns.takes[0].frame_rate_hz));
  double speed_budget = 0.0;  // pose distance per frame a blend may add
  if (blend_frames > 0 && settings.blend_speed_ratio > 0.0) {
    std::vector<double> speeds;
    for (const Clip& take : patterns.takes) {
      const std::vector<double> s = PoseSpeeds(take);
      speeds.insert(speeds.end(), s.begin(), s.end());
    }
    speed_budget = settings.blend_speed_ratio * Quantile(std::move(speeds), 0.5);
  }
  WorldPose seam_pose;
  auto seam_jump = [&](int seam) {
    ComputeWorldPose(skeleton, out.row(seam - 1), seam_pose);
    const Eigen::Matrix3Xd before = seam_pose.positions.colwise() - seam_pose.positions.col(0);
    ComputeWorldPose(skeleton, out.row(seam), seam_pose);
    const Eigen::Matrix3Xd after = seam_pose.positions.colwise() - seam_pose.positions.col(0);
    return (after - before).norm();
  };
  // Output root state at the last two written frames (horizontal position and heading).
  Eigen::Vector3d last_position = Eigen::Vector3d::Zero(), previous_position = last_position;
  double last_heading = 0.0, previous_heading = 0.0;
  Eigen::Vector3d root_euler = Eigen::Vector3d::Zero();
  for (size_t entry = 0; entry < walk.size() && cursor < output_frames; ++entry) {
    if (entry % 256 == 0) {
      if (task.Cancelled()) return CancelledError();
      task.Report(static_cast<double>(cursor) / output_frames);
    }
    const Pattern& pattern = patterns.patterns[walk[entry]];
    const Clip& take = patterns.takes[pattern.take];
    Eigen::MatrixXd block = take.values.middleRows(pattern.frames.begin, pattern.frames.size());
    const int target = entry < entry_frames.size() && entry_frames[entry] > 0
                           ? entry_frames[entry]
                           : pattern.frames.size();
    if (target != pattern.frames.size()) {
      for (const JointRotations& joint : layout) {
        for (int column : joint.columns) UnwrapDegrees(block.col(column));
      }
      if (pattern.frames.end < take.frame_count()) {
        Eigen::RowVectorXd next = take.values.row(pattern.frames.end);
        for (const JointRotations& joint : layout) {
          for (int column : joint.columns) {
            next[column] = NearestAlias(next[column], block(block.rows() - 1, column));
          }
        }
        block = ResampleFrames(block, target, &next);
      } else {
        block = ResampleFrames(block, target);
      }
    }
    if (cursor > 0) {
      const Eigen::RowVectorXd previous = out.row(cursor - 1);
      for (size_t j = 1; j < layout.size(); ++j) MatchRotations(layout[j], previous, block);
      if (!root_triple) MatchRotations(layout[0], previous, block);
    }
    const int rows = std::min<int>(static_cast<int>(block.rows()), output_frames - cursor);
    // Root placement: where this pattern starts and how much it is turned.
    const Eigen::Vector3d source_origin = JointLocalTranslation(root, block.row(0));
    const double source_heading = Heading(JointLocalRotation(root, block.row(0)), up);
    Eigen::Vector3d origin = source_origin;
    double turn_deg = 0.0;
    if (cursor > 0) {
      const bool extrapolate = cursor > 1;
      origin =
          extrapolate ? Eigen::Vector3d(2.0 * last_position - previous_position) : last_position;
      const double heading_step =
          extrapolate ? NearestAlias(last_heading - previous_heading, 0.0) : 0.0;
      turn_deg = NearestAlias(last_heading + heading_step - source_heading, 0.0);
      if (!root_triple && root_up_rotation_column < 0) turn_deg = 0.0;
    }
    const Eigen::Matrix3d turn = AxisRotation(up, turn_deg);
    for (int f = 0; f < rows; ++f) {
      Eigen::RowVectorXd frame = block.row(f);
      const Eigen::Vector3d source = JointLocalTranslation(root, frame);
      Eigen::Vector3d position = origin + turn * (source - source_origin);
      position[up] = source[up];
      if (settings.in_place && cursor + f > 0) {
        position[h1] = out.row(0)[root_position_column[h1] >= 0 ? root_position_column[h1] : 0];
        position[h2] = out.row(0)[root_position_column[h2] >= 0 ? root_position_column[h2] : 0];
      }
      for (int a = 0; a < 3; ++a) {
        if (root_position_column[a] >= 0) frame[root_position_column[a]] = position[a];
      }
      double heading = 0.0;
      if (root_triple) {
        const Eigen::Matrix3d rotation = turn * JointLocalRotation(root, block.row(f));
        const Eigen::Vector3d near = cursor + f > 0 ? root_euler
                                                    : Eigen::Vector3d(frame[layout[0].columns[0]],
                                                                      frame[layout[0].columns[1]],
                                                                      frame[layout[0].columns[2]]);
        root_euler = (cursor + f == 0) ? near : MatrixToEuler(layout[0].axes, rotation, near);
        for (int i = 0; i < 3; ++i) frame[layout[0].columns[i]] = root_euler[i];
        heading = Heading(rotation, up);
      } else {
        if (root_up_rotation_column >= 0) frame[root_up_rotation_column] += turn_deg;
        heading = Heading(JointLocalRotation(root, frame), up);
      }
      out.row(cursor + f) = frame;
      previous_position = last_position;
      last_position = position;
      previous_heading = last_heading;
      last_heading = heading;
    }
    dance.entry_begin_frames.push_back(cursor);
    if (cursor > 0) {
      dance.seams.push_back(cursor);
      int blend = blend_frames;
      if (blend > 0 && speed_budget > 0.0) {
        const double needed = std::ceil(M_PI / 4.0 * seam_jump(cursor) / speed_budget);
        blend = static_cast<int>(std::max<double>(blend, std::min(needed, 1e6)));
      }
      BlendSeam(out, cursor, previous_rows, rows, blend);
    }
    cursor += rows;
    previous_rows = rows;
  }
  task.Report(1.0);
  return dance;
}

}  // namespace choros
