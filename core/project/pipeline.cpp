#include "core/project/pipeline.h"

#include <numeric>

#include "core/base/limits.h"
#include "core/io/clip_io.h"

namespace choros {

Result<std::vector<Clip>> LoadProjectTakes(const Project& project, const TaskContext& task) {
  if (project.takes.empty()) return MakeError("the project has no takes");
  std::vector<Clip> takes;
  for (size_t i = 0; i < project.takes.size(); ++i) {
    if (task.Cancelled()) return CancelledError();
    LoadOptions options;
    options.animation = project.takes[i].animation;
    Result<Clip> clip = LoadClip(project.takes[i].path, options);
    if (!clip) return clip.error();
    takes.push_back(std::move(clip).value());
    task.Report(static_cast<double>(i + 1) / static_cast<double>(project.takes.size()));
  }
  return takes;
}

Result<std::optional<Segmentation>> SegmentTake(const Clip& take, const TakeEdits& edits,
                                                const SegmentationSettings& settings,
                                                const TaskContext& task) {
  if (edits.manual_boundaries) {
    const std::vector<int>& b = *edits.manual_boundaries;
    if (b.back() > take.frame_count()) {
      return MakeError("take '" + take.name + "': manual boundary " + std::to_string(b.back()) +
                       " is past the last frame (" + std::to_string(take.frame_count()) + ")");
    }
    return std::optional<Segmentation>();
  }
  SegmentationSettings with_pins = settings;
  with_pins.pinned_frames = edits.pinned_boundaries;
  Result<Segmentation> segmentation = SegmentClip(take, with_pins, task);
  if (!segmentation) {
    Error error = segmentation.error();
    if (!IsCancelledError(error) && !take.name.empty())
      error.message = "take '" + take.name + "': " + error.message;
    return error;
  }
  return std::optional<Segmentation>(std::move(segmentation).value());
}

Result<SynthesisSettings> ApplyBeatPlan(const SynthesisSettings& settings,
                                        const BeatSyncPlan& plan) {
  SynthesisSettings out = settings;
  out.output_frames = plan.output_frames;
  out.target_frames = plan.entry_frames;
  return out;
}

tempo::TempoSettings MusicTempoSettings(const MusicSettings& music) {
  tempo::TempoSettings settings;
  if (music.bpm) settings.manual_bpm = *music.bpm;
  settings.tempo_factor = music.tempo_factor;
  return settings;
}

Result<tempo::TempoAnalysis> AnalyzeMusic(const MusicSettings& music,
                                          std::optional<double> length_s, const TaskContext& task) {
  if (Status s = music.Validate(); !s) return s.error();
  if (music.path.empty()) {
    // A constant tempo without audio: the grid starts at time 0 and lasts as long as asked.
    if (!length_s) return MakeError("a tempo without music needs an output length");
    tempo::TempoAnalysis tempo_only;
    tempo_only.bpm = *music.bpm * music.tempo_factor;
    tempo_only.confidence = 1.0;
    tempo_only.duration_s = *length_s;
    return tempo_only;
  }
  return tempo::AnalyzeTempoFile(music.path, MusicTempoSettings(music), task);
}

Result<BeatSyncPlan> PlanBeatGrid(const MusicSettings& music, const tempo::TempoAnalysis& analysis,
                                  const std::vector<std::vector<int>>& boundaries,
                                  double frame_rate_hz, std::optional<double> length_s) {
  if (Status s = music.Validate(); !s) return s.error();
  double total_frames = 0.0;
  int patterns = 0;
  for (const std::vector<int>& b : boundaries) {
    if (b.size() < 2) continue;
    total_frames += b.back() - b.front();
    patterns += static_cast<int>(b.size()) - 1;
  }
  if (patterns == 0) return MakeError("no patterns to synchronise to the music");
  MusicTiming timing;
  timing.bpm = analysis.bpm;
  timing.beat_times_s = analysis.beat_times_s;
  timing.duration_s = analysis.duration_s;
  BeatSyncSettings sync;
  sync.beats_per_pattern = music.beats_per_pattern.value_or(0);
  sync.beat_locked = music.beat_locked;
  if (music.downbeat_s > 0.0) sync.downbeat_s = music.downbeat_s;
  if (length_s) sync.length_s = *length_s;
  return PlanBeatSync(timing, total_frames / patterns, frame_rate_hz, sync);
}

Result<std::pair<tempo::TempoAnalysis, BeatSyncPlan>> PlanMusic(
    const MusicSettings& music, const std::vector<std::vector<int>>& boundaries,
    double frame_rate_hz, std::optional<double> length_s, const TaskContext& task) {
  Result<tempo::TempoAnalysis> analysis = AnalyzeMusic(music, length_s, task);
  if (!analysis) return analysis.error();
  Result<BeatSyncPlan> plan = PlanBeatGrid(music, *analysis, boundaries, frame_rate_hz, length_s);
  if (!plan) return plan.error();
  return std::make_pair(std::move(analysis).value(), std::move(plan).value());
}

Result<ProjectRun> RunProject(const Project& project, const TaskContext& task) {
  if (Status s = project.Validate(); !s) return s.error();
  Result<std::vector<Clip>> takes = LoadProjectTakes(project, task.Sub(0.0, 0.1));
  if (!takes) return takes.error();
  return RunProjectWithTakes(project, std::move(takes).value(), task);
}

Result<ProjectRun> RunProjectWithTakes(const Project& project, std::vector<Clip> takes,
                                       const TaskContext& task) {
  if (Status s = project.Validate(); !s) return s.error();
  if (takes.empty()) return MakeError("the project has no takes");
  if (takes.size() != project.takes.size())
    return MakeError("one loaded clip is needed per project take");
  ProjectRun run;
  run.takes = std::move(takes);
  for (size_t t = 1; t < run.takes.size(); ++t) {
    if (Status s = CompareSkeletons(run.takes[0].skeleton, run.takes[t].skeleton); !s) {
      return MakeError(project.takes[t].path + " has another skeleton than " +
                       project.takes[0].path + ": " + s.error().message);
    }
  }

  // Before segmenting anything: the dance asked for must fit this skeleton.
  if (Status s = CheckClipSize(project.synthesis.output_frames, run.takes.front().channel_count(),
                               "the dance");
      !s) {
    return s.error();
  }
  const double per_take = 0.5 / static_cast<double>(run.takes.size());
  for (size_t t = 0; t < run.takes.size(); ++t) {
    const double begin = 0.1 + per_take * static_cast<double>(t);
    Result<std::optional<Segmentation>> segmentation =
        SegmentTake(run.takes[t], project.takes[t].edits, project.segmentation,
                    task.Sub(begin, begin + per_take));
    if (!segmentation) return segmentation.error();
    run.boundaries.push_back(*segmentation ? (*segmentation)->boundaries
                                           : *project.takes[t].edits.manual_boundaries);
    run.segmentations.push_back(std::move(segmentation).value());
  }

  SynthesisSettings settings = project.synthesis;
  const double fps = run.takes.front().frame_rate_hz;
  // Music that is only carried along (beat_sync off) leaves the dance alone.
  const bool sync = project.music && project.music->beat_sync;
  // The default length is the takes' total: summed wide, since many long takes pass an int.
  const auto total_frames = [&run]() -> Result<int> {
    double total = 0.0;
    for (const Clip& take : run.takes) total += take.frame_count();
    if (Status s = CheckClipSize(total, run.takes.front().channel_count(),
                                 "the dance (as long as the takes together)");
        !s) {
      return s.error();
    }
    return static_cast<int>(total);
  };
  if (sync && project.music->path.empty() && settings.output_frames == 0) {
    Result<int> total = total_frames();
    if (!total) return total.error();
    settings.output_frames = *total;
  }
  if (sync) {
    std::optional<double> length_s;
    if (settings.output_frames > 0) length_s = settings.output_frames / fps;
    auto planned = PlanMusic(*project.music, run.boundaries, fps, length_s, task.Sub(0.6, 0.7));
    if (!planned) return planned.error();
    run.tempo = std::move(planned->first);
    run.beat_plan = std::move(planned->second);
    Result<SynthesisSettings> synced = ApplyBeatPlan(settings, *run.beat_plan);
    if (!synced) return synced.error();
    settings = std::move(synced).value();
  } else if (settings.output_frames == 0) {
    Result<int> total = total_frames();
    if (!total) return total.error();
    settings.output_frames = *total;
  }
  Result<Dance> dance = SynthesizeDance(run.takes, run.boundaries, settings, task.Sub(0.7, 1.0));
  if (!dance) return dance.error();
  run.dance = std::move(dance).value();
  return run;
}

}  // namespace choros
