// TransportBar: play controls, frame slider, frame counter (frame / total, time), loop toggle and
// playback speed presets. Buttons use the actions it is given (the PlaybackController's), so
// tooltips show the same shortcuts as the menus. Shows what it is told (SetClip, SetFrame, SetRate)
// and asks for changes through its signals; TransportBinding (ui/controllers) connects it to the
// document and the playback.
#pragma once

#include <QWidget>
#include <vector>

class QAction;
class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;
class QToolButton;

namespace choros::ui {

// The buttons' actions, left to right.
struct TransportActions {
  QAction* to_start = nullptr;
  QAction* step_back = nullptr;
  QAction* play_pause = nullptr;
  QAction* step_forward = nullptr;
  QAction* to_end = nullptr;
  QAction* loop = nullptr;
};

class TransportBar : public QWidget {
  Q_OBJECT

 public:
  // `speed_presets`: the speed box's choices (1.0 selected at first). No clip until SetClip.
  TransportBar(const TransportActions& actions, const std::vector<double>& speed_presets,
               QWidget* parent = nullptr);

  // The displayed clip's length and rate (0 frames: none; the bar is then disabled).
  void SetClip(int frame_count, double frame_rate_hz, int current_frame);
  void SetFrame(int frame);
  // The playback's signed rate, whether it plays and its shuttle multiplier (the rate shows while
  // playing in shuttle or backwards).
  void SetRate(double rate, bool playing, int shuttle);

  QSlider* slider() { return slider_; }
  QSpinBox* frame_box() { return frame_box_; }
  QComboBox* speed_box() { return speed_box_; }
  [[nodiscard]] QString counter_text() const;

 signals:
  // The user moved the slider or typed a frame.
  void frameRequested(int frame);
  // The user picked a speed preset.
  void speedChosen(double speed);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  // Sets the tool tips with tr() again (on QEvent::LanguageChange).
  void Retranslate();
  void ShowTime();
  void ShowRate();
  QToolButton* AddButton(QAction* action);

  int frame_count_ = 0;
  double frame_rate_hz_ = 0.0;
  int frame_ = 0;
  double rate_ = 1.0;
  bool playing_ = false;
  int shuttle_ = 1;
  QSlider* slider_ = nullptr;
  QSpinBox* frame_box_ = nullptr;
  QLabel* total_label_ = nullptr;
  QLabel* time_label_ = nullptr;
  QLabel* rate_label_ = nullptr;
  QComboBox* speed_box_ = nullptr;
};

}  // namespace choros::ui
