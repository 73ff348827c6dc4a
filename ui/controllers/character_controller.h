// CharacterController: File > Load Character... / Unload Character / Joint Map... and the
// viewport's character toggles (View > Character Skeleton, View > Overlay Character, remembered in
// QSettings like the other view toggles). Loading and unloading are undo steps (the character is
// part of the project); a new character starts with the automatic joint map.
//
// Load Character reads the file on a worker (CharacterLoader: progress and Cancel in the status
// bar) and puts it in the document only when it could be read, so a broken file changes nothing
// and its error names it. The viewport then draws the character beside the source (or on it) in
// the displayed clip retargeted onto it (CharacterRetargeter), at rest until that is ready.
#pragma once

#include <QObject>
#include <QPointer>
#include <QString>
#include <functional>

#include "core/base/result.h"
#include "ui/workers/background_job.h"

class QAction;
class QWidget;

namespace choros::ui {

class CharacterLoader;
class Document;
class JointMapDialog;
class Viewport;
struct LoadedCharacter;

class CharacterController : public QObject {
  Q_OBJECT

 public:
  // `viewport` may be null (no OpenGL): the character still loads, the toggles are disabled.
  CharacterController(Document* document, Viewport* viewport, QWidget* dialog_parent,
                      QObject* parent = nullptr);
  ~CharacterController() override;

  QAction* load_action() { return load_; }
  QAction* unload_action() { return unload_; }
  // Sets the actions' texts with tr() again (the main window calls it on a language change).
  void Retranslate();
  // File > Joint Map…: the joint-map table (JointMapDialog), enabled with a character.
  QAction* joint_map_action() { return joint_map_; }
  // The table's dialog (created on first use; owned by the controller's dialog parent).
  JointMapDialog* joint_map_dialog();
  // File > Export Dance on Character…: the displayed clip retargeted onto the character, saved as
  // GLB with the character's mesh, skin and textures (core SaveCharacterGlb) on a worker. Enabled
  // once the retargeted dance is ready (glTF/GLB characters only).
  QAction* export_action() { return export_; }
  // Replaces the save dialog of Export Dance on Character (tests): the chosen path or "".
  void SetSaveDialog(std::function<QString(const QString& filter)> dialog) {
    save_dialog_ = std::move(dialog);
  }
  // Writes the retargeted dance to `path` in the background; false when there is none to write.
  bool ExportTo(const QString& path);
  QAction* skeleton_action() { return skeleton_; }
  QAction* overlay_action() { return overlay_; }

  // The open dialog's file filter (the character formats).
  static QString OpenFilter();
  // Replaces the file dialog of Load Character (tests): returns the chosen path or "".
  void SetOpenDialog(std::function<QString(const QString& filter)> dialog) {
    open_dialog_ = std::move(dialog);
  }
  // Loads `path` in the background; the result arrives through the document or errorOccurred.
  void LoadFile(const QString& path);
  void Unload();
  void Cancel();
  [[nodiscard]] bool busy() const;
  // Label, progress bar and Cancel for the status bar, shown while a character loads.
  QWidget* CreateStatusWidget(QWidget* parent);

 signals:
  void busyChanged(bool busy);
  void progressChanged(double fraction, const QString& label);
  void errorOccurred(const QString& title, const QString& message);
  void statusMessage(const QString& message);
  // A load finished (successfully or not).
  void loadFinished(bool ok);
  // An export finished (successfully or not).
  void exportFinished(bool ok);

 private:
  void Finish(const QString& path, Result<LoadedCharacter> loaded);
  void UpdateActions();

  Document* document_;
  Viewport* viewport_;
  QWidget* dialog_parent_;
  CharacterLoader* loader_ = nullptr;
  QAction* load_ = nullptr;
  QAction* unload_ = nullptr;
  QAction* skeleton_ = nullptr;
  QAction* overlay_ = nullptr;
  QAction* export_ = nullptr;
  QAction* joint_map_ = nullptr;
  QPointer<JointMapDialog> joint_map_dialog_;
  std::function<QString(const QString& filter)> open_dialog_;
  std::function<QString(const QString& filter)> save_dialog_;
  BackgroundJob export_job_;
};

}  // namespace choros::ui
