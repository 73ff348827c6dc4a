#include "core/project/pipeline.h"

#include <memory>

#include "core/io/clip_io.h"
#include "core/project/staged_pipeline.h"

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
  // The takes stay in one vector that synthesis reads in place; the pipeline sees each through an
  // aliasing pointer into it.
  auto all = std::make_shared<std::vector<Clip>>(std::move(takes));
  ProjectRun run;
  {
    PipelineInput input;
    input.take_vector = all;
    for (size_t t = 0; t < all->size(); ++t) {
      input.takes.emplace_back(all, &(*all)[t]);
      input.take_labels.push_back(project.takes[t].path);
      const TakeEdits& edits = project.takes[t].edits;
      input.boundary_overrides.push_back(edits.manual_boundaries.value_or(std::vector<int>{}));
      input.pinned_boundaries.push_back(edits.pinned_boundaries);
    }
    input.segment_overridden_takes = false;
    input.settings.segmentation = project.segmentation;
    input.settings.synthesis = project.synthesis;
    input.settings.music = project.music;
    Result<PipelineResult> result = RunPipelineKeepingDance(input, task.Sub(0.1, 1.0), run.dance);
    if (!result) return result.error();
    run.boundaries = std::move(result->boundaries);
    for (size_t t = 0; t < result->segmentations.size(); ++t) {
      Segmentation& segmentation = result->segmentations[t];
      if (segmentation.boundaries.empty()) {
        run.segmentations.emplace_back();
      } else {
        run.segmentations.emplace_back(std::move(segmentation));
      }
    }
    if (result->music_analysis) run.tempo = result->music_analysis->tempo;
    run.beat_plan = std::move(result->beat_plan);
  }  // the aliasing pointers are gone: the takes can leave the vector
  run.takes = std::move(*all);
  return run;
}

}  // namespace choros
