// TransportBar: play controls, frame slider, frame counter (frame / total, time), loop toggle and
// playback speed presets. Buttons use the PlaybackController's actions, so tooltips show the same
// shortcuts as the menus.
#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;
class QToolButton;

namespace choros::ui {

class Document;
class PlaybackController;

class TransportBar : public QWidget {
  Q_OBJECT

 public:
  TransportBar(Document* document, PlaybackController* playback, QWidget* parent = nullptr);

  QSlider* slider() { return slider_; }
  QSpinBox* frame_box() { return frame_box_; }
  QComboBox* speed_box() { return speed_box_; }
  [[nodiscard]] QString counter_text() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  // Sets the tool tips with tr() again (on QEvent::LanguageChange).
  void Retranslate();
  void OnClipChanged();
  void OnFrameChanged(int frame);
  void OnRateChanged();
  QToolButton* AddButton(class QAction* action);

  Document* document_;
  PlaybackController* playback_;
  QSlider* slider_ = nullptr;
  QSpinBox* frame_box_ = nullptr;
  QLabel* total_label_ = nullptr;
  QLabel* time_label_ = nullptr;
  QLabel* rate_label_ = nullptr;
  QComboBox* speed_box_ = nullptr;
};

}  // namespace choros::ui
