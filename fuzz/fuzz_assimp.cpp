// Assimp import front end (ReadAssimpSceneInfo, ReadAssimpFile): any file gives a clip or an error
// naming the file. The extension is chosen from the content the way a user's file would be named
// (binary glTF, glTF JSON, COLLADA XML, else FBX), so each of the importers we route to is reached.
// Assimp itself is not instrumented: this covers our scene walk, timing and limits on whatever
// scenes it returns, and catches the exceptions and aborts that escape it.
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/assimp_reader.h"
#include "fuzz/fuzz_support.h"

namespace {

const choros::fuzz::ScratchFile& FileFor(std::string_view bytes) {
  static const choros::fuzz::ScratchFile glb("glb"), gltf("gltf"), dae("dae"), fbx("fbx");
  if (bytes.substr(0, 4) == "glTF") return glb;
  const size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && bytes[first] == '{') return gltf;
  if (first != std::string_view::npos && bytes[first] == '<') return dae;
  return fbx;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace choros;
  const std::string_view bytes = fuzz::AsText(data, size);
  const fuzz::ScratchFile& file = FileFor(bytes);
  if (!file.Write(bytes)) return 0;
  Result<AssimpSceneInfo> info = ReadAssimpSceneInfo(file.path());
  if (!info) {
    if (info.error().message.empty()) fuzz::Fail("an error without a message");
    return 0;
  }
  Result<AssimpReadResult> read = ReadAssimpFile(file.path());
  if (!read) {
    if (read.error().message.empty()) fuzz::Fail("an error without a message");
    return 0;
  }
  if (Status valid = read->clip.Validate(); !valid) {
    fuzz::Fail("the importer returned an invalid clip: " + valid.error().Format());
  }
  return 0;
}
