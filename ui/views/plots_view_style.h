// Shared look of the analysis plots (Qt Charts): the editor's dark palette on a chart, and a chart
// view that paints vertical frame / bin markers (seams, the chosen period, search band) on top of
// the plot area without one series per marker.
#pragma once

#include <QChartView>
#include <QColor>
#include <QString>
#include <vector>

class QChart;
class QValueAxis;

namespace choros::ui {

void StyleChart(QChart* chart, const QPalette& palette);
void StyleAxis(QAbstractAxis* axis, const QPalette& palette, const QString& title);

// Axis titles and the legend take about 60 px of height that a short plot (the plots dock shares
// its column with the graph) does not have: Qt Charts then elides every tick label and title to
// "…". A chart view lower than this shows neither (the plots put what they said elsewhere).
inline constexpr int kChartDecorationsMinHeight = 220;
// Shows or hides the axis titles and the legend of `chart` for a view `view_height` px high;
// true when they are shown.
bool FitChartDecorations(QChart* chart, int view_height);

struct ChartMarker {
  double x = 0.0;  // in the chart's x units
  QColor color;
  Qt::PenStyle style = Qt::SolidLine;
  double width = 1.0;
  QString label;  // drawn at the top of the line (empty = none)
};

// A vertical band [begin_x, end_x) shaded lighter than the plot area (e.g. the FFT search band).
struct ChartBand {
  double begin_x = 0.0;
  double end_x = 0.0;
  QColor color;
};

class MarkedChartView : public QChartView {
  Q_OBJECT

 public:
  explicit MarkedChartView(QChart* chart, QWidget* parent = nullptr);
  void SetMarkers(std::vector<ChartMarker> markers);
  void SetBand(std::optional<ChartBand> band);
  [[nodiscard]] const std::vector<ChartMarker>& markers() const { return markers_; }
  // Viewport position of a chart value (for hit tests and tests).
  [[nodiscard]] QPointF ValueToViewport(QPointF value) const;

 signals:
  void pressedAt(QPointF viewport_pos, Qt::MouseButton button);

 protected:
  void drawForeground(QPainter* painter, const QRectF& rect) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  std::vector<ChartMarker> markers_;
  std::optional<ChartBand> band_;
};

}  // namespace choros::ui
