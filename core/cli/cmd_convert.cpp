// choros-cli convert IN OUT: load any supported format, save in the format of OUT's extension.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/file_util.h"
#include "core/cli/command.h"
#include "core/io/clip_io.h"

namespace choros::cli {
namespace {

struct ConvertOptions {
  std::string input;
  std::string output;
  std::string animation;
  std::optional<double> scale;
  bool mesh = true;
  int decimals = 6;
};

int RunConvert(const ConvertOptions& options) {
  // Before reading: the output must be writable and must not be the input (or its .bin).
  if (Status s = CheckSavable(options.output); !s) return ReportError(s.error());
  std::vector<OutputFile> outputs;
  for (const std::string& file : SavedFiles(options.output)) outputs.push_back({file, "output"});
  if (Status s = CheckOutputFiles(outputs, LoadedFiles(options.input)); !s) {
    return ReportError(s.error());
  }
  const TaskContext task(&CancelFlag(), nullptr);  // Ctrl-C
  LoadOptions load;
  load.animation = options.animation;
  load.task = task;
  Result<LoadedClip> loaded = LoadClipWithWarnings(options.input, load);
  if (!loaded.ok()) return ReportError(loaded.error());
  for (const Error& w : loaded->warnings) {
    // FILE:LINE:COL: warning: message, like ReportError's errors.
    Error location = w;
    location.message.clear();
    std::cerr << location.Format() << "warning: " << w.message << '\n';
  }
  SaveOptions save;
  save.scale = options.scale;
  save.mesh = options.mesh;
  save.bvh_decimals = options.decimals;
  save.task = task;
  if (Status s = SaveClip(options.output, loaded->clip, save); !s) return ReportError(s.error());
  std::cout << "wrote " << options.output << " (" << loaded->clip.frame_count() << " frames, "
            << loaded->clip.skeleton.animated_joint_count() << " joints)\n";
  return kExitOk;
}

std::function<int()> SetupConvert(CLI::App& app) {
  auto options = std::make_shared<ConvertOptions>();
  app.add_option("input", options->input, "Motion file to read")->required();
  app.add_option("output", options->output, "File to write; its extension picks the format")
      ->required();
  app.add_option(
      "--animation", options->animation,
      "Animation to take from a multi-animation file (FBX, DAE, glTF): name or 0-based index");
  app.add_option("--scale", options->scale,
                 "Multiply every length by this factor (glTF: metres per unit; default guessed "
                 "from the height)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--mesh,!--no-mesh", options->mesh,
               "glTF/GLB: include (default) or omit the skinned stick-figure mesh");
  app.add_option("--decimals", options->decimals,
                 "BVH: decimals of motion values (-1 = shortest exact)")
      ->check(CLI::Range(-1, 15));
  return [options] { return RunConvert(*options); };
}

const bool kRegistered = RegisterCommand(
    {"convert", "Convert BVH/FBX/DAE/glTF/GLB to BVH, glTF, GLB or FBX", SetupConvert});

}  // namespace
}  // namespace choros::cli
