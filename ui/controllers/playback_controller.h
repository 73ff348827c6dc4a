// PlaybackController: the transport's behaviour and its window-wide shortcuts (editor conventions):
// Space play/pause, J/K/L shuttle (repeated J or L doubles the rate up to 4x), K pause, Left/Right
// step, Shift+Left/Right start/end, Up/Down previous/next pattern boundary, loop toggle, speed
// presets. Playback follows wall-clock time (QElapsedTimer) at the clip's frame rate times the
// rate, so slow frames are skipped rather than slowing the dance down.
#pragma once

#include <QAction>
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <vector>

namespace choros::ui {

class Document;

class PlaybackController : public QObject {
  Q_OBJECT

 public:
  explicit PlaybackController(Document* document, QObject* parent = nullptr);

  [[nodiscard]] bool playing() const { return playing_; }
  // Signed playback rate: direction * shuttle multiplier * speed preset.
  [[nodiscard]] double rate() const;
  [[nodiscard]] double speed() const { return speed_; }
  [[nodiscard]] int shuttle() const { return shuttle_; }
  [[nodiscard]] bool loop() const { return loop_; }
  static const std::vector<double>& SpeedPresets();

  QAction* play_pause_action() { return play_pause_; }
  QAction* shuttle_back_action() { return shuttle_back_; }
  QAction* pause_action() { return pause_; }
  QAction* shuttle_forward_action() { return shuttle_forward_; }
  QAction* step_back_action() { return step_back_; }
  QAction* step_forward_action() { return step_forward_; }
  QAction* to_start_action() { return to_start_; }
  QAction* to_end_action() { return to_end_; }
  QAction* previous_boundary_action() { return previous_boundary_; }
  QAction* next_boundary_action() { return next_boundary_; }
  QAction* loop_action() { return loop_action_; }
  // Every action above, in menu order.
  [[nodiscard]] std::vector<QAction*> actions() const;
  // Sets the actions' texts with tr() again (the main window calls it on a language change).
  void Retranslate();

 public slots:
  void Play();
  void Pause();
  void TogglePlay();
  void ShuttleForward();
  void ShuttleBack();
  void Step(int frames);
  void GoToStart();
  void GoToEnd();
  void GoToPreviousBoundary();
  void GoToNextBoundary();
  void SetLoop(bool loop);
  void SetSpeed(double speed);

 signals:
  void playingChanged(bool playing);
  void rateChanged(double rate);
  void loopChanged(bool loop);

 private:
  QAction* MakeAction(const QKeySequence& key, const QString& icon = {});
  void StartClock();
  void Tick();
  void SetPlaying(bool playing);

  Document* document_;
  QTimer timer_;
  QElapsedTimer clock_;
  int anchor_frame_ = 0;   // frame at clock start
  int ticked_frame_ = -1;  // last frame Tick() set
  bool playing_ = false;
  int direction_ = 1;  // +1 forward, -1 backward
  int shuttle_ = 1;    // 1, 2, 4
  double speed_ = 1.0;
  bool loop_ = true;

  QAction* play_pause_ = nullptr;
  QAction* shuttle_back_ = nullptr;
  QAction* pause_ = nullptr;
  QAction* shuttle_forward_ = nullptr;
  QAction* step_back_ = nullptr;
  QAction* step_forward_ = nullptr;
  QAction* to_start_ = nullptr;
  QAction* to_end_ = nullptr;
  QAction* previous_boundary_ = nullptr;
  QAction* next_boundary_ = nullptr;
  QAction* loop_action_ = nullptr;
};

}  // namespace choros::ui
