#include "core/motion/clip.h"

#include <cmath>

namespace choros {

Status Clip::Validate() const {
  if (Status s = skeleton.Validate(); !s) return s;
  if (!std::isfinite(frame_rate_hz) || frame_rate_hz <= 0.0)
    return MakeError("frame rate must be a positive number of frames per second");
  if (values.cols() != skeleton.channel_count()) {
    return MakeError("motion has " + std::to_string(values.cols()) +
                     " channels but the skeleton declares " +
                     std::to_string(skeleton.channel_count()));
  }
  if (values.rows() == 0) return MakeError("motion has no frames");
  if (!values.allFinite()) return MakeError("motion contains non-finite values");
  return Status::Ok();
}

Clip Clip::Slice(FrameRange range) const {
  Clip out;
  out.skeleton = skeleton;
  out.frame_rate_hz = frame_rate_hz;
  out.name = name;
  out.values = values.middleRows(range.begin, range.size());
  return out;
}

}  // namespace choros
