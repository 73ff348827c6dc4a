// choros-cli synth IN... -o OUT: segments the takes, builds the motion graph, walks it and writes a
// new seamless dance of any length, plus an optional JSON report (patterns, graph, walk, seams,
// metrics). Options live in one struct and the work in SynthesizeDance, so new stages (beat sync)
// add a field, an option line and a settings line.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/segmentation.h"
#include "core/base/file_util.h"
#include "core/cli/command.h"
#include "core/io/clip_io.h"
#include "core/synthesis/beat_sync.h"
#include "core/synthesis/synthesize.h"
#include "core/tempo/tempo.h"

namespace choros::cli {
namespace {

struct SynthOptions {
  std::vector<std::string> inputs;
  std::string output;
  std::optional<int> frames;      // exact output length; default: the inputs' total length
  std::optional<double> seconds;  // or a duration, rounded to whole frames
  std::uint64_t seed = 1;
  std::optional<int> start;
  std::optional<int> end;
  int degree = 10;
  int min_out_degree = 1;
  bool heading_invariant = false;
  double cutoff_root_hz = 3.0;
  double cutoff_joints_hz = 6.0;
  bool no_filter = false;
  bool in_place = false;
  bool random_ties = false;
  int up_axis = 1;
  std::vector<int> exclude;
  std::string report;
  // Segmentation overrides.
  std::optional<int> periods;
  std::optional<double> period_s;
  double tolerance = 0.2;
  bool free_start = false;
  // Beat sync (ALGORITHM.md section 8): follow a music file's beats or a constant --bpm.
  std::string music;
  std::optional<double> bpm;
  int beats_per_pattern = 0;  // 0 = automatic
  bool beat_locked = false;
  std::optional<double> downbeat_s;
};

// Mean source pattern length in frames over every take's segmentation.
double MeanPatternFrames(const std::vector<std::vector<int>>& boundaries) {
  double total = 0.0;
  int count = 0;
  for (const std::vector<int>& take : boundaries) {
    for (size_t k = 1; k < take.size(); ++k) {
      total += take[k] - take[k - 1];
      ++count;
    }
  }
  return count > 0 ? total / count : 0.0;
}

// Fills settings.output_frames / target_frames from the music (or --bpm); returns the report part.
Result<nlohmann::json> PlanMusic(const SynthOptions& options, double frame_rate_hz,
                                 double mean_pattern_frames, bool length_given,
                                 SynthesisSettings& settings) {
  MusicTiming music;
  if (!options.music.empty()) {
    tempo::TempoSettings tempo_settings;
    if (options.bpm) tempo_settings.manual_bpm = *options.bpm;
    Result<tempo::TempoAnalysis> analysis = tempo::AnalyzeTempoFile(options.music, tempo_settings);
    if (!analysis.ok()) return analysis.error();
    music.bpm = analysis->bpm;
    music.beat_times_s = analysis->beat_times_s;
    music.duration_s = analysis->duration_s;
  } else {
    music.bpm = *options.bpm;
    music.duration_s = settings.output_frames / frame_rate_hz;
  }
  BeatSyncSettings sync;
  sync.beats_per_pattern = options.beats_per_pattern;
  sync.beat_locked = options.beat_locked;
  if (options.downbeat_s) sync.downbeat_s = *options.downbeat_s;
  if (length_given || options.music.empty()) sync.length_s = settings.output_frames / frame_rate_hz;
  Result<BeatSyncPlan> plan = PlanBeatSync(music, mean_pattern_frames, frame_rate_hz, sync);
  if (!plan.ok()) return plan.error();
  settings.output_frames = plan->output_frames;
  settings.target_frames = plan->entry_frames;
  nlohmann::json report;
  report["music"] = options.music.empty() ? nlohmann::json(nullptr) : nlohmann::json(options.music);
  report["bpm"] = music.bpm;
  report["beats"] = music.beat_times_s;
  report["beats_per_pattern"] = plan->beats_per_pattern;
  report["beat_locked"] = options.beat_locked;
  report["pattern_period_frames"] = plan->pattern_period_frames;
  report["stretch"] = plan->stretch;
  report["lead_in_frames"] = plan->lead_in_frames;
  report["entry_start_frames"] = plan->entry_start_frames;
  report["entry_frames"] = plan->entry_frames;
  return report;
}

nlohmann::json DanceReport(const Dance& dance) {
  nlohmann::json report;
  nlohmann::json& patterns = report["patterns"] = nlohmann::json::array();
  for (const Pattern& p : dance.patterns.patterns) {
    patterns.push_back(
        {{"id", p.id}, {"take", p.take}, {"begin", p.frames.begin}, {"end", p.frames.end}});
  }
  nlohmann::json& graph = report["graph"];
  graph["nodes"] = dance.graph.node_count;
  graph["edges"] = nlohmann::json::array();
  for (const GraphEdge& e : dance.graph.edges) {
    const char* origin = e.origin == EdgeOrigin::kUser      ? "user"
                         : e.origin == EdgeOrigin::kRelaxed ? "relaxed"
                                                            : "automatic";
    graph["edges"].push_back(
        {{"from", e.from}, {"to", e.to}, {"cost", e.cost}, {"origin", origin}});
  }
  graph["strongly_connected"] = dance.graph.strongly_connected;
  graph["relaxed_edges"] = nlohmann::json::array();
  for (const EdgeRef& e : dance.graph.relaxed_edges) {
    graph["relaxed_edges"].push_back({{"from", e.from}, {"to", e.to}});
  }
  std::vector<int> excluded;
  for (int u = 0; u < dance.graph.node_count; ++u) {
    if (dance.graph.excluded[u]) excluded.push_back(u);
  }
  graph["excluded"] = excluded;
  report["walk"] = dance.walk.patterns;
  report["seams"] = dance.seams;
  report["frames"] = dance.clip.frame_count();
  report["fps"] = dance.clip.frame_rate_hz;
  report["metrics"] = {{"coverage", dance.metrics.coverage},
                       {"novelty", dance.metrics.novelty},
                       {"seam_smoothness", dance.metrics.seam_smoothness},
                       {"filter_rms_deg", dance.metrics.filter_rms_deg}};
  return report;
}

int RunSynth(const SynthOptions& options) {
  ConsoleProgress progress("synth");
  const TaskContext task = progress.context();
  std::vector<Clip> takes;
  for (size_t i = 0; i < options.inputs.size(); ++i) {
    LoadOptions load;
    load.task = task.Sub(0.1 * i / options.inputs.size(), 0.1 * (i + 1) / options.inputs.size());
    Result<Clip> clip = LoadClip(options.inputs[i], load);
    if (!clip.ok()) return ReportError(clip.error());
    takes.push_back(std::move(clip).value());
  }
  SegmentationSettings segmentation;
  segmentation.periods = options.periods;
  segmentation.period_s = options.period_s;
  segmentation.tolerance = options.tolerance;
  segmentation.free_start = options.free_start;
  std::vector<std::vector<int>> boundaries;
  long long total_frames = 0;
  for (size_t i = 0; i < takes.size(); ++i) {
    if (i > 0) {
      if (Status s = CompareSkeletons(takes[0].skeleton, takes[i].skeleton); !s.ok()) {
        return ReportError(MakeError(options.inputs[i] + " has another skeleton than " +
                                     options.inputs[0] + ": " + s.error().message));
      }
    }
    Result<Segmentation> segments =
        SegmentClip(takes[i], segmentation,
                    task.Sub(0.1 + 0.4 * i / takes.size(), 0.1 + 0.4 * (i + 1) / takes.size()));
    if (!segments.ok()) {
      return ReportError(MakeError(options.inputs[i] + ": " + segments.error().message));
    }
    boundaries.push_back(segments->boundaries);
    total_frames += takes[i].frame_count();
  }
  SynthesisSettings settings;
  if (options.frames) {
    settings.output_frames = *options.frames;
  } else if (options.seconds) {
    settings.output_frames =
        static_cast<int>(std::lround(*options.seconds * takes[0].frame_rate_hz));
    if (settings.output_frames < 1)
      return ReportError(MakeError("--seconds gives no frame at this frame rate"));
  } else {
    settings.output_frames = static_cast<int>(total_frames);
  }
  nlohmann::json beat_sync;
  if (!options.music.empty() || options.bpm) {
    Result<nlohmann::json> planned =
        PlanMusic(options, takes[0].frame_rate_hz, MeanPatternFrames(boundaries),
                  options.frames.has_value() || options.seconds.has_value(), settings);
    if (!planned.ok()) return ReportError(planned.error());
    beat_sync = std::move(planned).value();
  }
  settings.graph.max_degree = options.degree;
  settings.graph.min_out_degree = options.min_out_degree;
  settings.graph.heading_invariant = options.heading_invariant;
  settings.graph.up_axis = options.up_axis;
  settings.edits.excluded_patterns = options.exclude;
  settings.walk.start_pattern = options.start;
  settings.walk.end_pattern = options.end;
  settings.walk.seed = options.seed;
  settings.walk.tie_break = options.random_ties ? TieBreak::kSeededRandom : TieBreak::kCheapest;
  settings.assembly.in_place = options.in_place;
  settings.stitch.root_orientation_cutoff_hz = options.cutoff_root_hz;
  settings.stitch.root_translation_cutoff_hz = options.cutoff_root_hz;
  settings.stitch.joint_cutoff_hz = options.cutoff_joints_hz;
  settings.stitch.enabled = !options.no_filter;
  Result<Dance> dance = SynthesizeDance(takes, boundaries, settings, task.Sub(0.5, 0.9));
  if (!dance.ok()) return ReportError(dance.error());
  if (Status s = SaveClip(options.output, dance->clip); !s.ok()) return ReportError(s.error());
  if (!options.report.empty()) {
    nlohmann::json report = DanceReport(*dance);
    report["beat_sync"] = beat_sync;
    if (Status s = WriteFileAtomically(options.report, report.dump(2) + "\n"); !s.ok()) {
      return ReportError(s.error());
    }
  }
  progress.Finish();
  const DanceMetrics& m = dance->metrics;
  std::printf("wrote %s (%d frames, %.3f s) from %d patterns in %zu takes\n",
              options.output.c_str(), dance->clip.frame_count(), dance->clip.duration_s(),
              dance->patterns.size(), takes.size());
  std::printf("graph: %zu edges%s, %zu relaxed\n", dance->graph.edges.size(),
              dance->graph.strongly_connected ? ", strongly connected" : ", NOT strongly connected",
              dance->graph.relaxed_edges.size());
  std::printf(
      "walk: %zu patterns, coverage %.3f, novelty %.3f, seam smoothness %.3f, filter RMS %.3f "
      "deg\n",
      dance->walk.patterns.size(), m.coverage, m.novelty, m.seam_smoothness, m.filter_rms_deg);
  return kExitOk;
}

std::function<int()> SetupSynth(CLI::App& app) {
  auto o = std::make_shared<SynthOptions>();
  app.add_option("inputs", o->inputs, "Motion takes of one periodic dance (same skeleton)")
      ->required();
  app.add_option("-o,--output", o->output, "Dance to write; its extension picks the format")
      ->required();
  auto* frames = app.add_option("--frames", o->frames,
                                "Exact output length in frames (default: the "
                                "inputs' total length)")
                     ->check(CLI::PositiveNumber);
  app.add_option("--seconds", o->seconds, "Output length in seconds")
      ->check(CLI::PositiveNumber)
      ->excludes(frames);
  app.add_option("--seed", o->seed, "Seed of the start pattern and random tie-breaks")
      ->capture_default_str();
  app.add_option("--start", o->start, "Pattern id the dance starts with (see --report)");
  app.add_option("--end", o->end, "Pattern id the dance ends with");
  app.add_option("--degree", o->degree, "Maximum in/out degree D of the motion graph")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--min-out-degree", o->min_out_degree,
                 "Every pattern gets at least this many successors")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_flag("--heading-invariant", o->heading_invariant,
               "Ignore the root yaw when comparing poses");
  app.add_option("--cutoff-root", o->cutoff_root_hz,
                 "Low-pass cutoff of the root rotation and translation (Hz)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--cutoff-joints", o->cutoff_joints_hz, "Low-pass cutoff of the other joints (Hz)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--no-filter", o->no_filter, "Skip the stitching low-pass (for comparisons)");
  app.add_flag("--in-place", o->in_place, "Keep the root's horizontal position fixed");
  app.add_flag("--random-ties", o->random_ties,
               "Break walk ties with the seed instead of the cheapest edge");
  app.add_option("--up-axis", o->up_axis, "Vertical axis: 0 X, 1 Y, 2 Z")
      ->check(CLI::Range(0, 2))
      ->capture_default_str();
  app.add_option("--exclude", o->exclude, "Pattern ids to leave out of the dance");
  app.add_option("--music", o->music,
                 "Dance to this music: seams on its beats (wav, flac, ogg, mp3)");
  app.add_option("--bpm", o->bpm, "Tempo to dance to (BPM): with --music it replaces the estimate")
      ->check(CLI::PositiveNumber);
  app.add_option("--beats-per-pattern", o->beats_per_pattern,
                 "Beats per pattern (default: automatic from 1,2,3,4,6,8,12,16)")
      ->check(CLI::Range(1, 64));
  app.add_flag("--beat-locked", o->beat_locked,
               "Start each pattern on a tracked beat (default: constant tempo grid)");
  app.add_option("--downbeat", o->downbeat_s, "Time of a pattern start in the music (seconds)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--report", o->report, "Write patterns, graph, walk, seams and metrics as JSON");
  app.add_option("--periods", o->periods, "Segmentation: number of periods p per take")
      ->check(CLI::Range(2, 100000));
  app.add_option("--period", o->period_s, "Segmentation: period length in seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--tolerance", o->tolerance,
                 "Segmentation: allowed relative deviation of a period")
      ->check(CLI::Range(0.01, 0.99))
      ->capture_default_str();
  app.add_flag("--free-start", o->free_start, "Segmentation: trim a lead-in and a tail");
  return [o] { return RunSynth(*o); };
}

const bool kRegistered = RegisterCommand(
    {"synth", "Synthesize a new seamless dance of any length from takes of a periodic dance",
     SetupSynth});

}  // namespace
}  // namespace choros::cli
