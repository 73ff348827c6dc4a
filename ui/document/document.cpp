#include "ui/document/document.h"

#include <QFileInfo>
#include <algorithm>

#include "core/motion/clip.h"
#include "core/project/music_analysis_cache.h"
#include "core/project/settings.h"
#include "core/project/staged_pipeline.h"
#include "ui/data/loaded_character.h"

namespace choros::ui {

Document::Document(QObject* parent)
    : QObject(parent),
      settings_(std::make_unique<PipelineSettings>()),
      music_cache_(std::make_shared<MusicAnalysisCache>()) {}

Document::~Document() {
  // QUndoStack::~QUndoStack clears the stack and emits canUndoChanged & co. to undo actions whose
  // menus may already be half torn down with the window; nobody needs those signals any more.
  undo_stack_.blockSignals(true);
  blockSignals(true);
}

void Document::ResetTakes(Take take) {
  std::vector<Take> takes;
  takes.push_back(std::move(take));
  ReplaceTakes(std::move(takes));
}

void Document::AddTake(Take take) {
  if (takes_.empty()) {
    ResetTakes(std::move(take));
    return;
  }
  takes_.push_back(std::move(take));
  boundary_overrides_.resize(takes_.size());
  pinned_boundaries_.resize(takes_.size());
  emit takesChanged();
  emit recomputeRequested(PipelineStage::kSegmentation);
}

void Document::RemoveLastTake() {
  if (takes_.size() < 2) return;
  takes_.pop_back();
  boundary_overrides_.resize(takes_.size());
  pinned_boundaries_.resize(takes_.size());
  if (current_take_ >= static_cast<int>(takes_.size())) {
    current_take_ = static_cast<int>(takes_.size()) - 1;
    emit currentTakeChanged(current_take_);
  }
  result_.reset();
  fidelity_.reset();
  emit takesChanged();
  emit resultChanged();
  ClampFrame();
  emit displayedClipChanged();
  emit recomputeRequested(PipelineStage::kSegmentation);
}

void Document::ClearTakes() { ReplaceTakes({}); }

void Document::ReplaceTakes(std::vector<Take> takes) {
  takes_ = std::move(takes);
  boundary_overrides_.assign(takes_.size(), {});
  pinned_boundaries_.assign(takes_.size(), {});
  current_take_ = takes_.empty() ? -1 : 0;
  result_.reset();
  fidelity_.reset();
  selected_pattern_ = -1;
  selected_joint_ = -1;
  current_frame_ = 0;
  undo_stack_.clear();
  emit takesChanged();
  emit currentTakeChanged(current_take_);
  emit resultChanged();
  emit displayedClipChanged();
  emit currentFrameChanged(current_frame_);
  emit selectedPatternChanged(-1);
  emit selectedJointChanged(-1);
  if (!takes_.empty()) emit recomputeRequested(PipelineStage::kSegmentation);
}

void Document::SetTakeEdits(int take, std::vector<int> pinned, std::vector<int> manual) {
  if (take < 0 || take >= static_cast<int>(takes_.size())) return;
  const size_t t = static_cast<size_t>(take);
  const bool pins_changed = pinned_boundaries_[t] != pinned;
  // Only setting manual boundaries can reuse the segmentation; dropping them needs its boundaries.
  const bool resegment = pins_changed || manual.empty() || !result_;
  pinned_boundaries_[t] = std::move(pinned);
  boundary_overrides_[t] = std::move(manual);
  emit takeEditsChanged(take);
  emit recomputeRequested(resegment ? PipelineStage::kSegmentation : PipelineStage::kSynthesis);
}

void Document::SetCurrentTake(int take) {
  if (take < 0 || take >= static_cast<int>(takes_.size()) || take == current_take_) return;
  current_take_ = take;
  emit currentTakeChanged(take);
  if (view_source_ == ViewSource::kTake || !showing_dance()) {
    ClampFrame();
    emit displayedClipChanged();
  }
}

const Take* Document::current_take_ptr() const {
  if (current_take_ < 0 || current_take_ >= static_cast<int>(takes_.size())) return nullptr;
  return &takes_[static_cast<size_t>(current_take_)];
}

QString Document::TakeName(int take) const {
  if (take < 0 || take >= static_cast<int>(takes_.size())) return {};
  const Take& t = takes_[static_cast<size_t>(take)];
  if (!t.path.isEmpty()) return QFileInfo(t.path).fileName();
  return QString::fromStdString(t.clip->name);
}

void Document::SetSettings(const PipelineSettings& settings, PipelineStage first_affected) {
  *settings_ = settings;
  emit settingsChanged();
  if (!takes_.empty()) emit recomputeRequested(first_affected);
}

void Document::SetBoundaryOverride(int take, std::vector<int> boundaries) {
  if (take < 0 || take >= static_cast<int>(takes_.size())) return;
  boundary_overrides_[static_cast<size_t>(take)] = std::move(boundaries);
  emit recomputeRequested(result_ ? PipelineStage::kSynthesis : PipelineStage::kSegmentation);
}

void Document::SetFidelity(const PipelineResult* of, std::shared_ptr<const FidelityReport> report) {
  if (of == nullptr || of != result_.get()) return;
  fidelity_ = std::move(report);
  emit fidelityChanged();
}

void Document::SetPipelineResult(std::shared_ptr<const PipelineResult> result) {
  const bool was_showing_dance = showing_dance();
  result_ = std::move(result);
  fidelity_.reset();  // it judged the previous dance; the new one is measured after it arrives
  emit resultChanged();
  if (was_showing_dance || showing_dance()) {
    ClampFrame();
    emit displayedClipChanged();
  }
}

PipelineInput Document::MakePipelineInput(PipelineStage first_stage) const {
  PipelineInput input;
  for (const Take& take : takes_) {
    input.takes.push_back(take.clip);
    input.take_labels.push_back(take.path.toStdString());  // errors name the file
  }
  input.boundary_overrides = boundary_overrides_;
  input.pinned_boundaries = pinned_boundaries_;
  input.settings = *settings_;
  input.previous = result_;
  input.first_stage = result_ ? first_stage : PipelineStage::kSegmentation;
  input.music_cache = music_cache_;
  return input;
}

void Document::SetMusic(std::shared_ptr<const MusicData> music) {
  if (music == music_) return;
  music_ = std::move(music);
  emit musicChanged();
}

void Document::SetCharacter(std::shared_ptr<const LoadedCharacter> character) {
  if (character == character_) return;
  character_ = std::move(character);
  character_dance_ = CharacterDance{};
  emit characterChanged();
}

void Document::SetCharacterMap(std::shared_ptr<const JointMap> map) {
  if (map == character_map_) return;
  character_map_ = std::move(map);
  emit characterMapChanged();
}

void Document::SetCharacterDance(CharacterDance dance) {
  character_dance_ = std::move(dance);
  emit characterDanceChanged();
}

void Document::SetViewSource(ViewSource source) {
  if (source == view_source_) return;
  view_source_ = source;
  ClampFrame();
  emit displayedClipChanged();
}

const Clip* Document::displayed_clip() const {
  if (showing_dance()) return result_->dance_clip();
  const Take* take = current_take_ptr();
  return take != nullptr ? take->clip.get() : nullptr;
}

bool Document::showing_dance() const {
  return view_source_ == ViewSource::kDance && result_ != nullptr && result_->has_dance();
}

int Document::frame_count() const {
  const Clip* clip = displayed_clip();
  return clip != nullptr ? clip->frame_count() : 0;
}

double Document::frame_rate_hz() const {
  const Clip* clip = displayed_clip();
  return clip != nullptr ? clip->frame_rate_hz : 30.0;
}

void Document::SetCurrentFrame(int frame) {
  const int clamped = std::clamp(frame, 0, std::max(0, frame_count() - 1));
  if (clamped == current_frame_) return;
  current_frame_ = clamped;
  emit currentFrameChanged(current_frame_);
}

void Document::ClampFrame() {
  const int clamped = std::clamp(current_frame_, 0, std::max(0, frame_count() - 1));
  if (clamped != current_frame_) {
    current_frame_ = clamped;
    emit currentFrameChanged(current_frame_);
  }
}

int Document::current_pattern() const {
  if (!result_) return -1;
  if (showing_dance()) return result_->DancePatternAt(current_frame_);
  return result_->PatternIdOf(current_take_, result_->TakeSegmentAt(current_take_, current_frame_));
}

std::vector<int> Document::DisplayedBoundaries() const {
  if (!result_) return {};
  if (showing_dance()) {
    std::vector<int> starts{0};
    starts.insert(starts.end(), result_->dance->seams.begin(), result_->dance->seams.end());
    return starts;
  }
  if (current_take_ < 0 || current_take_ >= static_cast<int>(result_->boundaries.size())) return {};
  return result_->boundaries[static_cast<size_t>(current_take_)];
}

void Document::SetSelectedPattern(int pattern) {
  if (pattern == selected_pattern_) return;
  selected_pattern_ = pattern;
  emit selectedPatternChanged(pattern);
}

void Document::SetSelectedJoint(int joint) {
  if (joint == selected_joint_) return;
  selected_joint_ = joint;
  emit selectedJointChanged(joint);
}

}  // namespace choros::ui
