// File helpers shared by every reader and writer.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/result.h"

namespace choros {

// Refuses anything that is not an existing regular file (symlinks followed) before it is opened:
// opening a FIFO blocks until a writer appears and a device such as /dev/zero never ends, so every
// reader calls this first. `what` names the file in the message: "PATH: cannot open WHAT: it is a
// FIFO (named pipe), not a regular file"; a missing file gives the system's "No such file or
// directory".
Status CheckRegularFile(const std::string& path, std::string_view what = "file");

// Reads a whole regular file (see CheckRegularFile). Refuses files larger than `max_bytes` with a
// clear error (no huge allocation).
Result<std::string> ReadFileBytes(const std::string& path, std::uint64_t max_bytes = 2ull << 30);

// Writes `bytes` to `path` atomically: a temporary file beside it is written, flushed and renamed over
// the target, so an interrupted save never leaves a half-written file behind.
Status WriteFileAtomically(const std::string& path, std::string_view bytes);

// Lower-case extension without the dot ("bvh", "glb"); empty when there is none.
std::string FileExtension(const std::string& path);

}  // namespace choros
