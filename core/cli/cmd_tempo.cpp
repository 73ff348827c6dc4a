// choros-cli tempo AUDIO [--json] [--bpm-min B] [--bpm-max B] [--bpm B | --double | --half]
// [--start S] [--duration S]: tempo, beat times and confidence of a piece of music.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/cli/command.h"
#include "core/tempo/tempo.h"

namespace choros::cli {
namespace {

struct TempoOptions {
  std::string path;
  bool json = false;
  tempo::TempoSettings settings;
  bool double_tempo = false;
  bool half_tempo = false;
};

int RunTempo(TempoOptions options) {
  if (options.double_tempo) options.settings.tempo_factor = 2.0;
  if (options.half_tempo) options.settings.tempo_factor = 0.5;
  ConsoleProgress progress("tempo");
  Result<tempo::TempoAnalysis> analysis =
      tempo::AnalyzeTempoFile(options.path, options.settings, progress.context());
  progress.Finish();
  if (!analysis.ok()) return ReportError(analysis.error());
  const tempo::TempoAnalysis& a = *analysis;
  if (options.json) {
    nlohmann::json out;
    out["file"] = options.path;
    out["bpm"] = a.bpm;
    out["estimated_bpm"] = a.estimated_bpm > 0.0 ? nlohmann::json(a.estimated_bpm) : nullptr;
    out["confidence"] = a.confidence;
    out["duration_s"] = a.duration_s;
    out["analysed_start_s"] = a.analysed_start_s;
    out["analysed_duration_s"] = a.analysed_duration_s;
    out["beats"] = a.beat_times_s;
    nlohmann::json alternatives = nlohmann::json::array();
    for (const tempo::TempoCandidate& c : a.alternatives) {
      alternatives.push_back({{"bpm", c.bpm}, {"score", c.score}});
    }
    out["alternatives"] = std::move(alternatives);
    std::cout << JsonText(out) << '\n';
    return kExitOk;
  }
  std::printf("%-14s%s\n", "file", options.path.c_str());
  std::printf("%-14s%.2f s (analysed %.2f-%.2f s)\n", "duration", a.duration_s, a.analysed_start_s,
              a.analysed_start_s + a.analysed_duration_s);
  std::printf("%-14s%.2f\n", "bpm", a.bpm);
  std::printf("%-14s%.2f\n", "confidence", a.confidence);
  std::string alternatives;
  for (const tempo::TempoCandidate& c : a.alternatives) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%s%.2f (%.2f)", alternatives.empty() ? "" : ", ", c.bpm,
                  c.score);
    alternatives += buffer;
  }
  std::printf("%-14s%s\n", "alternatives", alternatives.empty() ? "-" : alternatives.c_str());
  std::printf("%-14s%zu\n", "beats", a.beat_times_s.size());
  for (size_t i = 0; i < a.beat_times_s.size(); ++i) {
    std::printf("%s%.3f", i % 10 == 0 ? (i == 0 ? "  " : "\n  ") : " ", a.beat_times_s[i]);
  }
  if (!a.beat_times_s.empty()) std::printf("\n");
  return kExitOk;
}

std::function<int()> SetupTempo(CLI::App& app) {
  auto options = std::make_shared<TempoOptions>();
  tempo::TempoSettings& s = options->settings;
  app.add_option("audio", options->path, "Audio file (wav, flac, ogg, mp3)")->required();
  app.add_flag("--json", options->json, "Print JSON instead of text");
  app.add_option("--bpm-min", s.estimator.bpm_min, "Slowest tempo considered (BPM)")
      ->capture_default_str();
  app.add_option("--bpm-max", s.estimator.bpm_max, "Fastest tempo considered (BPM)")
      ->capture_default_str();
  CLI::Option* bpm =
      app.add_option("--bpm", s.manual_bpm, "Use this tempo (BPM) instead of estimating one");
  CLI::Option* twice =
      app.add_flag("--double", options->double_tempo, "Correct the estimate: twice as fast");
  CLI::Option* half =
      app.add_flag("--half", options->half_tempo, "Correct the estimate: half as fast");
  twice->excludes(half)->excludes(bpm);
  half->excludes(bpm);
  app.add_option("--start", s.excerpt.start_s, "Analyse from this time on (seconds)");
  app.add_option("--duration", s.excerpt.max_duration_s,
                 "Analyse at most this many seconds (0 = to the end)");
  return [options] { return RunTempo(*options); };
}

const bool kRegistered = RegisterCommand(
    {"tempo", "Estimate tempo (BPM), beat times and confidence of a music file", SetupTempo});

}  // namespace
}  // namespace choros::cli
