#include "ui/workers/task_status_widget.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>
#include <cmath>

#include "ui/workers/recompute_controller.h"

namespace choros::ui {

TaskStatusWidget::TaskStatusWidget(RecomputeController* recompute, QWidget* parent)
    : QWidget(parent) {
  setObjectName(QStringLiteral("taskStatus"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(6);
  label_ = new QLabel(this);
  // A fixed size: progress text changes must not re-layout the window (with software OpenGL a
  // relayout that resizes the viewport costs a full repaint of the window).
  label_->setFixedWidth(220);
  label_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  progress_->setFixedWidth(160);
  progress_->setFixedHeight(12);
  cancel_ = new QToolButton(this);
  cancel_->setText(tr("Cancel"));
  cancel_->setToolTip(tr("Stop the running recompute; the last result stays on screen"));
  cancel_->setAutoRaise(true);
  layout->addWidget(label_);
  layout->addWidget(progress_);
  layout->addWidget(cancel_);
  // Keep the space while hidden, so showing it when a recompute starts does not re-layout the window.
  QSizePolicy policy = sizePolicy();
  policy.setRetainSizeWhenHidden(true);
  setSizePolicy(policy);
  setVisible(false);

  connect(cancel_, &QToolButton::clicked, recompute, &RecomputeController::Cancel);
  connect(recompute, &RecomputeController::busyChanged, this, [this](bool busy) {
    setVisible(busy);
    if (busy) progress_->setValue(0);
  });
  connect(recompute, &RecomputeController::progressChanged, this,
          [this](double fraction, const QString& label) {
            label_->setText(label + QStringLiteral("…"));
            progress_->setValue(static_cast<int>(std::lround(fraction * 1000.0)));
          });
}

}  // namespace choros::ui
