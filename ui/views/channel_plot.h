// ChannelPlot: one joint-angle channel of the synthesised dance before (assembled) and after the
// stitching low-pass, with the seams marked (the paper's Fig. 3), and a channel picker. The
// default channel is the rotation with the largest jumps at the seams, where the filter matters.
#pragma once

#include <QWidget>
#include <memory>
#include <vector>

#include "core/motion/clip.h"

class QChart;
class QComboBox;
class QLabel;

namespace choros::ui {

class MarkedChartView;

class ChannelPlot : public QWidget {
  Q_OBJECT

 public:
  explicit ChannelPlot(QWidget* parent = nullptr);

  // `before` may be null (only the stitched curve is drawn). Both clips share one skeleton and
  // frame count when given; `seam_frames` are frames where a new pattern starts.
  void SetSignals(std::shared_ptr<const Clip> before, std::shared_ptr<const Clip> after,
                  std::vector<int> seam_frames);
  void SetChannel(int column);  // a column of the clips' value matrix
  [[nodiscard]] int channel() const { return channel_; }
  // Picks the first rotation channel of a joint (the viewport's selected joint); ignored for
  // joints without rotation channels.
  void ShowJoint(int joint);
  // Marks the playhead on the curve (-1 hides it).
  void SetPlayheadFrame(int frame);
  [[nodiscard]] QComboBox* channel_picker() const { return picker_; }
  [[nodiscard]] MarkedChartView* chart_view() const { return chart_view_; }
  // Channel whose stitched signal changes most across the seams (the plot's default).
  [[nodiscard]] static int MostDiscontinuousChannel(const Clip& clip,
                                                    const std::vector<int>& seams);

 signals:
  void channelChanged(int column);

 protected:
  void changeEvent(QEvent* event) override;  // rebuilds the texts for a new language or locale
  void resizeEvent(QResizeEvent* event) override;  // axis titles and legend only when tall enough

 private:
  void Retranslate();  // tool tips and the header's label (RebuildChart does the chart's texts)
  void RebuildPicker();
  void RebuildChart();
  void UpdateMarkers();

  std::shared_ptr<const Clip> before_;
  std::shared_ptr<const Clip> after_;
  std::vector<int> seams_;
  int channel_ = -1;
  int playhead_frame_ = -1;
  bool decorations_ = true;  // axis titles and legend shown
  QComboBox* picker_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* channel_label_ = nullptr;
  QChart* chart_ = nullptr;
  MarkedChartView* chart_view_ = nullptr;
};

}  // namespace choros::ui
