// Skeletal animation import through Assimp: FBX, COLLADA (.dae), glTF/GLB and the other formats
// Assimp reads with node animations.
//
// How a scene becomes a Clip:
//  - Skeleton: the nodes that are animated by the chosen animation or are mesh bones, plus their
//    ancestors up to the lowest common ancestor, which becomes the root joint. Childless nodes
//    below an included node that carry no mesh become End Sites. Everything above the root (the
//    scene root, FBX/glTF axis or unit conversion nodes) is baked into the root's channels.
//  - Channels: the root gets `Xposition Yposition Zposition Zrotation Xrotation Yrotation`; every
//    other joint `Zrotation Xrotation Yrotation`, plus position channels when its local translation
//    varies over the clip (else the translation is its OFFSET). Rotations are decomposed from the
//    world rotations of Assimp's own node evaluation with each frame closest to the previous one,
//    and local translations from world positions, so world joint positions equal Assimp's exactly
//    (scale is baked into the offsets; non-uniform or animated scale is not representable and is
//    warned).
//  - Units and axes: whatever Assimp's scene space is (no conversion; BVH-like Y-up for FBX and
//  glTF).
//  - Timing: keys in ticks; ticks per second 0 means "unspecified" to Assimp, and we then assume 25
//    (Assimp's own default) with a warning. When every key of every channel lies on one uniform
//    grid (within float precision: glTF key times are floats) the clip has exactly those frames;
//    otherwise the channels are sampled at 30 fps (or `frame_rate_hz`), positions and scales
//    linearly, rotations by slerp, with a warning.
//  - Limits: more than 2^24 frames x joints is refused before anything is allocated (key times
//    spanning days); FIFOs, devices and directories are refused before they are opened.
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"

namespace choros {

struct AssimpAnimationInfo {
  std::string name;
  double duration_s = 0.0;
  double ticks_per_second = 0.0;  // as stored; 0 = unspecified
  int channel_count = 0;          // animated nodes
};

struct AssimpSceneInfo {
  std::vector<AssimpAnimationInfo> animations;
  int node_count = 0;
  int mesh_count = 0;
};

struct AssimpReadOptions {
  // Animation to import: an exact name, else a 0-based index; empty = the first.
  std::string animation;
  // Resampling rate for irregular keys (and an override for regular ones when > 0).
  double frame_rate_hz = 0.0;
  TaskContext task;
};

struct AssimpReadResult {
  Clip clip;
  std::vector<Error> warnings;
};

// Lower-case extensions routed to Assimp by LoadClip.
std::vector<std::string> AssimpLoadableExtensions();

// Lists the animations of a file (for `choros-cli info`).
Result<AssimpSceneInfo> ReadAssimpSceneInfo(const std::string& path);

// Imports one animation as a clip. Errors name the file: Assimp's own errors, no animation, no
// skeleton, an unknown animation (listing the available ones).
// `options.task`: progress 0-0.4 for Assimp's import (through an Assimp::ProgressHandler, which
// Assimp's FBX/COLLADA/glTF parsers only call at the start and end of their read), 0.4-1 over the
// frames, non-decreasing and ending at 1 on success. Cancellation is checked before and after
// Assimp's read and on every frame; it gives CancelledError() ("cancelled"). A cancel while
// Assimp parses takes effect when the parse returns.
Result<AssimpReadResult> ReadAssimpFile(const std::string& path,
                                        const AssimpReadOptions& options = {});

}  // namespace choros
