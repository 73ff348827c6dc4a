// choros-cli synth IN... -o OUT: segments the takes, builds the motion graph, walks it and writes a
// new seamless dance of any length, plus an optional JSON report (patterns, graph, walk, seams,
// metrics). The options become a Project (or override a .choros input) and the work is RunProject,
// the same pipeline the editor exports with, so both give the same bytes. The settings' options
// come from the settings table (core/project/settings.h); only the inputs, outputs, the length,
// graph edits and the music file are declared here.
// With a character (--character, or the project's own with its joint map), the dance as written
// (its loop and root motion arrangement) is retargeted onto it and saved as `retarget` saves
// (character_output.h); the character and the map are checked before the synthesis runs. With
// --root-motion root-bone the dance is retargeted as the hips carry it and the character's own root
// bone then takes the travel and heading (character_root_motion.h).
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
#include "core/cli/character_output.h"
#include "core/cli/command.h"
#include "core/cli/setting_options.h"
#include "core/io/clip_io.h"
#include "core/project/pipeline.h"
#include "core/project/project.h"
#include "core/retarget/character_root_motion.h"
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
  // Spellings kept from before the settings table: one cutoff for the root's orientation and
  // translation, and "no denoising" (the default).
  std::optional<double> cutoff_root_hz;
  bool no_filter = false;
  std::vector<int> exclude;
  std::string report;
  std::string music;  // beat sync (ALGORITHM.md section 8): follow this music file's beats
  // The character to write the dance on (character_output.h); a project's own by default.
  std::string character;
  std::string map;            // its joint map (JSON), instead of the project's or the automatic one
  std::string write_map;      // the joint map used, written as JSON
  bool no_character = false;  // on the recorded skeleton even when the project has a character
  bool drop_clips = false;    // the character's own animations left out of its .glb
  std::shared_ptr<SettingOptions> settings;  // every pipeline setting (settings table)
};

// The beat-sync part of the report (null without music).
nlohmann::json BeatSyncReport(const ProjectRun& run, const Project& project) {
  if (!run.beat_plan || !run.tempo) return nullptr;
  const BeatSyncPlan& plan = *run.beat_plan;
  nlohmann::json report;
  report["music"] =
      project.music->path.empty() ? nlohmann::json(nullptr) : nlohmann::json(project.music->path);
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
  return {
      {"frames", dance.walk.frames},
      {"asked_frames", asked_frames > 0 ? nlohmann::json(asked_frames) : nlohmann::json(nullptr)},
      // Why the loop lasts `frames` (walk.h, LoopLengthChoice); null beyond the searched horizon.
      {"length_reason", dance.walk.loop_choice.lengths_tried > 0
                            ? nlohmann::json(dance.walk.loop_choice.Reason(dance.walk.frames))
                            : nlohmann::json(nullptr)},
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
  SynthesisSettings& syn = project.synthesis;
  if (o.cutoff_root_hz) {
    syn.stitch.root_orientation_cutoff_hz = *o.cutoff_root_hz;
    syn.stitch.root_translation_cutoff_hz = *o.cutoff_root_hz;
  }
  o.settings->Apply(project);  // the flags given; the rest keeps the project's or the defaults
  if (o.frames) syn.output_frames = *o.frames;
  if (app.count("--exclude") > 0 || !from_project) syn.edits.excluded_patterns = o.exclude;
  if (o.no_filter) syn.stitch.denoise = false;
  bool music_given = !o.music.empty();
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (spec.access.music && o.settings->Given(spec.key)) music_given = true;
  }
  if (music_given) {
    if (!project.music) project.music.emplace();
    if (!o.music.empty()) project.music->path = o.music;
    project.music->beat_sync = true;  // asked for on the command line
  }
  return project;
}

// Where the dance goes: a character (--character, else the project's own) or, without one, the
// recorded skeleton. A project whose character file is missing is refused rather than written on
// the recorded skeleton: the file asked for (the character dancing) cannot be made, and a stick
// figure where the character was expected would only be noticed in the engine.
struct CharacterChoice {
  std::string path;  // empty: the recorded skeleton
  std::optional<JointMap> inline_map;
  std::string inline_map_file;
};
Result<CharacterChoice> ChooseCharacter(const SynthOptions& o, const Project& project) {
  CharacterChoice choice;
  if (o.no_character) return choice;
  if (!o.character.empty()) {
    choice.path = o.character;
  } else if (project.character) {
    const std::string& file = o.inputs.front();
    if (MissingCharacter(project)) {
      return MakeFileError(file, 0, 0,
                           "the character '" + project.character->path +
                               "' was not found; give --character to put the dance on another "
                               "character, or --no-character to write it on the recorded skeleton");
    }
    choice.path = project.character->path;
    choice.inline_map = project.character->joint_map;
    choice.inline_map_file = file;
  }
  if (choice.path.empty() && (!o.map.empty() || !o.write_map.empty())) {
    return MakeError(std::string(!o.map.empty() ? "--map" : "--write-map") +
                     " needs a character: give --character CHARACTER or a project with one");
  }
  return choice;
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
  Result<CharacterChoice> choice = ChooseCharacter(options, *project);
  if (!choice.ok()) return ReportError(choice.error());
  const bool on_character = !choice->path.empty();
  // Root motion on a root bone: the character's own (the dance is retargeted as the hips carry it).
  const bool root_bone = on_character && project->synthesis.root_motion == RootMotion::kRootBone;
  std::vector<std::string> inputs = options.inputs;  // the takes, or the .choros project
  for (std::string& file : ProjectInputFiles(*project)) inputs.push_back(std::move(file));
  if (on_character) inputs.push_back(choice->path);
  if (!options.map.empty()) inputs.push_back(options.map);
  std::vector<OutputFile> outputs;
  for (const std::string& file : SavedFiles(options.output)) outputs.push_back({file, "dance"});
  if (!options.report.empty()) outputs.push_back({options.report, "report"});
  if (!options.write_map.empty()) outputs.push_back({options.write_map, "joint map"});
  if (Status s = CheckOutputFiles(outputs, inputs); !s) return ReportError(s.error());
  // The character, its map and a trial retarget of the first take before the synthesis runs.
  std::optional<CharacterTarget> target;
  if (on_character) {
    Result<CharacterTarget> loaded =
        LoadCharacterTarget(choice->path, options.map, choice->inline_map, choice->inline_map_file);
    if (!loaded.ok()) return ReportError(loaded.error());
    target = std::move(loaded).value();
    if (root_bone) {
      if (Status s = CheckCharacterRootBone(target->character); !s) {
        Error error = s.error();
        error.message += " (--root-motion root-bone); use hips or in-place, or --no-character";
        return ReportError(error);
      }
    }
  }
  Result<std::vector<Clip>> takes = LoadProjectTakes(*project, task.Sub(0.0, 0.1));
  if (!takes.ok()) return ReportError(takes.error());
  std::optional<JointMap> map;
  if (target) {
    Result<JointMap> resolved =
        ResolveJointMap(*target, takes->front(), project->takes.front().path);
    if (!resolved.ok()) return ReportError(resolved.error());
    map = std::move(resolved).value();
  }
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
  // With a character, retargeting and its file take the last 15 % of the progress bar.
  constexpr double kSynthesisEnd = 0.85;
  Result<ProjectRun> run = RunProjectWithTakes(*project, std::move(takes).value(),
                                               target ? task.Sub(0.0, kSynthesisEnd) : task);
  if (!run.ok()) return ReportError(run.error());
  const Dance& dance = run->dance;
  // The file carries the project's root motion arrangement (the figures below are the dance's).
  Result<WrittenDance> written = DanceAsWritten(dance, project->synthesis);
  if (!written.ok()) return ReportError(written.error());
  std::optional<CharacterWrite> on;
  if (target) {
    if (!options.write_map.empty()) {
      if (Status s = WriteJointMap(options.write_map, *map); !s) return ReportError(s.error());
    }
    CharacterWriteOptions write_options;
    write_options.root_bone = root_bone;
    write_options.keep_clips = !options.drop_clips;
    Result<CharacterWrite> retargeted =
        RetargetAndSave(root_bone ? dance.clip : written->clip, *target, *map, options.output,
                        write_options, task.Sub(kSynthesisEnd, 1.0));
    if (!retargeted.ok()) return ReportError(retargeted.error());
    on = std::move(retargeted).value();
  } else {
    SaveOptions save;
    save.task = task;
    if (Status s = SaveClip(options.output, written->clip, save); !s.ok())
      return ReportError(s.error());
  }
  FidelitySettings fidelity_settings;
  fidelity_settings.up_axis = project->synthesis.graph.up_axis;
  const FidelityReport fidelity = MeasureFidelity(dance.patterns.takes, dance.entries, dance.clip,
                                                  dance.seams, fidelity_settings);
  if (!options.report.empty()) {
    nlohmann::json report = DanceReport(dance);
    AddFidelity(fidelity, report);
    report["beat_sync"] = BeatSyncReport(*run, *project);
    report["root_motion"] = std::string(RootMotionName(project->synthesis.root_motion));
    report["loop"] = LoopReport(dance, *written, project->synthesis.output_frames);
    if (on) {
      // What `retarget --json` gives for the written dance (a key only reports on a character
      // have).
      nlohmann::json retarget = RetargetJson(*map, *on);
      retarget["character"] = target->character.source_path;
      report["retarget"] = std::move(retarget);
    }
    if (Status s = WriteFileAtomically(options.report, JsonText(report) + "\n", task); !s.ok()) {
      return ReportError(s.error());
    }
  }
  progress.Finish();
  const DanceMetrics& m = dance.metrics;
  if (on) {
    PrintRetarget(*map, *on);
    std::printf("on %s (%d joints%s)\n", target->character.source_path.c_str(),
                on->result.clip.skeleton.animated_joint_count(), on->what.c_str());
  }
  std::printf("wrote %s (%d frames, %.3f s) from %d patterns in %zu takes\n",
              options.output.c_str(), dance.clip.frame_count(), dance.clip.duration_s(),
              dance.patterns.size(), run->takes.size());
  if (!options.write_map.empty()) std::printf("wrote %s\n", options.write_map.c_str());
  std::printf("graph: %zu edges%s, %zu relaxed\n", dance.graph.edges.size(),
              dance.graph.strongly_connected ? ", strongly connected" : ", NOT strongly connected",
              dance.graph.relaxed_edges.size());
  std::printf(
      "walk: %zu patterns, coverage %.3f, novelty %.3f, seam smoothness %.3f, filter RMS %.3f "
      "deg\n",
      dance.walk.patterns.size(), m.coverage, m.novelty, m.seam_smoothness, m.filter_rms_deg);
  int rough = 0;
  for (const SeamQuality& q : fidelity.seams) rough += q.rough() ? 1 : 0;
  std::printf(
      "against the recording: joints moved %.2f %% (median frame), lean change %.2f / %.2f deg, "
      "foot sliding %.2fx, planted %.2fx, seams %.2fx speed %.2fx acceleration, %d of %zu "
      "rougher than the recording\n",
      fidelity.joints_moved_pct, fidelity.lean_change_deg, fidelity.lean_change_p95_deg,
      fidelity.foot_sliding_ratio, fidelity.planted_ratio, fidelity.seam_speed_ratio,
      fidelity.seam_acceleration_ratio, rough, fidelity.seams.size());
  if (dance.looped) {
    const LoopDisplacement& d = written->loop;
    std::printf(
        "loop: %lld frames of whole patterns%s; per loop the root moves (%.4g, %.4g, %.4g) "
        "and turns %.2f deg\n",
        dance.walk.frames,
        project->synthesis.output_frames > 0 &&
                dance.walk.frames != project->synthesis.output_frames
            ? (" (asked " + std::to_string(project->synthesis.output_frames) + ": " +
               dance.walk.loop_choice.Reason(dance.walk.frames) + ")")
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
  o->settings = std::make_shared<SettingOptions>(app, kCliSynth);
  app.add_option("--cutoff-root", o->cutoff_root_hz,
                 "Denoising low-pass cutoff of the root rotation and translation together (Hz)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--no-filter", o->no_filter,
               "No denoising (the default; seam transitions and foot locking still apply)");
  app.add_option("--exclude", o->exclude, "Pattern ids to leave out of the dance");
  app.add_option("--music", o->music,
                 "Dance to this music: seams on its beats (wav, flac, ogg, mp3)");
  app.add_option("--report", o->report,
                 "Write patterns, graph, walk, seams, metrics and seam quality as JSON (with a "
                 "character, also the joint mapping and the retarget figures)");
  auto* character =
      app.add_option("--character", o->character,
                     "Write the dance on this character (a rigged .glb/.gltf/.fbx/.dae or a .bvh "
                     "skeleton; default: the project's character). As `retarget` writes: .glb of a "
                     "glTF/GLB, FBX or DAE character = its mesh, skin and textures dancing; .fbx "
                     "= its skeleton (with its mesh and skin when it has them); .bvh = its "
                     "skeleton. With --root-motion root-bone the character's own root bone "
                     "carries the travel");
  auto* map = app.add_option("--map", o->map,
                             "Joint map (JSON) onto the character instead of the project's or the "
                             "automatic one");
  auto* write_map = app.add_option("--write-map", o->write_map, "Write the joint map used (JSON)");
  auto* drop_clips =
      app.add_flag("--drop-clips", o->drop_clips,
                   "Leave the character's own animations out of its .glb (kept by default)");
  app.add_flag("--no-character", o->no_character,
               "Write the dance on the recorded skeleton even when the project has a character")
      ->excludes(character)
      ->excludes(map)
      ->excludes(write_map)
      ->excludes(drop_clips);
  return [o, &app] { return RunSynth(*o, app); };
}

const bool kRegistered = RegisterCommand(
    {"synth", "Synthesize a new seamless dance of any length from takes of a periodic dance",
     SetupSynth});

}  // namespace
}  // namespace choros::cli
