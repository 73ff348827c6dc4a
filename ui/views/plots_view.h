// PlotsView: the analysis plots in one tabbed dock: the spectrum A(k) of the current take, a
// channel before / after stitching, and the pair energies of the segmentation. The tabs are plain
// widgets with their own setters and signals; this class only groups them.
#pragma once

#include <QTabWidget>

namespace choros::ui {

class ChannelPlot;
class EnergyPlot;
class SpectrumPlot;

class PlotsView : public QTabWidget {
  Q_OBJECT

 public:
  explicit PlotsView(QWidget* parent = nullptr);

  [[nodiscard]] SpectrumPlot* spectrum() const { return spectrum_; }
  [[nodiscard]] ChannelPlot* channel() const { return channel_; }
  [[nodiscard]] EnergyPlot* energy() const { return energy_; }
  [[nodiscard]] QSize sizeHint() const override { return {640, 300}; }

 protected:
  void changeEvent(QEvent* event) override;  // LanguageChange: Retranslate()

 private:
  void Retranslate();  // the tab texts and tool tips
  SpectrumPlot* spectrum_ = nullptr;
  ChannelPlot* channel_ = nullptr;
  EnergyPlot* energy_ = nullptr;
};

}  // namespace choros::ui
