#include "ui/commands/edit_operations.h"

#include <QUndoStack>
#include <algorithm>
#include <memory>

#include "core/project/staged_pipeline.h"
#include "ui/commands/boundary_limits.h"
#include "ui/commands/document_commands.h"
#include "ui/document/document.h"

namespace choros::ui {
namespace {

bool ValidTake(const Document& document, int take) {
  return take >= 0 && take < static_cast<int>(document.takes().size());
}

template <typename T>
bool Erase(std::vector<T>& values, const T& value) {
  const auto it = std::find(values.begin(), values.end(), value);
  if (it == values.end()) return false;
  values.erase(it);
  return true;
}

template <typename T>
bool Contains(const std::vector<T>& values, const T& value) {
  return std::find(values.begin(), values.end(), value) != values.end();
}

// Merge keys of boundary drags: one per (boundary index, mode).
int MoveMergeKey(int index, bool only_this) { return index * 2 + (only_this ? 1 : 0); }

bool GraphHasEdge(const Document& document, int from, int to) {
  const std::shared_ptr<const PipelineResult>& result = document.result();
  return result && result->dance && result->dance->graph.HasEdge(from, to);
}

}  // namespace

std::vector<int> EditOperations::CurrentBoundaries(const Document& document, int take) {
  if (!ValidTake(document, take)) return {};
  // Manual boundaries are authoritative (the result may not have caught up with the last edit).
  const std::vector<int>& manual = document.boundary_overrides()[static_cast<size_t>(take)];
  if (!manual.empty()) return manual;
  const std::shared_ptr<const PipelineResult>& result = document.result();
  if (result && take < static_cast<int>(result->boundaries.size())) {
    return result->boundaries[static_cast<size_t>(take)];
  }
  return {};
}

QString EditOperations::SettingsText(SettingGroup group) {
  switch (group) {
    case SettingGroup::kSegmentation:
      return tr("Change Segmentation Settings");
    case SettingGroup::kGraph:
      return tr("Change Graph Settings");
    case SettingGroup::kWalk:
      return tr("Change Walk Settings");
    case SettingGroup::kStitching:
      return tr("Change Stitching Settings");
    case SettingGroup::kOutput:
      return tr("Change Output Settings");
    case SettingGroup::kBeatSync:
      return tr("Change Beat Sync Settings");
  }
  return tr("Change Settings");
}

bool EditOperations::ChangeSettings(Document& document, const PipelineSettings& settings,
                                    PipelineStage first_affected, const QString& text,
                                    int merge_key) {
  document.undo_stack()->push(
      new SetSettingsCommand(&document, settings, first_affected, text, merge_key));
  return true;
}

namespace {

// The take's pins and manual boundaries with origin's boundary at `frame` (inside the neighbours).
void EditsForMove(const BoundaryDragOrigin& origin, int frame, bool only_this,
                  std::vector<int>& pinned, std::vector<int>& manual) {
  const size_t i = static_cast<size_t>(origin.index);
  const std::vector<int>& b = origin.boundaries;
  pinned = origin.pinned;
  manual.clear();
  if (only_this) {
    manual = b;
    manual[i] = frame;
  } else {
    // Any pin between the neighbours is this boundary's: the new frame replaces it.
    std::erase_if(pinned, [&](int pin) { return pin > b[i - 1] && pin < b[i + 1]; });
    pinned.push_back(frame);
    std::sort(pinned.begin(), pinned.end());
  }
}

}  // namespace

bool EditOperations::MoveBoundary(Document& document, int take, int index, int frame,
                                  bool only_this) {
  const std::vector<int> boundaries = CurrentBoundaries(document, take);
  const int count = static_cast<int>(boundaries.size());
  if (index <= 0 || index >= count - 1) return false;
  std::optional<BoundaryDragOrigin> origin =
      DragOrigin(document, take, index, boundaries[static_cast<size_t>(index)]);
  if (!origin) return false;
  // A boundary stays strictly between its neighbours.
  frame = std::clamp(frame, origin->min_frame(), origin->max_frame());
  if (frame == origin->frame()) return false;
  // Repeated moves of one boundary merge (the merged text names the end frame).
  return MoveBoundaryFrom(document, *origin, frame, only_this, MoveMergeKey(index, only_this));
}

std::optional<BoundaryDragOrigin> EditOperations::DragOrigin(const Document& document, int take,
                                                             int index, int expected_frame) {
  std::vector<int> boundaries = CurrentBoundaries(document, take);
  if (index <= 0 || index >= static_cast<int>(boundaries.size()) - 1) return std::nullopt;
  if (boundaries[static_cast<size_t>(index)] != expected_frame) return std::nullopt;
  const size_t t = static_cast<size_t>(take);
  return BoundaryDragOrigin{take, index, std::move(boundaries), document.pinned_boundaries()[t],
                            document.boundary_overrides()[t]};
}

QString EditOperations::MoveProblem(const Document& document, const BoundaryDragOrigin& origin,
                                    int frame, bool only_this) {
  if (frame < origin.min_frame() || frame > origin.max_frame()) {
    return tr("a boundary stays between its neighbours (frames %1 to %2)")
        .arg(origin.min_frame())
        .arg(origin.max_frame());
  }
  const std::shared_ptr<const PipelineResult>& result = document.result();
  if (!result || origin.take >= static_cast<int>(result->segmentations.size()) ||
      !ValidTake(document, origin.take)) {
    return tr("the take is not segmented yet");
  }
  const Segmentation& segmentation = result->segmentations[static_cast<size_t>(origin.take)];
  const size_t i = static_cast<size_t>(origin.index);
  if (only_this) {
    return BoundaryLimits::CheckManualMove(segmentation.min_length, segmentation.max_length,
                                           origin.boundaries[i - 1], frame,
                                           origin.boundaries[i + 1]);
  }
  std::vector<int> pinned;
  std::vector<int> manual;
  EditsForMove(origin, frame, false, pinned, manual);
  const Take& take = document.takes()[static_cast<size_t>(origin.take)];
  return BoundaryLimits::CheckPins(segmentation, document.settings().segmentation,
                                   take.clip ? take.clip->frame_count() : 0, pinned);
}

bool EditOperations::MoveBoundaryFrom(Document& document, const BoundaryDragOrigin& origin,
                                      int frame, bool only_this, int merge_key) {
  if (!ValidTake(document, origin.take)) return false;
  if (frame < origin.min_frame() || frame > origin.max_frame()) return false;
  std::vector<int> pinned;
  std::vector<int> manual;
  EditsForMove(origin, frame, only_this, pinned, manual);
  const QString text = only_this
                           ? tr("Move Only Boundary %1 to Frame %2").arg(origin.index).arg(frame)
                           : tr("Move Boundary %1 to Frame %2").arg(origin.index).arg(frame);
  document.undo_stack()->push(new SetTakeEditsCommand(&document, origin.take, std::move(pinned),
                                                      std::move(manual), text, merge_key));
  return true;
}

bool EditOperations::PreviewBoundaryMove(Document& document, const BoundaryDragOrigin& origin,
                                         int frame, bool only_this) {
  if (!ValidTake(document, origin.take)) return false;
  if (frame < origin.min_frame() || frame > origin.max_frame()) return false;
  std::vector<int> pinned;
  std::vector<int> manual;
  EditsForMove(origin, frame, only_this, pinned, manual);
  document.SetTakeEdits(origin.take, std::move(pinned), std::move(manual));
  return true;
}

void EditOperations::RestoreDragOrigin(Document& document, const BoundaryDragOrigin& origin) {
  if (!ValidTake(document, origin.take)) return;
  const size_t t = static_cast<size_t>(origin.take);
  if (document.pinned_boundaries()[t] == origin.pinned &&
      document.boundary_overrides()[t] == origin.manual) {
    return;
  }
  document.SetTakeEdits(origin.take, origin.pinned, origin.manual);
}

bool EditOperations::CommitBoundaryMove(Document& document, const BoundaryDragOrigin& origin,
                                        int frame, bool only_this) {
  if (!ValidTake(document, origin.take)) return false;
  if (frame < origin.min_frame() || frame > origin.max_frame()) return false;
  std::vector<int> pinned;
  std::vector<int> manual;
  EditsForMove(origin, frame, only_this, pinned, manual);
  const size_t t = static_cast<size_t>(origin.take);
  if (document.pinned_boundaries()[t] != pinned || document.boundary_overrides()[t] != manual) {
    // The preview shows another position (or none): step from the origin as a menu move does.
    RestoreDragOrigin(document, origin);
    return MoveBoundaryFrom(document, origin, frame, only_this, -1);
  }
  // The preview already shows the drop: record it as one step from the origin's edits.
  const QString text = only_this
                           ? tr("Move Only Boundary %1 to Frame %2").arg(origin.index).arg(frame)
                           : tr("Move Boundary %1 to Frame %2").arg(origin.index).arg(frame);
  document.undo_stack()->push(new SetTakeEditsCommand(&document, origin.take, std::move(pinned),
                                                      std::move(manual), text, origin.pinned,
                                                      origin.manual));
  return true;
}

bool EditOperations::SplitAt(Document& document, int take, int frame) {
  std::vector<int> boundaries = CurrentBoundaries(document, take);
  if (boundaries.size() < 2 || frame <= boundaries.front() || frame >= boundaries.back()) {
    return false;
  }
  if (Contains(boundaries, frame)) return false;
  boundaries.insert(std::upper_bound(boundaries.begin(), boundaries.end(), frame), frame);
  document.undo_stack()->push(new SetTakeEditsCommand(
      &document, take, document.pinned_boundaries()[static_cast<size_t>(take)],
      std::move(boundaries), tr("Split Pattern at Frame %1").arg(frame)));
  return true;
}

bool EditOperations::MergeAt(Document& document, int take, int index) {
  std::vector<int> boundaries = CurrentBoundaries(document, take);
  if (index <= 0 || index >= static_cast<int>(boundaries.size()) - 1) return false;
  const int frame = boundaries[static_cast<size_t>(index)];
  boundaries.erase(boundaries.begin() + index);
  std::vector<int> pinned = document.pinned_boundaries()[static_cast<size_t>(take)];
  Erase(pinned, frame);
  document.undo_stack()->push(new SetTakeEditsCommand(&document, take, std::move(pinned),
                                                      std::move(boundaries),
                                                      tr("Merge Patterns at Frame %1").arg(frame)));
  return true;
}

bool EditOperations::ResetTake(Document& document, int take) {
  if (!ValidTake(document, take)) return false;
  const size_t t = static_cast<size_t>(take);
  if (document.pinned_boundaries()[t].empty() && document.boundary_overrides()[t].empty()) {
    return false;
  }
  document.undo_stack()->push(new SetTakeEditsCommand(
      &document, take, {}, {}, tr("Reset %1 to Automatic").arg(document.TakeName(take))));
  return true;
}

bool EditOperations::SetPatternExcluded(Document& document, int pattern, bool excluded) {
  if (pattern < 0) return false;
  PipelineSettings settings = document.settings();
  std::vector<int>& list = settings.synthesis.edits.excluded_patterns;
  if (excluded == Contains(list, pattern)) return false;
  if (excluded) {
    list.push_back(pattern);
  } else {
    Erase(list, pattern);
  }
  return ChangeSettings(
      document, settings, PipelineStage::kSynthesis,
      excluded ? tr("Exclude Pattern %1").arg(pattern) : tr("Include Pattern %1").arg(pattern));
}

bool EditOperations::AddEdge(Document& document, int from, int to) {
  if (from < 0 || to < 0) return false;
  PipelineSettings settings = document.settings();
  GraphEdits& edits = settings.synthesis.edits;
  const EdgeRef edge{from, to};
  if (!Erase(edits.removed_edges, edge)) {
    if (Contains(edits.added_edges, edge) || GraphHasEdge(document, from, to)) return false;
    edits.added_edges.push_back(edge);
  }
  return ChangeSettings(document, settings, PipelineStage::kSynthesis,
                        tr("Add Edge %1 → %2").arg(from).arg(to));
}

bool EditOperations::RemoveEdge(Document& document, int from, int to) {
  if (from < 0 || to < 0) return false;
  PipelineSettings settings = document.settings();
  GraphEdits& edits = settings.synthesis.edits;
  const EdgeRef edge{from, to};
  if (!Erase(edits.added_edges, edge)) {
    if (Contains(edits.removed_edges, edge)) return false;
    edits.removed_edges.push_back(edge);
  }
  return ChangeSettings(document, settings, PipelineStage::kSynthesis,
                        tr("Remove Edge %1 → %2").arg(from).arg(to));
}

bool EditOperations::PinStartPattern(Document& document, std::optional<int> pattern) {
  PipelineSettings settings = document.settings();
  if (settings.synthesis.walk.start_pattern == pattern) return false;
  settings.synthesis.walk.start_pattern = pattern;
  return ChangeSettings(
      document, settings, PipelineStage::kSynthesis,
      pattern ? tr("Pin Start Pattern %1").arg(*pattern) : tr("Unpin Start Pattern"));
}

bool EditOperations::PinPatternAt(Document& document, int position, std::optional<int> pattern) {
  if (position < 0) return false;
  if (position == 0) return PinStartPattern(document, pattern);
  PipelineSettings settings = document.settings();
  std::vector<WalkPin>& pins = settings.synthesis.walk.pins;
  const auto it = std::find_if(pins.begin(), pins.end(),
                               [position](const WalkPin& pin) { return pin.position == position; });
  if (!pattern) {
    if (it == pins.end()) return false;
    pins.erase(it);
  } else if (it != pins.end()) {
    if (it->pattern == *pattern) return false;
    it->pattern = *pattern;
  } else {
    pins.push_back(WalkPin{position, *pattern});
    std::sort(pins.begin(), pins.end(),
              [](const WalkPin& a, const WalkPin& b) { return a.position < b.position; });
  }
  return ChangeSettings(document, settings, PipelineStage::kSynthesis,
                        pattern
                            ? tr("Pin Pattern %1 at Walk Position %2").arg(*pattern).arg(position)
                            : tr("Unpin Walk Position %1").arg(position));
}

bool EditOperations::PinEndPattern(Document& document, std::optional<int> pattern) {
  PipelineSettings settings = document.settings();
  if (settings.synthesis.walk.end_pattern == pattern) return false;
  settings.synthesis.walk.end_pattern = pattern;
  return ChangeSettings(
      document, settings, PipelineStage::kSynthesis,
      pattern ? tr("Pin Last Pattern %1").arg(*pattern) : tr("Unpin Last Pattern"));
}

bool EditOperations::AddTake(Document& document, Take take) {
  if (document.takes().empty() || !take.clip) return false;
  document.undo_stack()->push(new AddTakeCommand(&document, std::move(take)));
  return true;
}

}  // namespace choros::ui
