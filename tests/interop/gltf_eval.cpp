#include "gltf_eval.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <optional>

#include "interop_util.h"

namespace choros::testing {

GltfDocument LoadGltfDocument(const std::string& path, std::string& error) {
  GltfDocument doc;
  const std::string bytes = ReadTextFile(path);
  try {
    if (bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
      std::uint32_t json_length = 0;
      std::memcpy(&json_length, bytes.data() + 12, 4);
      doc.json = nlohmann::json::parse(bytes.substr(20, json_length));
      const size_t bin_header = 20 + json_length;
      if (bytes.size() >= bin_header + 8) {
        std::uint32_t bin_length = 0;
        std::memcpy(&bin_length, bytes.data() + bin_header, 4);
        doc.bin = bytes.substr(bin_header + 8, bin_length);
      }
    } else {
      doc.json = nlohmann::json::parse(bytes);
      const std::string uri = doc.json.at("buffers").at(0).at("uri").get<std::string>();
      doc.bin = ReadTextFile((std::filesystem::path(path).parent_path() / uri).string());
    }
  } catch (const std::exception& e) {
    error = e.what();
    doc.json = nlohmann::json();
  }
  return doc;
}

std::vector<float> ReadFloatAccessor(const GltfDocument& doc, int index) {
  const nlohmann::json& accessor = doc.json.at("accessors").at(index);
  const nlohmann::json& view = doc.json.at("bufferViews").at(accessor.at("bufferView").get<int>());
  const std::string type = accessor.at("type").get<std::string>();
  const int components = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
  const size_t count = accessor.at("count").get<size_t>();
  const size_t offset =
      view.value("byteOffset", size_t{0}) + accessor.value("byteOffset", size_t{0});
  const size_t stride = view.value("byteStride", size_t(components) * 4);
  std::vector<float> out(count * static_cast<size_t>(components));
  for (size_t i = 0; i < count; ++i) {
    std::memcpy(&out[i * static_cast<size_t>(components)], doc.bin.data() + offset + i * stride,
                static_cast<size_t>(components) * 4);
  }
  return out;
}

Eigen::Matrix3Xd EvaluateNodeWorldPositions(const GltfDocument& doc, int animation, int key) {
  const nlohmann::json& nodes = doc.json.at("nodes");
  const size_t n = nodes.size();
  std::vector<Eigen::Vector3d> t(n, Eigen::Vector3d::Zero()), s(n, Eigen::Vector3d::Ones());
  std::vector<Eigen::Quaterniond> r(n, Eigen::Quaterniond::Identity());
  // A node with `matrix` (column-major; never animated) instead of TRS.
  std::vector<std::optional<Eigen::Matrix4d>> matrix(n);
  for (size_t i = 0; i < n; ++i) {
    const nlohmann::json& node = nodes[i];
    if (node.contains("matrix")) {
      Eigen::Matrix4d m;
      for (int k = 0; k < 16; ++k)
        m(k % 4, k / 4) = node["matrix"][static_cast<size_t>(k)].get<double>();
      matrix[i] = m;
    }
    if (node.contains("translation")) {
      for (int k = 0; k < 3; ++k) t[i][k] = node["translation"][k].get<double>();
    }
    if (node.contains("scale")) {
      for (int k = 0; k < 3; ++k) s[i][k] = node["scale"][k].get<double>();
    }
    if (node.contains("rotation")) {
      const nlohmann::json& q = node["rotation"];
      r[i] = Eigen::Quaterniond(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(),
                                q[2].get<double>());
    }
  }
  if (animation >= 0) {
    const nlohmann::json& anim = doc.json.at("animations").at(animation);
    for (const nlohmann::json& channel : anim.at("channels")) {
      const nlohmann::json& sampler = anim.at("samplers").at(channel.at("sampler").get<int>());
      const std::vector<float> values = ReadFloatAccessor(doc, sampler.at("output").get<int>());
      const size_t node = channel.at("target").at("node").get<size_t>();
      const std::string path = channel.at("target").at("path").get<std::string>();
      const size_t k = static_cast<size_t>(key);
      if (path == "translation")
        t[node] = Eigen::Vector3d(values[3 * k], values[3 * k + 1], values[3 * k + 2]);
      if (path == "scale")
        s[node] = Eigen::Vector3d(values[3 * k], values[3 * k + 1], values[3 * k + 2]);
      if (path == "rotation") {
        r[node] = Eigen::Quaterniond(values[4 * k + 3], values[4 * k], values[4 * k + 1],
                                     values[4 * k + 2]);
      }
    }
  }
  std::vector<Eigen::Affine3d> world(n, Eigen::Affine3d::Identity());
  std::vector<bool> done(n, false);
  std::function<void(size_t, const Eigen::Affine3d&)> visit = [&](size_t i,
                                                                  const Eigen::Affine3d& parent) {
    Eigen::Affine3d local = Eigen::Affine3d::Identity();
    local.translate(t[i]);
    local.rotate(r[i].normalized());
    local.scale(s[i]);
    if (matrix[i]) local.matrix() = *matrix[i];
    world[i] = parent * local;
    done[i] = true;
    if (nodes[i].contains("children")) {
      for (const nlohmann::json& c : nodes[i]["children"]) visit(c.get<size_t>(), world[i]);
    }
  };
  for (const nlohmann::json& root : doc.json.at("scenes").at(0).at("nodes")) {
    visit(root.get<size_t>(), Eigen::Affine3d::Identity());
  }
  Eigen::Matrix3Xd positions(3, static_cast<Eigen::Index>(n));
  for (size_t i = 0; i < n; ++i)
    positions.col(static_cast<Eigen::Index>(i)) = world[i].translation();
  return positions;
}

}  // namespace choros::testing
