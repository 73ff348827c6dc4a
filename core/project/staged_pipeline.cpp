#include "core/project/staged_pipeline.h"

#include <algorithm>

#include "core/base/limits.h"
#include "core/project/pipeline.h"
#include "core/project/segmentation_cache.h"

namespace choros {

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

// Where the stages' progress ends when the run starts at segmentation.
constexpr double kSegmentationEnd = 5.0 / 9.0;
constexpr double kBeatPlanShare = 0.25;  // of what follows segmentation

std::string TakeLabel(const PipelineInput& input, size_t t) {
  if (t < input.take_labels.size() && !input.take_labels[t].empty()) return input.take_labels[t];
  return "take " + std::to_string(t + 1);
}

const std::vector<int>* OverrideOf(const PipelineInput& input, size_t t) {
  if (t >= input.boundary_overrides.size() || input.boundary_overrides[t].empty()) return nullptr;
  return &input.boundary_overrides[t];
}

// Checks that need no stage: one skeleton, and an asked-for dance that fits it.
Status CheckInput(const PipelineInput& input) {
  if (input.takes.empty()) return MakeError("nothing to compute: no take is loaded");
  for (const std::shared_ptr<const Clip>& take : input.takes) {
    if (take == nullptr) return MakeError("a take of the pipeline is missing (null)");
  }
  if (input.take_vector) {
    const std::vector<Clip>& all = *input.take_vector;
    bool same = all.size() == input.takes.size();
    for (size_t t = 0; same && t < all.size(); ++t) same = input.takes[t].get() == &all[t];
    if (!same) return MakeError("the pipeline's take vector does not hold its takes");
  }
  const Clip& first = *input.takes.front();
  for (size_t t = 1; t < input.takes.size(); ++t) {
    if (Status s = CompareSkeletons(first.skeleton, input.takes[t]->skeleton); !s) {
      return MakeError(TakeLabel(input, t) + " has another skeleton than " + TakeLabel(input, 0) +
                       ": " + s.error().message);
    }
  }
  return CheckClipSize(input.settings.synthesis.output_frames, first.channel_count(), "the dance");
}

Status RunSegmentation(const PipelineInput& input, const TaskContext& task, PipelineResult& out) {
  const size_t takes = input.takes.size();
  if (input.segmentation_cache) input.segmentation_cache->Retain(input.takes);  // frees gone takes
  out.segmentations.assign(takes, Segmentation{});
  out.boundaries.assign(takes, {});
  for (size_t t = 0; t < takes; ++t) {
    const Clip& take = *input.takes[t];
    const std::vector<int>* manual = OverrideOf(input, t);
    if (manual != nullptr && manual->back() > take.frame_count()) {
      return MakeError("take '" + take.name + "': manual boundary " +
                       std::to_string(manual->back()) + " is past the last frame (" +
                       std::to_string(take.frame_count()) + ")");
    }
    if (manual != nullptr && !input.segment_overridden_takes) {
      out.boundaries[t] = *manual;
      continue;
    }
    const TaskContext sub = task.Sub(static_cast<double>(t) / static_cast<double>(takes),
                                     static_cast<double>(t + 1) / static_cast<double>(takes));
    SegmentationSettings settings = input.settings.segmentation;
    if (t < input.pinned_boundaries.size()) settings.pinned_frames = input.pinned_boundaries[t];
    // The cache gives exactly SegmentClip's result, in milliseconds after a pin edit.
    Result<Segmentation> segmentation =
        input.segmentation_cache ? input.segmentation_cache->Segment(input.takes[t], settings, sub)
                                 : SegmentClip(take, settings, sub);
    if (!segmentation) {
      Error error = segmentation.error();
      if (!IsCancelledError(error) && !take.name.empty()) {
        error.message = "take '" + take.name + "': " + error.message;
      }
      return error;
    }
    out.boundaries[t] = manual != nullptr ? *manual : segmentation->boundaries;
    out.segmentations[t] = std::move(segmentation).value();
  }
  return Status::Ok();
}

// The music's analysis: from the shared cache, the previous run or the file.
Result<std::shared_ptr<const MusicAnalysis>> MusicAnalysisFor(const PipelineInput& input,
                                                              std::optional<double> length_s,
                                                              const TaskContext& task) {
  const MusicSettings& music = *input.settings.music;
  if (input.music_cache && !music.path.empty()) {
    return input.music_cache->GetOrCompute(
        music, [&] { return AnalyzeMusic(music, length_s, task); }, task);
  }
  if (input.previous && input.previous->music_analysis &&
      input.previous->music_analysis->Matches(music) && !music.path.empty()) {
    return input.previous->music_analysis;
  }
  Result<tempo::TempoAnalysis> tempo = AnalyzeMusic(music, length_s, task);
  if (!tempo) return tempo.error();
  return std::shared_ptr<const MusicAnalysis>(MusicAnalysis::Of(music, std::move(tempo).value()));
}

// The beat plan stage: `settings` gets the plan's entry lengths and output length.
Status RunBeatPlan(const PipelineInput& input, const TaskContext& task, double frame_rate_hz,
                   SynthesisSettings& settings, PipelineResult& out) {
  const MusicSettings& music = *input.settings.music;
  std::optional<double> length_s;
  if (settings.output_frames > 0) length_s = settings.output_frames / frame_rate_hz;
  Result<std::shared_ptr<const MusicAnalysis>> analysis = MusicAnalysisFor(input, length_s, task);
  if (!analysis) return analysis.error();
  if (task.Cancelled()) return CancelledError();
  Result<BeatSyncPlan> plan =
      PlanBeatGrid(music, (*analysis)->tempo, out.boundaries, frame_rate_hz, length_s);
  if (!plan) return plan.error();
  Result<SynthesisSettings> synced = ApplyBeatPlan(settings, *plan);
  if (!synced) return synced.error();
  settings = std::move(synced).value();
  out.music_analysis = std::move(analysis).value();
  out.beat_plan = std::move(plan).value();
  task.Report(1.0);
  return Status::Ok();
}

// The default output length: the takes' total, summed wide (many long takes pass an int).
Result<int> TotalFrames(const PipelineInput& input) {
  double total = 0.0;
  for (const std::shared_ptr<const Clip>& take : input.takes) total += take->frame_count();
  if (Status s = CheckClipSize(total, input.takes.front()->channel_count(),
                               "the dance (as long as the takes together)");
      !s) {
    return s.error();
  }
  return static_cast<int>(total);
}

Status RunSynthesis(const PipelineInput& input, double begin, const TaskContext& task,
                    PipelineResult& out, Dance* dance_out) {
  SynthesisSettings settings = input.settings.synthesis;
  // Music that is only carried along (beat_sync off) leaves the dance alone.
  const bool sync = input.settings.music && input.settings.music->beat_sync;
  double synthesis_begin = begin;
  if (sync) {
    // A constant tempo without a file lasts as long as the takes; with a file, as the music.
    if (input.settings.music->path.empty() && settings.output_frames == 0) {
      Result<int> total = TotalFrames(input);
      if (!total) return total.error();
      settings.output_frames = *total;
    }
    synthesis_begin = begin + (1.0 - begin) * kBeatPlanShare;
    if (Status s = RunBeatPlan(input, task.Sub(begin, synthesis_begin),
                               input.takes.front()->frame_rate_hz, settings, out);
        !s) {
      return s;
    }
  } else if (settings.output_frames == 0) {
    Result<int> total = TotalFrames(input);
    if (!total) return total.error();
    settings.output_frames = *total;
  }
  // The previous dance's analysis of the takes (contacts, accelerations); SynthesizeDance makes
  // a new one when the takes changed.
  std::shared_ptr<const SourceAnalysis> sources;
  if (input.previous != nullptr && input.previous->dance != nullptr) {
    sources = input.previous->dance->sources;
  }
  std::vector<Clip> copies;
  if (!input.take_vector) {
    copies.reserve(input.takes.size());
    for (const std::shared_ptr<const Clip>& take : input.takes) copies.push_back(*take);
  }
  const std::vector<Clip>& takes = input.take_vector ? *input.take_vector : copies;
  Result<Dance> dance = SynthesizeDance(takes, out.boundaries, settings,
                                        task.Sub(synthesis_begin, 1.0), std::move(sources));
  if (!dance) return dance.error();
  if (dance_out != nullptr) {
    *dance_out = std::move(dance).value();
  } else {
    out.dance = std::make_shared<const Dance>(std::move(dance).value());
  }
  return Status::Ok();
}

Result<PipelineResult> RunStages(const PipelineInput& input, const TaskContext& task,
                                 Dance* dance_out) {
  if (Status s = CheckInput(input); !s) return s.error();
  PipelineResult out;
  const bool reuse = input.first_stage > PipelineStage::kSegmentation && input.previous &&
                     input.previous->boundaries.size() == input.takes.size() &&
                     input.previous->segmentations.size() == input.takes.size();
  if (reuse) {
    out.segmentations = input.previous->segmentations;
    out.boundaries = input.previous->boundaries;
    for (size_t t = 0; t < input.takes.size(); ++t) {
      if (const std::vector<int>* manual = OverrideOf(input, t)) {
        out.boundaries[t] = *manual;
      } else if (!out.segmentations[t].boundaries.empty()) {
        out.boundaries[t] = out.segmentations[t].boundaries;
      }
    }
  } else {
    if (Status s = RunSegmentation(input, task.Sub(0.0, kSegmentationEnd), out); !s) {
      return s.error();
    }
  }
  if (task.Cancelled()) return CancelledError();
  const bool have_boundaries = std::all_of(out.boundaries.begin(), out.boundaries.end(),
                                           [](const std::vector<int>& b) { return b.size() >= 2; });
  if (have_boundaries) {
    if (Status s = RunSynthesis(input, reuse ? 0.0 : kSegmentationEnd, task, out, dance_out); !s) {
      return s.error();
    }
  } else {
    out.notes.emplace_back("no segmentation: synthesis skipped");
  }
  task.Report(1.0);
  return out;
}

}  // namespace

Result<PipelineResult> RunPipeline(const PipelineInput& input, const TaskContext& task) {
  return RunStages(input, task, nullptr);
}

Result<PipelineResult> RunPipelineKeepingDance(const PipelineInput& input, const TaskContext& task,
                                               Dance& dance) {
  return RunStages(input, task, &dance);
}

}  // namespace choros
