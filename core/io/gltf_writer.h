// glTF 2.0 export of a clip: `.gltf` (+ `.bin` beside it) or `.glb`, chosen by the extension.
//
// What the file contains (see CONVENTIONS.md, "glTF 2.0 export"):
//  - One node per joint, End Sites included as leaves. The rest pose of a node is its OFFSET
//    (converted to metres) with identity rotation; animated nodes carry TRS, never `matrix`.
//  - One skin listing every joint, with inverse bind matrices of that rest pose.
//  - Unless `mesh` is false, a skinned stick figure (one box per bone, every vertex weighted 1 to
//  the
//    bone's parent joint) on a node at the scene root that is never animated, so any viewer shows
//    the dancer. Without the mesh the skin is unused (the validator's info UNUSED_OBJECT).
//  - Animation "dance" (name configurable) over the whole clip: one shared float time accessor
//    t_i = i / fps with min/max, LINEAR samplers, unit quaternions x, y, z, w made
//    hemisphere-continuous, translation for every joint with position channels (the root), scale
//    for joints with scale channels. Optionally more animations, one per named frame range
//    (e.g. every pattern), each starting at t = 0.
//  - Units: metres. `metres_per_unit` overrides; otherwise GuessMetresPerUnit.
//  - Up axis: glTF is +Y up. BVH and Assimp imports are Y-up by convention, so by default nothing
//  is
//    rotated; `source_z_up` rotates a Z-up clip by -90 degrees about X at the root, (x, y, z) ->
//    (x, z, -y), which changes the root's rest rotation and its animated rotation/translation.
//
// Writing is atomic: for `.gltf` both files are written beside their targets first and then renamed
// over them, the `.bin` first (see WriteFilesAtomically), so an error, Ctrl-C or SIGTERM leaves the
// old pair as it was. The buffer carries the checksum of the `.bin` (gltf_buffers.h), so a pair
// that SIGKILL split between the two renames is refused when read, not misread.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"

namespace choros {

struct NamedFrameRange {
  std::string name;
  FrameRange frames;
  // Frames of this clip instead of the exported one (e.g. a pattern of a take beside the dance it
  // was synthesised into). Borrowed; must have the exported clip's skeleton layout and frame rate.
  const Clip* source = nullptr;
};

struct GltfWriteOptions {
  // Metres per skeleton unit; nullopt = GuessMetresPerUnit(skeleton). Must be finite and > 0.
  std::optional<double> metres_per_unit;
  // Adds the skinned stick-figure mesh.
  bool mesh = true;
  // The clip is Z-up: rotate it to glTF's +Y up at the root.
  bool source_z_up = false;
  // Name of the animation covering the whole clip (non-empty).
  std::string animation_name = "dance";
  // Extra animations, each a non-empty range inside the clip, written after the main one.
  std::vector<NamedFrameRange> extra_animations;

  // Checks the options against the clip they will be used with.
  [[nodiscard]] Status Validate(const Clip& clip) const;
};

// Metres per unit guessed from the rest-pose extent: GuessLengthUnit(skeleton).metres_per_unit.
double GuessMetresPerUnit(const Skeleton& skeleton);

// The bytes of a self-contained `.glb`.
Result<std::string> EncodeGlb(const Clip& clip, const GltfWriteOptions& options);

// The JSON of a `.gltf` whose single buffer is the file `bin_file_name` (percent-encoded into the
// URI), and that buffer's bytes.
struct GltfTextFiles {
  std::string json;
  std::string bin;
};
Result<GltfTextFiles> EncodeGltf(const Clip& clip, const GltfWriteOptions& options,
                                 const std::string& bin_file_name);

// Writes `path` (`.glb`, or `.gltf` plus GltfBinPath(path)). `task` can cancel the write.
Status WriteGltfFile(const Clip& clip, const std::string& path, const GltfWriteOptions& options,
                     const TaskContext& task = {});

// `<stem>.bin` beside a `.gltf`: the buffer file WriteGltfFile writes with it.
std::string GltfBinPath(const std::string& gltf_path);

}  // namespace choros
