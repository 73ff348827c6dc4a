#include "ui/controllers/playback_controller.h"

#include <algorithm>
#include <cmath>

#include "core/motion/clip.h"
#include "ui/document/document.h"
#include "ui/views/transport_icons.h"

namespace choros::ui {

PlaybackController::PlaybackController(Document* document, QObject* parent)
    : QObject(parent), document_(document) {
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.setInterval(8);
  connect(&timer_, &QTimer::timeout, this, &PlaybackController::Tick);

  play_pause_ = MakeAction(QKeySequence(Qt::Key_Space), QStringLiteral("play"));
  connect(play_pause_, &QAction::triggered, this, &PlaybackController::TogglePlay);
  shuttle_back_ = MakeAction(QKeySequence(Qt::Key_J));
  connect(shuttle_back_, &QAction::triggered, this, &PlaybackController::ShuttleBack);
  pause_ = MakeAction(QKeySequence(Qt::Key_K));
  connect(pause_, &QAction::triggered, this, &PlaybackController::Pause);
  shuttle_forward_ = MakeAction(QKeySequence(Qt::Key_L));
  connect(shuttle_forward_, &QAction::triggered, this, &PlaybackController::ShuttleForward);
  step_back_ = MakeAction(QKeySequence(Qt::Key_Left), QStringLiteral("step_back"));
  connect(step_back_, &QAction::triggered, this, [this] { Step(-1); });
  step_forward_ = MakeAction(QKeySequence(Qt::Key_Right), QStringLiteral("step_forward"));
  connect(step_forward_, &QAction::triggered, this, [this] { Step(1); });
  to_start_ =
      MakeAction(QKeySequence(Qt::ShiftModifier | Qt::Key_Left), QStringLiteral("to_start"));
  connect(to_start_, &QAction::triggered, this, &PlaybackController::GoToStart);
  to_end_ = MakeAction(QKeySequence(Qt::ShiftModifier | Qt::Key_Right), QStringLiteral("to_end"));
  connect(to_end_, &QAction::triggered, this, &PlaybackController::GoToEnd);
  previous_boundary_ = MakeAction(QKeySequence(Qt::Key_Up));
  connect(previous_boundary_, &QAction::triggered, this, &PlaybackController::GoToPreviousBoundary);
  next_boundary_ = MakeAction(QKeySequence(Qt::Key_Down));
  connect(next_boundary_, &QAction::triggered, this, &PlaybackController::GoToNextBoundary);
  loop_action_ = MakeAction(QKeySequence(Qt::ControlModifier | Qt::Key_L), QStringLiteral("loop"));
  loop_action_->setCheckable(true);
  loop_action_->setChecked(loop_);
  connect(loop_action_, &QAction::toggled, this, &PlaybackController::SetLoop);
  Retranslate();

  connect(document_, &Document::displayedClipChanged, this, [this] {
    if (playing_) StartClock();
  });
  // A frame set by someone else (slider, timeline click) while playing restarts the clock there.
  connect(document_, &Document::currentFrameChanged, this, [this](int frame) {
    if (playing_ && frame != ticked_frame_) StartClock();
  });
}

QAction* PlaybackController::MakeAction(const QKeySequence& key, const QString& icon) {
  auto* action = new QAction(this);
  action->setShortcut(key);
  action->setShortcutContext(Qt::WindowShortcut);
  if (!icon.isEmpty()) action->setIcon(TransportIcon(icon));
  return action;
}

void PlaybackController::Retranslate() {
  const std::pair<QAction*, QString> texts[] = {
      {play_pause_, tr("Play / Pause")},
      {shuttle_back_, tr("Shuttle Backward")},
      {pause_, tr("Pause")},
      {shuttle_forward_, tr("Shuttle Forward")},
      {step_back_, tr("Previous Frame")},
      {step_forward_, tr("Next Frame")},
      {to_start_, tr("Go to Start")},
      {to_end_, tr("Go to End")},
      {previous_boundary_, tr("Previous Pattern Boundary")},
      {next_boundary_, tr("Next Pattern Boundary")},
      {loop_action_, tr("Loop Playback")},
  };
  for (const auto& [action, text] : texts) {
    action->setText(text);
    action->setToolTip(
        QStringLiteral("%1 (%2)").arg(text, action->shortcut().toString(QKeySequence::NativeText)));
  }
}

std::vector<QAction*> PlaybackController::actions() const {
  return {play_pause_,        shuttle_back_,  pause_,      shuttle_forward_,
          step_back_,         step_forward_,  to_start_,   to_end_,
          previous_boundary_, next_boundary_, loop_action_};
}

const std::vector<double>& PlaybackController::SpeedPresets() {
  static const std::vector<double> presets = {0.25, 0.5, 0.75, 1.0, 1.5, 2.0};
  return presets;
}

double PlaybackController::rate() const { return direction_ * shuttle_ * speed_; }

void PlaybackController::SetPlaying(bool playing) {
  if (playing == playing_) return;
  playing_ = playing;
  play_pause_->setIcon(TransportIcon(playing ? QStringLiteral("pause") : QStringLiteral("play")));
  if (playing) {
    StartClock();
    timer_.start();
  } else {
    timer_.stop();
  }
  emit playingChanged(playing);
}

void PlaybackController::Play() {
  if (document_->frame_count() < 2) return;
  // Play from the start when parked on the last frame, as every player does.
  if (direction_ > 0 && !loop_ && document_->current_frame() >= document_->frame_count() - 1) {
    document_->SetCurrentFrame(0);
  }
  SetPlaying(true);
}

void PlaybackController::Pause() {
  SetPlaying(false);
  if (shuttle_ != 1 || direction_ != 1) {
    shuttle_ = 1;
    direction_ = 1;
    emit rateChanged(rate());
  }
}

void PlaybackController::TogglePlay() {
  if (playing_) {
    Pause();
  } else {
    Play();
  }
}

void PlaybackController::ShuttleForward() {
  if (playing_ && direction_ > 0) {
    shuttle_ = std::min(shuttle_ * 2, 4);
  } else {
    direction_ = 1;
    shuttle_ = 1;
  }
  emit rateChanged(rate());
  if (playing_) {
    StartClock();
  } else {
    Play();
  }
}

void PlaybackController::ShuttleBack() {
  if (playing_ && direction_ < 0) {
    shuttle_ = std::min(shuttle_ * 2, 4);
  } else {
    direction_ = -1;
    shuttle_ = 1;
  }
  emit rateChanged(rate());
  if (playing_) {
    StartClock();
  } else {
    SetPlaying(true);
  }
}

void PlaybackController::Step(int frames) {
  Pause();
  const int count = document_->frame_count();
  if (count == 0) return;
  int target = document_->current_frame() + frames;
  if (loop_) target = ((target % count) + count) % count;
  document_->SetCurrentFrame(target);
}

void PlaybackController::GoToStart() {
  Pause();
  document_->SetCurrentFrame(0);
}

void PlaybackController::GoToEnd() {
  Pause();
  document_->SetCurrentFrame(document_->frame_count() - 1);
}

void PlaybackController::GoToPreviousBoundary() {
  const std::vector<int> boundaries = document_->DisplayedBoundaries();
  const int frame = document_->current_frame();
  int target = 0;
  for (const int b : boundaries) {
    if (b < frame) target = b;
  }
  document_->SetCurrentFrame(target);
  if (playing_) StartClock();
}

void PlaybackController::GoToNextBoundary() {
  const std::vector<int> boundaries = document_->DisplayedBoundaries();
  const int frame = document_->current_frame();
  int target = document_->frame_count() - 1;
  for (const int b : boundaries) {
    if (b > frame && b < target) target = b;
  }
  document_->SetCurrentFrame(target);
  if (playing_) StartClock();
}

void PlaybackController::SetLoop(bool loop) {
  if (loop == loop_) return;
  loop_ = loop;
  loop_action_->setChecked(loop);
  emit loopChanged(loop);
}

void PlaybackController::SetSpeed(double speed) {
  if (!(speed > 0.0) || speed == speed_) return;
  speed_ = speed;
  if (playing_) StartClock();
  emit rateChanged(rate());
}

void PlaybackController::StartClock() {
  anchor_frame_ = document_->current_frame();
  clock_.start();
}

void PlaybackController::Tick() {
  const int count = document_->frame_count();
  if (count < 2) {
    SetPlaying(false);
    return;
  }
  const double elapsed_s = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
  const double advanced = elapsed_s * document_->frame_rate_hz() * rate();
  int target = anchor_frame_ + static_cast<int>(std::floor(advanced));
  if (target < 0 || target >= count) {
    if (!loop_) {
      document_->SetCurrentFrame(target < 0 ? 0 : count - 1);
      Pause();
      return;
    }
    target = ((target % count) + count) % count;
  }
  ticked_frame_ = target;
  document_->SetCurrentFrame(target);
}

}  // namespace choros::ui
