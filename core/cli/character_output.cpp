#include "core/cli/character_output.h"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "core/base/file_util.h"
#include "core/io/clip_io.h"
#include "core/retarget/character_export.h"
#include "core/retarget/character_root_motion.h"

namespace choros::cli {
namespace {

// Frames of the trial retarget ResolveJointMap runs: enough for the knee axes and the contacts to
// be computed, cheap next to any dance.
constexpr int kTrialFrames = 8;

nlohmann::json QualityJson(const RetargetQuality& q, const RetargetReport& report) {
  nlohmann::json bones = nlohmann::json::array();
  for (const BoneDirectionError& b : q.bones) {
    bones.push_back({{"bone", b.target}, {"median_deg", b.median_deg}, {"p95_deg", b.p95_deg}});
  }
  return {{"scale", report.scale},
          {"mapped_joints", report.mapped_joints},
          {"locked_runs", report.locked_runs},
          {"unreachable_frames", report.unreachable_frames},
          {"direction_median_deg", q.direction_median_deg},
          {"direction_p95_deg", q.direction_p95_deg},
          {"direction_max_deg", q.direction_max_deg},
          {"source_sliding_legs_per_s", q.source_sliding},
          {"target_sliding_legs_per_s", q.target_sliding},
          {"sliding_ratio", q.sliding_ratio},
          {"source_lowest_foot_legs", q.source_lowest_foot},
          {"target_lowest_foot_legs", q.target_lowest_foot},
          {"bones", std::move(bones)}};
}

}  // namespace

Result<CharacterTarget> LoadCharacterTarget(const std::string& path, const std::string& map_file,
                                            const std::optional<JointMap>& inline_map,
                                            const std::string& inline_map_file) {
  Result<Character> character = LoadCharacter(path);
  if (!character.ok()) return character.error();
  CharacterTarget target;
  target.character = std::move(character).value();
  target.rig = MakeRigView(target.character);
  if (Result<HumanoidRoles> roles = FindHumanoidRoles(target.rig); !roles.ok()) {
    return roles.error();
  }
  if (!map_file.empty()) {
    Result<std::string> bytes = ReadFileBytes(map_file, 64ull << 20);
    if (!bytes.ok()) return bytes.error();
    Result<JointMap> map = ParseJointMap(*bytes, map_file);
    if (!map.ok()) return map.error();
    target.given_map = std::move(map).value();
    target.map_file = map_file;
  } else if (inline_map) {
    target.given_map = inline_map;
    target.map_file = inline_map_file;
  }
  return target;
}

Result<JointMap> ResolveJointMap(const CharacterTarget& target, const Clip& sample,
                                 const std::string& source_file, const RetargetSettings& settings) {
  const RigView source_rig = MakeRigView(sample.skeleton, source_file);
  // The given map checked against both rigs, else the automatic one.
  Result<JointMap> map = target.given_map ? Result<JointMap>(*target.given_map)
                                          : AutoMapJoints(source_rig, target.rig);
  if (!map.ok()) return map.error();
  if (target.given_map) {
    if (Status s = CheckJointMap(*map, source_rig, target.rig, target.map_file); !s) {
      return s.error();
    }
    ListUnmappedTargets(*map, target.rig);
  }
  Clip trial = sample.Slice({0, std::min(sample.frame_count(), kTrialFrames)});
  trial.name = source_file;
  Result<RetargetResult> tried = Retarget(trial, target.character, *map, settings);
  if (!tried.ok()) {
    // The map's own faults name the map file; the others already name theirs.
    if (target.given_map && tried.error().file == target.character.source_path) {
      return MakeFileError(target.map_file, 0, 0,
                           tried.error().message + " (in " + target.character.source_path + ")");
    }
    return tried.error();
  }
  return map;
}

Result<CharacterWrite> RetargetAndSave(const Clip& dance, const CharacterTarget& target,
                                       const JointMap& map, const std::string& output,
                                       const CharacterWriteOptions& options,
                                       const TaskContext& task) {
  const Character& character = target.character;
  // Progress: retargeting 0-70 %, the file 70-100 %.
  Result<RetargetResult> result =
      Retarget(dance, character, map, options.retarget, task.Sub(0.0, 0.7));
  if (!result.ok()) return result.error();
  if (options.root_bone) {
    Result<Clip> carried = CarryRootMotionOnCharacterRoot(character, result->clip);
    if (!carried.ok()) return carried.error();
    result->clip = std::move(carried).value();
  }
  Result<RetargetQuality> quality =
      MeasureRetarget(dance, character, map, result->clip, options.retarget);
  if (!quality.ok()) return quality.error();
  CharacterWrite write{std::move(result).value(), std::move(quality).value(), ""};
  const TaskContext save_task = task.Sub(0.7, 1.0);
  const std::string extension = FileExtension(output);
  CharacterExportOptions export_options;
  export_options.keep_clips = options.keep_clips;
  const bool has_mesh = character.has_skinned_mesh();
  if (extension == "fbx") {
    if (Status s =
            SaveCharacterFbx(output, character, write.result.clip, export_options, save_task);
        !s)
      return s.error();
    write.what = has_mesh ? ", FBX with the character's mesh" : ", FBX of the skeleton";
  } else if (extension == "glb" && has_mesh) {
    if (Status s =
            SaveCharacterGlb(output, character, write.result.clip, export_options, save_task);
        !s)
      return s.error();
    // An FBX/DAE character's own animations are not carried into the GLB.
    write.what = options.keep_clips && character.format == CharacterFormat::kGltf
                     ? ", the character's mesh and clips, the dance added"
                     : ", the character's mesh, the dance as its only clip";
  } else {
    SaveOptions save;
    save.task = save_task;
    if (Status s = SaveClip(output, write.result.clip, save); !s) return s.error();
  }
  return write;
}

nlohmann::json RetargetJson(const JointMap& map, const CharacterWrite& write) {
  nlohmann::json out;
  nlohmann::json pairs = nlohmann::json::array();
  for (const JointPair& p : map.pairs) {
    pairs.push_back({{"source", p.source}, {"target", p.target}, {"role", p.role}});
  }
  out["joints"] = std::move(pairs);
  out["unmapped_targets"] = map.unmapped_targets;
  out["quality"] = QualityJson(write.quality, write.result.report);
  return out;
}

void PrintRetarget(const JointMap& map, const CharacterWrite& write) {
  const RetargetQuality& q = write.quality;
  const RetargetReport& report = write.result.report;
  std::printf("%-34s %-26s %s\n", "character joint", "source joint", "role");
  for (const JointPair& p : map.pairs) {
    std::printf("%-34s %-26s %s\n", p.target.c_str(), p.source.c_str(), p.role.c_str());
  }
  for (const std::string& name : map.unmapped_targets) {
    std::printf("%-34s %-26s %s\n", name.c_str(), "(unmapped: keeps its rest pose)", "");
  }
  std::printf("\n%-28s%.4f\n", "scale (leg)", report.scale);
  std::printf("%-28s%.2f deg median, %.2f deg p95, %.2f deg max\n", "bone directions",
              q.direction_median_deg, q.direction_p95_deg, q.direction_max_deg);
  std::printf("%-28s%.4f legs/s on the character, %.4f legs/s in the source (ratio %.3f)\n",
              "foot sliding", q.target_sliding, q.source_sliding, q.sliding_ratio);
  std::printf("%-28s%.3f legs above the floor (source %.3f)\n", "lowest foot", q.target_lowest_foot,
              q.source_lowest_foot);
  std::printf("%-28s%d contacts held, %d unreachable (frame, foot)\n", "feet", report.locked_runs,
              report.unreachable_frames);
}

}  // namespace choros::cli
