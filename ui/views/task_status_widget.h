// TaskStatusWidget: the status-bar face of a background task (the RecomputeController, the
// ClipLoader and the other loaders: anything with their signals): stage name, progress bar and a
// Cancel button, visible only while the task runs. Progress reports (up to ten a second) never
// re-layout or synchronously repaint the window: every child has a fixed size, and the bar is a
// ProgressStrip (QProgressBar::setValue calls repaint(), which with an OpenGL viewport in the
// window composites the whole window on the spot, on top of the next played frame).
#pragma once

#include <QToolButton>
#include <QWidget>
#include <functional>
#include <utility>

class QLabel;

namespace choros::ui {

// A horizontal progress bar drawn with the style's CE_ProgressBar, repainted by update().
class ProgressStrip : public QWidget {
  Q_OBJECT

 public:
  explicit ProgressStrip(QWidget* parent = nullptr);
  // `fraction` in [0, 1] (clamped); repaints only when the drawn permille changes.
  void SetFraction(double fraction);
  [[nodiscard]] double fraction() const { return permille_ / 1000.0; }

 protected:
  void paintEvent(class QPaintEvent* event) override;

 private:
  int permille_ = 0;
};

class TaskStatusWidget : public QWidget {
  Q_OBJECT

 public:
  // The face of a task: `Source` has the signals busyChanged(bool) and
  // progressChanged(double fraction, const QString& label) and a Cancel() member; `cancel_tip`
  // gives the Cancel button's tool tip (called again, with tr() inside, on a language change).
  template <typename Source>
  TaskStatusWidget(Source* source, std::function<QString()> cancel_tip, QWidget* parent = nullptr)
      : QWidget(parent) {
    Build(std::move(cancel_tip));
    connect(cancel_, &QToolButton::clicked, source, &Source::Cancel);
    connect(source, &Source::busyChanged, this, &TaskStatusWidget::SetBusy);
    connect(source, &Source::progressChanged, this, &TaskStatusWidget::ShowProgress);
  }
  // The Cancel button's tool tip for the RecomputeController.
  static QString RecomputeCancelTip();
  QToolButton* cancel_button() { return cancel_; }
  ProgressStrip* progress_bar() { return progress_; }
  [[nodiscard]] QString label_text() const;
  // True while the stage name, bar and Cancel show.
  [[nodiscard]] bool busy_shown() const { return cancel_->isVisibleTo(this); }

 protected:
  void changeEvent(QEvent* event) override;  // LanguageChange: Retranslate()

 private:
  void Build(std::function<QString()> cancel_tip);
  void Retranslate();
  void SetBusy(bool busy);
  void ShowProgress(double fraction, const QString& label);
  QLabel* label_ = nullptr;
  ProgressStrip* progress_ = nullptr;
  QToolButton* cancel_ = nullptr;
  std::function<QString()> cancel_tip_;
};

}  // namespace choros::ui
