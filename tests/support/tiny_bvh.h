// Small BVH takes written by the tests: a root, a chain of joints, one End Site and a few frames,
// laid out as BVH exporters do (one token group a line, two spaces a level), so that a test may
// assert the line and column of a frame row. Gtest-free. Tests of one parser case (a malformed
// file, CRLF line ends, the corpus in tests/io/corpus) keep their literal text instead.
#pragma once

#include <array>
#include <charconv>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace choros::testing {

inline constexpr const char* kSixChannels =
    "Xposition Yposition Zposition Zrotation Xrotation Yrotation";
inline constexpr const char* kRotationZxy = "Zrotation Xrotation Yrotation";

struct TinyBvhJoint {
  std::string name;
  std::array<double, 3> offset = {0, 1, 0};
  std::string channels = kRotationZxy;  // channel names separated by spaces
};

// The defaults: Hips (6 channels) -> Spine (Z X Y rotation) 150 up -> End Site 20 up, 3 frames at
// 30 fps of the root (90 up) moving along X and turning about Z while the spine bends.
struct TinyBvh {
  std::string root = "Hips";
  std::string root_channels = kSixChannels;
  std::vector<TinyBvhJoint> chain = {{"Spine", {0, 150, 0}, kRotationZxy}};  // each under the last
  std::array<double, 3> end_site = {0, 20, 0};
  std::string frame_time = "0.0333333";
  // One line a frame, the values as written (a test may put a bad token in one). Six decimals, as
  // exporters write them: a test of a Frames: count larger than the rows relies on the bytes
  // leaving room for the rows it declares.
  std::vector<std::string> frames = {
      "0.000000 90.000000 0.000000 0.000000 0.000000 0.000000 10.000000 0.000000 0.000000",
      "1.000000 90.000000 0.000000 5.000000 0.000000 0.000000 20.000000 0.000000 0.000000",
      "2.000000 90.000000 0.000000 9.000000 0.000000 0.000000 30.000000 0.000000 0.000000"};
  // The "Frames:" line as written; empty: "Frames: " and the number of frame lines.
  std::string frames_line;
};

namespace tiny_bvh_detail {

inline std::string Number(double value) {
  std::array<char, 32> text{};
  const std::to_chars_result end = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), end.ptr);
}

inline std::string Vector(const std::array<double, 3>& v) {
  return Number(v[0]) + " " + Number(v[1]) + " " + Number(v[2]);
}

inline int ChannelCount(const std::string& channels) {
  std::istringstream words(channels);
  int count = 0;
  for (std::string word; words >> word;) ++count;
  return count;
}

}  // namespace tiny_bvh_detail

inline std::string TinyBvhText(const TinyBvh& bvh) {
  using tiny_bvh_detail::ChannelCount;
  using tiny_bvh_detail::Vector;
  std::string text = "HIERARCHY\nROOT " + bvh.root + "\n{\n  OFFSET 0 0 0\n  CHANNELS " +
                     std::to_string(ChannelCount(bvh.root_channels)) + " " + bvh.root_channels +
                     "\n";
  std::string indent = "  ";
  for (const TinyBvhJoint& joint : bvh.chain) {
    text += indent + "JOINT " + joint.name + "\n" + indent + "{\n";
    indent += "  ";
    text += indent + "OFFSET " + Vector(joint.offset) + "\n" + indent + "CHANNELS " +
            std::to_string(ChannelCount(joint.channels)) + " " + joint.channels + "\n";
  }
  text += indent + "End Site\n" + indent + "{\n" + indent + "  OFFSET " + Vector(bvh.end_site) +
          "\n" + indent + "}\n";
  for (; indent.size() > 2; indent.resize(indent.size() - 2)) {
    text += indent.substr(2) + "}\n";
  }
  text += "}\nMOTION\n";
  text +=
      bvh.frames_line.empty() ? "Frames: " + std::to_string(bvh.frames.size()) : bvh.frames_line;
  text += "\nFrame Time: " + bvh.frame_time + "\n";
  for (const std::string& frame : bvh.frames) text += frame + "\n";
  return text;
}

// A chain of three joints along X (a -> b -> c -> End Site, 10 apart), 2 frames: no legs, no head.
inline TinyBvh SnakeBvh() {
  TinyBvh bvh;
  bvh.root = "a";
  bvh.chain = {{"b", {10, 0, 0}, kRotationZxy}, {"c", {10, 0, 0}, kRotationZxy}};
  bvh.end_site = {10, 0, 0};
  bvh.frames = {"0 0 0 0 0 0 0 0 0 0 0 0", "1 0 0 0 0 0 5 0 0 5 0 0"};
  return bvh;
}

// Writes TinyBvhText(bvh) to `path` (created or replaced) and returns `path`.
inline std::string WriteTinyBvh(const std::string& path, const TinyBvh& bvh = {}) {
  std::ofstream(path, std::ios::binary) << TinyBvhText(bvh);
  return path;
}

}  // namespace choros::testing
