// choros-cli info FILE [--json]: what a motion file contains, as a table or as JSON.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/base/file_util.h"
#include "core/cli/command.h"
#include "core/io/assimp_reader.h"
#include "core/io/clip_io.h"
#include "core/retarget/character.h"

namespace choros::cli {
namespace {

struct InfoOptions {
  std::string path;
  std::string animation;
  bool json = false;
  bool character = false;
};

std::string OrderLabel(const Skeleton& skeleton, int joint) {
  const std::string label = skeleton.RotationOrderLabel(joint);
  return label.empty() ? "none" : label;
}

std::string ChannelList(const Joint& joint) {
  std::string out;
  for (Channel c : joint.channels) out += (out.empty() ? "" : " ") + std::string(ChannelName(c));
  return out;
}

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

// The animations of a multi-animation file (formats read through Assimp); empty otherwise.
std::vector<AssimpAnimationInfo> ListAnimations(const std::string& path) {
  const std::vector<std::string> assimp = AssimpLoadableExtensions();
  if (std::find(assimp.begin(), assimp.end(), FileExtension(path)) == assimp.end()) return {};
  Result<AssimpSceneInfo> info = ReadAssimpSceneInfo(path);
  return info.ok() ? info->animations : std::vector<AssimpAnimationInfo>{};
}

const char* FormatName(CharacterFormat format) {
  switch (format) {
    case CharacterFormat::kGltf:
      return "glTF";
    case CharacterFormat::kAssimp:
      return "Assimp";
    case CharacterFormat::kBvh:
      return "BVH";
  }
  return "";
}

// The file as a retargeting target: joints (deforming or not), meshes, skins, clips.
int PrintCharacter(const Character& character, bool json) {
  const int end_sites =
      static_cast<int>(std::count_if(character.joints.begin(), character.joints.end(),
                                     [](const CharacterJoint& j) { return j.end_site; }));
  if (json) {
    nlohmann::json out;
    out["file"] = character.source_path;
    out["character"] = true;
    out["reader"] = FormatName(character.format);
    out["joints"] = character.joint_count() - end_sites;
    out["deforming_joints"] = character.deforming_joint_count();
    nlohmann::json joints = nlohmann::json::array();
    for (const CharacterJoint& j : character.joints) {
      if (j.end_site) continue;
      const Eigen::Vector3d p = j.rest_world.block<3, 1>(0, 3);
      joints.push_back(
          {{"name", j.name},
           {"parent", j.parent < 0
                          ? nlohmann::json(nullptr)
                          : nlohmann::json(character.joints[static_cast<size_t>(j.parent)].name)},
           {"deforming", j.deforming},
           {"in_skin", j.in_skin},
           {"rest_position", {p.x(), p.y(), p.z()}}});
    }
    out["joint_details"] = std::move(joints);
    nlohmann::json meshes = nlohmann::json::array();
    for (const CharacterMesh& m : character.meshes) {
      meshes.push_back({{"name", m.name}, {"vertices", m.vertex_count}, {"skin", m.skin}});
    }
    out["meshes"] = std::move(meshes);
    nlohmann::json skins = nlohmann::json::array();
    for (const CharacterSkin& s : character.skins)
      skins.push_back({{"name", s.name}, {"joints", s.joints.size()}});
    out["skins"] = std::move(skins);
    out["clips"] = character.clip_names;
    std::cout << JsonText(out) << '\n';
    return kExitOk;
  }
  std::printf("%-15s%s\n", "file", character.source_path.c_str());
  std::printf("%-15s%s character\n", "reader", FormatName(character.format));
  std::printf("%-15s%d (%d deforming)\n", "joints", character.joint_count() - end_sites,
              character.deforming_joint_count());
  std::printf("%-15s%zu\n", "meshes", character.meshes.size());
  for (const CharacterMesh& m : character.meshes) {
    std::printf("  '%s' %d vertices%s\n", m.name.c_str(), m.vertex_count,
                m.skin >= 0 ? (", skin " + std::to_string(m.skin)).c_str() : ", not skinned");
  }
  std::printf("%-15s%zu\n", "skins", character.skins.size());
  for (const CharacterSkin& s : character.skins)
    std::printf("  '%s' %zu joints\n", s.name.c_str(), s.joints.size());
  std::printf("%-15s%zu\n", "clips", character.clip_names.size());
  for (size_t i = 0; i < character.clip_names.size(); ++i)
    std::printf("  %zu '%s'\n", i, character.clip_names[i].c_str());
  std::printf("\n%-32s %-24s %s\n", "joint", "parent", "deforms");
  for (const CharacterJoint& j : character.joints) {
    if (j.end_site) continue;
    const std::string parent =
        j.parent < 0 ? "-" : character.joints[static_cast<size_t>(j.parent)].name;
    std::printf("%-32s %-24s %s\n", j.name.c_str(), parent.c_str(),
                j.deforming ? "yes" : (j.in_skin ? "no (in the skin, no vertex weights)" : "no"));
  }
  return kExitOk;
}

int RunInfo(const InfoOptions& options) {
  if (options.character) {
    Result<Character> character = LoadCharacter(options.path);
    if (!character.ok()) return ReportError(character.error());
    return PrintCharacter(*character, options.json);
  }
  LoadOptions load;
  load.animation = options.animation;
  Result<LoadedClip> loaded = LoadClipWithWarnings(options.path, load);
  if (!loaded.ok()) {
    // A rigged character without clips is still something to show (as a retargeting target).
    if (options.animation.empty()) {
      Result<Character> character = LoadCharacter(options.path);
      if (character.ok() && !character->skins.empty() && character->clip_names.empty()) {
        return PrintCharacter(*character, options.json);
      }
    }
    return ReportError(loaded.error());
  }
  const Clip& clip = loaded->clip;
  const Skeleton& skeleton = clip.skeleton;
  const double extent = RestPoseExtent(skeleton);
  const LengthUnitGuess unit = GuessLengthUnit(skeleton);
  std::map<std::string, int> order_counts;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    if (!skeleton.joints[static_cast<size_t>(j)].end_site) ++order_counts[OrderLabel(skeleton, j)];
  }
  const int end_sites = skeleton.joint_count() - skeleton.animated_joint_count();
  const std::vector<AssimpAnimationInfo> animations = ListAnimations(options.path);

  if (options.json) {
    nlohmann::json out;
    out["file"] = options.path;
    out["format"] = FileExtension(options.path);
    out["frames"] = clip.frame_count();
    out["joints"] = skeleton.animated_joint_count();
    out["end_sites"] = end_sites;
    out["channels"] = clip.channel_count();
    out["fps"] = clip.frame_rate_hz;
    out["frame_time_s"] = 1.0 / clip.frame_rate_hz;
    out["duration_s"] = clip.duration_s();
    out["height"] = extent;
    out["height_unit_guess"] = unit.plausible ? unit.name : "unknown";
    if (unit.plausible) {
      out["height_m"] = extent * unit.metres_per_unit;
    } else {
      out["height_m"] = nullptr;
    }
    out["rotation_orders"] = order_counts;
    nlohmann::json names = nlohmann::json::array();
    nlohmann::json details = nlohmann::json::array();
    for (int j = 0; j < skeleton.joint_count(); ++j) {
      const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
      if (!joint.end_site) names.push_back(joint.name);
      nlohmann::json d;
      d["name"] = joint.name;
      d["parent"] = joint.parent < 0
                        ? nlohmann::json(nullptr)
                        : nlohmann::json(skeleton.joints[static_cast<size_t>(joint.parent)].name);
      d["end_site"] = joint.end_site;
      d["channels"] = static_cast<int>(joint.channels.size());
      d["channel_names"] = ChannelList(joint);
      d["rotation_order"] = joint.end_site ? "" : OrderLabel(skeleton, j);
      d["offset"] = {joint.offset.x(), joint.offset.y(), joint.offset.z()};
      details.push_back(std::move(d));
    }
    out["joint_names"] = std::move(names);
    out["joint_details"] = std::move(details);
    nlohmann::json warnings = nlohmann::json::array();
    for (const Error& w : loaded->warnings) warnings.push_back(w.Format());
    out["warnings"] = std::move(warnings);
    if (!animations.empty()) {
      nlohmann::json list = nlohmann::json::array();
      for (size_t i = 0; i < animations.size(); ++i) {
        list.push_back({{"index", i},
                        {"name", animations[i].name},
                        {"duration_s", animations[i].duration_s},
                        {"ticks_per_second", animations[i].ticks_per_second},
                        {"channels", animations[i].channel_count}});
      }
      out["animations"] = std::move(list);
    }
    std::cout << JsonText(out) << '\n';
    return kExitOk;
  }

  std::string orders;
  for (const auto& [label, count] : order_counts) {
    orders += (orders.empty() ? "" : ", ") + label + " x" + std::to_string(count);
  }
  std::string height = Fixed(extent, 3);
  if (unit.plausible) {
    height += " (units look like " + std::string(unit.name) + ": about " +
              Fixed(extent * unit.metres_per_unit, 2) + " m)";
  } else {
    height += " (unit unknown)";
  }
  std::printf("%-15s%s\n", "file", options.path.c_str());
  std::printf("%-15s%d (+%d End Sites)\n", "joints", skeleton.animated_joint_count(), end_sites);
  std::printf("%-15s%d\n", "channels", clip.channel_count());
  std::printf("%-15s%d\n", "frames", clip.frame_count());
  std::printf("%-15s%s fps (Frame Time %s s)\n", "frame rate", Fixed(clip.frame_rate_hz, 3).c_str(),
              Fixed(1.0 / clip.frame_rate_hz, 7).c_str());
  std::printf("%-15s%s s\n", "duration", Fixed(clip.duration_s(), 3).c_str());
  std::printf("%-15s%s\n", "height", height.c_str());
  std::printf("%-15s%s\n", "rotation order", orders.c_str());
  std::printf("%-15s%zu\n", "warnings", loaded->warnings.size());
  for (const Error& w : loaded->warnings) std::printf("  %s\n", w.Format().c_str());
  if (!animations.empty()) {
    std::printf("%-15s%zu (select with --animation NAME|INDEX)\n", "animations", animations.size());
    for (size_t i = 0; i < animations.size(); ++i) {
      std::printf("  %zu '%s' %s s, %d channels\n", i, animations[i].name.c_str(),
                  Fixed(animations[i].duration_s, 3).c_str(), animations[i].channel_count);
    }
  }
  std::printf("\n%-32s %-24s %-5s %s\n", "joint", "parent", "order", "channels");
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    if (joint.end_site) continue;
    const std::string parent =
        joint.parent < 0 ? "-" : skeleton.joints[static_cast<size_t>(joint.parent)].name;
    std::printf("%-32s %-24s %-5s %zu (%s)\n", joint.name.c_str(), parent.c_str(),
                OrderLabel(skeleton, j).c_str(), joint.channels.size(), ChannelList(joint).c_str());
  }
  return kExitOk;
}

std::function<int()> SetupInfo(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  app.add_option("file", options->path, "Motion file (.bvh, .fbx, .dae, .gltf, .glb)")->required();
  app.add_flag("--json", options->json, "Print JSON instead of a table");
  app.add_option("--animation", options->animation,
                 "Animation to inspect in a multi-animation file");
  app.add_flag("--character", options->character,
               "Show the file as a character: joints (deforming or not), meshes, skins, clips");
  return [options] { return RunInfo(*options); };
}

const bool kRegistered = RegisterCommand(
    {"info", "Show joints, channels, frames, frame rate, duration, rotation orders and height",
     SetupInfo});

}  // namespace
}  // namespace choros::cli
