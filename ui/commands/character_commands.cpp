#include "ui/commands/character_commands.h"

#include "ui/document/document.h"

namespace choros::ui {

SetCharacterCommand::SetCharacterCommand(Document* document,
                                         std::shared_ptr<const LoadedCharacter> character,
                                         std::shared_ptr<const JointMap> map, const QString& text)
    : QUndoCommand(text),
      document_(document),
      character_before_(document->character()),
      character_after_(std::move(character)),
      map_before_(document->character_map()),
      map_after_(std::move(map)) {}

void SetCharacterCommand::undo() {
  // The map first: the character's change restarts the retargeting, which reads the map.
  document_->SetCharacterMap(map_before_);
  document_->SetCharacter(character_before_);
}

void SetCharacterCommand::redo() {
  document_->SetCharacterMap(map_after_);
  document_->SetCharacter(character_after_);
}

SetJointMapCommand::SetJointMapCommand(Document* document, std::shared_ptr<const JointMap> map,
                                       const QString& text)
    : QUndoCommand(text),
      document_(document),
      before_(document->character_map()),
      after_(std::move(map)) {}

void SetJointMapCommand::undo() { document_->SetCharacterMap(before_); }

void SetJointMapCommand::redo() { document_->SetCharacterMap(after_); }

}  // namespace choros::ui
