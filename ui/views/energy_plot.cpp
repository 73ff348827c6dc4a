#include "ui/views/energy_plot.h"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QEvent>
#include <QFontMetricsF>
#include <QLineSeries>
#include <QStackedBarSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>

#include "ui/data/pattern_palette.h"
#include "ui/util/number_format.h"
#include "ui/views/plots_view_style.h"

namespace choros::ui {

EnergyPlot::EnergyPlot(QWidget* parent) : QWidget(parent) {
  chart_ = new QChart();
  chart_view_ = new MarkedChartView(chart_, this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(chart_view_);
  Rebuild();
  Retranslate();
}

void EnergyPlot::Retranslate() {
  chart_view_->setToolTip(
      tr("Segmentation energy per consecutive pattern pair; click a bar to "
         "select its first pattern"));
}

void EnergyPlot::SetEnergies(std::vector<PairEnergyData> per_take) {
  per_take_ = std::move(per_take);
  Rebuild();
}

void EnergyPlot::Rebuild() {
  chart_->removeAllSeries();
  for (QAbstractAxis* axis : chart_->axes()) {
    chart_->removeAxis(axis);
    delete axis;
  }
  StyleChart(chart_, palette());
  bar_pattern_ids_.clear();
  for (const PairEnergyData& take : per_take_) {
    for (size_t k = 0; k < take.energies.size(); ++k) {
      bar_pattern_ids_.push_back(take.first_pattern_id + static_cast<int>(k));
    }
  }
  bar_count_ = static_cast<int>(bar_pattern_ids_.size());
  pair_labels_ = FittingPairLabels();
  QStringList categories;
  for (const int first : bar_pattern_ids_) {
    categories << (pair_labels_ == PairLabels::kPair
                       ? QStringLiteral("%1-%2").arg(first).arg(first + 1)
                       : QString::number(first));
  }
  if (bar_count_ == 0) {
    chart_->setTitle(tr("Pair energies: no segmentation yet"));
    chart_->legend()->hide();
    return;
  }
  // One bar set per take (zeros elsewhere), stacked, so each take has its own colour.
  auto* bars = new QStackedBarSeries();
  bars->setBarWidth(0.75);
  double sum = 0.0;
  double max_energy = 0.0;
  size_t offset = 0;
  for (size_t t = 0; t < per_take_.size(); ++t) {
    auto* set = new QBarSet(tr("take %1").arg(t + 1));
    const QColor color = PatternColor(per_take_[t].first_pattern_id).lighter(110);
    set->setColor(color);
    set->setBorderColor(color.darker(150));
    for (size_t i = 0; i < bar_pattern_ids_.size(); ++i) {
      const bool mine = i >= offset && i < offset + per_take_[t].energies.size();
      const double e = mine ? per_take_[t].energies[i - offset] : 0.0;
      set->append(e);
      sum += e;
      max_energy = std::max(max_energy, e);
    }
    offset += per_take_[t].energies.size();
    bars->append(set);
  }
  chart_->addSeries(bars);
  connect(bars, &QStackedBarSeries::clicked, this, [this](int index, QBarSet*) {
    if (index >= 0 && index < bar_count_)
      emit pairClicked(bar_pattern_ids_[static_cast<size_t>(index)]);
  });
  const double mean = sum / bar_count_;
  auto* mean_line = new QLineSeries();
  mean_line->setName(tr("mean %1").arg(FormatSignificant(mean, 3)));
  mean_line->append(-0.5, mean);
  mean_line->append(bar_count_ - 0.5, mean);
  mean_line->setPen(QPen(QColor(255, 204, 92), 1.4, Qt::DashLine));
  chart_->addSeries(mean_line);

  auto* x_axis = new QBarCategoryAxis();
  x_axis->append(categories);
  StyleAxis(x_axis, palette(),
            pair_labels_ == PairLabels::kPair ? tr("consecutive pattern pair")
                                              : tr("consecutive pattern pair (its first pattern)"));
  if (pair_labels_ == PairLabels::kFirstUpright) x_axis->setLabelsAngle(-90);
  chart_->addAxis(x_axis, Qt::AlignBottom);
  auto* hidden_x = new QValueAxis();  // the mean line lives on a numeric axis over the same bars
  hidden_x->setRange(-0.5, bar_count_ - 0.5);
  hidden_x->setVisible(false);
  chart_->addAxis(hidden_x, Qt::AlignBottom);
  auto* y_axis = new QValueAxis();
  y_axis->setRange(0, max_energy * 1.15 + 1e-12);
  y_axis->setLabelFormat("%.6g");  // localized labels need a precision (see StyleChart)
  y_axis->applyNiceNumbers();
  StyleAxis(y_axis, palette(), tr("distance d (deg²)"));
  chart_->addAxis(y_axis, Qt::AlignLeft);
  bars->attachAxis(x_axis);
  bars->attachAxis(y_axis);
  mean_line->attachAxis(hidden_x);
  mean_line->attachAxis(y_axis);
  decorations_ = FitChartDecorations(chart_, chart_view_->height());
  // The unit in the title too: a short plot has no axis titles.
  chart_->setTitle(
      tr("Distance d of consecutive pattern pairs (deg²), E = %1").arg(FormatSignificant(sum, 4)));
}

EnergyPlot::PairLabels EnergyPlot::FittingPairLabels() const {
  if (bar_count_ == 0) return PairLabels::kPair;
  // The plot area is known only after the chart's layout; estimate it from the view (the y axis
  // and the margins take about 70 px).
  const double plot_px = std::max(40.0, chart_view_->width() - 70.0);
  const double bar_px = plot_px / bar_count_;
  QFont font = chart_view_->font();
  font.setPointSizeF(8.5);  // StyleAxis' labels
  const QFontMetricsF metrics(font);
  const int last = bar_pattern_ids_.back();
  const double gap = 6.0;
  if (metrics.horizontalAdvance(QStringLiteral("%1-%2").arg(last).arg(last + 1)) + gap <= bar_px) {
    return PairLabels::kPair;
  }
  if (metrics.horizontalAdvance(QString::number(last)) + gap <= bar_px) return PairLabels::kFirst;
  return PairLabels::kFirstUpright;
}

void EnergyPlot::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);  // the layout has already resized the chart view
  if (bar_count_ == 0) return;
  if (FittingPairLabels() != pair_labels_) {
    Rebuild();
  } else if ((chart_view_->height() >= kChartDecorationsMinHeight) != decorations_) {
    decorations_ = FitChartDecorations(chart_, chart_view_->height());
  }
}

void EnergyPlot::changeEvent(QEvent* event) {
  if (chart_ != nullptr && event->type() == QEvent::LanguageChange) Retranslate();
  if (chart_ != nullptr &&
      (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange)) {
    Rebuild();
  }
  QWidget::changeEvent(event);
}

}  // namespace choros::ui
