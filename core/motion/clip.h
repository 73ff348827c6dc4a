// Clip: a skeleton plus its motion, frames x channels.
//
// Validity rules (Clip::Validate): the skeleton is valid; values has skeleton.channel_count()
// columns and at least one row; every value is finite; frame_rate_hz is finite and > 0.
// Rotations are in degrees, positions in skeleton units, exactly as declared by the channels.
// The matrix is column-major, so one channel over time is contiguous (what FFTW wants).
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/base/result.h"
#include "core/motion/skeleton.h"

namespace choros {

// Half-open frame range [begin, end).
struct FrameRange {
  int begin = 0;
  int end = 0;
  [[nodiscard]] int size() const { return end - begin; }
  [[nodiscard]] bool empty() const { return end <= begin; }
  friend bool operator==(const FrameRange&, const FrameRange&) = default;
};

struct Clip {
  Skeleton skeleton;
  Eigen::MatrixXd values;  // frames x channels
  double frame_rate_hz = 30.0;
  std::string name;  // take name (file stem), informative only

  [[nodiscard]] int frame_count() const { return static_cast<int>(values.rows()); }
  [[nodiscard]] int channel_count() const { return static_cast<int>(values.cols()); }
  [[nodiscard]] double duration_s() const { return frame_count() / frame_rate_hz; }
  [[nodiscard]] FrameRange all_frames() const { return {0, frame_count()}; }
  [[nodiscard]] Status Validate() const;
  // A copy of frames [range.begin, range.end) (range must lie inside the clip).
  [[nodiscard]] Clip Slice(FrameRange range) const;
};

// One frame of a clip: a row of the column-major value matrix (strided).
using FrameRef = Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;

}  // namespace choros
