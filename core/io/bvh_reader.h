// BVH reader: HIERARCHY + MOTION text into a Clip, in one pass over the bytes.
//
// Accepted (see /work/shared/CONVENTIONS.md): per-joint channel lists of any length 0-9 and any
// token order (positions, rotations, scales), six channels on every joint, dummy roots with no
// channels, names with spaces, colons or dots, CRLF / CR / LF / mixed line ends, tabs, a UTF-8 BOM,
// scientific notation, a leading '+', and keywords in any letter case. `{` may end the JOINT line.
//
// Policy where files disagree with themselves:
//  - `Frames: N` with fewer complete rows before the end of the file: a warning, the rows present
//  are
//    kept (hand-edited and re-saved files often carry a stale count). A row cut short by the end of
//    the file is an error (the file is truncated, its last row would be garbage).
//  - Rows beyond N: an error ("trailing data"); a silently ignored tail is worse than a refusal.
//  - `Frames:` larger than the remaining bytes could hold (each value needs at least two bytes) is
//  an
//    error raised before anything is allocated.
//  - A missing, zero, negative or non-finite Frame Time is an error: it is never replaced.
//  - Joints nested deeper than kMaxBvhDepth levels are refused (no unbounded recursion or state).
// Every error carries the file name and the 1-based line and column of the offending token.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"

namespace choros {

inline constexpr int kMaxBvhDepth = 256;

struct BvhReadResult {
  Clip clip;
  // Problems that did not stop the read (e.g. a Frames: count larger than the rows present), each
  // located like an error. Empty for a clean file.
  std::vector<Error> warnings;
};

// Parses BVH text. `file_name` is only used in messages; the clip's name is left empty.
// `task` may cancel (polled every 4096 motion rows; a cancelled parse returns
// CancelledError()) and receives progress as the fraction of the bytes parsed, reported at
// the same interval, non-decreasing and ending at exactly 1 on success.
Result<BvhReadResult> ParseBvh(std::string_view bytes, const std::string& file_name,
                               const TaskContext& task = {});

// Reads and parses a file; the clip is named after the file stem. `task` as for ParseBvh (and
// polled once more between reading and parsing).
Result<BvhReadResult> ReadBvhFile(const std::string& path, const TaskContext& task = {});

}  // namespace choros
