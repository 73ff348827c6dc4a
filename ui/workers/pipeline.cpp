#include "ui/workers/pipeline.h"

#include <algorithm>

#include "ui/workers/segmentation_cache.h"
#include "core/project/pipeline.h"

namespace choros::ui {

const char* PipelineStageLabel(PipelineStage stage) {
  switch (stage) {
    case PipelineStage::kSegmentation:
      return "Segmenting";
    case PipelineStage::kSynthesis:
      return "Synthesising";
    case PipelineStage::kDone:
      return "Done";
  }
  return "";
}

bool PipelineResult::has_dance() const { return dance_clip() != nullptr; }

const Clip* PipelineResult::dance_clip() const {
  if (dance) return &dance->clip;
  return nullptr;
}

int PipelineResult::DancePatternAt(int frame) const {
  if (!dance || frame < 0 || frame >= dance->clip.frame_count()) return -1;
  const auto& walk = dance->walk.patterns;
  // seams[i] is the first frame of walk entry i + 1.
  const auto it = std::upper_bound(dance->seams.begin(), dance->seams.end(), frame);
  const size_t entry = static_cast<size_t>(it - dance->seams.begin());
  return entry < walk.size() ? walk[entry] : -1;
}

int PipelineResult::TakeSegmentAt(int take, int frame) const {
  if (take < 0 || take >= static_cast<int>(boundaries.size())) return -1;
  const std::vector<int>& b = boundaries[static_cast<size_t>(take)];
  if (b.size() < 2 || frame < b.front() || frame >= b.back()) return -1;
  const auto it = std::upper_bound(b.begin(), b.end(), frame);
  return static_cast<int>(it - b.begin()) - 1;
}

int PipelineResult::PatternIdOf(int take, int segment) const {
  if (take < 0 || take >= static_cast<int>(boundaries.size()) || segment < 0) return -1;
  int id = 0;
  for (int t = 0; t < take; ++t) {
    id += std::max(0, static_cast<int>(boundaries[static_cast<size_t>(t)].size()) - 1);
  }
  const int segments = static_cast<int>(boundaries[static_cast<size_t>(take)].size()) - 1;
  return segment < segments ? id + segment : -1;
}

namespace {

Status RunSegmentation(const PipelineInput& input, const TaskContext& task, PipelineResult& out) {
  const size_t takes = input.takes.size();
  if (input.segmentation_cache) input.segmentation_cache->Retain(input.takes);  // frees gone takes
  out.segmentations.clear();
  out.boundaries.assign(takes, {});
  for (size_t t = 0; t < takes; ++t) {
    const TaskContext sub = task.Sub(static_cast<double>(t) / static_cast<double>(takes),
                                     static_cast<double>(t + 1) / static_cast<double>(takes));
    SegmentationSettings settings = input.settings.segmentation;
    if (t < input.pinned_boundaries.size()) settings.pinned_frames = input.pinned_boundaries[t];
    // The cache gives exactly SegmentClip's result, in milliseconds after a pin edit.
    Result<Segmentation> segmentation =
        input.segmentation_cache ? input.segmentation_cache->Segment(input.takes[t], settings, sub)
                                 : SegmentClip(*input.takes[t], settings, sub);
    if (!segmentation.ok()) return segmentation.error();
    out.boundaries[t] = segmentation->boundaries;
    out.segmentations.push_back(std::move(segmentation).value());
  }
  return Status::Ok();
}

// The beat plan stage, as RunProjectWithTakes runs it: `settings` gets the plan's entry lengths
// and output length. The analysis comes from the input, the previous result or the file.
Status RunBeatPlan(const PipelineInput& input, const TaskContext& task, double frame_rate_hz,
                   SynthesisSettings& settings, PipelineResult& out) {
  const MusicSettings& music = *input.settings.music;
  std::optional<double> length_s;
  if (settings.output_frames > 0) length_s = settings.output_frames / frame_rate_hz;
  std::shared_ptr<const MusicAnalysis> analysis;
  if (input.music_cache && !music.path.empty()) {
    Result<std::shared_ptr<const MusicAnalysis>> shared = input.music_cache->GetOrCompute(
        music, [&] { return AnalyzeMusic(music, length_s, task); }, task);
    if (!shared) return shared.error();
    analysis = std::move(shared).value();
  } else if (input.previous && input.previous->music_analysis &&
             input.previous->music_analysis->Matches(music) && !music.path.empty()) {
    analysis = input.previous->music_analysis;
  } else {
    Result<tempo::TempoAnalysis> tempo = AnalyzeMusic(music, length_s, task);
    if (!tempo) return tempo.error();
    analysis = MusicAnalysis::Of(music, std::move(tempo).value());
  }
  if (task.Cancelled()) return CancelledError();
  Result<BeatSyncPlan> plan =
      PlanBeatGrid(music, analysis->tempo, out.boundaries, frame_rate_hz, length_s);
  if (!plan) return MakeError("beat sync: " + plan.error().message);
  Result<SynthesisSettings> synced = ApplyBeatPlan(settings, *plan);
  if (!synced) return synced.error();
  settings = std::move(synced).value();
  out.music_analysis = std::move(analysis);
  out.beat_plan = std::move(plan).value();
  return Status::Ok();
}

Status RunSynthesis(const PipelineInput& input, const TaskContext& task, PipelineResult& out) {
  std::vector<Clip> takes;
  int total_frames = 0;
  for (const auto& take : input.takes) {
    takes.push_back(*take);
    total_frames += take->frame_count();
  }
  SynthesisSettings settings = input.settings.synthesis;
  TaskContext synthesis_task = task;
  const bool sync = input.settings.music && input.settings.music->beat_sync;
  if (sync) {
    // A constant tempo without a file lasts as long as the takes; with a file, as the music.
    if (input.settings.music->path.empty() && settings.output_frames <= 0) {
      settings.output_frames = total_frames;
    }
    const Status status =
        RunBeatPlan(input, task.Sub(0.0, 0.2), input.takes.front()->frame_rate_hz, settings, out);
    if (!status.ok()) return status;
    synthesis_task = task.Sub(0.2, 1.0);
  }
  if (!sync && settings.output_frames <= 0) settings.output_frames = total_frames;
  // The previous dance's analysis of the takes (contacts, accelerations); SynthesizeDance makes
  // a new one when the takes changed.
  std::shared_ptr<const SourceAnalysis> sources;
  if (input.previous != nullptr && input.previous->dance != nullptr) {
    sources = input.previous->dance->sources;
  }
  Result<Dance> dance = SynthesizeDance(takes, out.boundaries, settings, synthesis_task, sources);
  if (!dance.ok()) return dance.error();
  out.dance = std::make_shared<const Dance>(std::move(dance).value());
  return Status::Ok();
}

}  // namespace

Result<PipelineResult> RunPipeline(const PipelineInput& input, const TaskContext& task) {
  PipelineResult out;
  if (input.takes.empty()) return MakeError("nothing to compute: no take is loaded");
  const bool reuse = input.first_stage > PipelineStage::kSegmentation && input.previous != nullptr;
  if (reuse) {
    out.boundaries = input.previous->boundaries;
    out.segmentations = input.previous->segmentations;
  } else {
    const Status status = RunSegmentation(input, task.Sub(0.0, 0.6), out);
    if (!status.ok()) return status.error();
  }
  if (task.Cancelled()) return CancelledError();
  for (size_t t = 0; t < input.boundary_overrides.size() && t < out.boundaries.size(); ++t) {
    if (!input.boundary_overrides[t].empty()) out.boundaries[t] = input.boundary_overrides[t];
  }
  const bool have_boundaries = std::all_of(out.boundaries.begin(), out.boundaries.end(),
                                           [](const std::vector<int>& b) { return b.size() >= 2; });
  if (have_boundaries) {
    const Status status = RunSynthesis(input, task.Sub(reuse ? 0.0 : 0.6, 1.0), out);
    if (!status.ok()) return status.error();
  } else {
    out.notes.emplace_back("no segmentation: synthesis skipped");
  }
  task.Report(1.0);
  return out;
}

}  // namespace choros::ui
