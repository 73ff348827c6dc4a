#include "ui/commands/document_commands.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>

#include "core/motion/clip.h"
#include "ui/document/document.h"

namespace choros::ui {

SetSettingsCommand::SetSettingsCommand(Document* document, PipelineSettings settings,
                                       PipelineStage first_affected, const QString& text,
                                       int merge_key)
    : QUndoCommand(text),
      document_(document),
      before_(document->settings()),
      after_(std::move(settings)),
      first_affected_(first_affected),
      merge_key_(merge_key),
      pushed_ms_(QDateTime::currentMSecsSinceEpoch()) {}

void SetSettingsCommand::undo() { document_->SetSettings(before_, first_affected_); }

void SetSettingsCommand::redo() { document_->SetSettings(after_, first_affected_); }

bool SetSettingsCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = static_cast<const SetSettingsCommand*>(other);
  if (merge_key_ < 0 || next->merge_key_ != merge_key_) return false;
  if (next->pushed_ms_ - pushed_ms_ > kMergeWindowMs) return false;
  setText(next->text());
  after_ = next->after_;
  first_affected_ = std::min(first_affected_, next->first_affected_);
  pushed_ms_ = next->pushed_ms_;
  return true;
}

SetTakeEditsCommand::SetTakeEditsCommand(Document* document, int take, std::vector<int> pinned,
                                         std::vector<int> manual, const QString& text,
                                         int merge_key)
    : QUndoCommand(text),
      document_(document),
      take_(take),
      pinned_after_(std::move(pinned)),
      manual_after_(std::move(manual)),
      merge_key_(merge_key) {
  const size_t t = static_cast<size_t>(take);
  if (t < document->pinned_boundaries().size()) pinned_before_ = document->pinned_boundaries()[t];
  if (t < document->boundary_overrides().size()) manual_before_ = document->boundary_overrides()[t];
}

SetTakeEditsCommand::SetTakeEditsCommand(Document* document, int take, std::vector<int> pinned,
                                         std::vector<int> manual, const QString& text,
                                         std::vector<int> pinned_before,
                                         std::vector<int> manual_before)
    : QUndoCommand(text),
      document_(document),
      take_(take),
      pinned_before_(std::move(pinned_before)),
      manual_before_(std::move(manual_before)),
      pinned_after_(std::move(pinned)),
      manual_after_(std::move(manual)),
      merge_key_(-1),
      skip_first_redo_(true) {}

void SetTakeEditsCommand::undo() { document_->SetTakeEdits(take_, pinned_before_, manual_before_); }

void SetTakeEditsCommand::redo() {
  if (skip_first_redo_) {
    skip_first_redo_ = false;
    return;
  }
  document_->SetTakeEdits(take_, pinned_after_, manual_after_);
}

bool SetTakeEditsCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = static_cast<const SetTakeEditsCommand*>(other);
  if (merge_key_ < 0 || next->merge_key_ != merge_key_ || next->take_ != take_) return false;
  setText(next->text());
  pinned_after_ = next->pinned_after_;
  manual_after_ = next->manual_after_;
  // A drag that ends where it started (or is cancelled) leaves no step behind.
  setObsolete(pinned_after_ == pinned_before_ && manual_after_ == manual_before_);
  return true;
}

AddTakeCommand::AddTakeCommand(Document* document, Take take)
    : QUndoCommand(QCoreApplication::translate("choros::ui::Commands", "Add Take %1")
                       .arg(take.path.isEmpty() ? QString::fromStdString(take.clip->name)
                                                : QFileInfo(take.path).fileName())),
      document_(document),
      take_(std::move(take)) {}

void AddTakeCommand::undo() { document_->RemoveLastTake(); }

void AddTakeCommand::redo() { document_->AddTake(take_); }

}  // namespace choros::ui
