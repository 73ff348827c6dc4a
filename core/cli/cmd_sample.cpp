// choros-cli sample NAME.bvh [--seed S] [--periods N] [--variants V] [--noise DEG] [--fps F] ...:
// writes the built-in sample dance and, beside it, NAME.truth.json with its true period boundaries.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/base/file_util.h"
#include "core/cli/command.h"
#include "core/io/clip_io.h"
#include "core/sample/sample_dance.h"

namespace choros::cli {
namespace {

struct SampleOptions {
  std::string path;
  SampleDanceSettings settings;
};

// NAME.bvh -> NAME.truth.json (same folder).
std::string TruthPath(const std::string& path) {
  std::filesystem::path truth(path);
  truth.replace_extension(".truth.json");
  return truth.string();
}

int RunSample(const SampleOptions& options) {
  const std::string truth_path = TruthPath(options.path);
  // Both outputs checked before the dance is generated, so a bad second path writes nothing.
  if (Status s = CheckSavable(options.path); !s) return ReportError(s.error());
  std::vector<OutputFile> outputs;
  for (const std::string& file : SavedFiles(options.path)) outputs.push_back({file, "dance"});
  outputs.push_back({truth_path, "truth file"});
  if (Status s = CheckOutputFiles(outputs, {}); !s) return ReportError(s.error());
  const TaskContext task(&CancelFlag(), nullptr);  // Ctrl-C
  Result<SampleDance> dance = GenerateSampleDance(options.settings);
  if (!dance.ok()) return ReportError(dance.error());
  dance->clip.name = std::filesystem::path(options.path).stem().string();
  SaveOptions save;
  save.task = task;
  if (Status saved = SaveClip(options.path, dance->clip, save); !saved.ok()) {
    return ReportError(saved.error());
  }
  nlohmann::json truth;
  truth["fps"] = dance->clip.frame_rate_hz;
  truth["frames"] = dance->clip.frame_count();
  truth["periods"] = static_cast<int>(dance->period_starts.size());
  truth["starts"] = dance->period_starts;
  truth["dance_end_frame"] = dance->dance_end_frame;
  truth["figures"] = dance->figure_of_period;
  nlohmann::json names = nlohmann::json::array();
  for (int figure : dance->figure_of_period) names.push_back(SampleFigureName(figure));
  truth["figure_names"] = std::move(names);
  truth["seed"] = options.settings.seed;
  if (Status saved = WriteFileAtomically(truth_path, truth.dump(2) + "\n", task); !saved.ok()) {
    return ReportError(saved.error());
  }
  std::printf("wrote %s (%d frames at %g fps, %d periods) and %s\n", options.path.c_str(),
              dance->clip.frame_count(), dance->clip.frame_rate_hz,
              static_cast<int>(dance->period_starts.size()), truth_path.c_str());
  return kExitOk;
}

std::function<int()> SetupSample(CLI::App& app) {
  auto options = std::make_shared<SampleOptions>();
  SampleDanceSettings& s = options->settings;
  app.add_option("file", options->path,
                 "Output motion file (.bvh); NAME.truth.json is written beside it")
      ->required();
  app.add_option("--seed", s.seed, "Random seed")->capture_default_str();
  app.add_option("--periods", s.periods, "Figure repetitions (1-1000)")->capture_default_str();
  app.add_option("--variants", s.variant_count, "Distinct figure variants (1-6)")
      ->capture_default_str();
  app.add_option("--noise", s.noise_deg, "Capture noise std-dev in degrees (0-10)")
      ->capture_default_str();
  app.add_option("--fps", s.frame_rate_hz, "Frame rate (1-1000)")->capture_default_str();
  app.add_option("--period", s.period_s, "Mean period length in seconds (0.5-10)")
      ->capture_default_str();
  app.add_option("--jitter", s.period_jitter, "Max relative deviation of a period's length (0-0.1)")
      ->capture_default_str();
  app.add_option("--turn", s.turn_deg_per_period, "Heading change per period in degrees (-90-90)")
      ->capture_default_str();
  app.add_option("--lead-in", s.lead_in_s, "Seconds standing still before the dance (0-60)")
      ->capture_default_str();
  app.add_flag("--mixed-orders", s.mixed_rotation_orders, "Give the joints a mix of Euler orders");
  return [options] { return RunSample(*options); };
}

const bool kRegistered = RegisterCommand(
    {"sample", "Write the built-in sample dance (a Syrtos-like figure dance) and its true periods",
     SetupSample});

}  // namespace
}  // namespace choros::cli
