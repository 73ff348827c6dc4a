// Undo commands of the character: loading or unloading one (with the joint map it brings) and
// editing the joint map. Each remembers the state it replaces and changes the document only
// through its setters, so the project counts as changed until it is saved (or the edit undone).
#pragma once

#include <QString>
#include <QUndoCommand>
#include <memory>

namespace choros {
struct JointMap;  // core/retarget/joint_map.h
}  // namespace choros

namespace choros::ui {

class Document;
struct LoadedCharacter;  // ui/data/loaded_character.h

// Replaces the character and its joint map (null character: unloaded; null map: automatic).
class SetCharacterCommand : public QUndoCommand {
 public:
  SetCharacterCommand(Document* document, std::shared_ptr<const LoadedCharacter> character,
                      std::shared_ptr<const JointMap> map, const QString& text);
  void undo() override;
  void redo() override;

 private:
  Document* document_;
  std::shared_ptr<const LoadedCharacter> character_before_, character_after_;
  std::shared_ptr<const JointMap> map_before_, map_after_;
};

// Replaces the joint map (null: the automatic map).
class SetJointMapCommand : public QUndoCommand {
 public:
  SetJointMapCommand(Document* document, std::shared_ptr<const JointMap> map, const QString& text);
  void undo() override;
  void redo() override;

 private:
  Document* document_;
  std::shared_ptr<const JointMap> before_, after_;
};

}  // namespace choros::ui
