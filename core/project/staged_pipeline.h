// The one pipeline the CLI and the editor run: segmentation of every take, then (with music and
// beat sync on) the beat plan, then synthesis (graph, walk, assembly, stitching). A run starts at
// its first stale stage and takes the earlier stages' results from the previous run; caches keep
// the expensive parts between runs (segmentation_cache.h, music_analysis_cache.h). Pure C++ over
// the core stages, so the editor runs it on a worker thread and tests run it without a display.
// RunProject (pipeline.h) is this pipeline from the first stage with no previous results and no
// caches, so the editor's dance and the CLI's are the same bytes.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/segmentation.h"
#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"
#include "core/project/music_analysis_cache.h"
#include "core/project/settings.h"
#include "core/synthesis/beat_sync.h"
#include "core/synthesis/synthesize.h"

namespace choros {

class SegmentationCache;

// Stages in pipeline order. A change invalidates its stage and every later one.
enum class PipelineStage { kSegmentation = 0, kSynthesis = 1, kDone = 2 };

// English label of a stage for progress displays ("Segmenting", "Synthesising", "Done").
const char* PipelineStageLabel(PipelineStage stage);

struct PipelineResult {
  // Per take, parallel to PipelineInput::takes. Boundaries are what synthesis used (overrides
  // included). A take that was not segmented (PipelineInput::segment_overridden_takes false) has
  // an empty Segmentation (no boundaries).
  std::vector<std::vector<int>> boundaries;
  std::vector<Segmentation> segmentations;
  std::shared_ptr<const Dance> dance;  // null when synthesis was skipped
  // With beat sync: the tempo analysis the dance followed and the beat grid it was laid on.
  std::shared_ptr<const MusicAnalysis> music_analysis;
  std::optional<BeatSyncPlan> beat_plan;
  std::vector<std::string> notes;  // why a stage was skipped, for the status bar
  [[nodiscard]] bool has_dance() const;
  [[nodiscard]] const Clip* dance_clip() const;
  // Pattern id of a frame of the dance (-1 outside or without a dance).
  [[nodiscard]] int DancePatternAt(int frame) const;
  // Index of the segment of take `take` containing `frame` (-1 when unknown).
  [[nodiscard]] int TakeSegmentAt(int take, int frame) const;
  // Pattern id (graph node) of segment `segment` of take `take` (-1 when unknown).
  [[nodiscard]] int PatternIdOf(int take, int segment) const;
};

struct PipelineInput {
  // The takes, which must share one skeleton (the error names the first difference).
  std::vector<std::shared_ptr<const Clip>> takes;
  // Optional: the same takes as one vector (takes[t] pointing at (*take_vector)[t]), which
  // synthesis then reads in place instead of copying every take.
  std::shared_ptr<const std::vector<Clip>> take_vector;
  // Per take, how errors name it (its file); missing or empty: "take N" (1-based).
  std::vector<std::string> take_labels;
  // Per take: user-edited boundaries replacing the segmentation's (empty = use the segmentation).
  std::vector<std::vector<int>> boundary_overrides;
  // Whether a take with overrides is segmented all the same: the editor shows the optimiser's
  // curves beside the user's boundaries; the CLI skips the search (same dance either way).
  bool segment_overridden_takes = true;
  // Per take: frames the optimiser must make boundaries (replaces settings.segmentation's pins).
  std::vector<std::vector<int>> pinned_boundaries;
  // Per-take problems and pin-edit solvers kept between runs, so a pin edit re-solves in
  // milliseconds; null: every take is segmented from scratch (the same results). Not thread-safe:
  // one run at a time may use it.
  std::shared_ptr<SegmentationCache> segmentation_cache;
  PipelineSettings settings;
  PipelineStage first_stage = PipelineStage::kSegmentation;
  // Results of the stages before first_stage (without them the run starts at segmentation).
  std::shared_ptr<const PipelineResult> previous;
  // Analyses shared with other users of the music (the editor's loader): the beat stage takes the
  // music's analysis from it, or waits for the one being made, instead of analysing twice. Null:
  // the stage reuses previous's analysis of the same music or analyses the file itself.
  std::shared_ptr<MusicAnalysisCache> music_cache;
};

// Runs the stages from input.first_stage. Progress: segmentation 0-5/9, beat plan 5/9-6/9,
// synthesis the rest (from 0 when segmentation is reused). `synthesis.output_frames` = 0 means: as
// long as the music when there is music to sync to, else as long as all takes together. Returns
// CancelledError() when the task is cancelled.
Result<PipelineResult> RunPipeline(const PipelineInput& input, const TaskContext& task = {});

// The same run for a caller that keeps the dance by value (RunProject): the dance is moved into
// `dance` instead of being shared, and the result's dance stays null. Saves a copy of the dance and
// of the takes it holds.
Result<PipelineResult> RunPipelineKeepingDance(const PipelineInput& input, const TaskContext& task,
                                               Dance& dance);

}  // namespace choros
