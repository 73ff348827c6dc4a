#include "ui/controllers/music_controller.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "core/project/staged_pipeline.h"
#include "ui/commands/edit_operations.h"
#include "ui/document/document.h"
#include "ui/util/number_format.h"
#include "ui/views/inspector.h"
#include "ui/views/music_track.h"
#include "ui/views/task_status_widget.h"
#include "ui/workers/music_loader.h"

namespace choros::ui {
namespace {

bool SameKey(const MusicSettings& a, const MusicSettings& b) {
  return a.path == b.path && a.bpm == b.bpm && a.tempo_factor == b.tempo_factor;
}

QString FileName(const std::string& path) {
  return QFileInfo(QString::fromStdString(path)).fileName();
}

}  // namespace

MusicController::MusicController(Document* document, QWidget* dialog_parent, Inspector* inspector,
                                 MusicTrack* track, QObject* parent)
    : QObject(parent),
      document_(document),
      dialog_parent_(dialog_parent),
      inspector_(inspector),
      track_(track) {
  setObjectName(QStringLiteral("musicController"));
  load_ = new QAction(this);
  load_->setShortcut(QKeySequence(Qt::ControlModifier | Qt::ShiftModifier | Qt::Key_M));
  connect(load_, &QAction::triggered, this, [this] {
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("music/lastDir")).toString();
    const QString path = QFileDialog::getOpenFileName(
        dialog_parent_, tr("Load Music"), dir,
        tr("Audio (*.wav *.flac *.ogg *.oga *.opus *.mp3 *.aiff *.aif);;All files (*)"));
    if (path.isEmpty()) return;
    settings.setValue(QStringLiteral("music/lastDir"), QFileInfo(path).absolutePath());
    LoadFile(path);
  });
  remove_ = new QAction(this);
  connect(remove_, &QAction::triggered, this, &MusicController::RemoveMusic);

  connect(&job_, &BackgroundJob::progressChanged, this, &MusicController::progressChanged);
  connect(document_, &Document::settingsChanged, this, [this] {
    SyncWithSettings();
    RefreshViews();
  });
  connect(document_, &Document::musicChanged, this, &MusicController::RefreshViews);
  connect(document_, &Document::resultChanged, this, &MusicController::RefreshViews);
  connect(document_, &Document::currentFrameChanged, this, [this](int frame) {
    if (track_ != nullptr) track_->SetPlayheadFrame(frame);
  });
  if (track_ != nullptr) {
    connect(track_, &MusicTrack::frameScrubbed, document_, &Document::SetCurrentFrame);
    connect(track_, &MusicTrack::downbeatPicked, this, [this](double seconds) {
      PipelineSettings settings = document_->settings();
      if (!settings.music) return;
      settings.music->downbeat_s = seconds;
      EditOperations::ChangeSettings(*document_, settings, PipelineStage::kSynthesis,
                                     tr("Set Downbeat"));
    });
  }
  UpdateActions();
  SyncWithSettings();
  Retranslate();
}

MusicController::~MusicController() = default;

void MusicController::Retranslate() {
  load_->setText(tr("Load &Music…"));
  load_->setToolTip(tr("Load a music file: its waveform and beats appear under the timeline, it "
                       "plays with the dance and the dance follows its beat (%1)")
                        .arg(load_->shortcut().toString(QKeySequence::NativeText)));
  remove_->setText(tr("Remove Music"));
  remove_->setToolTip(tr("Forget the music: no waveform, no playback, no beat sync"));
  // The tempo read-out is built here from several tr() pieces and numbers: again in the new
  // language and locale.
  RefreshViews();
}

bool MusicController::IsAudioPath(const QString& path) {
  static const QStringList kExtensions = {QStringLiteral("wav"),  QStringLiteral("flac"),
                                          QStringLiteral("ogg"),  QStringLiteral("oga"),
                                          QStringLiteral("opus"), QStringLiteral("mp3"),
                                          QStringLiteral("aiff"), QStringLiteral("aif")};
  return kExtensions.contains(QFileInfo(path).suffix().toLower());
}

bool MusicController::LoadFile(const QString& path) {
  if (path.isEmpty()) return false;
  MusicSettings music;
  music.path = QFileInfo(path).absoluteFilePath().toStdString();
  // A new file keeps how the dance follows music (beats per pattern, mode, sync on/off), not the
  // tempo corrections or the downbeat of the previous one.
  if (const std::optional<MusicSettings>& old = document_->settings().music) {
    music.beats_per_pattern = old->beats_per_pattern;
    music.beat_locked = old->beat_locked;
    music.beat_sync = old->beat_sync;
  }
  Start(music, /*apply_to_settings=*/true);
  return true;
}

void MusicController::RemoveMusic() {
  if (!document_->settings().music) return;
  Cancel();
  PipelineSettings settings = document_->settings();
  settings.music.reset();
  EditOperations::ChangeSettings(*document_, settings, PipelineStage::kSynthesis,
                                 tr("Remove Music"));
  emit statusMessage(tr("Music removed"));
}

void MusicController::Cancel() {
  if (!job_.Cancel()) return;
  emit busyChanged(false);
  emit statusMessage(tr("Music analysis cancelled"));
  if (!current_applies_) DropStaleMusic();
}

void MusicController::DropStaleMusic() {
  if (!document_->music()) return;
  previous_ = document_->music();
  document_->SetMusic(nullptr);
}

void MusicController::SyncWithSettings() {
  const std::optional<MusicSettings>& music = document_->settings().music;
  if (!music || music->path.empty()) {
    if (job_.running() && !current_applies_) Cancel();
    DropStaleMusic();
    UpdateActions();
    return;
  }
  UpdateActions();
  const std::shared_ptr<const MusicData>& current = document_->music();
  if (current && current->analysis->Matches(*music)) return;
  if (job_.running() && SameKey(current_, *music)) return;  // already on its way
  if (previous_ && previous_->analysis->Matches(*music)) {
    std::shared_ptr<const MusicData> swap = current;
    document_->SetMusic(previous_);
    previous_ = swap;
    return;
  }
  Start(*music, /*apply_to_settings=*/false);
}

void MusicController::Start(const MusicSettings& music, bool apply_to_settings) {
  current_ = music;
  current_applies_ = apply_to_settings;
  std::shared_ptr<const MusicData> reuse;
  if (document_->music() && document_->music()->path == music.path) reuse = document_->music();
  // Shared with the pipeline's beat stage.
  std::shared_ptr<MusicAnalysisCache> cache = document_->music_cache();
  // Written by the worker, read by Finish after the thread finished.
  auto result = std::make_shared<std::optional<Result<MusicData>>>();
  // A running job is superseded: it stops at its next cancellation check and its result is
  // dropped (the UI never waits for it).
  job_.Start(
      tr("Analysing %1").arg(FileName(music.path)),
      [result, music, reuse, cache](const TaskContext& task) {
        *result = LoadMusicData(music, task, reuse.get(), cache.get());
      },
      [this, result] { Finish(std::move(**result)); });
  emit busyChanged(true);
}

void MusicController::Finish(Result<MusicData> result) {
  emit busyChanged(false);
  const MusicSettings music = current_;
  const bool applies = current_applies_;
  const QString name = FileName(music.path);
  if (!result.ok()) {
    if (IsCancelledError(result.error())) {
      emit statusMessage(tr("Music analysis cancelled"));
    } else {
      QString message = QString::fromStdString(result.error().Format());
      if (!message.contains(name)) message = tr("%1: %2").arg(name, message);
      emit errorOccurred(tr("Cannot load the music"), message);
    }
    // Music set by a project or a typed path that cannot be read: show none rather than the
    // previous file's waveform under the new name (the pipeline reports the same error).
    if (!applies) DropStaleMusic();
    return;
  }
  auto data = std::make_shared<const MusicData>(std::move(result).value());
  if (document_->music()) previous_ = document_->music();
  document_->SetMusic(data);
  if (applies) {
    PipelineSettings settings = document_->settings();
    settings.music = music;
    EditOperations::ChangeSettings(*document_, settings, PipelineStage::kSynthesis,
                                   tr("Load Music"));
  } else {
    // The settings may have moved on while this ran (another tempo typed): catch up.
    SyncWithSettings();
  }
  const tempo::TempoAnalysis& tempo = data->analysis->tempo;
  emit statusMessage(tr("%1: %2 BPM, %3 beats, %4 s")
                         .arg(name)
                         .arg(FormatFixed(tempo.bpm, 1))
                         .arg(tempo.beat_times_s.size())
                         .arg(FormatFixed(data->duration_s, 1)));
  emit musicReady();
}

void MusicController::UpdateActions() {
  remove_->setEnabled(document_->settings().music.has_value());
}

void MusicController::RefreshViews() {
  const std::shared_ptr<const MusicData>& music = document_->music();
  const std::shared_ptr<const PipelineResult>& result = document_->result();
  const std::optional<MusicSettings>& settings = document_->settings().music;
  const BeatSyncPlan* plan = result && result->beat_plan ? &*result->beat_plan : nullptr;
  if (track_ != nullptr) {
    track_->SetMusic(music);
    if (music) {
      // Strong markers where patterns start: every b-th beat from the downbeat, b = the plan's
      // beats per pattern (the user's choice, else 4 until a plan exists).
      int beats = plan != nullptr ? plan->beats_per_pattern : 0;
      if (beats <= 0 && settings) beats = settings->beats_per_pattern.value_or(4);
      // The plan's downbeat is the one its seams follow (the fitted grid when none is set).
      double downbeat_s = settings ? settings->downbeat_s : 0.0;
      if (plan != nullptr) downbeat_s = std::max(plan->downbeat_s, 0.0);
      track_->SetDownbeats(DownbeatIndices(music->analysis->tempo.beat_times_s, downbeat_s, beats));
    }
    track_->SetPlayheadFrame(document_->current_frame());
  }
  if (inspector_ != nullptr) {
    if (!music) {
      inspector_->SetTempoInfo(QString());
    } else {
      const tempo::TempoAnalysis& tempo = music->analysis->tempo;
      QString text = tr("%1 BPM").arg(FormatFixed(tempo.bpm, 2));
      if (tempo.estimated_bpm > 0.0 && std::abs(tempo.estimated_bpm - tempo.bpm) > 0.05) {
        text += tr(" (estimate %1)").arg(FormatFixed(tempo.estimated_bpm, 2));
      }
      if (tempo.estimated_bpm > 0.0) {
        text += tr(", confidence %1%").arg(std::lround(tempo.confidence * 100.0));
      }
      if (plan != nullptr) {
        text += tr("\n%1 beats / pattern, stretch ×%2")
                    .arg(plan->beats_per_pattern)
                    .arg(FormatFixed(plan->stretch, 2));
      }
      inspector_->SetTempoInfo(text);
    }
  }
}

QWidget* MusicController::CreateStatusWidget(QWidget* parent) {
  auto* widget = new TaskStatusWidget(
      this, [] { return tr("Stop analysing the music; the previous music stays"); }, parent);
  widget->setObjectName(QStringLiteral("musicStatus"));
  widget->cancel_button()->setObjectName(QStringLiteral("musicCancel"));
  // Hidden while idle; keeps its place in the status bar when it hides.
  QSizePolicy policy = widget->sizePolicy();
  policy.setRetainSizeWhenHidden(true);
  widget->setSizePolicy(policy);
  widget->setVisible(busy());
  connect(this, &MusicController::busyChanged, widget, &QWidget::setVisible);
  return widget;
}

}  // namespace choros::ui
