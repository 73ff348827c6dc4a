// JointMapDialog: File > Joint Map…: one row per deforming joint of the character, with its role
// and the joint of the takes' skeleton mapped onto it (a combo of the source joints, or "none").
// Unmapped joints are flagged in colour and in words. The rows show the document's joint map, or
// the automatic one (AutoMapJoints) while the user has not edited it.
//
// Every edit (a row's combo, Load Map…, Automatic) goes on the undo stack (SetJointMapCommand);
// the CharacterRetargeter then retargets the displayed clip again in the background. Save Map…
// writes the map shown, in the JSON format choros-cli's --map reads. Non-modal: the table follows
// the document (a new character, take or map, an undo) while it is open.
#pragma once

#include <QDialog>
#include <QString>
#include <functional>
#include <optional>

#include "core/retarget/joint_map.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace choros::ui {

class Document;

class JointMapDialog : public QDialog {
  Q_OBJECT

 public:
  enum Column { kTargetColumn = 0, kRoleColumn, kSourceColumn, kStatusColumn };

  explicit JointMapDialog(Document* document, QWidget* parent = nullptr);

  [[nodiscard]] QTableWidget* table() const { return table_; }
  // The map the rows show (the document's, else the automatic one); nullopt without a character
  // and a take, or when the automatic map cannot be made (summary() says why).
  [[nodiscard]] const std::optional<JointMap>& shown_map() const { return shown_; }
  [[nodiscard]] QString summary() const;

  // Maps the character joint `target` from the source joint `source` ("" = none), as one undo
  // step; false when nothing changed or there is no such row.
  bool SetSource(const QString& target, const QString& source);
  // Reads a map file (checked against both skeletons) into the document as one undo step; an
  // unreadable or wrong file is reported through errorOccurred and changes nothing.
  bool LoadMap(const QString& path);
  // Writes the map shown to `path` (atomically); errors through errorOccurred.
  bool SaveMap(const QString& path);
  // Back to the automatic map (one undo step).
  void UseAutomaticMap();

  // Replace the file dialogs of Load Map… and Save Map… (tests): the chosen path or "".
  void SetOpenDialog(std::function<QString()> dialog) { open_dialog_ = std::move(dialog); }
  void SetSaveDialog(std::function<QString()> dialog) { save_dialog_ = std::move(dialog); }

 signals:
  void errorOccurred(const QString& title, const QString& message);
  void statusMessage(const QString& message);

 private:
  void Rebuild();
  [[nodiscard]] bool Ready() const;

  Document* document_;
  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
  QPushButton* load_ = nullptr;
  QPushButton* save_ = nullptr;
  QPushButton* automatic_ = nullptr;
  std::optional<JointMap> shown_;
  RigView source_rig_;
  RigView target_rig_;
  QString problem_;  // why there is no map to show
  std::function<QString()> open_dialog_;
  std::function<QString()> save_dialog_;
};

}  // namespace choros::ui
