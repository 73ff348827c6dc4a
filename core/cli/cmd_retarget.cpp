// choros-cli retarget IN CHARACTER -o OUT [--map MAP.json] [--write-map MAP.json]: the dance of IN
// on the skeleton of CHARACTER (glTF/GLB, FBX/DAE or a BVH skeleton), written as BVH, as the
// character itself dancing (.glb of a glTF/GLB character: its mesh, skin, materials and textures
// with the dance as a new animation, SaveCharacterGlb; .fbx of any character: its skeleton, and a
// glTF/GLB character's mesh and skin, SaveCharacterFbx) or as glTF/GLB with the stick figure, with
// the joint mapping and the quality figures printed.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/base/file_util.h"
#include "core/cli/command.h"
#include "core/io/clip_io.h"
#include "core/retarget/character_export.h"
#include "core/retarget/retarget.h"

namespace choros::cli {
namespace {

struct RetargetOptions {
  std::string input;
  std::string character;
  std::string output;
  std::string map;
  std::string write_map;
  std::string animation;
  bool plant_feet = true;
  bool drop_clips = false;
  bool json = false;
};

// The character's own file with the dance added: a .glb output of a glTF/GLB character.
bool WritesCharacter(const std::string& output, const Character& character) {
  return character.format == CharacterFormat::kGltf && FileExtension(output) == "glb";
}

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

int RunRetarget(const RetargetOptions& options) {
  if (Status s = CheckSavable(options.output); !s) return ReportError(s.error());
  std::vector<OutputFile> outputs;
  for (const std::string& file : SavedFiles(options.output)) outputs.push_back({file, "output"});
  if (!options.write_map.empty()) outputs.push_back({options.write_map, "joint map"});
  std::vector<std::string> inputs = LoadedFiles(options.input);
  inputs.push_back(options.character);
  if (!options.map.empty()) inputs.push_back(options.map);
  if (Status s = CheckOutputFiles(outputs, inputs); !s) return ReportError(s.error());

  const TaskContext task(&CancelFlag(), nullptr);
  LoadOptions load;
  load.animation = options.animation;
  load.task = task;
  Result<LoadedClip> source = LoadClipWithWarnings(options.input, load);
  if (!source.ok()) return ReportError(source.error());
  Result<Character> character = LoadCharacter(options.character);
  if (!character.ok()) return ReportError(character.error());
  const RigView source_rig = MakeRigView(source->clip.skeleton, options.input);
  const RigView target_rig = MakeRigView(*character);
  Result<JointMap> map = options.map.empty() ? AutoMapJoints(source_rig, target_rig)
                                             : ReadJointMap(options.map, source_rig, target_rig);
  if (!map.ok()) return ReportError(map.error());
  RetargetSettings settings;
  settings.plant_feet = options.plant_feet;
  Result<RetargetResult> result = Retarget(source->clip, *character, *map, settings, task);
  if (!result.ok()) return ReportError(result.error());
  Result<RetargetQuality> quality =
      MeasureRetarget(source->clip, *character, *map, result->clip, settings);
  if (!quality.ok()) return ReportError(quality.error());
  if (!options.write_map.empty()) {
    if (Status s = WriteJointMap(options.write_map, *map); !s) return ReportError(s.error());
  }
  const bool with_mesh = WritesCharacter(options.output, *character);
  const bool fbx = FileExtension(options.output) == "fbx";
  if (fbx) {
    CharacterExportOptions export_options;
    if (Status s = SaveCharacterFbx(options.output, *character, result->clip, export_options, task);
        !s) {
      return ReportError(s.error());
    }
  } else if (with_mesh) {
    CharacterExportOptions export_options;
    export_options.keep_clips = !options.drop_clips;
    if (Status s = SaveCharacterGlb(options.output, *character, result->clip, export_options, task);
        !s) {
      return ReportError(s.error());
    }
  } else {
    SaveOptions save;
    save.task = task;
    if (Status s = SaveClip(options.output, result->clip, save); !s) return ReportError(s.error());
  }

  const RetargetQuality& q = *quality;
  if (options.json) {
    nlohmann::json out;
    out["input"] = options.input;
    out["character"] = options.character;
    out["output"] = options.output;
    nlohmann::json pairs = nlohmann::json::array();
    for (const JointPair& p : map->pairs)
      pairs.push_back({{"source", p.source}, {"target", p.target}, {"role", p.role}});
    out["joints"] = std::move(pairs);
    out["unmapped_targets"] = map->unmapped_targets;
    out["quality"] = QualityJson(q, result->report);
    std::cout << JsonText(out) << '\n';
    return kExitOk;
  }
  std::printf("%-34s %-26s %s\n", "character joint", "source joint", "role");
  for (const JointPair& p : map->pairs) {
    std::printf("%-34s %-26s %s\n", p.target.c_str(), p.source.c_str(), p.role.c_str());
  }
  for (const std::string& name : map->unmapped_targets) {
    std::printf("%-34s %-26s %s\n", name.c_str(), "(unmapped: keeps its rest pose)", "");
  }
  std::printf("\n%-28s%.4f\n", "scale (leg)", result->report.scale);
  std::printf("%-28s%.2f deg median, %.2f deg p95, %.2f deg max\n", "bone directions",
              q.direction_median_deg, q.direction_p95_deg, q.direction_max_deg);
  std::printf("%-28s%.4f legs/s on the character, %.4f legs/s in the source (ratio %.3f)\n",
              "foot sliding", q.target_sliding, q.source_sliding, q.sliding_ratio);
  std::printf("%-28s%.3f legs above the floor (source %.3f)\n", "lowest foot", q.target_lowest_foot,
              q.source_lowest_foot);
  std::printf("%-28s%d contacts held, %d unreachable (frame, foot)\n", "feet",
              result->report.locked_runs, result->report.unreachable_frames);
  std::printf("wrote %s (%d frames, %d joints%s)\n", options.output.c_str(),
              result->clip.frame_count(), result->clip.skeleton.animated_joint_count(),
              fbx ? (character->format == CharacterFormat::kGltf ? ", FBX with the character's mesh"
                                                                 : ", FBX of the skeleton")
              : !with_mesh         ? ""
              : options.drop_clips ? ", the character's mesh, the dance as its only clip"
                                   : ", the character's mesh and clips, the dance added");
  if (!options.write_map.empty()) std::printf("wrote %s\n", options.write_map.c_str());
  return kExitOk;
}

std::function<int()> SetupRetarget(CLI::App& app) {
  auto options = std::make_shared<RetargetOptions>();
  app.add_option("input", options->input, "Dance to retarget (.bvh, .fbx, .dae, .gltf, .glb)")
      ->required();
  app.add_option("character", options->character,
                 "Character to put it on: a rigged .glb/.gltf/.fbx/.dae or a .bvh skeleton")
      ->required();
  app.add_option("-o,--output", options->output,
                 "File to write: .bvh; .glb of a glTF/GLB character: the character with its mesh "
                 "dancing; .fbx: the character's skeleton dancing (with the mesh and skin of a "
                 "glTF/GLB character); otherwise .glb/.gltf with a stick figure")
      ->required();
  app.add_flag("--drop-clips", options->drop_clips,
               "Leave the character's own animations out of its .glb (kept by default)");
  app.add_option("--map", options->map, "Joint map (JSON) instead of the automatic one");
  app.add_option("--write-map", options->write_map, "Write the joint map used (JSON)");
  app.add_option("--animation", options->animation,
                 "Animation of a multi-animation input: name or index");
  app.add_flag("--plant-feet,!--no-plant-feet", options->plant_feet,
               "Hold the feet over the source's foot contacts (default on)");
  app.add_flag("--json", options->json, "Print the mapping and the figures as JSON");
  return [options] { return RunRetarget(*options); };
}

const bool kRegistered = RegisterCommand(
    {"retarget", "Put a dance on a character's skeleton (joint mapping, scale, planted feet)",
     SetupRetarget});

}  // namespace
}  // namespace choros::cli
