#include "ui/views/channel_plot.h"

#include <QChart>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "ui/util/number_format.h"
#include "ui/views/plots_view_style.h"

namespace choros::ui {
namespace {

const QColor kBeforeColor(150, 160, 175);
const QColor kAfterColor(255, 140, 70);
const QColor kSeamColor(255, 204, 92, 150);
const QColor kPlayheadColor(255, 112, 67);

const Clip* Reference(const std::shared_ptr<const Clip>& before,
                      const std::shared_ptr<const Clip>& after) {
  return after ? after.get() : before.get();
}

}  // namespace

ChannelPlot::ChannelPlot(QWidget* parent) : QWidget(parent) {
  picker_ = new QComboBox(this);
  picker_->setMinimumContentsLength(18);
  picker_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("stitchingSummary"));
  summary_->setForegroundRole(QPalette::PlaceholderText);
  // Wraps rather than widening the dock (the Greek sentence is longer than the plot).
  summary_->setWordWrap(true);
  summary_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  summary_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  chart_ = new QChart();
  chart_view_ = new MarkedChartView(chart_, this);
  chart_view_->setRubberBand(QChartView::HorizontalRubberBand);
  auto* header = new QHBoxLayout();
  header->setContentsMargins(6, 4, 6, 0);
  channel_label_ = new QLabel(this);
  header->addWidget(channel_label_);
  header->addWidget(picker_);
  header->addWidget(summary_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addLayout(header);
  layout->addWidget(chart_view_, 1);
  connect(picker_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (index < 0) return;
    SetChannel(picker_->itemData(index).toInt());
    emit channelChanged(channel_);
  });
  RebuildChart();
  Retranslate();
}

int ChannelPlot::MostDiscontinuousChannel(const Clip& clip, const std::vector<int>& seams) {
  int best = -1;
  double best_jump = -1.0;
  for (const Joint& joint : clip.skeleton.joints) {
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      if (!IsRotation(joint.channels[c])) continue;
      const int column = joint.first_channel + static_cast<int>(c);
      double jump = 0.0;
      for (int seam : seams) {
        if (seam <= 0 || seam >= clip.frame_count()) continue;
        jump += std::abs(clip.values(seam, column) - clip.values(seam - 1, column));
      }
      if (seams.empty()) {
        const Eigen::VectorXd series = clip.values.col(column);
        jump = (series.array() - series.mean()).square().sum();
      }
      if (jump > best_jump) {
        best_jump = jump;
        best = column;
      }
    }
  }
  return best;
}

void ChannelPlot::SetSignals(std::shared_ptr<const Clip> before, std::shared_ptr<const Clip> after,
                             std::vector<int> seam_frames) {
  const Clip* old_reference = Reference(before_, after_);
  const int old_channels = old_reference != nullptr ? old_reference->channel_count() : -1;
  before_ = std::move(before);
  after_ = std::move(after);
  seams_ = std::move(seam_frames);
  const Clip* reference = Reference(before_, after_);
  if (reference == nullptr) {
    channel_ = -1;
  } else if (channel_ < 0 || channel_ >= reference->channel_count() ||
             reference->channel_count() != old_channels) {
    // A new rig (or the first data): start on the channel where the stitching shows most.
    channel_ = MostDiscontinuousChannel(before_ ? *before_ : *reference, seams_);
  }
  RebuildPicker();
  RebuildChart();
}

void ChannelPlot::SetChannel(int column) {
  const Clip* reference = Reference(before_, after_);
  if (reference == nullptr || column < 0 || column >= reference->channel_count()) return;
  if (column == channel_ && !chart_->series().isEmpty()) return;
  channel_ = column;
  const QSignalBlocker block(picker_);
  picker_->setCurrentIndex(picker_->findData(column));
  RebuildChart();
}

void ChannelPlot::ShowJoint(int joint) {
  const Clip* reference = Reference(before_, after_);
  if (reference == nullptr || joint < 0 || joint >= reference->skeleton.joint_count()) return;
  const Joint& j = reference->skeleton.joints[static_cast<size_t>(joint)];
  for (size_t c = 0; c < j.channels.size(); ++c) {
    if (IsRotation(j.channels[c])) {
      SetChannel(j.first_channel + static_cast<int>(c));
      return;
    }
  }
}

void ChannelPlot::SetPlayheadFrame(int frame) {
  if (frame == playhead_frame_) return;
  playhead_frame_ = frame;
  UpdateMarkers();
}

void ChannelPlot::RebuildPicker() {
  const QSignalBlocker block(picker_);
  picker_->clear();
  const Clip* reference = Reference(before_, after_);
  if (reference == nullptr) return;
  for (const Joint& joint : reference->skeleton.joints) {
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      const QString name = QStringLiteral("%1  %2").arg(
          QString::fromStdString(joint.name),
          QString::fromUtf8(ChannelName(joint.channels[c]).data(),
                            static_cast<int>(ChannelName(joint.channels[c]).size())));
      picker_->addItem(name, joint.first_channel + static_cast<int>(c));
    }
  }
  picker_->setCurrentIndex(picker_->findData(channel_));
}

void ChannelPlot::RebuildChart() {
  chart_->removeAllSeries();
  for (QAbstractAxis* axis : chart_->axes()) {
    chart_->removeAxis(axis);
    delete axis;
  }
  StyleChart(chart_, palette());
  const Clip* reference = Reference(before_, after_);
  if (reference == nullptr || channel_ < 0) {
    chart_->setTitle(tr("Stitching: no dance synthesised yet"));
    summary_->clear();
    chart_view_->SetMarkers({});
    return;
  }
  double lo = 1e300;
  double hi = -1e300;
  const auto add_series = [&](const Clip& clip, const QString& name, const QColor& color,
                              double width) {
    auto* series = new QLineSeries();
    series->setName(name);
    QList<QPointF> points;
    points.reserve(clip.frame_count());
    for (int f = 0; f < clip.frame_count(); ++f) {
      const double v = clip.values(f, channel_);
      points.append(QPointF(f, v));
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    series->replace(points);
    series->setPen(QPen(color, width));
    chart_->addSeries(series);
  };
  if (before_) add_series(*before_, tr("before stitching A(s)"), kBeforeColor, 1.2);
  if (after_) add_series(*after_, tr("after stitching F(s)"), kAfterColor, 1.8);

  auto* x_axis = new QValueAxis();
  x_axis->setRange(0, std::max(reference->frame_count() - 1, 1));
  x_axis->setLabelFormat("%.0d");  // localized labels need a precision (see StyleChart)
  StyleAxis(x_axis, palette(),
            tr("frame  (%1 fps)").arg(FormatSignificant(reference->frame_rate_hz, 4)));
  chart_->addAxis(x_axis, Qt::AlignBottom);
  auto* y_axis = new QValueAxis();
  const double pad = std::max((hi - lo) * 0.08, 0.5);
  y_axis->setRange(lo - pad, hi + pad);
  y_axis->setLabelFormat("%.0f°");  // the unit on the ticks: a short plot has no axis titles
  StyleAxis(y_axis, palette(), tr("angle (degrees)"));
  chart_->addAxis(y_axis, Qt::AlignLeft);
  for (QAbstractSeries* series : chart_->series()) {
    series->attachAxis(x_axis);
    series->attachAxis(y_axis);
  }
  // No chart title: the picker names the channel, and the plot needs the height.
  chart_->setTitle(QString());
  decorations_ = FitChartDecorations(chart_, chart_view_->height());
  // The largest jump of this channel across a seam beyond the motion's own step (the step between
  // the seam's two frames minus the mean of the steps on either side), in the patterns as cut
  // (before) and in the stitched dance (after): what the transitions are there to shrink.
  const auto jump = [&](const Clip& clip, int seam) {
    if (seam < 2 || seam + 1 >= clip.frame_count()) return 0.0;
    const auto x = [&](int f) { return clip.values(f, channel_); };
    return std::abs((x(seam) - x(seam - 1)) -
                    0.5 * ((x(seam - 1) - x(seam - 2)) + (x(seam + 1) - x(seam))));
  };
  double jump_before = 0.0;
  double jump_after = 0.0;
  for (int seam : seams_) {
    if (seam <= 0 || seam >= reference->frame_count()) continue;
    if (before_) jump_before = std::max(jump_before, jump(*before_, seam));
    if (after_) jump_after = std::max(jump_after, jump(*after_, seam));
  }
  // "as cut" and "stitched" in their curves' colours: a short plot has no legend.
  const auto colored = [](const QString& text, const QColor& color) {
    return QStringLiteral("<span style=\"color:%1\">%2</span>")
        .arg(color.name(), text.toHtmlEscaped());
  };
  summary_->setText(
      before_ && after_
          ? tr("%1 seams · largest seam jump beyond the motion, %2 → %3: %4° → %5°")
                .arg(seams_.size())
                .arg(colored(tr("as cut"), kBeforeColor), colored(tr("stitched"), kAfterColor))
                .arg(FormatFixed(jump_before, 1))
                .arg(FormatFixed(jump_after, 1))
          : tr("%1 seams").arg(seams_.size()));
  UpdateMarkers();
}

void ChannelPlot::Retranslate() {
  picker_->setToolTip(tr("Joint-angle channel to plot"));
  chart_view_->setToolTip(tr("Drag to zoom into frames, right-click to zoom out"));
  channel_label_->setText(tr("Channel"));
}

void ChannelPlot::changeEvent(QEvent* event) {
  if (chart_ != nullptr && event->type() == QEvent::LanguageChange) Retranslate();
  if (chart_ != nullptr &&
      (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange)) {
    RebuildChart();
  }
  QWidget::changeEvent(event);
}

void ChannelPlot::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);  // the layout has already resized the chart view
  if ((chart_view_->height() >= kChartDecorationsMinHeight) != decorations_) {
    decorations_ = FitChartDecorations(chart_, chart_view_->height());
  }
}

void ChannelPlot::UpdateMarkers() {
  std::vector<ChartMarker> markers;
  markers.reserve(seams_.size() + 1);
  // Seam s sits between frames s-1 and s.
  for (int seam : seams_) markers.push_back({seam - 0.5, kSeamColor, Qt::DashLine, 1.0, QString()});
  if (playhead_frame_ >= 0)
    markers.push_back({double(playhead_frame_), kPlayheadColor, Qt::SolidLine, 1.5, QString()});
  chart_view_->SetMarkers(std::move(markers));
}

}  // namespace choros::ui
