#include "core/synthesis/assembly.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/synthesis/channel_layout.h"
#include "core/synthesis/metrics.h"
#include "core/synthesis/source_analysis.h"

namespace choros {
namespace {

// How close to a cut a foot contact counts as planted across it (assembly of planted feet).
constexpr double kContactWindowS = 0.1;

// Moves a joint's angles in `block` (whole pattern) to the representation whose row
// `reference_row` is closest to `previous`.
void MatchRotations(const JointRotations& joint, const Eigen::RowVectorXd& previous,
                    Eigen::MatrixXd& block, int reference_row) {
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
  for (size_t i = 0; i < first.size(); ++i) first[i] = block(reference_row, joint.columns[i]);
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

// The cut search (AssemblySettings::seam_search_s): shift[e] moves the start of walk entry e and
// the end of entry e - 1 (shift[0] = shift[walk size] = 0). Cuts next to a rough source frame are
// not taken (0 when every candidate is rough). A cut where a foot is planted on one side and in
// the air on the other is taken only when no candidate agrees on both feet (after Kovar, Gleicher
// and Pighin, "Motion Graphs", 2002: a transition joins matching contact states); among those
// that agree, the closest poses win.
// How much farther apart than the closest candidate's poses a cut may be and still be preferred
// for agreeing on the foot contacts: further apart, the pose gap costs more than the contact
// mismatch (on the CMU takes a contact-first rule doubled the seam speed of 02_01 and 61_04).
constexpr double kContactCutSlack = 1.5;

std::vector<int> SearchCuts(const PatternSet& patterns, const std::vector<int>& walk,
                            const SourceAnalysis& sources, int radius) {
  std::vector<int> shift(walk.size() + 1, 0);
  if (radius < 1 || walk.size() < 2) return shift;
  const std::vector<Eigen::MatrixXd>& poses = sources.aligned_poses;
  const auto calm = [&](int take, int from, int to) {  // no rough frame in [from, to]
    const std::vector<std::uint8_t>& flags = sources.rough[static_cast<size_t>(take)];
    for (int f = std::max(0, from); f <= std::min<int>(to, static_cast<int>(flags.size()) - 1);
         ++f) {
      if (flags[static_cast<size_t>(f)]) return false;
    }
    return true;
  };
  for (size_t e = 1; e < walk.size(); ++e) {
    const Pattern& u = patterns.patterns[walk[e - 1]];
    const Pattern& v = patterns.patterns[walk[e]];
    if (patterns.IsRecordedSuccessor(u.id, v.id)) continue;
    const Eigen::MatrixXd& pu = poses[static_cast<size_t>(u.take)];
    const Eigen::MatrixXd& pv = poses[static_cast<size_t>(v.take)];
    const int u_begin = u.frames.begin + shift[e - 1];
    const auto planted = [&](int take, int foot, int frame) {
      const std::vector<std::uint8_t>& flags =
          sources.contacts[static_cast<size_t>(take)].planted[static_cast<size_t>(foot)];
      return frame >= 0 && frame < static_cast<int>(flags.size()) &&
             flags[static_cast<size_t>(frame)] != 0;
    };
    struct Candidate {
      int shift = 0;
      int mismatches = 0;
      double cost = 0.0;
    };
    std::vector<Candidate> candidates;
    double closest = std::numeric_limits<double>::infinity();
    for (int d = -radius; d <= radius; ++d) {
      const int u_next = u.frames.end + d, v_first = v.frames.begin + d;
      // Both cut patterns keep at least half their length and real frames on both sides.
      if (u_next - u_begin < u.frames.size() / 2 || u_next >= pu.rows()) continue;
      if (v_first < 1 || v.frames.end - v_first < v.frames.size() / 2) continue;
      if (!calm(u.take, u_next - 2, u_next + 1) || !calm(v.take, v_first - 2, v_first + 1))
        continue;
      Candidate c;
      c.shift = d;
      for (int foot = 0; foot < 2; ++foot) {
        c.mismatches += planted(u.take, foot, u_next - 1) != planted(v.take, foot, v_first) ? 1 : 0;
      }
      c.cost = (pu.row(u_next) - pv.row(v_first)).squaredNorm() +
               (pu.row(u_next - 1) - pv.row(v_first - 1)).squaredNorm() + 1e-9 * d * d;
      closest = std::min(closest, c.cost);
      candidates.push_back(c);
    }
    const Candidate* best = nullptr;
    for (const Candidate& c : candidates) {
      if (c.cost > kContactCutSlack * closest) continue;
      if (best == nullptr || c.mismatches < best->mismatches ||
          (c.mismatches == best->mismatches && c.cost < best->cost)) {
        best = &c;
      }
    }
    if (best != nullptr) shift[e] = best->shift;
  }
  return shift;
}

}  // namespace

Status AssemblySettings::Validate() const {
  if (up_axis < 0 || up_axis > 2) return MakeError("the up axis must be 0 (X), 1 (Y) or 2 (Z)");
  if (!std::isfinite(seam_blend_s) || seam_blend_s < 0.0) {
    return MakeError("the seam blend must be a duration of 0 seconds or more");
  }
  if (!std::isfinite(seam_search_s) || seam_search_s < 0.0) {
    return MakeError("the cut search must be a duration of 0 seconds or more");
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
                                     const AssemblySettings& settings, const TaskContext& task,
                                     const SourceAnalysis* sources) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  if (output_frames < 1) return MakeError("the output must have at least 1 frame");
  if (walk.empty()) return MakeError("the walk is empty");
  if (patterns.takes.empty()) return MakeError("no takes given; need at least one motion clip");
  if (sources != nullptr && !sources->Fits(patterns.takes, settings.up_axis)) {
    return MakeError("the source analysis was made of other takes");
  }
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
  const int up = settings.up_axis;
  const int h1 = (up + 1) % 3, h2 = (up + 2) % 3;
  const std::vector<JointRotations> layout = RotationLayout(skeleton);
  const int root_index = MotionRootJoint(patterns.takes[0]);
  const Joint& root = skeleton.joints[static_cast<size_t>(root_index)];
  const JointRotations& root_layout = layout[static_cast<size_t>(root_index)];
  std::array<int, 3> root_position_column{-1, -1, -1};
  int root_up_rotation_column = -1;
  for (size_t i = 0; i < root.channels.size(); ++i) {
    const int column = root.first_channel + static_cast<int>(i);
    if (IsPosition(root.channels[i])) root_position_column[ChannelAxis(root.channels[i])] = column;
    if (IsRotation(root.channels[i]) && ChannelAxis(root.channels[i]) == up) {
      root_up_rotation_column = column;
    }
  }
  const bool root_triple = root_layout.euler_triple;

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
    const Eigen::Matrix3Xd before =
        seam_pose.positions.colwise() - seam_pose.positions.col(root_index);
    ComputeWorldPose(skeleton, out.row(seam), seam_pose);
    const Eigen::Matrix3Xd after =
        seam_pose.positions.colwise() - seam_pose.positions.col(root_index);
    return (after - before).norm();
  };
  // Output root state at the last two written frames (horizontal position and heading).
  Eigen::Vector3d last_position = Eigen::Vector3d::Zero(), previous_position = last_position;
  double last_heading = 0.0, previous_heading = 0.0;
  Eigen::Vector3d root_euler = Eigen::Vector3d::Zero();
  Eigen::RowVectorXd outgoing_next;  // the previous entry's next source frame, placed like it
  int outgoing_take = -1, outgoing_last_frame = -1;
  std::shared_ptr<const SourceAnalysis> own_sources;
  if (sources == nullptr && (settings.seam_search_s > 0.0 || settings.align_planted_feet)) {
    own_sources = AnalyzeSources(patterns.takes, up);
    sources = own_sources.get();
  }
  const std::vector<int> shift =
      sources == nullptr
          ? std::vector<int>(walk.size() + 1, 0)
          : SearchCuts(patterns, walk, *sources,
                       static_cast<int>(
                           std::lround(settings.seam_search_s * patterns.takes[0].frame_rate_hz)));
  const std::vector<FootContacts>* contacts =
      settings.align_planted_feet && sources != nullptr ? &sources->contacts : nullptr;
  for (size_t entry = 0; entry < walk.size() && cursor < output_frames; ++entry) {
    if (entry % 256 == 0) {
      if (task.Cancelled()) return CancelledError();
      task.Report(static_cast<double>(cursor) / output_frames);
    }
    const Pattern& pattern = patterns.patterns[walk[entry]];
    const Clip& take = patterns.takes[pattern.take];
    const FrameRange frames{pattern.frames.begin + shift[entry],
                            pattern.frames.end + shift[entry + 1]};
    const int source_rows = frames.size();
    Eigen::MatrixXd block = take.values.middleRows(frames.begin, source_rows);
    // The source frames just before and after the pattern (extrapolated at the take's ends).
    Eigen::RowVectorXd before_first =
        frames.begin > 0  ? Eigen::RowVectorXd(take.values.row(frames.begin - 1))
        : source_rows > 1 ? Eigen::RowVectorXd(2.0 * block.row(0) - block.row(1))
                          : Eigen::RowVectorXd(block.row(0));
    Eigen::RowVectorXd after_last =
        frames.end < take.frame_count() ? Eigen::RowVectorXd(take.values.row(frames.end))
        : source_rows > 1
            ? Eigen::RowVectorXd(2.0 * block.row(source_rows - 1) - block.row(source_rows - 2))
            : Eigen::RowVectorXd(block.row(source_rows - 1));
    for (const JointRotations& joint : layout) {
      for (int column : joint.columns) {
        before_first[column] = NearestAlias(before_first[column], block(0, column));
        after_last[column] = NearestAlias(after_last[column], block(source_rows - 1, column));
      }
    }
    const int target =
        entry < entry_frames.size() && entry_frames[entry] > 0 ? entry_frames[entry] : source_rows;
    if (target != source_rows) {
      for (const JointRotations& joint : layout) {
        for (int column : joint.columns) UnwrapDegrees(block.col(column));
      }
      for (const JointRotations& joint : layout) {
        for (int column : joint.columns) {
          after_last[column] = NearestAlias(after_last[column], block(source_rows - 1, column));
          before_first[column] = NearestAlias(before_first[column], block(0, column));
        }
      }
      const Eigen::RowVectorXd first = block.row(0);
      block = ResampleFrames(block, target, &after_last);
      // One output frame before the first lies source_rows / target source frames back.
      before_first = first + (before_first - first) * (static_cast<double>(source_rows) / target);
    }
    // Matched with the block: the extra rows ride along with the aliasing of the whole pattern.
    Eigen::MatrixXd extended(block.rows() + 2, block.cols());
    extended.row(0) = before_first;
    extended.middleRows(1, block.rows()) = block;
    extended.row(block.rows() + 1) = after_last;
    if (cursor > 0) {
      const Eigen::RowVectorXd previous = out.row(cursor - 1);
      for (size_t j = 0; j < layout.size(); ++j) {
        if (static_cast<int>(j) != root_index || !root_triple) {
          MatchRotations(layout[j], previous, extended, 1);
        }
      }
    }
    const int rows = std::min<int>(static_cast<int>(block.rows()), output_frames - cursor);
    // Root placement: where this pattern starts and how much it is turned.
    const Eigen::Vector3d source_origin = JointLocalTranslation(root, extended.row(1));
    const double source_heading = Heading(JointLocalRotation(root, extended.row(1)), up);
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
    const Eigen::RowVectorXd first_output = out.row(0);
    // One source row placed in the output: root position carried on, root turned. `near` is the
    // root's Euler triple the result is chosen closest to (three-axis roots).
    const auto place = [&](const Eigen::RowVectorXd& source_row, const Eigen::Vector3d& near,
                           bool first_frame, Eigen::Vector3d* euler, double* heading) {
      Eigen::RowVectorXd frame = source_row;
      const Eigen::Vector3d source = JointLocalTranslation(root, frame);
      Eigen::Vector3d position = origin + turn * (source - source_origin);
      position[up] = source[up];
      if (settings.in_place && !first_frame) {
        position[h1] = first_output[root_position_column[h1] >= 0 ? root_position_column[h1] : 0];
        position[h2] = first_output[root_position_column[h2] >= 0 ? root_position_column[h2] : 0];
      }
      for (int a = 0; a < 3; ++a) {
        if (root_position_column[a] >= 0) frame[root_position_column[a]] = position[a];
      }
      if (root_triple) {
        const Eigen::Matrix3d rotation = turn * JointLocalRotation(root, source_row);
        const Eigen::Vector3d angles =
            first_frame
                ? Eigen::Vector3d(frame[root_layout.columns[0]], frame[root_layout.columns[1]],
                                  frame[root_layout.columns[2]])
                : MatrixToEuler(root_layout.axes, rotation, near);
        for (int i = 0; i < 3; ++i) frame[root_layout.columns[i]] = angles[i];
        if (euler != nullptr) *euler = angles;
        if (heading != nullptr) *heading = Heading(rotation, up);
      } else {
        if (root_up_rotation_column >= 0) frame[root_up_rotation_column] += turn_deg;
        if (heading != nullptr) *heading = Heading(JointLocalRotation(root, frame), up);
      }
      return std::make_pair(frame, position);
    };
    // Planted feet across the cut: move the incoming pattern so each foot planted near the cut on
    // both sides (within contact_window_s) lands where the outgoing pattern left it: the outgoing
    // pattern's last planted frame against the incoming one's first (the transition then carries
    // the hips over). Both feet: the mean of the two moves.
    if (cursor > 0 && contacts != nullptr && outgoing_take >= 0 && !settings.in_place) {
      const FootContacts& out_feet = (*contacts)[static_cast<size_t>(outgoing_take)];
      const FootContacts& in_feet = (*contacts)[static_cast<size_t>(pattern.take)];
      const int window = static_cast<int>(std::lround(kContactWindowS * take.frame_rate_hz));
      Eigen::Vector3d move = Eigen::Vector3d::Zero();
      int planted = 0;
      WorldPose u_pose, v_pose;
      for (int foot = 0; foot < 2; ++foot) {
        if (!out_feet.found(foot) || !in_feet.found(foot)) continue;
        const size_t k = static_cast<size_t>(foot);
        int du = -1, dv = -1;  // frames from the cut to the nearest planted frame on each side
        for (int d = 0; d <= window && du < 0; ++d) {
          const int g = outgoing_last_frame - d;
          if (g >= 0 && d < cursor && out_feet.planted[k][static_cast<size_t>(g)]) du = d;
        }
        for (int d = 0; d <= window && dv < 0; ++d) {
          const int g = frames.begin + d;
          if (g < frames.end && d < block.rows() && in_feet.planted[k][static_cast<size_t>(g)])
            dv = d;
        }
        if (du < 0 || dv < 0) continue;
        ComputeWorldPose(skeleton, out.row(cursor - 1 - du), u_pose);
        ComputeWorldPose(skeleton,
                         place(extended.row(1 + dv), root_euler, false, nullptr, nullptr).first,
                         v_pose);
        const int ankle = out_feet.legs[k].ankle;
        move += u_pose.positions.col(ankle) - v_pose.positions.col(ankle);
        ++planted;
      }
      if (planted > 0) {
        move /= planted;
        move[up] = 0.0;
        origin += move;
      }
    }
    for (int f = 0; f < rows; ++f) {
      double heading = 0.0;
      auto [frame, position] =
          place(extended.row(f + 1), root_euler, cursor + f == 0, &root_euler, &heading);
      out.row(cursor + f) = frame;
      previous_position = last_position;
      last_position = position;
      previous_heading = last_heading;
      last_heading = heading;
    }
    // The rows beyond the pattern, placed like it, for the transitions.
    Eigen::Vector3d first_euler = Eigen::Vector3d::Zero();
    if (root_triple) {
      for (int i = 0; i < 3; ++i) first_euler[i] = out(cursor, root_layout.columns[i]);
    }
    const Eigen::RowVectorXd incoming_previous =
        place(extended.row(0), first_euler, false, nullptr, nullptr).first;
    dance.entry_begin_frames.push_back(cursor);
    SourceSpan span;
    span.pattern = pattern.id;
    span.take = pattern.take;
    span.source = frames;
    span.output_begin = cursor;
    span.output_frames = target;
    dance.entries.push_back(span);
    if (cursor > 0) {
      dance.seams.push_back(cursor);
      dance.seam_frames.push_back(SeamFrames{cursor, outgoing_next, incoming_previous});
      int blend = blend_frames;
      if (blend > 0 && speed_budget > 0.0) {
        const double needed = std::ceil(M_PI / 4.0 * seam_jump(cursor) / speed_budget);
        blend = static_cast<int>(std::max<double>(blend, std::min(needed, 1e6)));
      }
      BlendSeam(out, cursor, previous_rows, rows, blend);
    }
    outgoing_next =
        place(extended.row(block.rows() + 1), root_euler, false, nullptr, nullptr).first;
    outgoing_take = pattern.take;
    outgoing_last_frame = frames.end - 1;
    cursor += rows;
    previous_rows = rows;
  }
  task.Report(1.0);
  return dance;
}

int SourceFrameOf(const SourceSpan& span, int output_frame) {
  const long long offset = output_frame - span.output_begin;
  const long long frame =
      span.source.begin + offset * span.source.size() / std::max(1, span.output_frames);
  return static_cast<int>(std::clamp<long long>(frame, span.source.begin, span.source.end - 1));
}

bool ContinuesRecording(const SourceSpan& before, const SourceSpan& after) {
  return before.take == after.take && before.source.end == after.source.begin &&
         before.output_frames == before.source.size() && after.output_frames == after.source.size();
}

}  // namespace choros
