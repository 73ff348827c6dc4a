#include "core/io/fbx_records.h"

#include <cstring>
#include <iterator>
#include <limits>

namespace choros {
namespace {

constexpr std::size_t kNullRecordBytes = 13;  // FBX < 7.5: three uint32 and a zero name length
constexpr std::size_t kRecordHeaderBytes = 13;
constexpr char kMagic[] = "Kaydara FBX Binary  \0\x1a";  // 23 bytes with the terminating NUL
// The footer and the FileId / CreationTime pair that the FBX SDK accepts together (the values
// every writer outside Autodesk uses, Blender's among them).
constexpr unsigned char kFileId[16] = {0x28, 0xb3, 0x2a, 0xeb, 0xb6, 0x24, 0xcc, 0xc2,
                                       0xbf, 0xc8, 0xb0, 0x2a, 0xa9, 0x2b, 0xfc, 0xf1};
constexpr unsigned char kFooterId[16] = {0xfa, 0xbc, 0xab, 0x09, 0xd0, 0xc8, 0xd4, 0x66,
                                         0xb1, 0x76, 0xfb, 0x83, 0x1c, 0xf7, 0x26, 0x7e};
constexpr unsigned char kFooterMagic[16] = {0xf8, 0x5a, 0x8c, 0x6a, 0xde, 0xf5, 0xd9, 0x7e,
                                            0xec, 0xe9, 0x0c, 0xe3, 0x75, 0x8f, 0x29, 0x0b};
constexpr char kCreationTime[] = "1970-01-01 10:00:00:000";

template <typename T>
void Put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));  // x86-64 and arm64 are little-endian, as FBX is
  out.append(bytes, sizeof(T));
}

bool NamesFit(const FbxRecord& record) {
  if (record.name().size() > 255) return false;
  for (const FbxRecord& child : record.children()) {
    if (!NamesFit(child)) return false;
  }
  return true;
}

}  // namespace

template <typename T>
FbxRecord& FbxRecord::Scalar(char type, T value) {
  properties_ += type;
  Put(properties_, value);
  ++property_count_;
  return *this;
}

FbxRecord& FbxRecord::Bool(bool value) {
  return Scalar('C', static_cast<std::uint8_t>(value ? 1 : 0));
}
FbxRecord& FbxRecord::Int16(std::int16_t value) { return Scalar('Y', value); }
FbxRecord& FbxRecord::Int32(std::int32_t value) { return Scalar('I', value); }
FbxRecord& FbxRecord::Int64(std::int64_t value) { return Scalar('L', value); }
FbxRecord& FbxRecord::Float(float value) { return Scalar('F', value); }
FbxRecord& FbxRecord::Double(double value) { return Scalar('D', value); }
FbxRecord& FbxRecord::Bytes(char type, std::string_view bytes) {
  properties_ += type;
  Put(properties_, static_cast<std::uint32_t>(bytes.size()));
  properties_.append(bytes);
  ++property_count_;
  return *this;
}
FbxRecord& FbxRecord::String(std::string_view value) { return Bytes('S', value); }
FbxRecord& FbxRecord::Raw(std::string_view bytes) { return Bytes('R', bytes); }

void FbxRecord::Array(char type, std::uint32_t count, const void* data, std::size_t bytes) {
  properties_ += type;
  Put(properties_, count);
  Put(properties_, std::uint32_t{0});  // not compressed
  Put(properties_, static_cast<std::uint32_t>(bytes));
  properties_.append(static_cast<const char*>(data), bytes);
  ++property_count_;
}
FbxRecord& FbxRecord::Int32Array(std::span<const std::int32_t> values) {
  Array('i', static_cast<std::uint32_t>(values.size()), values.data(), values.size_bytes());
  return *this;
}
FbxRecord& FbxRecord::Int64Array(std::span<const std::int64_t> values) {
  Array('l', static_cast<std::uint32_t>(values.size()), values.data(), values.size_bytes());
  return *this;
}
FbxRecord& FbxRecord::FloatArray(std::span<const float> values) {
  Array('f', static_cast<std::uint32_t>(values.size()), values.data(), values.size_bytes());
  return *this;
}
FbxRecord& FbxRecord::DoubleArray(std::span<const double> values) {
  Array('d', static_cast<std::uint32_t>(values.size()), values.data(), values.size_bytes());
  return *this;
}

FbxRecord& FbxRecord::Add(std::string name) { return Add(FbxRecord(std::move(name))); }
FbxRecord& FbxRecord::Add(FbxRecord child) {
  children_.push_back(std::move(child));
  return children_.back();
}

std::uint64_t FbxRecord::EncodedSize() const {
  std::uint64_t size = kRecordHeaderBytes + name_.size() + properties_.size();
  for (const FbxRecord& child : children_) size += child.EncodedSize();
  if (!children_.empty() || property_count_ == 0) size += kNullRecordBytes;
  return size;
}

void FbxRecord::Encode(std::string& out, std::uint64_t offset) const {
  const std::uint64_t end = offset + EncodedSize();
  Put(out, static_cast<std::uint32_t>(end));
  Put(out, property_count_);
  Put(out, static_cast<std::uint32_t>(properties_.size()));
  out += static_cast<char>(static_cast<unsigned char>(name_.size()));
  out += name_;
  out += properties_;
  std::uint64_t child_offset = offset + kRecordHeaderBytes + name_.size() + properties_.size();
  for (const FbxRecord& child : children_) {
    child.Encode(out, child_offset);
    child_offset += child.EncodedSize();
  }
  if (!children_.empty() || property_count_ == 0) out.append(kNullRecordBytes, '\0');
}

FbxRecord FbxProperty(std::string_view name, std::string_view type, std::string_view label,
                      std::string_view flags) {
  FbxRecord p("P");
  p.String(name).String(type).String(label).String(flags);
  return p;
}

std::string FbxObjectName(std::string_view name, std::string_view object_class) {
  std::string out(name);
  out += '\0';
  out += '\x01';
  out += object_class;
  return out;
}

Result<std::string> EncodeFbxDocument(std::vector<FbxRecord> records) {
  // FileId and CreationTime after the first record (FBXHeaderExtension), as the FBX SDK writes
  // them: Assimp's parser refuses a file whose last top-level record has no children.
  std::vector<FbxRecord> ids;
  ids.emplace_back("FileId").Raw(
      std::string_view(reinterpret_cast<const char*>(kFileId), sizeof kFileId));
  ids.emplace_back("CreationTime").String(kCreationTime);
  records.insert(records.begin() + (records.empty() ? 0 : 1), std::make_move_iterator(ids.begin()),
                 std::make_move_iterator(ids.end()));
  const std::vector<FbxRecord>& all = records;
  std::uint64_t size = sizeof kMagic + 4 + kNullRecordBytes + 256;
  for (const FbxRecord& record : all) {
    if (!NamesFit(record)) return MakeError("an FBX record name is longer than 255 bytes");
    size += record.EncodedSize();
  }
  if (size > std::numeric_limits<std::uint32_t>::max()) {
    return MakeError("the FBX file would exceed 4 GiB, the limit of FBX 7.4's 32-bit offsets");
  }
  std::string out;
  out.reserve(size);
  out.append(kMagic, sizeof kMagic);
  Put(out, kFbxVersion);
  for (const FbxRecord& record : all) record.Encode(out, out.size());
  out.append(kNullRecordBytes, '\0');
  out.append(reinterpret_cast<const char*>(kFooterId), sizeof kFooterId);
  out.append(4, '\0');
  const std::size_t pad = 16 - out.size() % 16;  // 1-16: a whole block when already aligned
  out.append(pad, '\0');
  Put(out, kFbxVersion);
  out.append(120, '\0');
  out.append(reinterpret_cast<const char*>(kFooterMagic), sizeof kFooterMagic);
  return out;
}

}  // namespace choros
