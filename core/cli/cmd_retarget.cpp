// choros-cli retarget IN CHARACTER -o OUT [--map MAP.json] [--write-map MAP.json]: the dance of IN
// on the skeleton of CHARACTER (glTF/GLB, FBX/DAE or a BVH skeleton), written as BVH, as the
// character itself dancing (.glb of a character with a skinned mesh, glTF/GLB, FBX or DAE: its
// mesh, skin, materials and textures with the dance as a new animation, SaveCharacterGlb; .fbx of
// any character: its skeleton, with the mesh and skin of one that has them, SaveCharacterFbx) or as
// glTF/GLB with the stick figure, with the joint mapping and the quality figures printed.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/base/file_util.h"
#include "core/cli/character_output.h"
#include "core/cli/command.h"
#include "core/io/clip_io.h"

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
  Result<CharacterTarget> target = LoadCharacterTarget(options.character, options.map);
  if (!target.ok()) return ReportError(target.error());
  LoadOptions load;
  load.animation = options.animation;
  load.task = task;
  Result<LoadedClip> source = LoadClipWithWarnings(options.input, load);
  if (!source.ok()) return ReportError(source.error());
  CharacterWriteOptions write_options;
  write_options.retarget.plant_feet = options.plant_feet;
  write_options.keep_clips = !options.drop_clips;
  Result<JointMap> map =
      ResolveJointMap(*target, source->clip, options.input, write_options.retarget);
  if (!map.ok()) return ReportError(map.error());
  if (!options.write_map.empty()) {
    if (Status s = WriteJointMap(options.write_map, *map); !s) return ReportError(s.error());
  }
  Result<CharacterWrite> written =
      RetargetAndSave(source->clip, *target, *map, options.output, write_options, task);
  if (!written.ok()) return ReportError(written.error());

  if (options.json) {
    nlohmann::json out;
    out["input"] = options.input;
    out["character"] = options.character;
    out["output"] = options.output;
    out.update(RetargetJson(*map, *written));
    std::cout << JsonText(out) << '\n';
    return kExitOk;
  }
  PrintRetarget(*map, *written);
  std::printf("wrote %s (%d frames, %d joints%s)\n", options.output.c_str(),
              written->result.clip.frame_count(),
              written->result.clip.skeleton.animated_joint_count(), written->what.c_str());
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
                 "File to write: .bvh; .glb of a glTF/GLB, FBX or DAE character: the character "
                 "with its mesh dancing; .fbx: the character's skeleton dancing (with its mesh and "
                 "skin when it has them); otherwise .glb/.gltf with a stick figure")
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
