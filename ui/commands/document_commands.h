// Undo commands of the editor (Qt undo framework, Tiled style): each one remembers the state it
// replaces and changes the document only through its setters, so undo followed by redo restores
// the exact state. Consecutive edits of the same thing (a drag, typing in one spin box) merge into
// one step through mergeWith() and a shared id().
//
// The edit operations in edit_operations.h compute the new state and push these commands.
#pragma once

#include <QString>
#include <QUndoCommand>
#include <vector>

#include "core/project/settings.h"
#include "ui/data/take.h"

namespace choros {
enum class PipelineStage;  // core/project/staged_pipeline.h
}  // namespace choros

namespace choros::ui {

class Document;

// Ids for QUndoCommand::id(); commands with the same id and merge key merge.
enum CommandId {
  kSettingsCommandId = 1,
  kTakeEditsCommandId = 2,
};

// Replaces the pipeline settings (inspector edits, graph edits, walk pins).
class SetSettingsCommand : public QUndoCommand {
 public:
  // `merge_key` < 0: never merges. Else merges with the previous command of the same key when it
  // was pushed less than kMergeWindowMs before.
  SetSettingsCommand(Document* document, PipelineSettings settings, PipelineStage first_affected,
                     const QString& text, int merge_key = -1);
  void undo() override;
  void redo() override;
  [[nodiscard]] int id() const override { return kSettingsCommandId; }
  bool mergeWith(const QUndoCommand* other) override;

  static constexpr qint64 kMergeWindowMs = 1500;

 private:
  Document* document_;
  PipelineSettings before_;
  PipelineSettings after_;
  PipelineStage first_affected_;
  int merge_key_;
  qint64 pushed_ms_;
};

// Replaces the pinned and manual boundaries of one take (move, split, merge, reset).
class SetTakeEditsCommand : public QUndoCommand {
 public:
  // `merge_key` < 0: never merges; else merges with the previous command on the same take with the
  // same key (one drag of one boundary). A merge back to the state before the first command makes
  // the step obsolete: QUndoStack drops it (a cancelled drag leaves no history).
  SetTakeEditsCommand(Document* document, int take, std::vector<int> pinned,
                      std::vector<int> manual, const QString& text, int merge_key = -1);
  // The document already shows `pinned` / `manual` (a boundary drag's preview) and held
  // `pinned_before` / `manual_before` before it: the push records the step without applying it
  // again (no second recompute); undo and redo then work as for the constructor above.
  SetTakeEditsCommand(Document* document, int take, std::vector<int> pinned,
                      std::vector<int> manual, const QString& text, std::vector<int> pinned_before,
                      std::vector<int> manual_before);
  void undo() override;
  void redo() override;
  [[nodiscard]] int id() const override { return kTakeEditsCommandId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* document_;
  int take_;
  std::vector<int> pinned_before_;
  std::vector<int> manual_before_;
  std::vector<int> pinned_after_;
  std::vector<int> manual_after_;
  int merge_key_;
  bool skip_first_redo_ = false;
};

// Appends a take; undo removes it again. The document must already hold a take (opening the first
// one is File > Open, which starts a new history).
class AddTakeCommand : public QUndoCommand {
 public:
  AddTakeCommand(Document* document, Take take);
  void undo() override;
  void redo() override;

 private:
  Document* document_;
  Take take_;
};

}  // namespace choros::ui
