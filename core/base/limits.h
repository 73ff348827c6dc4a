// The largest motion the tools read, generate or write. A take, a sample or a dance that would be
// larger is refused with a message naming the limit before anything of that size is allocated, so
// a typo (`--frames 2147483647`) or a hostile file ends in a clear error, never std::bad_alloc.
// The README's Known limitations quotes these figures.
#pragma once

#include <string_view>

#include "core/base/result.h"

namespace choros {

// Frames of one clip: 2^24 = 16,777,216 (155 hours at 30 fps, 4.6 hours at 1000 fps).
inline constexpr int kMaxClipFrames = 1 << 24;
// Values (frames x channels) of one clip: 2^27 = 134,217,728, 1 GiB as doubles; 2.2 million
// frames (20 hours at 30 fps) of a 60-channel skeleton. Written as BVH that is about 1.3 GB, so the
// BVH reader's 2 GiB file limit reads it back.
inline constexpr long long kMaxClipValues = 1LL << 27;

// Ok when a clip of `frames` frames (any finite or infinite number; NaN is refused) and `channels`
// channels is within both limits. `what` starts the message: "WHAT would have 3e+301 frames; a
// clip may have at most 16777216".
Status CheckClipSize(double frames, int channels, std::string_view what);

}  // namespace choros
