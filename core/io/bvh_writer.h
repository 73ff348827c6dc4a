// BVH writer following the CONVENTIONS writer profile: one ROOT with
// `CHANNELS 6 Xposition Yposition Zposition` + 3 rotations, 3 rotations on every other joint, End
// Sites kept, C-locale fixed-point numbers (never scientific), Frame Time with at least 7 decimals,
// joint names verbatim. Files are written atomically.
//
// Converting other layouts to the profile (ToBvhWriterProfile) preserves world joint positions:
//  - A joint that already has exactly three distinct rotation channels keeps its order and values
//    verbatim. Other joints (0-2 rotations, repeated axes, scale interleaved) get `Z X Y` with
//    angles decomposed from the local rotation, each frame closest to the previous one.
//  - Position channels on a non-root joint that are constant over the clip are folded into its
//    OFFSET and dropped. If they vary, they are kept (the joint writes 6 channels): that leaves the
//    profile, but dropping real motion would be worse. `ToBvhWriterProfile` reports it as a note.
//  - A root without position channels gets them, holding its OFFSET.
//  - Scale channels that are constant and uniform (within 1e-9) are folded into the offsets and
//    positions below the joint; animated or non-uniform scale cannot be expressed and is an error.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"

namespace choros {

struct BvhWriteOptions {
  // Decimals of every motion value and OFFSET (fixed notation). 6 matches Blender and keeps
  // rotations within 5e-7 degrees; -1 writes the shortest text that reads back bit-exact.
  int decimals = 6;
  // Multiplies every length (offsets and position channels), e.g. 100 for metres -> centimetres.
  std::optional<double> scale;

  [[nodiscard]] Status Validate() const;
};

struct ProfileClip {
  Clip clip;
  std::vector<std::string> notes;  // deviations from the profile that were needed (kept positions)
};

// `clip` in the writer profile layout, with identical world joint positions (up to rounding).
Result<ProfileClip> ToBvhWriterProfile(const Clip& clip);

// BVH text of `clip` (converted to the profile first).
// `task` is polled every 4096 frames: a cancelled call returns CancelledError().
Result<std::string> FormatBvh(const Clip& clip, const BvhWriteOptions& options = {},
                              const TaskContext& task = {});

// FormatBvh + WriteFileAtomically; a cancelled write leaves `path` as it was.
Status WriteBvhFile(const std::string& path, const Clip& clip, const BvhWriteOptions& options = {},
                    const TaskContext& task = {});

}  // namespace choros
