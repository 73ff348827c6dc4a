// The editor's recompute pipeline: segmentation of every take, then the beat plan (with music and
// beat sync on), then synthesis (graph, walk, assembly, stitching). Pure C++ over the core stages
// so it can run on a worker thread; the Qt side lives in pipeline_worker.h. Stages whose core
// module is not built are skipped with a note.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"

#include "core/analysis/segmentation.h"
#include "core/synthesis/synthesize.h"
#include <optional>

#include "core/project/project.h"
#include "core/synthesis/beat_sync.h"
#include "ui/workers/music_loader.h"

namespace choros::ui {

class SegmentationCache;

// Stages in pipeline order. A change invalidates its stage and every later one.
enum class PipelineStage { kSegmentation = 0, kSynthesis = 1, kDone = 2 };

const char* PipelineStageLabel(PipelineStage stage);

// The segmentation, synthesis and music settings (core/project/settings.h, one table).
using PipelineSettings = choros::PipelineSettings;

struct PipelineResult {
  // Per take, parallel to PipelineInput::takes. Boundaries are what synthesis used (user overrides
  // included); empty when segmentation is not available.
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
  std::vector<std::shared_ptr<const Clip>> takes;
  // Per take: user-edited boundaries replacing the segmentation's (empty = use the segmentation).
  std::vector<std::vector<int>> boundary_overrides;
  // Per take: frames the optimiser must make boundaries (replaces settings.segmentation's pins).
  std::vector<std::vector<int>> pinned_boundaries;
  // Per-take problems and pin-edit solvers kept between runs (segmentation_cache.h), so a pin edit
  // re-solves in milliseconds; null: every take is segmented from scratch (the same results).
  // Used only by the thread running the pipeline (PipelineWorker owns the editor's).
  std::shared_ptr<SegmentationCache> segmentation_cache;
  PipelineSettings settings;
  PipelineStage first_stage = PipelineStage::kSegmentation;
  // Results of the stages before first_stage (required when first_stage > kSegmentation).
  std::shared_ptr<const PipelineResult> previous;
  // Analyses shared with the MusicController (Document::music_cache): the beat stage takes the
  // music's analysis from it, or waits for the one being made, instead of analysing twice. Null:
  // the stage analyses the file itself (or reuses previous's).
  std::shared_ptr<MusicAnalysisCache> music_cache;
};

// Runs the stages from input.first_stage. Returns CancelledError() when the task is cancelled.
Result<PipelineResult> RunPipeline(const PipelineInput& input, const TaskContext& task);

}  // namespace choros::ui
