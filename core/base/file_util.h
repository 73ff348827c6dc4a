// File helpers shared by every reader and writer.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/result.h"

namespace choros {

// Reads a whole file. Refuses files larger than `max_bytes` with a clear error (no huge allocation).
Result<std::string> ReadFileBytes(const std::string& path, std::uint64_t max_bytes = 2ull << 30);

// Writes `bytes` to `path` atomically: a temporary file beside it is written, flushed and renamed over
// the target, so an interrupted save never leaves a half-written file behind.
Status WriteFileAtomically(const std::string& path, std::string_view bytes);

// Lower-case extension without the dot ("bvh", "glb"); empty when there is none.
std::string FileExtension(const std::string& path);

}  // namespace choros
