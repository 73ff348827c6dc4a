#include "ui/views/plots_view.h"

#include "ui/views/channel_plot.h"
#include "ui/views/energy_plot.h"
#include "ui/views/spectrum_plot.h"

namespace choros::ui {

PlotsView::PlotsView(QWidget* parent) : QTabWidget(parent) {
  spectrum_ = new SpectrumPlot(this);
  channel_ = new ChannelPlot(this);
  energy_ = new EnergyPlot(this);
  setDocumentMode(true);
  addTab(spectrum_, tr("Spectrum"));
  setTabToolTip(0, tr("FFT amplitude of the current take; pick another peak to change p"));
  addTab(channel_, tr("Stitching"));
  setTabToolTip(1, tr("A joint angle before and after the stitching filter, seams dashed"));
  addTab(energy_, tr("Pair energy"));
  setTabToolTip(2, tr("Distance between consecutive patterns of the segmentation"));
}

}  // namespace choros::ui
