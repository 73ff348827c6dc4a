// The external buffers of a `.gltf` (its `.bin` files), checked before anything reads them.
//
// A `.gltf` and its `.bin` are two files: a `.bin` from another write beside the `.gltf` (an
// interrupted rewrite, a copy of one file of the pair) would be read as the wrong numbers, time
// stamps as positions, without an error. So every reader of a `.gltf` first calls
// CheckGltfBuffers: each buffer's file must exist, be a regular file and have the buffer's
// `byteLength` (3 bytes of padding more are allowed); buffers Choros wrote also carry the FNV-1a
// checksum of their bytes (`extras.choros_fnv1a64`, 16 hex digits), compared too.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace choros {

// The key under a buffer's `extras` that holds GltfBufferChecksum of its bytes.
inline constexpr const char* kGltfChecksumKey = "choros_fnv1a64";

// FNV-1a (64 bit) of `bytes` as 16 lower-case hex digits.
std::string GltfBufferChecksum(std::string_view bytes);

// Ok, or an error naming the `.bin` and what does not match: "DIR/walk.bin: the buffer file has
// 4000 bytes but walk.gltf declares 4096 (buffers[0].byteLength); the .gltf and the .bin are not
// one pair (an interrupted write?)". A file that is not JSON is left to the importer's message.
Status CheckGltfBuffers(const std::string& gltf_path);

// The files the external buffers of a `.gltf` name, resolved against its folder (best effort:
// empty when the file cannot be parsed).
std::vector<std::string> GltfBufferFiles(const std::string& gltf_path);

}  // namespace choros
