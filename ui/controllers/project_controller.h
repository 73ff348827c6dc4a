// ProjectController: File > New Project / Open Project / Save / Save As (.choros through
// core/project), the autosave to a recovery file and the offer to restore it.
//
// - Opening never half-applies: the project is parsed and every take loaded first; a newer or
//   corrupt file, or a take that cannot be found, reports the exact error and leaves the document
//   as it was. Takes that moved are asked for (locate_take hook, a file dialog by default); so is
//   a music file that moved (locate_music), and without one the project opens without its music
//   (a status message says so, and the project counts as changed). A character file that moved
//   is not asked for: the project opens without it, and characterLeftOut and the status bar name
//   the project and the file.
// - The takes load on a worker thread (ProjectLoader) after those questions: OpenProject (and a
//   restore in OfferRecovery) returns once the load is queued, the status bar shows one progress
//   bar over all takes with Cancel (CreateStatusWidget), and the loaded project then replaces the
//   document in one step (loadFinished tells when). Cancel, or a take that fails to load, leaves
//   the document as it was. A new Open or New Project while a project loads cancels it, as does
//   a take entering the document meanwhile (File > Open of a take, the sample: the later request
//   wins).
// - Generated takes (the built-in sample) are written as BVH next to the project on save.
// - Autosave: every autosave_interval_ms while there are unsaved changes, the project is written
//   atomically to AutosavePath(project, recovery_dir). Saving removes the recovery file. When a
//   recovery file is newer than its project (or exists for an unsaved session), OfferRecovery asks
//   (ask_restore hook) and restores it as unsaved changes.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <optional>

#include "core/project/project.h"

class QAction;
class QWidget;

namespace choros::ui {

class Document;
class ProjectLoader;

class ProjectController : public QObject {
  Q_OBJECT

 public:
  enum class SaveChoice { kSave, kDiscard, kCancel };
  // Hooks for dialogs (tests replace them). Empty strings mean "cancelled".
  struct Hooks {
    std::function<QString(const QString& missing_path)> locate_take;
    // A music file that moved; empty = open the project without its music.
    std::function<QString(const QString& missing_path)> locate_music;
    std::function<bool(const QString& recovery_path)> ask_restore;
    std::function<SaveChoice()> ask_save_changes;
    std::function<QString(bool save)> choose_project_path;
  };

  ProjectController(Document* document, QWidget* dialog_parent, QObject* parent = nullptr);

  QAction* new_action() { return new_; }
  QAction* open_action() { return open_; }
  QAction* save_action() { return save_; }
  QAction* save_as_action() { return save_as_; }
  // Sets the actions' texts with tr() again (the main window calls it on a language change).
  void Retranslate();

  Hooks& hooks() { return hooks_; }
  [[nodiscard]] const QString& project_path() const { return project_path_; }
  // Unsaved edits (or a restored recovery file not yet saved).
  [[nodiscard]] bool dirty() const;

  void SetRecoveryDir(const QString& dir) { recovery_dir_ = dir; }
  [[nodiscard]] const QString& recovery_dir() const { return recovery_dir_; }
  void SetAutosaveInterval(int interval_ms);
  // The recovery file of the current project (or of the unsaved session).
  [[nodiscard]] QString AutosaveFile() const;

  // Each returns false when it did not happen (error reported through errorOccurred, or
  // cancelled); the document is then unchanged. OpenProject returns true once the project is
  // parsed, its moved files asked for and its takes queued for loading; the outcome arrives
  // through loadFinished() (after errorOccurred on failure).
  bool NewProject();
  bool OpenProject(const QString& path);
  bool Save();
  bool SaveAs(const QString& path);
  // Writes the recovery file now when there are unsaved changes; true when written.
  bool Autosave();
  // Offers to restore a recovery file newer than the project; true when the restore was queued
  // (it arrives like an opened project, through loadFinished). Does nothing while a project loads:
  // that project offers its own recovery file once it is open.
  bool OfferRecovery();
  // Asks to save unsaved changes; false when the user cancelled (or saving failed).
  bool MaybeSave();
  // The project of the current state for `project_path` (generated takes written beside it).
  Result<Project> MakeProject(const QString& project_path);

  // True while a project's takes load (OpenProject or a restore); false when idle.
  [[nodiscard]] bool loading() const;
  // Stops the running project load; the document stays as it was.
  void CancelLoading();
  ProjectLoader* loader() { return loader_; }
  // Label ("Loading <project>.choros"), progress bar and Cancel for the status bar (a
  // TaskStatusWidget named "projectLoadStatus"), shown while a project loads.
  QWidget* CreateStatusWidget(QWidget* parent);

 signals:
  void errorOccurred(const QString& title, const QString& message);
  void statusMessage(const QString& message);
  void projectPathChanged(const QString& path);
  // A new, opened or restored project replaces the session (emitted when New Project empties the
  // document and when a project's load starts): a pending take load is void.
  void sessionReplaced();
  // A queued project load (`path`: the project or recovery file) ended: `ok` when the project
  // replaced the document (after errorOccurred when not). Not emitted for cancelled or
  // superseded loads.
  void loadFinished(const QString& path, bool ok);
  // An opened project's character was left out: its file is missing or unreadable. `message`
  // names the project and the file (also in the status bar); the project opened without it.
  void characterLeftOut(const QString& message);

 private:
  // A project with its moved files resolved (asked for on the UI thread), ready to load.
  struct Prepared {
    Project project;
    bool relocated = false;     // takes or music found elsewhere, or the music left out
    QString dropped_music;      // the music file left out (empty: none)
    QString dropped_character;  // MissingCharacterMessage when the character file is missing
  };
  // Asks for moved takes and music; nullopt after reporting an error (a take not found).
  std::optional<Prepared> Prepare(const Project& project, const QString& file_for_errors,
                                  const QString& title);
  // Loads the prepared project's takes on the worker; `applied` runs after it replaced the
  // document (then, with `offer_recovery`, OfferRecovery), an error is reported under `title`.
  void StartLoad(Prepared prepared, const QString& path, const QString& title,
                 std::function<void()> applied, bool offer_recovery);
  void SetProjectPath(const QString& path);
  void RemoveRecoveryFile();
  bool RunChooser(bool save, QString* path);

  Document* document_;
  QWidget* dialog_parent_;
  Hooks hooks_;
  QString project_path_;
  QString recovery_dir_;
  bool restored_unsaved_ = false;
  QString apply_note_;  // what the last Apply left out (a music file not found), for the status bar
  bool applying_ = false;  // a project is being applied to the document
  ProjectLoader* loader_ = nullptr;
  int autosaved_index_ = -1;  // undo index of the last autosave (-1: none since the last save)
  QTimer autosave_timer_;
  QAction* new_ = nullptr;
  QAction* open_ = nullptr;
  QAction* save_ = nullptr;
  QAction* save_as_ = nullptr;
};

}  // namespace choros::ui
