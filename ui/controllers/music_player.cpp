#include "ui/controllers/music_player.h"

#include <QAction>
#include <QAudioDevice>
#include <QAudioOutput>
#include <QMediaDevices>
#include <QMediaPlayer>
#include <QUrl>
#include <cmath>
#include <cstdlib>

#include "core/motion/clip.h"
#include "ui/controllers/playback_controller.h"
#include "ui/document/document.h"
#include "ui/workers/music_loader.h"

namespace choros::ui {
namespace {

// After a seek or a start the backend needs a moment before position() means anything.
constexpr qint64 kSettleMs = 300;

}  // namespace

MusicPlayer::MusicPlayer(Document* document, PlaybackController* playback, QObject* parent)
    : QObject(parent), document_(document), playback_(playback) {
  setObjectName(QStringLiteral("musicPlayer"));
  mute_ = new QAction(this);
  mute_->setCheckable(true);
  Retranslate();
  connect(mute_, &QAction::toggled, this, [this](bool muted) {
    if (output_ != nullptr) output_->setMuted(muted);
  });
  connect(playback_, &PlaybackController::playingChanged, this, &MusicPlayer::Update);
  connect(playback_, &PlaybackController::rateChanged, this, &MusicPlayer::Update);
  connect(document_, &Document::displayedClipChanged, this, &MusicPlayer::Update);
  connect(document_, &Document::musicChanged, this, &MusicPlayer::Update);
  connect(document_, &Document::currentFrameChanged, this, &MusicPlayer::Update);
}

void MusicPlayer::Retranslate() {
  mute_->setText(tr("Mute Music"));
  mute_->setToolTip(tr("Play the dance without its music"));
}

MusicPlayer::~MusicPlayer() {
  if (player_ != nullptr) player_->stop();
}

qint64 MusicPlayer::TargetPositionMs() const {
  if (!document_->music()) return -1;
  return static_cast<qint64>(
      std::llround(document_->current_frame() / document_->frame_rate_hz() * 1000.0));
}

bool MusicPlayer::EnsurePlayer() {
  if (player_ != nullptr) return true;
  if (player_failed_) return false;
  if (QMediaDevices::audioOutputs().isEmpty()) {
    player_failed_ = true;
    if (!told_silent_) {
      told_silent_ = true;
      emit statusMessage(tr("No audio output device: the dance plays without its music"));
    }
    return false;
  }
  output_ = new QAudioOutput(QMediaDevices::defaultAudioOutput(), this);
  output_->setMuted(mute_->isChecked());
  player_ = new QMediaPlayer(this);
  player_->setAudioOutput(output_);
  connect(
      player_, &QMediaPlayer::errorOccurred, this,
      [this](QMediaPlayer::Error error, const QString& message) {
        if (error == QMediaPlayer::NoError) return;
        emit statusMessage(tr("Music playback failed (%1): the dance plays silently").arg(message));
        sounding_ = false;
        player_->stop();
      });
  return true;
}

void MusicPlayer::LoadSource() {
  const QString path = QString::fromStdString(document_->music()->path);
  if (path == source_path_) return;
  source_path_ = path;
  player_->setSource(QUrl::fromLocalFile(path));
}

void MusicPlayer::Update() {
  const std::shared_ptr<const MusicData>& music = document_->music();
  const qint64 target_ms = TargetPositionMs();
  const bool want = music != nullptr && playback_->playing() && playback_->rate() > 0.0 &&
                    document_->showing_dance() && target_ms >= 0 &&
                    target_ms < static_cast<qint64>(music->duration_s * 1000.0);
  if (!want) {
    if (sounding_ && player_ != nullptr) player_->pause();
    sounding_ = false;
    return;
  }
  if (!EnsurePlayer()) return;
  LoadSource();
  if (std::abs(player_->playbackRate() - playback_->rate()) > 1e-6) {
    player_->setPlaybackRate(playback_->rate());
  }
  if (!sounding_) {
    player_->setPosition(target_ms);
    player_->play();
    sounding_ = true;
    since_seek_.start();
    return;
  }
  if (since_seek_.isValid() && since_seek_.elapsed() < kSettleMs) return;
  // Drift (or a jump: scrub, loop, boundary keys) between the animation's clock and the audio.
  const qint64 drift_ms = player_->position() - target_ms;
  if (std::abs(drift_ms) > kMaxDriftMs) {
    player_->setPosition(target_ms);
    since_seek_.start();
  }
}

}  // namespace choros::ui
