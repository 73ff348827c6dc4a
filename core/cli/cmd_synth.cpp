// choros-cli synth IN... -o OUT: segments the takes, builds the motion graph, walks it and writes a
// new seamless dance of any length, plus an optional JSON report (patterns, graph, walk, seams,
// metrics). The options become a Project (or override a .choros input) and the work is RunProject,
// the same pipeline the editor exports with, so both give the same bytes. New stages (beat sync)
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
#include "core/base/limits.h"
#include "core/cli/command.h"
#include "core/io/clip_io.h"
#include "core/project/pipeline.h"
#include "core/project/project.h"
#include "core/synthesis/beat_sync.h"
#include "core/synthesis/fidelity.h"
#include "core/synthesis/synthesize.h"
#include "core/tempo/tempo.h"

namespace choros::cli {
namespace {

// A number as the user would type it: 30, 29.97, 1e+300.
std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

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
  bool denoise = false;
  std::string transition = SeamTransitionName(StitchSettings{}.transition);
  double transition_s = StitchSettings{}.transition_s;
  bool no_foot_lock = false;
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
  double lead_in_speed = SegmentationSettings{}.lead_in_speed;
  double step_weight = SegmentationSettings{}.step_weight;
  // Beat sync (ALGORITHM.md section 8): follow a music file's beats or a constant --bpm.
  std::string music;
  std::optional<double> bpm;
  int beats_per_pattern = 0;  // 0 = automatic
  bool beat_locked = false;
  std::optional<double> downbeat_s;
};

// The beat-sync part of the report (null without music).
nlohmann::json BeatSyncReport(const ProjectRun& run, const Project& project) {
  if (!run.beat_plan || !run.tempo) return nullptr;
  const BeatSyncPlan& plan = *run.beat_plan;
  nlohmann::json report;
  report["music"] = project.music->path.empty() ? nlohmann::json(nullptr) : nlohmann::json(project.music->path);
  report["bpm"] = run.tempo->bpm;
  report["beats"] = run.tempo->beat_times_s;
  report["beats_per_pattern"] = plan.beats_per_pattern;
  report["beat_locked"] = project.music->beat_locked;
  report["pattern_period_frames"] = plan.pattern_period_frames;
  report["stretch"] = plan.stretch;
  report["lead_in_frames"] = plan.lead_in_frames;
  report["entry_start_frames"] = plan.entry_start_frames;
  report["entry_frames"] = plan.entry_frames;
  return report;
}

// A loop's length and its root displacement as the file carries it (null when not a loop): frame
// N, the first of the next repetition, is frame 0 turned by heading_deg about the vertical line
// through `pivot` and moved by `translation` (skeleton units, world axes).
nlohmann::json LoopReport(const Dance& dance, const WrittenDance& written, int asked_frames) {
  if (!dance.looped) return nullptr;
  const LoopDisplacement& d = written.loop;
  const auto vector = [](const Eigen::Vector3d& v) { return nlohmann::json{v.x(), v.y(), v.z()}; };
  return {{"frames", dance.walk.frames},
          {"asked_frames", asked_frames > 0 ? nlohmann::json(asked_frames) : nlohmann::json(nullptr)},
          {"root_joint", written.clip.skeleton.joints[static_cast<size_t>(d.root_joint)].name},
          {"pivot", vector(d.pivot)},
          {"translation", vector(d.translation)},
          {"heading_deg", d.heading_deg}};
}

// The dance's fidelity to the recording: dance figures and one entry per seam.
void AddFidelity(const FidelityReport& f, nlohmann::json& report) {
  nlohmann::json& metrics = report["metrics"];
  metrics["joints_moved_pct"] = f.joints_moved_pct;
  metrics["joints_moved_far_pct"] = f.joints_moved_far_pct;
  metrics["lean_change_deg"] = f.lean_change_deg;
  metrics["lean_change_p95_deg"] = f.lean_change_p95_deg;
  metrics["foot_sliding_ratio"] = f.foot_sliding_ratio;
  metrics["planted_ratio"] = f.planted_ratio;
  metrics["seam_speed_ratio"] = f.seam_speed_ratio;
  metrics["seam_acceleration_ratio"] = f.seam_acceleration_ratio;
  metrics["knee_speed_ratio"] = f.knee_speed_ratio;
  nlohmann::json& seams = report["seam_quality"] = nlohmann::json::array();
  for (const SeamQuality& q : f.seams) {
    seams.push_back({{"frame", q.frame},
                     {"cut", q.cut},
                     {"pose_jump_ratio", q.pose_jump_ratio},
                     {"peak_acceleration_ratio", q.peak_acceleration_ratio},
                     {"foot_sliding_ratio", q.foot_sliding_ratio},
                     {"rough", q.rough()}});
  }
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
  // Where each walk entry's frames come from: the pattern, its cut moved by the cut search.
  nlohmann::json& entries = report["entries"] = nlohmann::json::array();
  for (const SourceSpan& e : dance.entries) {
    entries.push_back({{"pattern", e.pattern},
                       {"take", e.take},
                       {"begin", e.source.begin},
                       {"end", e.source.end},
                       {"output_begin", e.output_begin},
                       {"output_frames", e.output_frames}});
  }
  report["seams"] = dance.seams;
  // Foot contacts of the dance (from the source frames it copies) as [begin, end) runs per foot.
  nlohmann::json& contacts = report["contacts"];
  for (int foot = 0; foot < 2; ++foot) {
    nlohmann::json runs = nlohmann::json::array();
    const std::vector<std::uint8_t>& planted = dance.contacts[static_cast<size_t>(foot)];
    for (size_t f = 0; f < planted.size();) {
      if (!planted[f]) {
        ++f;
        continue;
      }
      size_t end = f;
      while (end < planted.size() && planted[end]) ++end;
      runs.push_back({f, end});
      f = end;
    }
    contacts[foot == 0 ? "left" : "right"] = std::move(runs);
  }
  report["frames"] = dance.clip.frame_count();
  report["fps"] = dance.clip.frame_rate_hz;
  report["metrics"] = {{"coverage", dance.metrics.coverage},
                       {"novelty", dance.metrics.novelty},
                       {"seam_smoothness", dance.metrics.seam_smoothness},
                       {"filter_rms_deg", dance.metrics.filter_rms_deg}};
  return report;
}

// The project the command runs: a .choros input, or the takes given. With a project, only the
// options given explicitly on the command line override its settings.
Result<Project> ProjectFromOptions(const SynthOptions& o, const CLI::App& app) {
  Project project;
  bool from_project = false;
  for (const std::string& input : o.inputs) {
    if (!IsProjectPath(input)) continue;
    if (o.inputs.size() != 1) return MakeError(input + ": a project must be the only input");
    Result<Project> loaded = LoadProject(input);
    if (!loaded.ok()) return loaded.error();
    project = std::move(loaded).value();
    from_project = true;
  }
  if (!from_project) {
    for (const std::string& input : o.inputs) {
      ProjectTake take;
      take.path = input;
      project.takes.push_back(take);
    }
  }
  const auto given = [&](const char* name) { return !from_project || app.count(name) > 0; };
  SegmentationSettings& seg = project.segmentation;
  if (given("--periods")) seg.periods = o.periods;
  if (given("--period")) seg.period_s = o.period_s;
  if (given("--tolerance")) seg.tolerance = o.tolerance;
  if (given("--free-start")) seg.free_start = o.free_start;
  if (given("--lead-in-speed")) seg.lead_in_speed = o.lead_in_speed;
  if (given("--step-weight")) seg.step_weight = o.step_weight;
  SynthesisSettings& syn = project.synthesis;
  if (o.frames) syn.output_frames = *o.frames;
  if (given("--degree")) syn.graph.max_degree = o.degree;
  if (given("--min-out-degree")) syn.graph.min_out_degree = o.min_out_degree;
  if (given("--heading-invariant")) syn.graph.heading_invariant = o.heading_invariant;
  if (given("--up-axis")) syn.graph.up_axis = o.up_axis;
  if (given("--exclude")) syn.edits.excluded_patterns = o.exclude;
  if (given("--start")) syn.walk.start_pattern = o.start;
  if (given("--end")) syn.walk.end_pattern = o.end;
  if (given("--seed")) syn.walk.seed = o.seed;
  if (given("--random-ties")) syn.walk.tie_break = o.random_ties ? TieBreak::kSeededRandom : TieBreak::kCheapest;
  if (given("--in-place")) syn.assembly.in_place = o.in_place;
  if (given("--cutoff-root")) {
    syn.stitch.root_orientation_cutoff_hz = o.cutoff_root_hz;
    syn.stitch.root_translation_cutoff_hz = o.cutoff_root_hz;
  }
  if (given("--cutoff-joints")) syn.stitch.joint_cutoff_hz = o.cutoff_joints_hz;
  if (given("--denoise")) syn.stitch.denoise = o.denoise;
  if (given("--no-filter") && o.no_filter) syn.stitch.denoise = false;
  if (given("--transition")) syn.stitch.transition = *ParseSeamTransition(o.transition);
  if (given("--transition-seconds")) syn.stitch.transition_s = o.transition_s;
  if (given("--no-foot-lock")) syn.stitch.foot_lock = !o.no_foot_lock;
  if (!o.music.empty() || o.bpm) {
    MusicSettings music = project.music.value_or(MusicSettings{});
    if (!o.music.empty()) music.path = o.music;
    if (o.bpm) music.bpm = o.bpm;
    if (o.beats_per_pattern > 0) music.beats_per_pattern = o.beats_per_pattern;
    if (o.beat_locked) music.beat_locked = true;
    if (o.downbeat_s) music.downbeat_s = *o.downbeat_s;
    music.beat_sync = true;  // asked for on the command line
    project.music = music;
  }
  return project;
}

int RunSynth(const SynthOptions& options, const CLI::App& app) {
  ConsoleProgress progress("synth");
  const TaskContext task = progress.context();
  Result<Project> project = ProjectFromOptions(options, app);
  if (!project.ok()) return ReportError(project.error());
  // Before any take is read: a length beyond the limits is refused at once, and every output must
  // be writable and none of the inputs.
  if (options.frames) {
    const std::string asked = "--frames " + std::to_string(*options.frames) + ": the dance";
    if (Status s = CheckClipSize(*options.frames, 1, asked); !s) return ReportError(s.error());
  }
  if (Status s = project->Validate(); !s) return ReportError(s.error());
  if (Status s = CheckSavable(options.output); !s) return ReportError(s.error());
  std::vector<std::string> inputs = options.inputs;  // the takes, or the .choros project
  for (const ProjectTake& take : project->takes) {
    for (std::string& file : LoadedFiles(take.path)) inputs.push_back(std::move(file));
  }
  if (project->music && !project->music->path.empty()) inputs.push_back(project->music->path);
  std::vector<OutputFile> outputs;
  for (const std::string& file : SavedFiles(options.output)) outputs.push_back({file, "dance"});
  if (!options.report.empty()) outputs.push_back({options.report, "report"});
  if (Status s = CheckOutputFiles(outputs, inputs); !s) return ReportError(s.error());
  Result<std::vector<Clip>> takes = LoadProjectTakes(*project, task.Sub(0.0, 0.1));
  if (!takes.ok()) return ReportError(takes.error());
  if (options.seconds) {
    // Rounded as a double and checked before it becomes an int (no wrap modulo 2^32).
    const double fps = takes->front().frame_rate_hz;
    const double frames = std::round(*options.seconds * fps);
    const std::string asked =
        "--seconds " + FormatNumber(*options.seconds) + " at " + FormatNumber(fps) + " fps";
    if (Status s = CheckClipSize(frames, takes->front().channel_count(), asked + ": the dance");
        !s) {
      return ReportError(s.error());
    }
    if (frames < 1) return ReportError(MakeError(asked + " gives no frame"));
    project->synthesis.output_frames = static_cast<int>(frames);
  }
  Result<ProjectRun> run = RunProjectWithTakes(*project, std::move(takes).value(), task);
  if (!run.ok()) return ReportError(run.error());
  const Dance& dance = run->dance;
  // The file carries the project's root motion arrangement (the figures below are the dance's).
  Result<WrittenDance> written = DanceAsWritten(dance, project->synthesis);
  if (!written.ok()) return ReportError(written.error());
  SaveOptions save;
  save.task = task;
  if (Status s = SaveClip(options.output, written->clip, save); !s.ok()) return ReportError(s.error());
  FidelitySettings fidelity_settings;
  fidelity_settings.up_axis = project->synthesis.graph.up_axis;
  const FidelityReport fidelity =
      MeasureFidelity(dance.patterns.takes, dance.entries, dance.clip, dance.seams, fidelity_settings);
  if (!options.report.empty()) {
    nlohmann::json report = DanceReport(dance);
    AddFidelity(fidelity, report);
    report["beat_sync"] = BeatSyncReport(*run, *project);
    report["root_motion"] = std::string(RootMotionName(project->synthesis.root_motion));
    report["loop"] = LoopReport(dance, *written, project->synthesis.output_frames);
    if (Status s = WriteFileAtomically(options.report, JsonText(report) + "\n", task); !s.ok()) {
      return ReportError(s.error());
    }
  }
  progress.Finish();
  const DanceMetrics& m = dance.metrics;
  std::printf("wrote %s (%d frames, %.3f s) from %d patterns in %zu takes\n", options.output.c_str(),
              dance.clip.frame_count(), dance.clip.duration_s(), dance.patterns.size(),
              run->takes.size());
  std::printf("graph: %zu edges%s, %zu relaxed\n", dance.graph.edges.size(),
              dance.graph.strongly_connected ? ", strongly connected" : ", NOT strongly connected",
              dance.graph.relaxed_edges.size());
  std::printf("walk: %zu patterns, coverage %.3f, novelty %.3f, seam smoothness %.3f, filter RMS %.3f deg\n",
              dance.walk.patterns.size(), m.coverage, m.novelty, m.seam_smoothness, m.filter_rms_deg);
  int rough = 0;
  for (const SeamQuality& q : fidelity.seams) rough += q.rough() ? 1 : 0;
  std::printf("against the recording: joints moved %.2f %% (median frame), lean change %.2f / %.2f deg, "
              "foot sliding %.2fx, planted %.2fx, seams %.2fx speed %.2fx acceleration, %d of %zu "
              "rougher than the recording\n",
              fidelity.joints_moved_pct, fidelity.lean_change_deg, fidelity.lean_change_p95_deg,
              fidelity.foot_sliding_ratio, fidelity.planted_ratio, fidelity.seam_speed_ratio,
              fidelity.seam_acceleration_ratio, rough, fidelity.seams.size());
  if (dance.looped) {
    const LoopDisplacement& d = written->loop;
    std::printf("loop: %lld frames of whole patterns%s; per loop the root moves (%.4g, %.4g, %.4g) "
                "and turns %.2f deg\n",
                dance.walk.frames,
                project->synthesis.output_frames > 0 &&
                        dance.walk.frames != project->synthesis.output_frames
                    ? (" (asked " + std::to_string(project->synthesis.output_frames) +
                       ": the nearest length a closed walk has)")
                          .c_str()
                    : "",
                d.translation.x(), d.translation.y(), d.translation.z(), d.heading_deg);
  }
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
                 "Denoising low-pass cutoff of the root rotation and translation (Hz)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--cutoff-joints", o->cutoff_joints_hz, "Denoising low-pass cutoff of the other joints (Hz)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--denoise", o->denoise,
               "Denoise noisy input: the paper's FFT low-pass over the whole dance, on rotations "
               "(cutoffs --cutoff-root, --cutoff-joints), followed by foot locking");
  app.add_flag("--no-filter", o->no_filter,
               "No denoising (the default; seam transitions and foot locking still apply)");
  app.add_option("--transition", o->transition,
                 "Seam transition: inertialize (on rotations, seam-local), raised-cosine (blend "
                 "only) or euler-lowpass (blend, then the low-pass per Euler channel; the old "
                 "default, for comparison)")
      ->check(CLI::IsMember({"inertialize", "raised-cosine", "euler-lowpass"}))
      ->capture_default_str();
  app.add_option("--transition-seconds", o->transition_s,
                 "Half width of a seam's transition in seconds")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  app.add_flag("--no-foot-lock", o->no_foot_lock,
               "Do not restore the source's foot contacts after stitching");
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
  app.add_option("--report", o->report,
                 "Write patterns, graph, walk, seams, metrics and seam quality as JSON");
  app.add_option("--periods", o->periods, "Segmentation: number of periods p per take")
      ->check(CLI::Range(2, 100000));
  app.add_option("--period", o->period_s, "Segmentation: period length in seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--tolerance", o->tolerance,
                 "Segmentation: allowed relative deviation of a period")
      ->check(CLI::Range(0.01, 0.99))
      ->capture_default_str();
  app.add_flag("--free-start", o->free_start, "Segmentation: the first and last period float within one period of the danced span");
  app.add_option("--lead-in-speed", o->lead_in_speed,
                 "Segmentation: opening and closing stretches slower than this fraction of the "
                 "median speed are lead-in and tail, never a period (0 = off)")
      ->check(CLI::Range(0.0, 0.99))
      ->capture_default_str();
  app.add_option("--step-weight", o->step_weight,
                 "Segmentation: step anchoring, the weight of the feet's state at period starts (0 = off; "
                 "about 0.15 with --free-start for loosely periodic step dances)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  return [o, &app] { return RunSynth(*o, app); };
}

const bool kRegistered = RegisterCommand(
    {"synth", "Synthesize a new seamless dance of any length from takes of a periodic dance",
     SetupSynth});

}  // namespace
}  // namespace choros::cli
