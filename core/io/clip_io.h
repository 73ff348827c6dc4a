// Format-independent clip loading and saving, dispatched on the file extension (case-insensitive).
// Loads .bvh (our reader) and every format Assimp imports (FBX, COLLADA, glTF/GLB, ...: see
// AssimpLoadableExtensions); saves .bvh, .gltf (with its .bin), .glb and .fbx (binary FBX 7.4,
// fbx_writer.h). An unknown extension is
// an error naming the supported ones.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"

namespace choros {

struct LoadOptions {
  // Which animation to take from a multi-animation file (by name); empty = the first. BVH files
  // hold exactly one, so a non-empty selector is an error for them.
  std::string animation;
  // Cancel + progress (default: neither). Progress is non-decreasing and ends at 1 on success; a
  // cancelled load returns CancelledError() ("cancelled", no file). BVH polls every 4096 rows,
  // Assimp formats before and after Assimp's parse and on every frame (see assimp_reader.h).
  TaskContext task;
};

struct SaveOptions {
  // Multiplies every length on export (e.g. 0.01 for centimetres -> metres). Unset = unchanged
  // (glTF exporters may apply their own default unit conversion when unset).
  std::optional<double> scale;
  // Export a mesh along with the skeleton where the format supports it (glTF/GLB: a skinned stick
  // figure, so any viewer shows the dancer).
  bool mesh = true;
  // BVH: decimals of motion values (see BvhWriteOptions::decimals).
  int bvh_decimals = 6;
  // Cancels the write (Ctrl-C); the files being replaced then stay as they were.
  TaskContext task;
};

struct LoadedClip {
  Clip clip;
  std::vector<Error> warnings;  // located problems that did not stop the load
};

// Loads a clip and its warnings.
Result<LoadedClip> LoadClipWithWarnings(const std::string& path, const LoadOptions& options = {});
// Loads a clip; warnings are dropped (use LoadClipWithWarnings to show them).
Result<Clip> LoadClip(const std::string& path, const LoadOptions& options = {});

Status SaveClip(const std::string& path, const Clip& clip, const SaveOptions& options = {});

// Ok when SaveClip can write this format (the extension), else SaveClip's error, to refuse an
// output before the work that produces it.
Status CheckSavable(const std::string& path);
// Every file SaveClip(path, ...) writes: `path`, and for `.gltf` its `.bin`.
std::vector<std::string> SavedFiles(const std::string& path);
// Every file LoadClip(path) reads: `path`, and for `.gltf` the buffer files it names.
std::vector<std::string> LoadedFiles(const std::string& path);

// Extensions (lower case, no dot) LoadClip / SaveClip accept, for help texts.
std::vector<std::string> LoadableExtensions();
std::vector<std::string> SavableExtensions();

}  // namespace choros
