// EnergyPlot: the distance d(pattern k, pattern k+1) of every consecutive pair of every take as a
// bar chart (one colour per take) with the mean as a line: a pair far above the mean is where the
// segmentation is least sure. Clicking a bar emits pairClicked with the first pattern's id.
#pragma once

#include <QWidget>
#include <cstdint>
#include <vector>

#include "ui/data/view_data.h"

class QChart;

namespace choros::ui {

class MarkedChartView;

class EnergyPlot : public QWidget {
  Q_OBJECT

 public:
  explicit EnergyPlot(QWidget* parent = nullptr);

  void SetEnergies(std::vector<PairEnergyData> per_take);
  [[nodiscard]] int bar_count() const { return bar_count_; }
  [[nodiscard]] MarkedChartView* chart_view() const { return chart_view_; }

 signals:
  void pairClicked(int first_pattern_id);

 protected:
  void changeEvent(QEvent* event) override;  // rebuilds the texts for a new language or locale
  void resizeEvent(QResizeEvent* event) override;  // labels and titles for the new size

 private:
  void Retranslate();  // the tool tip (Rebuild() does the chart's texts)
  // How the pair labels fit under their bars: "3-4", only the first pattern "3", or that turned
  // upright (Qt Charts elides a label wider than its bar to "1…").
  enum class PairLabels : std::uint8_t { kPair, kFirst, kFirstUpright };
  void Rebuild();
  [[nodiscard]] PairLabels FittingPairLabels() const;

  std::vector<PairEnergyData> per_take_;
  std::vector<int> bar_pattern_ids_;  // first pattern id of each bar (category)
  int bar_count_ = 0;
  PairLabels pair_labels_ = PairLabels::kPair;
  bool decorations_ = true;  // axis titles and legend shown (tall enough)
  QChart* chart_ = nullptr;
  MarkedChartView* chart_view_ = nullptr;
};

}  // namespace choros::ui
