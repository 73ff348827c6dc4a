// SpectrumPlot: the FFT amplitude A(k) of a take against cycles per take (bottom axis) and period
// seconds (top axis), with the search band shaded, the chosen p marked and the alternative peaks
// (often harmonics: the step instead of the figure) as clickable points. Clicking a peak emits
// periodsPicked(p); the owner re-runs the segmentation with that period count.
#pragma once

#include <QWidget>
#include <optional>

#include "ui/models/view_data.h"

class QChart;
class QLineSeries;
class QScatterSeries;

namespace choros::ui {

class MarkedChartView;

class SpectrumPlot : public QWidget {
  Q_OBJECT

 public:
  explicit SpectrumPlot(QWidget* parent = nullptr);

  void setSpectrum(SpectrumData spectrum);  // an empty amplitude clears the plot
  [[nodiscard]] const SpectrumData& spectrum() const { return spectrum_; }
  [[nodiscard]] MarkedChartView* chartView() const { return chart_view_; }
  // Viewport position (of chartView()) of the point drawn for a period count, if drawn.
  [[nodiscard]] std::optional<QPointF> peakPosition(int periods) const;
  // The clickable peak within `tolerance_px` of a viewport position.
  [[nodiscard]] std::optional<int> peakAt(QPointF viewport_pos, double tolerance_px = 10.0) const;

 signals:
  void periodsPicked(int periods);

 private:
  void rebuild();
  void onPressed(QPointF viewport_pos, Qt::MouseButton button);

  SpectrumData spectrum_;
  QChart* chart_ = nullptr;
  MarkedChartView* chart_view_ = nullptr;
};

}  // namespace choros::ui
