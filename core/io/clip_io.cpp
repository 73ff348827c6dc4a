#include "core/io/clip_io.h"

#include "core/base/file_util.h"
#include "core/io/bvh_reader.h"
#include "core/io/bvh_writer.h"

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
                       "unsupported format: cannot " + verb + " " + what + " (supported: " +
                           JoinExtensions(supported) + ")");
}

}  // namespace

std::vector<std::string> LoadableExtensions() { return {"bvh"}; }
std::vector<std::string> SavableExtensions() { return {"bvh"}; }

Result<LoadedClip> LoadClipWithWarnings(const std::string& path, const LoadOptions& options) {
  const std::string ext = FileExtension(path);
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
  return UnsupportedFormat(path, "load", LoadableExtensions());
}

Result<Clip> LoadClip(const std::string& path, const LoadOptions& options) {
  Result<LoadedClip> loaded = LoadClipWithWarnings(path, options);
  if (!loaded.ok()) return loaded.error();
  return std::move(loaded->clip);
}

Status SaveClip(const std::string& path, const Clip& clip, const SaveOptions& options) {
  const std::string ext = FileExtension(path);
  if (ext == "bvh") {
    BvhWriteOptions bvh;
    bvh.decimals = options.bvh_decimals;
    bvh.scale = options.scale;
    return WriteBvhFile(path, clip, bvh);
  }
  return UnsupportedFormat(path, "save", SavableExtensions());
}

}  // namespace choros
