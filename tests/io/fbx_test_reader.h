// A strict reader of binary FBX 7.4 records for the tests (independent of the writer's code): it
// checks every record's end offset, the null record closing each child list (present exactly when
// a record has children or no property, the writer's rule), uncompressed arrays of the stated
// length, and the footer; and it evaluates a written scene (Models, their Lcl properties, curve
// nodes and curves linked by Connections) into world transforms per key, as FBX defines them:
// world = parent * T * Rz Ry Rx * S.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace choros::testing {

struct FbxValue {
  char type = 0;
  std::int64_t integer = 0;            // C Y I L
  double number = 0.0;                 // F D
  std::string text;                    // S R
  std::vector<double> numbers;         // f d arrays
  std::vector<std::int64_t> integers;  // b i l arrays
};

struct FbxNode {
  std::string name;
  std::vector<FbxValue> props;
  std::vector<FbxNode> children;

  const FbxNode* Find(const std::string& child) const {
    for (const FbxNode& c : children) {
      if (c.name == child) return &c;
    }
    return nullptr;
  }
  // The child named `child`, or an empty node (so a chain of lookups never dereferences null).
  const FbxNode& Get(const std::string& child) const {
    static const FbxNode empty;
    const FbxNode* found = Find(child);
    return found != nullptr ? *found : empty;
  }
  // Property i, or an empty value.
  const FbxValue& Prop(std::size_t i) const {
    static const FbxValue empty;
    return i < props.size() ? props[i] : empty;
  }
  std::vector<const FbxNode*> All(const std::string& child) const {
    std::vector<const FbxNode*> out;
    for (const FbxNode& c : children) {
      if (c.name == child) out.push_back(&c);
    }
    return out;
  }
  // The values of a Properties70 entry (after its four strings), or empty.
  std::vector<FbxValue> Property(const std::string& property) const {
    const FbxNode* p70 = Find("Properties70");
    if (p70 == nullptr) return {};
    for (const FbxNode& p : p70->children) {
      if (p.name == "P" && !p.props.empty() && p.props[0].text == property) {
        return std::vector<FbxValue>(p.props.begin() + 4, p.props.end());
      }
    }
    return {};
  }
};

struct FbxFile {
  std::uint32_t version = 0;
  std::vector<FbxNode> records;
  std::string error;  // empty when the file parsed

  const FbxNode* Find(const std::string& name) const {
    for (const FbxNode& r : records) {
      if (r.name == name) return &r;
    }
    return nullptr;
  }
};

namespace fbx_detail {

class Cursor {
 public:
  explicit Cursor(const std::string& bytes) : bytes_(bytes) {}
  bool Has(std::size_t n) const { return pos_ + n <= bytes_.size(); }
  template <typename T>
  T Get() {
    T value{};
    if (!Has(sizeof(T))) {
      failed_ = true;
      return value;
    }
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  std::string Take(std::size_t n) {
    if (!Has(n)) {
      failed_ = true;
      return {};
    }
    std::string out = bytes_.substr(pos_, n);
    pos_ += n;
    return out;
  }
  std::size_t pos() const { return pos_; }
  bool failed() const { return failed_; }
  void Fail() { failed_ = true; }

 private:
  const std::string& bytes_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

template <typename T>
bool ReadArray(Cursor& c, FbxValue& v, std::string& error) {
  const auto count = c.Get<std::uint32_t>();
  const auto encoding = c.Get<std::uint32_t>();
  const auto bytes = c.Get<std::uint32_t>();
  if (encoding != 0) {
    error = "compressed array";
    return false;
  }
  if (bytes != count * sizeof(T)) {
    error = "array byte length does not match its count";
    return false;
  }
  const std::string data = c.Take(bytes);
  for (std::uint32_t i = 0; i < count && !c.failed(); ++i) {
    T element;
    std::memcpy(&element, data.data() + i * sizeof(T), sizeof(T));
    if constexpr (std::is_floating_point_v<T>) {
      v.numbers.push_back(static_cast<double>(element));
    } else {
      v.integers.push_back(static_cast<std::int64_t>(element));
    }
  }
  return !c.failed();
}

inline bool ReadRecord(Cursor& c, FbxNode& node, bool& null_record, std::string& error) {
  const std::size_t start = c.pos();
  const auto end = c.Get<std::uint32_t>();
  const auto count = c.Get<std::uint32_t>();
  const auto list_bytes = c.Get<std::uint32_t>();
  const auto name_length = c.Get<std::uint8_t>();
  if (c.failed()) {
    error = "truncated record header";
    return false;
  }
  null_record = end == 0 && count == 0 && list_bytes == 0 && name_length == 0;
  if (null_record) return true;
  node.name = c.Take(name_length);
  const std::size_t props_start = c.pos();
  for (std::uint32_t i = 0; i < count; ++i) {
    FbxValue v;
    v.type = c.Get<char>();
    switch (v.type) {
      case 'C':
        v.integer = c.Get<std::uint8_t>();
        break;
      case 'Y':
        v.integer = c.Get<std::int16_t>();
        break;
      case 'I':
        v.integer = c.Get<std::int32_t>();
        break;
      case 'L':
        v.integer = c.Get<std::int64_t>();
        break;
      case 'F':
        v.number = c.Get<float>();
        break;
      case 'D':
        v.number = c.Get<double>();
        break;
      case 'S':
      case 'R':
        v.text = c.Take(c.Get<std::uint32_t>());
        break;
      case 'f':
        if (!ReadArray<float>(c, v, error)) return false;
        break;
      case 'd':
        if (!ReadArray<double>(c, v, error)) return false;
        break;
      case 'i':
        if (!ReadArray<std::int32_t>(c, v, error)) return false;
        break;
      case 'l':
        if (!ReadArray<std::int64_t>(c, v, error)) return false;
        break;
      case 'b':
        if (!ReadArray<std::uint8_t>(c, v, error)) return false;
        break;
      default:
        error = "unknown property type in " + node.name;
        return false;
    }
    if (c.failed()) {
      error = "truncated property in " + node.name;
      return false;
    }
    node.props.push_back(std::move(v));
  }
  if (c.pos() - props_start != list_bytes) {
    error = "property list length of " + node.name + " is wrong";
    return false;
  }
  bool closed = false;
  while (c.pos() < end) {
    FbxNode child;
    bool child_null = false;
    if (!ReadRecord(c, child, child_null, error)) return false;
    if (child_null) {
      closed = true;
      break;
    }
    node.children.push_back(std::move(child));
  }
  if (c.pos() != end) {
    error = "end offset of " + node.name + " is wrong (record at " + std::to_string(start) + ")";
    return false;
  }
  const bool needs_null = !node.children.empty() || node.props.empty();
  if (closed != needs_null) {
    error = "null record of " + node.name + (closed ? " where none belongs" : " missing");
    return false;
  }
  return true;
}

}  // namespace fbx_detail

inline FbxFile ParseFbx(const std::string& bytes) {
  FbxFile file;
  static const std::string magic("Kaydara FBX Binary  \0\x1a\0", 23);
  if (bytes.compare(0, magic.size(), magic) != 0) {
    file.error = "bad magic";
    return file;
  }
  fbx_detail::Cursor c(bytes);
  c.Take(magic.size());
  file.version = c.Get<std::uint32_t>();
  for (;;) {
    FbxNode node;
    bool null_record = false;
    if (!fbx_detail::ReadRecord(c, node, null_record, file.error)) return file;
    if (null_record) break;
    file.records.push_back(std::move(node));
  }
  // Footer: 16-byte id, 4 zeros, padding to 16, the version, 120 zeros, 16-byte magic.
  const std::size_t rest = bytes.size() - c.pos();
  const std::size_t pad = rest >= 160 ? rest - 160 : 0;
  if (pad < 1 || pad > 16 || (c.pos() + 20 + pad) % 16 != 0) {
    file.error = "bad footer length";
    return file;
  }
  std::uint32_t footer_version = 0;
  std::memcpy(&footer_version, bytes.data() + bytes.size() - 140, 4);
  if (footer_version != file.version) file.error = "footer version differs";
  return file;
}

// World transforms of every Model (by name) at key `key` of the curves (the rest pose where a
// property has no curve).
inline std::map<std::string, Eigen::Matrix4d> FbxWorldAt(const FbxFile& file, int key) {
  std::map<std::int64_t, const FbxNode*> models;
  std::map<std::int64_t, const FbxNode*> curves;
  std::map<std::int64_t, std::int64_t> parent;
  // curve node id -> (model id, property); curve id -> (curve node id, axis)
  std::map<std::int64_t, std::pair<std::int64_t, std::string>> node_target;
  std::map<std::int64_t, std::pair<std::int64_t, std::string>> curve_target;
  const FbxNode* objects = file.Find("Objects");
  const FbxNode* connections = file.Find("Connections");
  if (objects == nullptr || connections == nullptr) return {};
  for (const FbxNode& o : objects->children) {
    if (o.name == "Model") models[o.props[0].integer] = &o;
    if (o.name == "AnimationCurve") curves[o.props[0].integer] = &o;
  }
  for (const FbxNode& link : connections->children) {
    const std::int64_t child = link.props[1].integer, to = link.props[2].integer;
    if (link.props[0].text == "OO" && models.count(child)) parent[child] = to;
    if (link.props[0].text == "OP" && models.count(to))
      node_target[child] = {to, link.props[3].text};
    if (link.props[0].text == "OP" && curves.count(child))
      curve_target[child] = {to, link.props[3].text};
  }
  std::map<std::int64_t, std::map<std::string, Eigen::Vector3d>> animated;  // model -> property
  for (const auto& [curve, target] : curve_target) {
    const auto& [node, axis] = target;
    if (!node_target.count(node)) continue;
    const auto& [model, property] = node_target[node];
    const std::vector<double>& values = curves[curve]->Get("KeyValueFloat").Prop(0).numbers;
    Eigen::Vector3d& v =
        animated[model].try_emplace(property, Eigen::Vector3d::Constant(NAN)).first->second;
    const int a = axis == "d|X" ? 0 : axis == "d|Y" ? 1 : 2;
    v[a] = values.at(static_cast<std::size_t>(key));
  }
  std::map<std::int64_t, Eigen::Matrix4d> local;
  for (const auto& [id, model] : models) {
    const auto vector = [&](const std::string& property, double fallback) {
      if (animated.count(id) && animated[id].count(property)) return animated[id][property];
      const std::vector<FbxValue> v = model->Property(property);
      if (v.size() < 3) return Eigen::Vector3d::Constant(fallback).eval();
      return Eigen::Vector3d(v[0].number, v[1].number, v[2].number);
    };
    const Eigen::Vector3d t = vector("Lcl Translation", 0.0);
    const Eigen::Vector3d r = vector("Lcl Rotation", 0.0) * (M_PI / 180.0);
    const Eigen::Vector3d s = vector("Lcl Scaling", 1.0);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix() *
                              s.asDiagonal();
    m.topRightCorner<3, 1>() = t;
    local[id] = m;
  }
  std::map<std::string, Eigen::Matrix4d> world;
  for (const auto& [id, model] : models) {
    Eigen::Matrix4d m = local[id];
    for (std::int64_t p = parent.count(id) ? parent[id] : 0; models.count(p);
         p = parent.count(p) ? parent[p] : 0) {
      m = local[p] * m;
    }
    const std::string& full = model->props[1].text;
    world[full.substr(0, full.find('\0'))] = m;
  }
  return world;
}

}  // namespace choros::testing
