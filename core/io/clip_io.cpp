#include "core/io/clip_io.h"

#include <algorithm>

#include "core/base/file_util.h"
#include "core/io/assimp_reader.h"
#include "core/io/bvh_reader.h"
#include "core/io/bvh_writer.h"
#include "core/io/fbx_writer.h"
#include "core/io/gltf_buffers.h"
#include "core/io/gltf_writer.h"

namespace choros {
namespace {

std::string JoinExtensions(const std::vector<std::string>& extensions) {
  std::string out;
  for (const std::string& e : extensions) out += (out.empty() ? "." : ", .") + e;
  return out;
}

Error UnsupportedFormat(const std::string& path, const std::string& verb,
                        const std::vector<std::string>& supported) {
  const std::string ext = FileExtension(path);
  const std::string what = ext.empty() ? "a file without extension" : "'." + ext + "' files";
  return MakeFileError(path, 0, 0,
                       "unsupported format: cannot " + verb + " " + what +
                           " (supported: " + JoinExtensions(supported) + ")");
}

}  // namespace

std::vector<std::string> LoadableExtensions() {
  std::vector<std::string> extensions = {"bvh"};
  for (const std::string& e : AssimpLoadableExtensions()) extensions.push_back(e);
  return extensions;
}
std::vector<std::string> SavableExtensions() { return {"bvh", "gltf", "glb", "fbx"}; }

Result<LoadedClip> LoadClipWithWarnings(const std::string& path, const LoadOptions& options) {
  const std::string ext = FileExtension(path);
  const std::vector<std::string> assimp = AssimpLoadableExtensions();
  const bool loadable =
      ext == "bvh" || std::find(assimp.begin(), assimp.end(), ext) != assimp.end();
  if (!loadable) return UnsupportedFormat(path, "load", LoadableExtensions());
  // Before any reader opens it: a FIFO would block the open, a device would never end.
  if (Status s = CheckRegularFile(path); !s) return s.error();
  if (ext == "bvh") {
    if (!options.animation.empty()) {
      return MakeFileError(path, 0, 0,
                           "a BVH file holds a single animation; no animation named '" +
                               options.animation + "' can be selected");
    }
    Result<BvhReadResult> read = ReadBvhFile(path, options.task);
    if (!read.ok()) return read.error();
    return LoadedClip{std::move(read->clip), std::move(read->warnings)};
  }
  AssimpReadOptions assimp_options;
  assimp_options.animation = options.animation;
  assimp_options.task = options.task;
  Result<AssimpReadResult> read = ReadAssimpFile(path, assimp_options);
  if (!read.ok()) return read.error();
  return LoadedClip{std::move(read->clip), std::move(read->warnings)};
}

Result<Clip> LoadClip(const std::string& path, const LoadOptions& options) {
  Result<LoadedClip> loaded = LoadClipWithWarnings(path, options);
  if (!loaded.ok()) return loaded.error();
  return std::move(loaded->clip);
}

Status CheckSavable(const std::string& path) {
  const std::vector<std::string> savable = SavableExtensions();
  if (std::find(savable.begin(), savable.end(), FileExtension(path)) != savable.end()) {
    return Status::Ok();
  }
  return UnsupportedFormat(path, "save", savable);
}

std::vector<std::string> SavedFiles(const std::string& path) {
  if (FileExtension(path) == "gltf") return {path, GltfBinPath(path)};
  return {path};
}

std::vector<std::string> LoadedFiles(const std::string& path) {
  std::vector<std::string> files{path};
  if (FileExtension(path) == "gltf") {
    for (std::string& buffer : GltfBufferFiles(path)) files.push_back(std::move(buffer));
  }
  return files;
}

Status SaveClip(const std::string& path, const Clip& clip, const SaveOptions& options) {
  const std::string ext = FileExtension(path);
  if (ext == "bvh") {
    BvhWriteOptions bvh;
    bvh.decimals = options.bvh_decimals;
    bvh.scale = options.scale;
    return WriteBvhFile(path, clip, bvh, options.task);
  }
  if (ext == "gltf" || ext == "glb") {
    GltfWriteOptions gltf;
    gltf.metres_per_unit = options.scale;  // unset: guessed from the skeleton's height
    gltf.mesh = options.mesh;
    return WriteGltfFile(clip, path, gltf, options.task);
  }
  if (ext == "fbx") {
    Result<FbxScene> scene = FbxSceneFromClip(clip, options.scale);
    if (!scene.ok()) return MakeFileError(path, 0, 0, "cannot write FBX: " + scene.error().message);
    return WriteFbxFile(path, *scene, options.task);
  }
  return UnsupportedFormat(path, "save", SavableExtensions());
}

}  // namespace choros
