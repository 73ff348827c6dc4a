// A project through the staged pipeline (staged_pipeline.h) as one pure function: load the takes,
// segment each (its manual boundaries, or the optimiser with its pins), optionally track the music
// and plan the beat grid, then synthesise the dance. The CLI and the editor's export call
// RunProject, and the editor's recompute runs the same stages, so the same project gives the same
// bytes from either. The helpers below are the stages' music steps.
#pragma once

#include <optional>
#include <vector>

#include "core/analysis/segmentation.h"
#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"
#include "core/project/project.h"
#include "core/synthesis/beat_sync.h"
#include "core/synthesis/synthesize.h"
#include "core/tempo/tempo.h"

namespace choros {

struct ProjectRun {
  std::vector<Clip> takes;
  // Per take: the optimiser's result, or nullopt when the take has manual boundaries.
  std::vector<std::optional<Segmentation>> segmentations;
  std::vector<std::vector<int>> boundaries;  // per take, p + 1 frames
  std::optional<tempo::TempoAnalysis> tempo;
  std::optional<BeatSyncPlan> beat_plan;
  Dance dance;
};

// Loads every take of the project (errors name the take's file).
Result<std::vector<Clip>> LoadProjectTakes(const Project& project, const TaskContext& task = {});

// Synthesis settings with the beat plan applied (target lengths and output length), for callers
// that already hold takes and boundaries.
Result<SynthesisSettings> ApplyBeatPlan(const SynthesisSettings& settings,
                                        const BeatSyncPlan& plan);

// The tempo settings AnalyzeMusic tracks `music`'s file with (its manual BPM and tempo factor).
tempo::TempoSettings MusicTempoSettings(const MusicSettings& music);

// The tempo analysis the beat plan stage uses for `music` (its file tracked with its manual BPM and
// tempo factor, or a constant tempo lasting `length_s` when it has no file).
Result<tempo::TempoAnalysis> AnalyzeMusic(const MusicSettings& music,
                                          std::optional<double> length_s,
                                          const TaskContext& task = {});

// The beat grid for the given pattern boundaries from an analysis of `music` (AnalyzeMusic), so a
// caller holding the analysis (the editor's cache) plans exactly what RunProject plans.
Result<BeatSyncPlan> PlanBeatGrid(const MusicSettings& music, const tempo::TempoAnalysis& analysis,
                                  const std::vector<std::vector<int>>& boundaries,
                                  double frame_rate_hz, std::optional<double> length_s);

// Every stage. Progress: loading 0-10%, segmentation 10-60%, music 60-70% and synthesis 70-100%
// (synthesis 60-100% without music to sync to).
// `synthesis.output_frames` = 0 means: as long as the music when there is music, else as long as
// all takes together. Takes must share one skeleton (the error names the first difference).
Result<ProjectRun> RunProject(const Project& project, const TaskContext& task = {});
// The same with the takes already loaded (one per project take, in order); progress starts at 10%.
// Takes with manual boundaries are not segmented (ProjectRun::segmentations holds nullopt).
Result<ProjectRun> RunProjectWithTakes(const Project& project, std::vector<Clip> takes,
                                       const TaskContext& task = {});

}  // namespace choros
