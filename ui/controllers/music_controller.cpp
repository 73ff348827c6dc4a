#include "ui/controllers/music_controller.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QSettings>
#include <QThread>
#include <QToolButton>
#include <cmath>

#include "ui/commands/edit_operations.h"
#include "ui/document.h"
#include "ui/util/number_format.h"
#include "ui/views/inspector.h"
#include "ui/views/music_track.h"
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

struct MusicController::Job {
  quint64 generation = 0;
  MusicSettings music;
  bool apply_to_settings = false;  // Load Music: set the settings once the file decoded
  std::atomic<bool> cancel{false};
  std::atomic<double> progress{0.0};
  std::shared_ptr<const MusicData> reuse;
  std::shared_ptr<MusicAnalysisCache> cache;  // shared with the pipeline's beat stage
  std::optional<Result<MusicData>> result;    // written by the thread, read after it finished
  QThread* thread = nullptr;
};

MusicController::MusicController(Document* document, QWidget* dialog_parent, Inspector* inspector,
                                 MusicTrack* track, QObject* parent)
    : QObject(parent),
      document_(document),
      dialog_parent_(dialog_parent),
      inspector_(inspector),
      track_(track) {
  setObjectName(QStringLiteral("musicController"));
  load_ = new QAction(tr("Load &Music…"), this);
  load_->setShortcut(QKeySequence(Qt::ControlModifier | Qt::ShiftModifier | Qt::Key_M));
  load_->setToolTip(tr("Load a music file: its waveform and beats appear under the timeline, it "
                       "plays with the dance and the dance follows its beat (%1)")
                        .arg(load_->shortcut().toString(QKeySequence::NativeText)));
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
  remove_ = new QAction(tr("Remove Music"), this);
  remove_->setToolTip(tr("Forget the music: no waveform, no playback, no beat sync"));
  connect(remove_, &QAction::triggered, this, &MusicController::RemoveMusic);

  progress_timer_.setInterval(100);
  connect(&progress_timer_, &QTimer::timeout, this, [this] {
    if (job_) {
      emit progressChanged(job_->progress.load(),
                           tr("Analysing %1").arg(FileName(job_->music.path)));
    }
  });
  connect(document_, &Document::settingsChanged, this, [this] {
    SyncWithSettings();
    RefreshViews();
  });
  connect(document_, &Document::musicChanged, this, &MusicController::RefreshViews);
  connect(document_, &Document::resultChanged, this, &MusicController::RefreshViews);
  connect(document_, &Document::currentFrameChanged, this, [this](int frame) {
    if (track_ != nullptr) track_->setPlayheadFrame(frame);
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
}

MusicController::~MusicController() {
  if (job_) stale_.push_back(std::move(job_));
  for (std::unique_ptr<Job>& job : stale_) {
    job->cancel.store(true);
    job->thread->wait();
    delete job->thread;
  }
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
  if (job_) job_->cancel.store(true);
}

void MusicController::SyncWithSettings() {
  const std::optional<MusicSettings>& music = document_->settings().music;
  if (!music || music->path.empty()) {
    if (job_ && !job_->apply_to_settings) Cancel();
    if (document_->music()) {
      previous_ = document_->music();
      document_->SetMusic(nullptr);
    }
    UpdateActions();
    return;
  }
  UpdateActions();
  const std::shared_ptr<const MusicData>& current = document_->music();
  if (current && current->analysis->Matches(*music)) return;
  if (job_ && SameKey(job_->music, *music)) return;  // already on its way
  if (previous_ && previous_->analysis->Matches(*music)) {
    std::shared_ptr<const MusicData> swap = current;
    document_->SetMusic(previous_);
    previous_ = swap;
    return;
  }
  Start(*music, /*apply_to_settings=*/false);
}

void MusicController::Start(const MusicSettings& music, bool apply_to_settings) {
  if (job_) {
    // Superseded: it stops at its next cancellation check and its result is dropped (the UI
    // never waits for it).
    job_->cancel.store(true);
    stale_.push_back(std::move(job_));
  }
  auto job = std::make_unique<Job>();
  job->generation = ++generation_;
  job->music = music;
  job->apply_to_settings = apply_to_settings;
  if (document_->music() && document_->music()->path == music.path) job->reuse = document_->music();
  job->cache = document_->music_cache();
  Job* raw = job.get();
  job->thread = QThread::create([raw] {
    const TaskContext task(&raw->cancel, [raw](double f) { raw->progress.store(f); });
    raw->result = LoadMusicData(raw->music, task, raw->reuse.get(), raw->cache.get());
  });
  const quint64 generation = job->generation;
  connect(
      job->thread, &QThread::finished, this, [this, generation] { Finish(generation); },
      Qt::QueuedConnection);
  job_ = std::move(job);
  job_->thread->start();
  progress_timer_.start();
  emit busyChanged(true);
  emit progressChanged(0.0, tr("Analysing %1").arg(FileName(music.path)));
}

void MusicController::Finish(quint64 generation) {
  for (auto it = stale_.begin(); it != stale_.end(); ++it) {
    if ((*it)->generation != generation) continue;
    (*it)->thread->wait();
    delete (*it)->thread;
    stale_.erase(it);
    return;
  }
  if (!job_ || job_->generation != generation) return;
  job_->thread->wait();
  delete job_->thread;
  std::unique_ptr<Job> job = std::move(job_);
  progress_timer_.stop();
  emit busyChanged(false);
  Result<MusicData>& result = *job->result;
  const QString name = FileName(job->music.path);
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
    if (!job->apply_to_settings && document_->music()) {
      previous_ = document_->music();
      document_->SetMusic(nullptr);
    }
    return;
  }
  auto data = std::make_shared<const MusicData>(std::move(result).value());
  if (document_->music()) previous_ = document_->music();
  document_->SetMusic(data);
  if (job->apply_to_settings) {
    PipelineSettings settings = document_->settings();
    settings.music = job->music;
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
    track_->setMusic(music);
    if (music) {
      // Strong markers where patterns start: every b-th beat from the downbeat, b = the plan's
      // beats per pattern (the user's choice, else 4 until a plan exists).
      int beats = plan != nullptr ? plan->beats_per_pattern : 0;
      if (beats <= 0 && settings) beats = settings->beats_per_pattern.value_or(4);
      const double downbeat_s = settings ? settings->downbeat_s : 0.0;
      track_->setDownbeats(DownbeatIndices(music->analysis->tempo.beat_times_s, downbeat_s, beats));
    }
    track_->setPlayheadFrame(document_->current_frame());
  }
  if (inspector_ != nullptr) {
    if (!music) {
      inspector_->setTempoInfo(QString());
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
      inspector_->setTempoInfo(text);
    }
  }
}

QWidget* MusicController::CreateStatusWidget(QWidget* parent) {
  auto* widget = new QWidget(parent);
  widget->setObjectName(QStringLiteral("musicStatus"));
  auto* layout = new QHBoxLayout(widget);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(6);
  auto* label = new QLabel(widget);
  label->setFixedWidth(220);  // fixed: progress text must not re-layout the window
  label->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  auto* progress = new QProgressBar(widget);
  progress->setRange(0, 1000);
  progress->setTextVisible(false);
  progress->setFixedWidth(120);
  progress->setFixedHeight(12);
  auto* cancel = new QToolButton(widget);
  cancel->setObjectName(QStringLiteral("musicCancel"));
  cancel->setText(tr("Cancel"));
  cancel->setToolTip(tr("Stop analysing the music; the previous music stays"));
  cancel->setAutoRaise(true);
  layout->addWidget(label);
  layout->addWidget(progress);
  layout->addWidget(cancel);
  QSizePolicy policy = widget->sizePolicy();
  policy.setRetainSizeWhenHidden(true);
  widget->setSizePolicy(policy);
  widget->setVisible(busy());
  connect(cancel, &QToolButton::clicked, this, &MusicController::Cancel);
  connect(this, &MusicController::busyChanged, widget, [widget, progress](bool busy) {
    widget->setVisible(busy);
    if (busy) progress->setValue(0);
  });
  connect(this, &MusicController::progressChanged, widget,
          [label, progress](double fraction, const QString& text) {
            label->setText(label->fontMetrics().elidedText(text + QStringLiteral("…"),
                                                           Qt::ElideMiddle, label->width()));
            progress->setValue(static_cast<int>(std::lround(fraction * 1000.0)));
          });
  return widget;
}

}  // namespace choros::ui
