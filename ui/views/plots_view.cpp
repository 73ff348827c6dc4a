#include "ui/views/plots_view.h"

#include <QEvent>

#include "ui/views/channel_plot.h"
#include "ui/views/energy_plot.h"
#include "ui/views/spectrum_plot.h"

namespace choros::ui {

PlotsView::PlotsView(QWidget* parent) : QTabWidget(parent) {
  spectrum_ = new SpectrumPlot(this);
  channel_ = new ChannelPlot(this);
  energy_ = new EnergyPlot(this);
  setDocumentMode(true);
  addTab(spectrum_, QString());
  addTab(channel_, QString());
  addTab(energy_, QString());
  Retranslate();
}

void PlotsView::Retranslate() {
  setTabText(indexOf(spectrum_), tr("Spectrum"));
  setTabToolTip(indexOf(spectrum_),
                tr("FFT amplitude of the current take; pick another peak to change p"));
  setTabText(indexOf(channel_), tr("Stitching"));
  setTabToolTip(indexOf(channel_),
                tr("A joint angle before and after the stitching filter, seams dashed"));
  setTabText(indexOf(energy_), tr("Pair energy"));
  setTabToolTip(indexOf(energy_), tr("Distance between consecutive patterns of the segmentation"));
}

void PlotsView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QTabWidget::changeEvent(event);
}

}  // namespace choros::ui
