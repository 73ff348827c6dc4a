// ProjectLoader: loads the takes of a .choros project (LoadProjectForEditor: core LoadClip for each
// take) on a worker thread, so opening a project with large takes keeps the window responsive.
// A BackgroundJob, like ClipLoader's loads: one QThread per load, an atomic cancel flag, one
// progress fraction over all takes (each take weighted by its file size) polled twenty times a
// second for a TaskStatusWidget, superseded loads left to finish in the background and dropped.
//
// One project loads at a time: a new Load replaces the running one (its result is dropped). The
// result reaches the load's `done` callback on the UI thread; a cancelled or superseded load never
// calls it. Pure transport: what the loaded project does to the document is the caller's business
// (ProjectController), so Cancel leaves the document untouched.
#pragma once

#include <QObject>
#include <QString>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/project/project.h"
#include "core/project/settings.h"
#include "core/retarget/joint_map.h"
#include "ui/data/loaded_character.h"
#include "ui/data/take.h"
#include "ui/workers/background_job.h"

namespace choros::ui {

// A project with its takes loaded, ready to replace the document's state in one step.
struct LoadedProject {
  std::vector<Take> takes;
  PipelineSettings settings;
  std::vector<std::vector<int>> pinned_boundaries;  // per take
  std::vector<std::vector<int>> manual_boundaries;  // per take, empty = none
  // The project's character, read with the takes; null when there is none or it could not be
  // read (character_note then says why: the project opens without it).
  std::shared_ptr<const LoadedCharacter> character;
  std::shared_ptr<const JointMap> character_map;
  std::string character_note;
};

// Loads every take (errors name the take's file) and the character (a character that cannot be
// read leaves the project without it, with a note); the music goes into settings.music (its file
// is decoded later by the MusicController, which reports a missing one). Touches no document, so it
// runs on a worker thread (ProjectLoader). `task`: one progress range over all takes (each take's
// share is its file size) and cancellation, checked between takes and inside LoadClip; a cancelled
// load returns CancelledError().
Result<LoadedProject> LoadProjectForEditor(const Project& project, const TaskContext& task = {});

class ProjectLoader : public QObject {
  Q_OBJECT

 public:
  // Called on the UI thread with the loaded takes, or the first take's error exactly as
  // LoadProjectForEditor returns it.
  using Done = std::function<void(Result<LoadedProject> loaded)>;

  explicit ProjectLoader(QObject* parent = nullptr);
  // Cancels the running load and waits for the worker threads (BackgroundJob's destructor).
  ~ProjectLoader() override = default;

  // Loads `project`'s takes (paths already resolved), replacing a running load. `name` (the
  // project's file name) names the load in the status bar: "Loading <name>".
  void Load(Project project, const QString& name, Done done);
  // Stops the running load; emits cancelled() if there was one. Its `done` is never called.
  void Cancel();
  // True while a load runs; superseded loads still finishing do not count.
  [[nodiscard]] bool busy() const { return job_.running(); }
  // The running load's latest progress in [0, 1] (0 when idle).
  [[nodiscard]] double progress() const;

 signals:
  void busyChanged(bool busy);
  void progressChanged(double fraction, const QString& label);
  // Cancel() stopped the load named `name`.
  void cancelled(const QString& name);

 private:
  void SetBusy(bool busy);

  QString name_;       // the running load's name (valid while job_.running())
  BackgroundJob job_;  // the running load
  bool busy_shown_ = false;
};

}  // namespace choros::ui
