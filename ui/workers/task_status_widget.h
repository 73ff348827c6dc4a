// TaskStatusWidget: the status-bar face of the RecomputeController: stage name, progress bar and a
// Cancel button, visible only while a recompute runs.
#pragma once

#include <QWidget>

class QLabel;
class QProgressBar;
class QToolButton;

namespace choros::ui {

class RecomputeController;

class TaskStatusWidget : public QWidget {
  Q_OBJECT

 public:
  explicit TaskStatusWidget(RecomputeController* recompute, QWidget* parent = nullptr);
  QToolButton* cancel_button() { return cancel_; }
  QProgressBar* progress_bar() { return progress_; }

 private:
  QLabel* label_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancel_ = nullptr;
};

}  // namespace choros::ui
