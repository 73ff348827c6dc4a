#include "core/io/gltf_buffers.h"

#include <sys/stat.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/base/file_util.h"

namespace choros {
namespace {

constexpr std::uint64_t kMaxGltfJsonBytes = std::uint64_t{256} << 20;

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// A relative URI's percent-encoding undone ("my%20dance.bin" -> "my dance.bin").
std::string DecodeUri(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && HexDigit(uri[i + 1]) >= 0 &&
        HexDigit(uri[i + 2]) >= 0) {
      out += static_cast<char>(HexDigit(uri[i + 1]) * 16 + HexDigit(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

struct ExternalBuffer {
  size_t index = 0;
  std::string path;
  std::optional<std::uint64_t> byte_length;
  std::optional<std::string> checksum;
};

// The buffers with a file URI; nullopt when the file is not a parsable glTF JSON.
std::optional<std::vector<ExternalBuffer>> ExternalBuffers(const std::string& gltf_path) {
  Result<std::string> text = ReadFileBytes(gltf_path, kMaxGltfJsonBytes);
  if (!text) return std::nullopt;
  const nlohmann::json json = nlohmann::json::parse(*text, nullptr, false);
  if (json.is_discarded() || !json.is_object()) return std::nullopt;
  const auto buffers = json.find("buffers");
  if (buffers == json.end() || !buffers->is_array()) return std::vector<ExternalBuffer>{};
  const std::filesystem::path dir = std::filesystem::path(gltf_path).parent_path();
  std::vector<ExternalBuffer> out;
  for (size_t i = 0; i < buffers->size(); ++i) {
    const nlohmann::json& buffer = (*buffers)[i];
    if (!buffer.is_object()) continue;
    const auto uri = buffer.find("uri");
    if (uri == buffer.end() || !uri->is_string()) continue;
    const std::string text_uri = uri->get<std::string>();
    if (text_uri.rfind("data:", 0) == 0 || text_uri.find("://") != std::string::npos) continue;
    ExternalBuffer external;
    external.index = i;
    external.path = (dir / DecodeUri(text_uri)).string();
    const auto length = buffer.find("byteLength");
    if (length != buffer.end() && length->is_number_unsigned()) {
      external.byte_length = length->get<std::uint64_t>();
    }
    const auto extras = buffer.find("extras");
    if (extras != buffer.end() && extras->is_object()) {
      const auto checksum = extras->find(kGltfChecksumKey);
      if (checksum != extras->end() && checksum->is_string()) {
        external.checksum = checksum->get<std::string>();
      }
    }
    out.push_back(std::move(external));
  }
  return out;
}

}  // namespace

std::string GltfBufferChecksum(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  static const char* kHex = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, hash >>= 4) out[static_cast<size_t>(i)] = kHex[hash & 15];
  return out;
}

Status CheckGltfBuffers(const std::string& gltf_path) {
  const std::optional<std::vector<ExternalBuffer>> buffers = ExternalBuffers(gltf_path);
  if (!buffers) return Status::Ok();
  const std::string name = std::filesystem::path(gltf_path).filename().string();
  const std::string not_a_pair =
      "; the .gltf and the .bin are not one pair (an interrupted write, or one of them replaced)";
  for (const ExternalBuffer& buffer : *buffers) {
    const std::string key = "buffers[" + std::to_string(buffer.index) + "]";
    if (Status s = CheckRegularFile(buffer.path, "the buffer file of " + name); !s) return s;
    struct stat info {};
    if (::stat(buffer.path.c_str(), &info) != 0) {
      return MakeFileError(buffer.path, 0, 0, "cannot open the buffer file of " + name);
    }
    const auto size = static_cast<std::uint64_t>(info.st_size);
    if (buffer.byte_length && (size < *buffer.byte_length || size > *buffer.byte_length + 3)) {
      return MakeFileError(buffer.path, 0, 0,
                           "the buffer file has " + std::to_string(size) + " bytes but " + name +
                               " declares " + std::to_string(*buffer.byte_length) + " (" + key +
                               ".byteLength)" + not_a_pair);
    }
    if (buffer.checksum) {
      Result<std::string> bytes = ReadFileBytes(buffer.path);
      if (!bytes) return bytes.error();
      if (GltfBufferChecksum(*bytes) != *buffer.checksum) {
        return MakeFileError(buffer.path, 0, 0,
                             "the buffer file's bytes are not the ones " + name +
                                 " was written with (" + key + ".extras." + kGltfChecksumKey + ")" +
                                 not_a_pair);
      }
    }
  }
  return Status::Ok();
}

std::vector<std::string> GltfBufferFiles(const std::string& gltf_path) {
  std::vector<std::string> files;
  if (const auto buffers = ExternalBuffers(gltf_path)) {
    for (const ExternalBuffer& buffer : *buffers) files.push_back(buffer.path);
  }
  return files;
}

}  // namespace choros
