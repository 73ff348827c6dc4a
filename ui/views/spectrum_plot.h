// SpectrumPlot: the FFT amplitude A(k) of a take against cycles per take (bottom axis) and period
// seconds (top axis), with the search band shaded, the chosen p marked and the alternative peaks
// (often harmonics: the step instead of the figure) as clickable points. Clicking a peak emits
// periodsPicked(p); the owner re-runs the segmentation with that period count.
#pragma once

#include <QWidget>
#include <optional>
#include <utility>
#include <vector>

#include "ui/data/view_data.h"

class QCategoryAxis;
class QChart;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace choros::ui {

class MarkedChartView;

class SpectrumPlot : public QWidget {
  Q_OBJECT

 public:
  explicit SpectrumPlot(QWidget* parent = nullptr);

  void SetSpectrum(SpectrumData spectrum);  // an empty amplitude clears the plot
  [[nodiscard]] const SpectrumData& spectrum() const { return spectrum_; }
  [[nodiscard]] MarkedChartView* chart_view() const { return chart_view_; }
  // Viewport position (of chart_view()) of the point drawn for a period count, if drawn.
  [[nodiscard]] std::optional<QPointF> PeakPosition(int periods) const;
  // The clickable peak within `tolerance_px` of a viewport position.
  [[nodiscard]] std::optional<int> PeakAt(QPointF viewport_pos, double tolerance_px = 10.0) const;
  // The axis labels as laid out for the current width (tests check they never crowd): the bottom
  // axis' tick interval in cycles, and the top axis' labels at their cycle positions.
  [[nodiscard]] double CycleTickInterval() const;
  [[nodiscard]] std::vector<std::pair<QString, double>> PeriodLabels() const;
  // Why the marked p is not the tallest peak (empty when it is), as the plot's title says it.
  [[nodiscard]] QString ChoiceText() const;

 signals:
  void periodsPicked(int periods);

 protected:
  void changeEvent(QEvent* event) override;  // rebuilds the texts for a new language or locale

 private:
  void Retranslate();  // the tool tip (Rebuild() does the chart's texts)
  void Rebuild();
  // Spaces the bottom ticks and the top period labels for the plot's width, and drops the axis
  // titles when the plot is short, so that a small dock shows fewer labels instead of elided
  // ones ("2…").
  void LayoutAxisLabels();
  void OnPressed(QPointF viewport_pos, Qt::MouseButton button);

  SpectrumData spectrum_;
  QChart* chart_ = nullptr;
  MarkedChartView* chart_view_ = nullptr;
  QValueAxis* cycle_axis_ = nullptr;  // owned by chart_; null while empty
  QCategoryAxis* period_axis_ = nullptr;
  QValueAxis* amplitude_axis_ = nullptr;
  int last_bin_ = 0;
  double labelled_plot_px_ = 0.0;  // the plot width the labels were spaced for
};

}  // namespace choros::ui
