// MusicController: File > Load Music / Remove Music and everything that follows the loaded music.
//
// - The music's settings live in the document's settings().music (undoable, saved in the project,
//   fed to the pipeline's beat plan). This controller keeps Document::music() (the decoded
//   waveform and tempo analysis) in step with them: whenever the path, the manual tempo or the
//   tempo factor change (load, undo/redo, project open, inspector edit) it decodes and analyses on
//   a worker thread, with progress and Cancel, and hands the result to the document.
// - Load Music decodes first and changes the settings only when the file could be read, so a
//   corrupt file never enters the document; the error names the file.
// - It binds the music views: the MusicTrack under the timeline (waveform, beats, downbeats of the
//   plan, playhead) and the inspector's tempo read-out.
#pragma once

#include <QObject>
#include <QString>
#include <memory>

#include "core/base/result.h"
#include "core/project/project.h"
#include "ui/workers/background_job.h"

class QAction;
class QWidget;

namespace choros::ui {

class Document;
class Inspector;
class MusicTrack;
struct MusicData;

class MusicController : public QObject {
  Q_OBJECT

 public:
  // `dialog_parent` hosts the file dialog; `inspector` and `track` may be null.
  MusicController(Document* document, QWidget* dialog_parent, Inspector* inspector,
                  MusicTrack* track, QObject* parent = nullptr);
  ~MusicController() override;

  QAction* load_action() { return load_; }
  QAction* remove_action() { return remove_; }
  // Sets the actions' texts and the tempo read-out with tr() again (the main window calls it on a
  // language change).
  void Retranslate();

  // File extensions (lower case, no dot) Load Music and drag-and-drop accept.
  static bool IsAudioPath(const QString& path);

  // Decodes and analyses `path` in the background; on success the music is set (one undo step).
  // Returns false when nothing was started (empty path); errors arrive through errorOccurred.
  bool LoadFile(const QString& path);
  // Removes the music (one undo step); the dance is no longer synchronised.
  void RemoveMusic();
  // Stops the running decode/analysis (it finishes in the background, its result dropped); the
  // previous music stays.
  void Cancel();
  [[nodiscard]] bool busy() const { return job_.running(); }

  // Label, progress bar and Cancel button for the status bar (a TaskStatusWidget), shown while
  // busy.
  QWidget* CreateStatusWidget(QWidget* parent);

 signals:
  void busyChanged(bool busy);
  void progressChanged(double fraction, const QString& label);
  void errorOccurred(const QString& title, const QString& message);
  void statusMessage(const QString& message);
  // A load (or re-analysis) finished and Document::music() holds its result.
  void musicReady();

 private:
  void SyncWithSettings();
  void Start(const MusicSettings& music, bool apply_to_settings);
  void Finish(Result<MusicData> result);
  // A job that mirrors the settings (not Load Music) ended without a result: show no music rather
  // than the previous file's waveform under the new settings.
  void DropStaleMusic();
  void UpdateActions();
  void RefreshViews();

  Document* document_;
  QWidget* dialog_parent_;
  Inspector* inspector_;
  MusicTrack* track_;
  QAction* load_ = nullptr;
  QAction* remove_ = nullptr;
  // The running decode/analysis: what it was asked for (valid while job_.running()).
  MusicSettings current_;
  bool current_applies_ = false;  // Load Music: set the settings once the file decoded
  BackgroundJob job_;
  // The last loaded music besides the current one: undo/redo of Load Music swaps without decoding.
  std::shared_ptr<const MusicData> previous_;
};

}  // namespace choros::ui
