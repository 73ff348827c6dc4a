#include "ui/views/task_status_widget.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QStyle>
#include <QStyleOptionProgressBar>
#include <QToolButton>
#include <algorithm>
#include <cmath>

namespace choros::ui {

ProgressStrip::ProgressStrip(QWidget* parent) : QWidget(parent) {}

void ProgressStrip::SetFraction(double fraction) {
  const int permille = std::isfinite(fraction)
                           ? static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000))
                           : 0;
  if (permille == permille_) return;
  permille_ = permille;
  update();
}

void ProgressStrip::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  QStyleOptionProgressBar option;
  option.initFrom(this);
  option.minimum = 0;
  option.maximum = 1000;
  option.progress = permille_;
  option.textVisible = false;
  option.state |= QStyle::State_Horizontal;
  style()->drawControl(QStyle::CE_ProgressBar, &option, &painter, this);
}

QString TaskStatusWidget::label_text() const { return label_->text(); }

void TaskStatusWidget::SetBusy(bool busy) {
  if (busy) progress_->SetFraction(0.0);
  label_->setVisible(busy);
  progress_->setVisible(busy);
  cancel_->setVisible(busy);
}

void TaskStatusWidget::ShowProgress(double fraction, const QString& label) {
  label_->setText(label + QStringLiteral("…"));
  progress_->SetFraction(fraction);
}

QString TaskStatusWidget::RecomputeCancelTip() {
  return tr("Stop the running recompute; the last result stays on screen");
}

void TaskStatusWidget::Build(std::function<QString()> cancel_tip) {
  cancel_tip_ = std::move(cancel_tip);
  setObjectName(QStringLiteral("taskStatus"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(6);
  label_ = new QLabel(this);
  // A fixed size: progress text changes must not re-layout the window (with software OpenGL a
  // relayout that resizes the viewport costs a full repaint of the window).
  // (Width and height: a label fixed in one direction only still re-layouts on every setText.)
  label_->setFixedSize(220, label_->sizeHint().height());
  label_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  progress_ = new ProgressStrip(this);
  progress_->setFixedSize(160, 12);
  cancel_ = new QToolButton(this);
  Retranslate();
  cancel_->setAutoRaise(true);
  cancel_->setFixedSize(cancel_->sizeHint());
  for (QWidget* child : {static_cast<QWidget*>(label_), static_cast<QWidget*>(progress_),
                         static_cast<QWidget*>(cancel_)}) {
    QSizePolicy policy = child->sizePolicy();
    policy.setRetainSizeWhenHidden(true);
    child->setSizePolicy(policy);
    layout->addWidget(child);
  }
  // This widget always stays visible at one fixed size; a recompute starting or ending shows or
  // hides its children. (Showing a widget always invalidates its parent's layout: were this one
  // shown and hidden, the status bar and with it the whole window would re-layout each time.)
  setFixedSize(layout->sizeHint());
  SetBusy(false);
}

void TaskStatusWidget::Retranslate() {
  cancel_->setText(tr("Cancel"));
  cancel_->setToolTip(cancel_tip_ ? cancel_tip_() : QString());
}

void TaskStatusWidget::changeEvent(QEvent* event) {
  if (cancel_ != nullptr && event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

}  // namespace choros::ui
