#include "ui/views/spectrum_plot.h"

#include <QCategoryAxis>
#include <QChart>
#include <QEvent>
#include <QFontMetricsF>
#include <QLineSeries>
#include <QScatterSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "ui/util/number_format.h"
#include "ui/views/plots_view_style.h"

namespace choros::ui {
namespace {

const QColor kCurveColor(120, 180, 230);
const QColor kChosenColor(255, 112, 67);
const QColor kAlternativeColor(255, 204, 92);

double AmplitudeAt(const SpectrumData& s, int k) {
  return k >= 0 && k < static_cast<int>(s.amplitude.size()) ? s.amplitude[static_cast<size_t>(k)]
                                                            : 0.0;
}

}  // namespace

SpectrumPlot::SpectrumPlot(QWidget* parent) : QWidget(parent) {
  chart_ = new QChart();
  chart_view_ = new MarkedChartView(chart_, this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(chart_view_);
  connect(chart_view_, &MarkedChartView::pressedAt, this, &SpectrumPlot::OnPressed);
  Retranslate();
  // The plot area settles after the chart's own (deferred) layout: re-space the labels then, but
  // only for a new width (new labels may change the area's height, never its width).
  connect(chart_, &QChart::plotAreaChanged, this, [this](const QRectF& area) {
    const bool titles = chart_view_->height() >= 220;
    if (std::abs(area.width() - labelled_plot_px_) > 1.0 ||
        (cycle_axis_ != nullptr && cycle_axis_->isTitleVisible() != titles)) {
      LayoutAxisLabels();
    }
  });
  Rebuild();
}

void SpectrumPlot::SetSpectrum(SpectrumData spectrum) {
  spectrum_ = std::move(spectrum);
  Rebuild();
}

void SpectrumPlot::Rebuild() {
  cycle_axis_ = nullptr;
  period_axis_ = nullptr;
  amplitude_axis_ = nullptr;
  chart_->removeAllSeries();
  for (QAbstractAxis* axis : chart_->axes()) {
    chart_->removeAxis(axis);
    delete axis;
  }
  StyleChart(chart_, palette());
  const SpectrumData& s = spectrum_;
  const int bins = static_cast<int>(s.amplitude.size());
  if (bins < 2 || s.frame_count <= 0) {
    chart_->setTitle(tr("Spectrum: no take analysed yet"));
    chart_view_->SetMarkers({});
    chart_view_->SetBand(std::nullopt);
    return;
  }
  // Show the search band with some context, but not the (uninteresting) high frequencies.
  const int max_marked =
      std::max({s.chosen_periods, s.search_end_cycles,
                s.alternative_periods.empty() ? 0
                                              : *std::max_element(s.alternative_periods.begin(),
                                                                  s.alternative_periods.end())});
  const int last_bin = std::min(bins - 1, std::max(8, static_cast<int>(max_marked * 1.15) + 2));

  auto* curve = new QLineSeries();
  curve->setName(tr("amplitude A(k)"));
  double max_amplitude = 0.0;
  for (int k = 1; k <= last_bin; ++k) {
    curve->append(k, AmplitudeAt(s, k));
    max_amplitude = std::max(max_amplitude, AmplitudeAt(s, k));
  }
  curve->setPen(QPen(kCurveColor, 1.6));
  chart_->addSeries(curve);

  auto* alternatives = new QScatterSeries();
  alternatives->setName(tr("alternative peaks (click to use)"));
  alternatives->setMarkerSize(11);
  alternatives->setColor(kAlternativeColor);
  alternatives->setBorderColor(kAlternativeColor.darker(160));
  for (int p : s.alternative_periods) {
    if (p >= 1 && p <= last_bin) alternatives->append(p, AmplitudeAt(s, p));
  }
  chart_->addSeries(alternatives);

  auto* chosen = new QScatterSeries();
  chosen->setName(tr("chosen p"));
  chosen->setMarkerSize(14);
  chosen->setColor(kChosenColor);
  chosen->setBorderColor(QColor(255, 255, 255));
  if (s.chosen_periods >= 1 && s.chosen_periods <= last_bin) {
    chosen->append(s.chosen_periods, AmplitudeAt(s, s.chosen_periods));
  }
  chart_->addSeries(chosen);

  auto* x_axis = new QValueAxis();
  x_axis->setRange(0.5, last_bin + 0.5);
  x_axis->setLabelFormat("%.0d");  // localized labels need a precision (see StyleChart)
  x_axis->setTickType(QValueAxis::TicksDynamic);
  x_axis->setTickAnchor(0);
  StyleAxis(x_axis, palette(), tr("cycles in the take (p)"));
  chart_->addAxis(x_axis, Qt::AlignBottom);

  // Top axis: the period length of a bin, at readable round values (placed by LayoutAxisLabels).
  auto* period_axis = new QCategoryAxis();
  period_axis->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
  period_axis->setRange(0.5, last_bin + 0.5);
  StyleAxis(period_axis, palette(), tr("period"));
  period_axis->setGridLineVisible(false);
  chart_->addAxis(period_axis, Qt::AlignTop);
  cycle_axis_ = x_axis;
  period_axis_ = period_axis;
  last_bin_ = last_bin;
  LayoutAxisLabels();

  auto* y_axis = new QValueAxis();
  y_axis->setRange(0.0, max_amplitude * 1.12 + 1e-12);
  y_axis->setLabelFormat("%.6g");  // localized labels need a precision (see StyleChart)
  y_axis->applyNiceNumbers();
  StyleAxis(y_axis, palette(), tr("amplitude"));
  chart_->addAxis(y_axis, Qt::AlignLeft);
  amplitude_axis_ = y_axis;
  LayoutAxisLabels();
  for (QAbstractSeries* series : chart_->series()) {
    series->attachAxis(x_axis);
    series->attachAxis(y_axis);
  }
  curve->attachAxis(period_axis);

  const QString title = tr("p = %1 periods, period %2 s")
                            .arg(s.chosen_periods)
                            .arg(FormatFixed(s.ChosenPeriodSeconds(), 2));
  const QString why = ChoiceText();
  // The reason on a second, smaller line (the chart title is rich text).
  chart_->setTitle(why.isEmpty() ? title
                                 : QStringLiteral("<div align=\"center\">%1<br><span "
                                                  "style=\"font-size:8pt; font-weight:normal\">"
                                                  "%2</span></div>")
                                       .arg(title.toHtmlEscaped(), why.toHtmlEscaped()));
  chart_view_->SetBand(ChartBand{static_cast<double>(s.search_begin_cycles) - 0.5,
                                 static_cast<double>(s.search_end_cycles) - 0.5,
                                 QColor(120, 180, 230, 22)});
  chart_view_->SetMarkers({ChartMarker{static_cast<double>(s.chosen_periods), kChosenColor,
                                       Qt::DashLine, 1.2, QString()}});
}

void SpectrumPlot::LayoutAxisLabels() {
  if (cycle_axis_ == nullptr || period_axis_ == nullptr || last_bin_ < 1) return;
  const SpectrumData& s = spectrum_;
  // The plot area is known only after the chart's layout ran; before that, estimate it from the
  // view (the y axis and margins take about 70 px).
  const double plot_px = std::max(
      40.0, chart_->plotArea().width() > 1.0 ? chart_->plotArea().width() : width() - 70.0);
  labelled_plot_px_ = plot_px;
  const double px_per_bin = plot_px / last_bin_;
  // A short dock (the plots share the column with the graph) has no height for three axis
  // titles: without them the tick labels fit instead of eliding to "…".
  const bool titles = chart_view_->height() >= 220;
  for (QAbstractAxis* axis :
       {static_cast<QAbstractAxis*>(cycle_axis_), static_cast<QAbstractAxis*>(period_axis_),
        static_cast<QAbstractAxis*>(amplitude_axis_)}) {
    if (axis != nullptr) axis->setTitleVisible(titles);
  }
  chart_->legend()->setVisible(titles);  // the legend repeats the tooltip; the plot needs the room
  const QFontMetricsF metrics(cycle_axis_->labelsFont());
  // Bottom: a 1-2-5 step with at least a label's width (plus a gap) between ticks.
  const double label_px = metrics.horizontalAdvance(QString::number(last_bin_)) + 14.0;
  double step = 1.0;
  for (double scale = 1.0; step * px_per_bin < label_px; scale *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      step = m * scale;
      if (step * px_per_bin >= label_px) break;
    }
  }
  cycle_axis_->setTickInterval(step);
  // Top: the round periods whose labels fit without touching their left neighbour.
  for (const QString& label : period_axis_->categoriesLabels()) period_axis_->remove(label);
  constexpr double kPeriodsS[] = {60,  30, 20,  12,  8, 6,   5,   4,  3,
                                  2.5, 2,  1.5, 1.2, 1, 0.8, 0.6, 0.5};
  double last_x = -1e9;
  double last_width = 0.0;
  for (double period_s : kPeriodsS) {
    const double k = s.frame_count / (s.frame_rate_hz * period_s);
    if (k < 0.5 || k > last_bin_ + 0.5) continue;
    const QString label = QStringLiteral("%1 s").arg(FormatSignificant(period_s, 3));
    const double width_px = QFontMetricsF(period_axis_->labelsFont()).horizontalAdvance(label);
    // Centred labels: half of each plus a gap between them.
    if ((k - last_x) * px_per_bin < (last_width + width_px) / 2 + 10.0) continue;
    period_axis_->append(label, k);
    last_x = k;
    last_width = width_px;
  }
}

void SpectrumPlot::Retranslate() {
  chart_view_->setToolTip(
      tr("FFT amplitude of the take. Click a marked peak to segment the take "
         "into that many periods."));
}

void SpectrumPlot::changeEvent(QEvent* event) {
  if (chart_ != nullptr && event->type() == QEvent::LanguageChange) Retranslate();
  if (chart_ != nullptr &&
      (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange)) {
    Rebuild();
  }
  QWidget::changeEvent(event);
}

QString SpectrumPlot::ChoiceText() const {
  // Short: it shares the title's width with nothing, but a narrow dock elides what is longer.
  const SpectrumData& s = spectrum_;
  if (s.chosen_periods <= 0 || s.tallest_periods <= 0) return {};
  switch (s.choice) {
    case SpectrumData::Choice::kOverride:
      return s.chosen_periods == s.tallest_periods
                 ? QString()
                 : tr("p set by hand; the tallest peak is p = %1").arg(s.tallest_periods);
    case SpectrumData::Choice::kRepeats:
      return tr("tallest peak p = %1, but a shorter period repeats as well (autocorrelation)")
          .arg(s.tallest_periods);
    case SpectrumData::Choice::kSegmentation:
      return tr("spectrum peak p = %1; the segmentation fits p = %2 better")
          .arg(s.fft_periods)
          .arg(s.chosen_periods);
    case SpectrumData::Choice::kTallestPeak:
      break;
  }
  return {};
}

double SpectrumPlot::CycleTickInterval() const {
  return cycle_axis_ != nullptr ? cycle_axis_->tickInterval() : 0.0;
}

std::vector<std::pair<QString, double>> SpectrumPlot::PeriodLabels() const {
  std::vector<std::pair<QString, double>> labels;
  if (period_axis_ == nullptr) return labels;
  for (const QString& label : period_axis_->categoriesLabels()) {
    labels.emplace_back(label, period_axis_->endValue(label));
  }
  return labels;
}

std::optional<QPointF> SpectrumPlot::PeakPosition(int periods) const {
  const bool drawn =
      periods == spectrum_.chosen_periods ||
      std::find(spectrum_.alternative_periods.begin(), spectrum_.alternative_periods.end(),
                periods) != spectrum_.alternative_periods.end();
  if (!drawn || chart_->series().isEmpty()) return std::nullopt;
  return chart_view_->ValueToViewport(QPointF(periods, AmplitudeAt(spectrum_, periods)));
}

std::optional<int> SpectrumPlot::PeakAt(QPointF viewport_pos, double tolerance_px) const {
  std::optional<int> best;
  double best_distance = tolerance_px;
  std::vector<int> candidates = spectrum_.alternative_periods;
  candidates.push_back(spectrum_.chosen_periods);
  for (int p : candidates) {
    const std::optional<QPointF> pos = PeakPosition(p);
    if (!pos) continue;
    const double distance = std::hypot(pos->x() - viewport_pos.x(), pos->y() - viewport_pos.y());
    if (distance <= best_distance) {
      best_distance = distance;
      best = p;
    }
  }
  return best;
}

void SpectrumPlot::OnPressed(QPointF viewport_pos, Qt::MouseButton button) {
  if (button != Qt::LeftButton) return;
  if (const std::optional<int> p = PeakAt(viewport_pos)) emit periodsPicked(*p);
}

}  // namespace choros::ui
