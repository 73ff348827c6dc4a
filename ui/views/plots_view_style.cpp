#include "ui/views/plots_view_style.h"

#include <QAbstractAxis>
#include <QChart>
#include <QLegendMarker>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QRegion>
#include <optional>

namespace choros::ui {

void StyleChart(QChart* chart, const QPalette& palette) {
  chart->setTheme(QChart::ChartThemeDark);
  chart->setBackgroundBrush(palette.color(QPalette::Base));
  chart->setBackgroundRoundness(0);
  chart->setPlotAreaBackgroundBrush(palette.color(QPalette::Base).lighter(115));
  chart->setPlotAreaBackgroundVisible(true);
  chart->setMargins(QMargins(4, 4, 8, 4));
  chart->setAnimationOptions(QChart::NoAnimation);
  // Axis labels in the interface's locale, like every other number shown (decimal comma in Greek).
  // Localized, Qt Charts only understands label formats with a precision ("%.0d", "%.6g", "%.1f"):
  // "%d" or "%g" would give empty labels.
  chart->setLocalizeNumbers(true);
  QLocale locale;
  locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
  chart->setLocale(locale);
  QFont title_font = chart->titleFont();
  title_font.setPointSizeF(10);
  title_font.setBold(true);
  chart->setTitleFont(title_font);
  chart->setTitleBrush(palette.color(QPalette::WindowText));
  chart->legend()->setLabelColor(palette.color(QPalette::WindowText));
  chart->legend()->setAlignment(Qt::AlignBottom);
  QFont legend_font = chart->legend()->font();
  legend_font.setPointSizeF(8.5);
  chart->legend()->setFont(legend_font);
}

void StyleAxis(QAbstractAxis* axis, const QPalette& palette, const QString& title) {
  axis->setTitleText(title);
  axis->setTitleBrush(palette.color(QPalette::PlaceholderText));
  QFont title_font = axis->titleFont();
  title_font.setPointSizeF(8.5);
  title_font.setBold(false);
  axis->setTitleFont(title_font);
  axis->setLabelsColor(palette.color(QPalette::WindowText));
  QFont labels_font = axis->labelsFont();
  labels_font.setPointSizeF(8.5);
  axis->setLabelsFont(labels_font);
  axis->setGridLineColor(palette.color(QPalette::Mid));
  axis->setLinePenColor(palette.color(QPalette::Mid));
}

bool FitChartDecorations(QChart* chart, int view_height) {
  const bool roomy = view_height >= kChartDecorationsMinHeight;
  for (QAbstractAxis* axis : chart->axes()) axis->setTitleVisible(roomy);
  chart->legend()->setVisible(roomy);
  return roomy;
}

MarkedChartView::MarkedChartView(QChart* chart, QWidget* parent) : QChartView(chart, parent) {
  setRenderHint(QPainter::Antialiasing);
  setFrameShape(QFrame::NoFrame);
}

void MarkedChartView::SetMarkers(std::vector<ChartMarker> markers) {
  // A moving playhead changes one marker per played frame: repaint the two thin strips it left
  // and entered, not the whole chart (every series again).
  QRegion dirty;
  bool everything = markers.size() != markers_.size() || chart()->series().isEmpty();
  if (!everything) {
    const QRectF plot = mapFromScene(chart()->mapRectToScene(chart()->plotArea())).boundingRect();
    for (size_t i = 0; i < markers.size(); ++i) {
      const ChartMarker& a = markers_[i];
      const ChartMarker& b = markers[i];
      if (a.x == b.x && a.color == b.color && a.style == b.style && a.width == b.width &&
          a.label == b.label) {
        continue;
      }
      if (!a.label.isEmpty() || !b.label.isEmpty()) {
        everything = true;  // labels are wider than a strip
        break;
      }
      for (const ChartMarker* m : {&a, &b}) {
        const double x = ValueToViewport(QPointF(m->x, 0)).x();
        const double half = m->width / 2 + 2;
        dirty += QRectF(x - half, plot.top() - 1, 2 * half, plot.height() + 2).toAlignedRect();
      }
    }
  }
  markers_ = std::move(markers);
  if (everything) {
    viewport()->update();
  } else if (!dirty.isEmpty()) {
    viewport()->update(dirty);
  }
}

void MarkedChartView::SetBand(std::optional<ChartBand> band) {
  band_ = band;
  viewport()->update();
}

QPointF MarkedChartView::ValueToViewport(QPointF value) const {
  const QPointF scene = chart()->mapToScene(chart()->mapToPosition(value));
  return mapFromScene(scene);
}

void MarkedChartView::drawForeground(QPainter* painter, const QRectF& rect) {
  QChartView::drawForeground(painter, rect);
  if (chart()->series().isEmpty()) return;
  const QRectF plot = chart()->mapRectToScene(chart()->plotArea());
  painter->save();
  painter->setClipRect(plot);
  painter->setRenderHint(QPainter::Antialiasing);
  const auto scene_x = [&](double x) {
    return chart()->mapToScene(chart()->mapToPosition(QPointF(x, 0))).x();
  };
  if (band_) {
    const double x0 = std::max(scene_x(band_->begin_x), plot.left());
    const double x1 = std::min(scene_x(band_->end_x), plot.right());
    if (x1 > x0) painter->fillRect(QRectF(x0, plot.top(), x1 - x0, plot.height()), band_->color);
  }
  QFont small = font();
  small.setPointSizeF(8);
  painter->setFont(small);
  for (const ChartMarker& marker : markers_) {
    const double x = scene_x(marker.x);
    if (x < plot.left() || x > plot.right()) continue;
    painter->setPen(QPen(marker.color, marker.width, marker.style));
    painter->drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    if (!marker.label.isEmpty()) {
      painter->setPen(marker.color);
      painter->drawText(QPointF(x + 3, plot.top() + 11), marker.label);
    }
  }
  painter->restore();
}

void MarkedChartView::mousePressEvent(QMouseEvent* event) {
  emit pressedAt(event->position(), event->button());
  QChartView::mousePressEvent(event);
}

}  // namespace choros::ui
