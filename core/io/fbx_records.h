// The node-record layer of binary FBX 7.4 ("Kaydara FBX Binary"), as Blender's and Assimp's readers
// parse it.
//
// A file is the 23-byte magic "Kaydara FBX Binary  \0\x1a\0", the version (uint32, 7400 here), the
// top-level records, a null record (13 zero bytes) and a footer. A record is
//   uint32 end_offset (absolute, from the start of the file), uint32 property_count,
//   uint32 property_list_bytes, uint8 name_length, name, the properties, the child records,
// and, when it has children or has no property at all, a 13-byte null record closing the child
// list. A property is a type code and its little-endian value: C bool (1 byte), Y int16, I int32,
// L int64, F float, D double, S string and R raw bytes (uint32 length + bytes), and the arrays
// b i l f d (uint32 count, uint32 encoding, uint32 byte length, the elements). Arrays are stored
// uncompressed (encoding 0), which every reader accepts; a string may hold "Name\0\x01Class", the
// FBX spelling of an object's name and class.
//
// FBX 7.4 offsets are 32-bit: a document past 4 GiB is refused (7.5's 64-bit layout is what
// Assimp 5.2 gets wrong in its own exporter).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace choros {

class FbxRecord {
 public:
  explicit FbxRecord(std::string name) : name_(std::move(name)) {}

  FbxRecord& Bool(bool value);
  FbxRecord& Int16(std::int16_t value);
  FbxRecord& Int32(std::int32_t value);
  FbxRecord& Int64(std::int64_t value);
  FbxRecord& Float(float value);
  FbxRecord& Double(double value);
  FbxRecord& String(std::string_view value);
  FbxRecord& Raw(std::string_view bytes);
  FbxRecord& Int32Array(std::span<const std::int32_t> values);
  FbxRecord& Int64Array(std::span<const std::int64_t> values);
  FbxRecord& FloatArray(std::span<const float> values);
  FbxRecord& DoubleArray(std::span<const double> values);

  // Appends a child and returns it (valid until the next Add on this record).
  FbxRecord& Add(std::string name);
  FbxRecord& Add(FbxRecord child);

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] int property_count() const { return static_cast<int>(property_count_); }
  [[nodiscard]] const std::vector<FbxRecord>& children() const { return children_; }
  // Encoded size of this record with its children, in bytes.
  [[nodiscard]] std::uint64_t EncodedSize() const;
  // Appends the encoding; `offset` is where the record starts in the file.
  void Encode(std::string& out, std::uint64_t offset) const;

 private:
  template <typename T>
  FbxRecord& Scalar(char type, T value);
  FbxRecord& Bytes(char type, std::string_view bytes);
  void Array(char type, std::uint32_t count, const void* data, std::size_t bytes);

  std::string name_;
  std::string properties_;  // encoded: type code + value, one after another
  std::uint32_t property_count_ = 0;
  std::vector<FbxRecord> children_;
};

// One "P" record of a Properties70 block: name, type, label, flags ("" or "A" for animatable),
// then the values.
FbxRecord FbxProperty(std::string_view name, std::string_view type, std::string_view label,
                      std::string_view flags);

// "Name\0\x01Class": an object's name as FBX stores it.
std::string FbxObjectName(std::string_view name, std::string_view object_class);

// The whole file: header, `records` (FileId and CreationTime inserted after the first), the null
// record and the footer. The last record must have children (Assimp's parser needs a closing
// bracket at the end). Errors: a name longer than 255 bytes, a document past 4 GiB.
Result<std::string> EncodeFbxDocument(std::vector<FbxRecord> records);

inline constexpr std::uint32_t kFbxVersion = 7400;

}  // namespace choros
