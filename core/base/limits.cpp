#include "core/base/limits.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace choros {
namespace {

// Whole counts as digits ("2147483647"), larger ones in the shortest exponent form ("3e+301").
std::string Count(double value) {
  if (std::isfinite(value) && std::abs(value) < 1e15) {
    return std::to_string(static_cast<long long>(value));
  }
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

Status CheckClipSize(double frames, int channels, std::string_view what) {
  const std::string subject(what);
  if (std::isnan(frames)) return MakeError(subject + " has no valid frame count");
  if (frames > kMaxClipFrames) {
    return MakeError(subject + " would have " + Count(frames) +
                     " frames; a clip may have at most " + std::to_string(kMaxClipFrames));
  }
  const double values = frames * std::max(channels, 1);
  if (values > static_cast<double>(kMaxClipValues)) {
    const long long most_frames = kMaxClipValues / std::max(channels, 1);
    return MakeError(subject + " would have " + Count(frames) + " frames x " +
                     std::to_string(channels) + " channels = " + Count(values) +
                     " values; a clip may have at most " + std::to_string(kMaxClipValues) + " (" +
                     std::to_string(most_frames) + " frames of this skeleton)");
  }
  return Status::Ok();
}

}  // namespace choros
