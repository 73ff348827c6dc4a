// choros-cli segment FILE [--pin FRAME]... [--json] [segmentation settings: settings.h]
// Optimal temporal segmentation of a periodic dance into its motion patterns.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/analysis/segmentation.h"
#include "core/cli/command.h"
#include "core/cli/setting_options.h"
#include "core/io/clip_io.h"
#include "core/project/project.h"

namespace choros::cli {
namespace {

struct SegmentOptions {
  std::string path;
  std::vector<int> pins;
  bool json = false;
  int take = 0;                              // with a .choros project: which take
  std::shared_ptr<SettingOptions> settings;  // the segmentation settings (settings table)
};

nlohmann::json PeakJson(const SpectralPeak& peak, double fps) {
  return {{"bin", peak.bin},
          {"cycles", peak.cycles},
          {"amplitude", peak.amplitude},
          {"period_frames", peak.period_frames},
          {"period_s", peak.period_frames / fps}};
}

int RunSegment(const SegmentOptions& options, const CLI::App& app) {
  const auto start = std::chrono::steady_clock::now();
  // A .choros project gives the take (--take, default the first), its pins and the settings; the
  // options given explicitly on the command line override them.
  SegmentationSettings settings;
  std::string take_path = options.path;
  std::string animation;
  const bool from_project = IsProjectPath(options.path);
  // An error that names no file is about the input: the project's content (settings, pins) or
  // the take.
  const auto report = [&](Error error) {
    if (error.file.empty() && !IsCancelledError(error)) error.file = options.path;
    return ReportError(error);
  };
  if (from_project) {
    Result<Project> project = LoadProject(options.path);
    if (!project) return ReportError(project.error());
    if (options.take < 0 || options.take >= static_cast<int>(project->takes.size())) {
      return ReportError(MakeFileError(options.path, 0, 0,
                                       "the project has no take " + std::to_string(options.take) +
                                           " (it has " + std::to_string(project->takes.size()) +
                                           ")"));
    }
    const ProjectTake& take = project->takes[static_cast<size_t>(options.take)];
    settings = project->segmentation;
    settings.pinned_frames = take.edits.pinned_boundaries;
    take_path = take.path;
    animation = take.animation;
  }
  LoadOptions load;
  load.animation = animation;
  Result<Clip> clip = LoadClip(take_path, load);
  if (!clip) return ReportError(clip.error());
  PipelineSettings pipeline;
  pipeline.segmentation = settings;
  options.settings->Apply(pipeline);
  if (app.count("--pin") > 0) pipeline.segmentation.pinned_frames = options.pins;
  if (Status s = ValidateSettings(pipeline); !s) return report(s.error());
  settings = pipeline.segmentation;
  Result<Segmentation> seg = [&] {
    ConsoleProgress progress("segmenting");
    return SegmentClip(*clip, settings, progress.context());
  }();
  if (!seg) return report(seg.error());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double fps = clip->frame_rate_hz;
  const Segmentation& s = *seg;

  if (options.json) {
    nlohmann::json spectrum;
    spectrum["peak_bin"] = s.spectrum.peak_bin;
    spectrum["refined_cycles"] = s.spectrum.refined_cycles;
    spectrum["min_bin"] = s.spectrum.min_bin;
    spectrum["max_bin"] = s.spectrum.max_bin;
    spectrum["peak_amplitude"] =
        s.spectrum.amplitude.empty()
            ? 0.0
            : s.spectrum.amplitude[static_cast<size_t>(s.spectrum.peak_bin)];
    spectrum["amplitude"] = s.spectrum.amplitude;
    nlohmann::json alternatives = nlohmann::json::array();
    for (const SpectralPeak& peak : s.spectrum.alternatives)
      alternatives.push_back(PeakJson(peak, fps));
    spectrum["alternatives"] = std::move(alternatives);
    nlohmann::json out;
    out["file"] = options.path;
    out["frames"] = clip->frame_count();
    out["fps"] = fps;
    out["periods"] = s.periods;
    out["boundaries"] = s.boundaries;
    out["energy"] = s.energy;
    out["pair_energies"] = s.pair_energies;
    out["nominal_period_frames"] = s.nominal_period_frames;
    out["min_length"] = s.min_length;
    out["max_length"] = s.max_length;
    out["resample_length"] = s.resample_length;
    out["distance"] = settings.distance == SegmentDistance::kLag ? "lag" : "resample";
    out["free_start"] = settings.free_start;
    out["lead_in_frames"] = s.lead_in_frames;
    out["tail_frames"] = s.tail_frames;
    out["pins"] = options.pins;
    out["candidate_periods"] = s.candidate_periods_tried;
    out["candidate_mean_energies"] = s.candidate_mean_energies;
    out["spectrum"] = std::move(spectrum);
    out["seconds"] = seconds;
    std::cout << JsonText(out) << '\n';
    return kExitOk;
  }

  std::printf("%-22s%s\n", "file", options.path.c_str());
  std::printf("%-22s%d at %.3f fps (%.2f s)\n", "frames", clip->frame_count(), fps,
              clip->duration_s());
  std::printf("%-22s%d\n", "periods", s.periods);
  std::printf("%-22s%.2f frames (%.3f s)\n", "nominal period", s.nominal_period_frames,
              s.nominal_period_frames / fps);
  std::printf("%-22s%d to %d frames\n", "allowed lengths", s.min_length, s.max_length);
  if (s.lead_in_frames > 0 || s.tail_frames > 0) {
    std::printf("%-22s%d frames (%.2f s) lead-in, %d frames (%.2f s) tail\n", "trimmed",
                s.lead_in_frames, s.lead_in_frames / fps, s.tail_frames, s.tail_frames / fps);
  }
  if (s.resample_length > 0) {
    std::printf("%-22sresample to %d samples\n", "distance", s.resample_length);
  } else {
    std::printf("%-22slag\n", "distance");
  }
  std::printf("%-22s%.6g (mean pair %.6g)\n", "energy", s.energy,
              s.periods > 1 ? s.energy / (s.periods - 1) : 0.0);
  std::string tried;
  for (size_t i = 0; i < s.candidate_periods_tried.size(); ++i) {
    char text[64];
    std::snprintf(text, sizeof text, "%s%d (%.4g)", i ? ", " : "", s.candidate_periods_tried[i],
                  s.candidate_mean_energies[i]);
    tried += text;
  }
  std::printf("%-22s%s\n", "candidates (mean E)", tried.c_str());
  if (!s.spectrum.amplitude.empty()) {
    std::printf("%-22sbin %d (%.2f cycles)", "spectral peak", s.spectrum.peak_bin,
                s.spectrum.refined_cycles);
    std::string alternatives;
    for (size_t i = 0; i < s.spectrum.alternatives.size() && i < 4; ++i) {
      const SpectralPeak& peak = s.spectrum.alternatives[i];
      char text[96];
      std::snprintf(
          text, sizeof text, "%s%d (%.2f s, %.3g)", i ? ", " : "", peak.bin,
          peak.period_frames / fps,
          peak.amplitude / s.spectrum.amplitude[static_cast<size_t>(s.spectrum.peak_bin)]);
      alternatives += text;
    }
    if (!alternatives.empty())
      std::printf("; other peaks (bin, period, relative amplitude): %s", alternatives.c_str());
    std::printf("\n");
  }
  std::printf("%-22s%.3f s\n", "time", seconds);
  std::printf("\n%7s %8s %8s %7s %9s %14s\n", "pattern", "begin", "end", "frames", "seconds",
              "E with next");
  for (int k = 0; k < s.periods; ++k) {
    const int begin = s.boundaries[static_cast<size_t>(k)],
              end = s.boundaries[static_cast<size_t>(k + 1)];
    char energy[32] = "-";
    if (k + 1 < s.periods)
      std::snprintf(energy, sizeof energy, "%.6g", s.pair_energies[static_cast<size_t>(k)]);
    std::printf("%7d %8d %8d %7d %9.3f %14s\n", k + 1, begin, end, end - begin, (end - begin) / fps,
                energy);
  }
  return kExitOk;
}

std::function<int()> SetupSegment(CLI::App& app) {
  auto options = std::make_shared<SegmentOptions>();
  app.add_option("file", options->path, "Motion file (BVH, FBX, DAE, glTF) or a .choros project")
      ->required();
  app.add_option("--take", options->take, "With a project: the take to segment (0 = the first)")
      ->check(CLI::NonNegativeNumber);
  options->settings = std::make_shared<SettingOptions>(app, kCliSegment);
  app.add_option("--pin", options->pins, "Frame that must be a period boundary (repeatable)");
  app.add_flag("--json", options->json, "Print JSON instead of a table");
  return [options, &app] { return RunSegment(*options, app); };
}

const bool kRegistered = RegisterCommand(
    {"segment", "Split a periodic dance into its motion patterns (optimal temporal segmentation)",
     SetupSegment});

}  // namespace
}  // namespace choros::cli
