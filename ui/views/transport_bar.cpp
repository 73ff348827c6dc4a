#include "ui/views/transport_bar.h"

#include <QAction>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/util/number_format.h"

namespace choros::ui {
namespace {

QString SpeedText(double speed) { return QStringLiteral("%1×").arg(FormatSignificant(speed, 6)); }

}  // namespace

TransportBar::TransportBar(const TransportActions& actions,
                           const std::vector<double>& speed_presets, QWidget* parent)
    : QWidget(parent) {
  setObjectName(QStringLiteral("transportBar"));
  // Two rows: the frame slider alone across the whole width, the controls below it. On one row the
  // controls (about 600 px) left the slider a stub once the docks narrowed the central area.
  auto* rows = new QVBoxLayout(this);
  rows->setContentsMargins(8, 2, 8, 4);
  rows->setSpacing(0);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("frameSlider"));
  slider_->setFocusPolicy(Qt::NoFocus);
  rows->addWidget(slider_);
  auto* layout = new QHBoxLayout();
  layout->setSpacing(4);
  rows->addLayout(layout);

  layout->addWidget(AddButton(actions.to_start));
  layout->addWidget(AddButton(actions.step_back));
  QToolButton* play = AddButton(actions.play_pause);
  play->setIconSize(QSize(26, 26));
  layout->addWidget(play);
  layout->addWidget(AddButton(actions.step_forward));
  layout->addWidget(AddButton(actions.to_end));
  layout->addSpacing(12);

  // Fixed sizes for everything that changes while playing: a widget whose size may change makes
  // the whole window re-layout (and, with software OpenGL, repaint) on every frame.
  frame_box_ = new QSpinBox(this);
  frame_box_->setObjectName(QStringLiteral("frameBox"));
  frame_box_->setKeyboardTracking(false);
  frame_box_->setAlignment(Qt::AlignRight);
  frame_box_->setButtonSymbols(QAbstractSpinBox::NoButtons);
  frame_box_->setFixedSize(
      std::max(72, frame_box_->fontMetrics().horizontalAdvance(QStringLiteral("0000000")) + 16),
      frame_box_->sizeHint().height());
  layout->addWidget(frame_box_);
  total_label_ = new QLabel(this);
  total_label_->setObjectName(QStringLiteral("totalLabel"));
  total_label_->setFixedSize(
      total_label_->fontMetrics().horizontalAdvance(QStringLiteral("/ 0000000")) + 4,
      total_label_->sizeHint().height());
  layout->addWidget(total_label_);
  layout->addSpacing(8);
  time_label_ = new QLabel(this);
  time_label_->setObjectName(QStringLiteral("timeLabel"));
  time_label_->setFixedSize(std::max(120, time_label_->fontMetrics().horizontalAdvance(
                                              QStringLiteral("00000.00 / 00000.00 s")) +
                                              8),
                            time_label_->sizeHint().height());
  layout->addWidget(time_label_);
  layout->addStretch(1);

  layout->addWidget(AddButton(actions.loop));
  speed_box_ = new QComboBox(this);
  speed_box_->setObjectName(QStringLiteral("speedBox"));
  speed_box_->setFocusPolicy(Qt::NoFocus);
  for (const double speed : speed_presets) {
    speed_box_->addItem(SpeedText(speed), speed);
  }
  speed_box_->setCurrentIndex(speed_box_->findData(1.0));
  layout->addWidget(speed_box_);
  rate_label_ = new QLabel(this);
  rate_label_->setFixedSize(
      std::max(56, rate_label_->fontMetrics().horizontalAdvance(QStringLiteral("◀ 16×")) + 8),
      rate_label_->sizeHint().height());
  layout->addWidget(rate_label_);

  connect(slider_, &QSlider::valueChanged, this, &TransportBar::frameRequested);
  connect(frame_box_, qOverload<int>(&QSpinBox::valueChanged), this, &TransportBar::frameRequested);
  connect(speed_box_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int index) { emit speedChosen(speed_box_->itemData(index).toDouble()); });
  SetClip(0, 0.0, 0);
  ShowRate();
  Retranslate();
}

QToolButton* TransportBar::AddButton(QAction* action) {
  auto* button = new QToolButton(this);
  button->setDefaultAction(action);
  button->setAutoRaise(true);
  button->setFocusPolicy(Qt::NoFocus);
  button->setIconSize(QSize(20, 20));
  return button;
}

void TransportBar::SetClip(int frame_count, double frame_rate_hz, int current_frame) {
  frame_count_ = frame_count;
  frame_rate_hz_ = frame_rate_hz;
  const int count = frame_count_;
  const QSignalBlocker block_slider(slider_);
  const QSignalBlocker block_box(frame_box_);
  slider_->setRange(0, std::max(0, count - 1));
  frame_box_->setRange(0, std::max(0, count - 1));
  total_label_->setText(QStringLiteral("/ %1").arg(count));
  setEnabled(count > 0);
  SetFrame(current_frame);
}

void TransportBar::SetFrame(int frame) {
  frame_ = frame;
  {
    const QSignalBlocker block_slider(slider_);
    const QSignalBlocker block_box(frame_box_);
    slider_->setValue(frame);
    frame_box_->setValue(frame);
  }
  ShowTime();
}

void TransportBar::SetRate(double rate, bool playing, int shuttle) {
  rate_ = rate;
  playing_ = playing;
  shuttle_ = shuttle;
  ShowRate();
}

void TransportBar::ShowTime() {
  const double fps = frame_rate_hz_ > 0.0 ? frame_rate_hz_ : 1.0;  // no clip: 0 frames anyway
  time_label_->setText(
      tr("%1 / %2 s").arg(FormatFixed(frame_ / fps, 2), FormatFixed(frame_count_ / fps, 2)));
}

void TransportBar::ShowRate() {
  const double rate = rate_;
  const bool show = playing_ && (shuttle_ != 1 || rate < 0);
  rate_label_->setText(show ? QStringLiteral("%1%2×").arg(rate < 0 ? "◀ " : "▶ ",
                                                          FormatSignificant(std::abs(rate), 6))
                            : QString());
}

void TransportBar::Retranslate() {
  slider_->setToolTip(
      tr("Current frame (Left/Right step, Shift+Left/Right start/end, "
         "Up/Down pattern boundaries, Alt+wheel in the viewport scrubs)"));
  frame_box_->setToolTip(tr("Current frame (0-based)"));
  speed_box_->setToolTip(tr("Playback speed (J/K/L shuttle multiplies it)"));
  rate_label_->setToolTip(tr("Shuttle rate"));
}

void TransportBar::changeEvent(QEvent* event) {
  if (speed_box_ != nullptr && event->type() == QEvent::LanguageChange) Retranslate();
  // The texts hold numbers: rebuild them in the new locale.
  if (speed_box_ != nullptr &&
      (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange)) {
    for (int i = 0; i < speed_box_->count(); ++i) {
      speed_box_->setItemText(i, SpeedText(speed_box_->itemData(i).toDouble()));
    }
    ShowTime();
    ShowRate();
  }
  QWidget::changeEvent(event);
}

QString TransportBar::counter_text() const {
  return QStringLiteral("%1 %2 %3")
      .arg(frame_box_->value())
      .arg(total_label_->text(), time_label_->text());
}

}  // namespace choros::ui
