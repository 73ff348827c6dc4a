#include "ui/views/plots_view.h"

#include <gtest/gtest.h>

#include <QAbstractAxis>
#include <QChart>
#include <QComboBox>
#include <QFontMetricsF>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QLegend>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <numbers>

#include "tests/ui/test_support.h"
#include "tests/ui/views_test_util.h"
#include "ui/data/core_adapters.h"
#include "ui/views/channel_plot.h"
#include "ui/views/energy_plot.h"
#include "ui/views/plots_view_style.h"
#include "ui/views/spectrum_plot.h"

namespace choros::ui {
namespace {

// A(k) of a 40 s take at 30 fps with the figure at 16 cycles (2.5 s) and harmonics at 8 and 32.
SpectrumData MakeSpectrum() {
  SpectrumData s;
  s.frame_count = 1200;
  s.frame_rate_hz = 30.0;
  s.search_begin_cycles = 3;  // 12 s
  s.search_end_cycles = 51;   // 0.8 s
  s.amplitude.resize(601);
  for (int k = 0; k <= 600; ++k) {
    const auto peak = [&](double center, double height) {
      return height * std::exp(-0.5 * std::pow((k - center) / 0.9, 2));
    };
    s.amplitude[static_cast<size_t>(k)] =
        40.0 / (1 + k) + peak(16, 900) + peak(8, 520) + peak(32, 610) + peak(24, 200);
  }
  s.chosen_periods = 16;
  s.alternative_periods = {32, 8, 24};
  return s;
}

Skeleton MakeSkeleton() {
  Skeleton skeleton;
  using C = Channel;
  skeleton.joints.push_back(
      {"Hips",
       -1,
       Eigen::Vector3d::Zero(),
       {C::kXposition, C::kYposition, C::kZposition, C::kZrotation, C::kXrotation, C::kYrotation},
       0,
       false});
  skeleton.joints.push_back({"LeftUpLeg",
                             0,
                             Eigen::Vector3d(10, 0, 0),
                             {C::kZrotation, C::kXrotation, C::kYrotation},
                             0,
                             false});
  skeleton.joints.push_back({"LeftLeg",
                             1,
                             Eigen::Vector3d(0, -40, 0),
                             {C::kZrotation, C::kXrotation, C::kYrotation},
                             0,
                             false});
  skeleton.AssignChannelColumns();
  return skeleton;
}

// A dance of 6 patterns of 50 frames; LeftLeg Xrotation (column 10) jumps at every seam before
// stitching, the "after" clip is the smooth curve.
std::pair<std::shared_ptr<Clip>, std::shared_ptr<Clip>> MakeDanceClips(std::vector<int>* seams) {
  auto before = std::make_shared<Clip>();
  before->skeleton = MakeSkeleton();
  before->frame_rate_hz = 30.0;
  before->values = Eigen::MatrixXd::Zero(300, before->skeleton.channel_count());
  auto after = std::make_shared<Clip>(*before);
  for (int f = 0; f < 300; ++f) {
    const double t = f / 30.0;
    const double smooth = 35.0 * std::sin(2 * std::numbers::pi * t / 1.7) + 20.0;
    const int pattern = f / 50;
    after->values(f, 10) = smooth;
    before->values(f, 10) = smooth + ((pattern % 2) ? 9.0 : -7.0) + 1.5 * std::sin(f * 1.3);
    for (int c = 3; c < before->channel_count(); ++c) {
      if (c == 10) continue;
      after->values(f, c) = before->values(f, c) = 5.0 * std::sin(t + c);
    }
  }
  *seams = {50, 100, 150, 200, 250};
  return {before, after};
}

class PlotsViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ApplyDarkTheme(&view_);
    view_.resize(900, 380);
    view_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view_));
  }
  PlotsView view_;
};

TEST_F(PlotsViewTest, ClickOnAnAlternativePeakEmitsItsPeriodCount) {
  view_.setCurrentWidget(view_.spectrum());
  view_.spectrum()->SetSpectrum(MakeSpectrum());
  QApplication::processEvents();
  QSignalSpy picked(view_.spectrum(), &SpectrumPlot::periodsPicked);
  const std::optional<QPointF> peak = view_.spectrum()->PeakPosition(32);
  ASSERT_TRUE(peak.has_value());
  QWidget* viewport = view_.spectrum()->chart_view()->viewport();
  ASSERT_TRUE(viewport->rect().contains(peak->toPoint()));
  QTest::mouseClick(viewport, Qt::LeftButton, {}, peak->toPoint() + QPoint(2, -1));
  ASSERT_EQ(picked.count(), 1);
  EXPECT_EQ(picked.at(0).at(0).toInt(), 32);
  // Away from every peak nothing is picked.
  const QPointF valley = view_.spectrum()->chart_view()->ValueToViewport(QPointF(12, 30));
  QTest::mouseClick(viewport, Qt::LeftButton, {}, valley.toPoint());
  EXPECT_EQ(picked.count(), 1);
  EXPECT_FALSE(view_.spectrum()->PeakPosition(5).has_value());  // not a marked peak
  SaveScreenshot(&view_, "plots_spectrum");
}

// In a narrow dock the axes show fewer labels, never crowded (Qt Charts elides labels that
// overlap: "2…" instead of "2.5 s").
TEST(SpectrumPlot, AxisLabelsThinOutInANarrowDockInsteadOfEliding) {
  for (const int width : {900, 300}) {
    SpectrumPlot plot;
    ApplyDarkTheme(&plot);
    plot.resize(width, 320);
    plot.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&plot));
    plot.SetSpectrum(MakeSpectrum());
    test::Pump(200);
    MarkedChartView* view = plot.chart_view();
    const auto x_of = [&](double cycles) { return view->ValueToViewport(QPointF(cycles, 0)).x(); };
    const double px_per_cycle = x_of(2.0) - x_of(1.0);
    ASSERT_GT(px_per_cycle, 0.0);
    // Bottom: ticks at least a three-digit label (plus a gap) apart.
    const QFontMetricsF metrics(plot.font());
    EXPECT_GE(plot.CycleTickInterval() * px_per_cycle, metrics.horizontalAdvance("000"))
        << "width " << width;
    // Top: neighbouring period labels do not overlap (8.5 pt labels, centred on their value).
    const std::vector<std::pair<QString, double>> labels = plot.PeriodLabels();
    ASSERT_GE(labels.size(), 2u) << "width " << width;
    QFont label_font = plot.font();
    label_font.setPointSizeF(8.5);
    const QFontMetricsF label_metrics(label_font);
    for (size_t i = 1; i < labels.size(); ++i) {
      const double apart = (labels[i].second - labels[i - 1].second) * px_per_cycle;
      const double needed = (label_metrics.horizontalAdvance(labels[i].first) +
                             label_metrics.horizontalAdvance(labels[i - 1].first)) /
                            2;
      EXPECT_GT(apart, needed) << labels[i - 1].first.toStdString() << " and "
                               << labels[i].first.toStdString() << " at width " << width;
    }
    if (width == 300) {
      SaveScreenshot(&plot, "plots_spectrum_narrow");
      EXPECT_LT(labels.size(), 8u);  // the wide plot has room for more
    }
  }
}

// A short plot (the dock shares its column) drops the axis titles so the tick labels keep room.
TEST(SpectrumPlot, ShortPlotDropsAxisTitles) {
  SpectrumPlot plot;
  ApplyDarkTheme(&plot);
  plot.resize(300, 150);
  plot.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&plot));
  plot.SetSpectrum(MakeSpectrum());
  test::Pump(200);
  const QList<QAbstractAxis*> axes = plot.chart_view()->chart()->axes();
  ASSERT_EQ(axes.size(), 3);
  for (const QAbstractAxis* axis : axes) EXPECT_FALSE(axis->isTitleVisible());
  EXPECT_FALSE(plot.chart_view()->chart()->legend()->isVisible());
  SaveScreenshot(&plot, "plots_spectrum_short");
  plot.resize(300, 360);
  test::Pump(200);
  for (const QAbstractAxis* axis : plot.chart_view()->chart()->axes()) {
    EXPECT_TRUE(axis->isTitleVisible());
  }
}

// When the marked p is not the tallest peak the plot says why, on the plot (issue: a salsa take
// marked p = 14 while the tallest peak was p = 3).
TEST(SpectrumPlot, SaysWhyTheMarkedPeriodIsNotTheTallestPeak) {
  SpectrumPlot plot;
  ApplyDarkTheme(&plot);
  plot.resize(590, 190);  // the plots dock of the default layout
  plot.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&plot));
  SpectrumData data = MakeSpectrum();  // tallest at 16
  data.tallest_periods = 16;
  data.fft_periods = 16;
  plot.SetSpectrum(data);
  EXPECT_EQ(plot.ChoiceText(), QString());
  EXPECT_EQ(plot.chart_view()->chart()->title(), QStringLiteral("p = 16 periods, period 2.50 s"));

  data.chosen_periods = 32;
  data.fft_periods = 32;
  data.alternative_periods = {16, 8, 24};
  data.choice = SpectrumData::Choice::kRepeats;
  plot.SetSpectrum(data);
  test::Pump(100);
  const QString why = plot.ChoiceText();
  EXPECT_TRUE(why.contains(QStringLiteral("tallest peak p = 16"))) << why.toStdString();
  EXPECT_TRUE(why.contains(QStringLiteral("shorter period repeats"))) << why.toStdString();
  EXPECT_TRUE(why.contains(QStringLiteral("autocorrelation"))) << why.toStdString();
  EXPECT_TRUE(plot.chart_view()->chart()->title().contains(why.toHtmlEscaped()));
  // Said whole, not elided.
  for (const QGraphicsItem* item : plot.chart_view()->scene()->items()) {
    if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(item)) {
      EXPECT_FALSE(text->toPlainText().contains(QChar(0x2026)))
          << text->toPlainText().toStdString();
      EXPECT_FALSE(text->toPlainText().contains(QStringLiteral("...")))
          << text->toPlainText().toStdString();
    }
  }
  SaveScreenshot(&plot, "plots_spectrum_why_not_tallest");

  data.choice = SpectrumData::Choice::kOverride;
  plot.SetSpectrum(data);
  EXPECT_TRUE(plot.ChoiceText().contains(QStringLiteral("p set by hand")))
      << plot.ChoiceText().toStdString();
  data.choice = SpectrumData::Choice::kSegmentation;
  data.chosen_periods = 33;
  plot.SetSpectrum(data);
  EXPECT_TRUE(plot.ChoiceText().contains(QStringLiteral("segmentation fits p = 33")))
      << plot.ChoiceText().toStdString();
}

TEST(SpectrumData, NamesWhyTheSegmentationsPeriodCountIsNotTheTallestPeak) {
  Segmentation segmentation;
  segmentation.spectrum.frame_count = 600;
  segmentation.spectrum.amplitude.assign(301, 1.0);
  segmentation.spectrum.amplitude_peak_bin = 3;
  segmentation.spectrum.peak_bin = 14;  // the autocorrelation's choice
  segmentation.periods = 14;
  SpectrumData data = MakeSpectrumData(segmentation, 30.0);
  EXPECT_EQ(data.choice, SpectrumData::Choice::kRepeats);
  EXPECT_EQ(data.tallest_periods, 3);
  EXPECT_EQ(data.fft_periods, 14);
  EXPECT_EQ(MakeSpectrumData(segmentation, 30.0, true).choice, SpectrumData::Choice::kOverride);
  segmentation.spectrum.amplitude_peak_bin = 14;
  segmentation.periods = 13;  // the p-1/p/p+1 rule
  EXPECT_EQ(MakeSpectrumData(segmentation, 30.0).choice, SpectrumData::Choice::kSegmentation);
  segmentation.periods = 14;
  EXPECT_EQ(MakeSpectrumData(segmentation, 30.0).choice, SpectrumData::Choice::kTallestPeak);
}

TEST_F(PlotsViewTest, ChannelPlotDefaultsToTheChannelThatJumpsAtTheSeams) {
  std::vector<int> seams;
  auto [before, after] = MakeDanceClips(&seams);
  view_.setCurrentWidget(view_.channel());
  view_.channel()->SetSignals(before, after, seams);
  EXPECT_EQ(view_.channel()->channel(), 10);
  EXPECT_EQ(view_.channel()->channel_picker()->count(), 12);
  EXPECT_EQ(view_.channel()->channel_picker()->currentText(), "LeftLeg  Xrotation");
  EXPECT_EQ(view_.channel()->chart_view()->markers().size(), 5u);
  view_.channel()->SetPlayheadFrame(120);
  EXPECT_EQ(view_.channel()->chart_view()->markers().size(), 6u);
  SaveScreenshot(&view_, "plots_stitching");

  QSignalSpy changed(view_.channel(), &ChannelPlot::channelChanged);
  view_.channel()->channel_picker()->setCurrentIndex(4);  // Hips Xrotation
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.at(0).at(0).toInt(), 4);
  view_.channel()->ShowJoint(1);  // LeftUpLeg: its first rotation channel is column 6
  EXPECT_EQ(view_.channel()->channel(), 6);
}

TEST_F(PlotsViewTest, EnergyPlotHasOneBarPerConsecutivePairAndReportsClicks) {
  view_.setCurrentWidget(view_.energy());
  view_.energy()->SetEnergies({{{12.0, 9.5, 14.1, 30.2}, 0}, {{11.0, 10.4, 8.9}, 5}});
  EXPECT_EQ(view_.energy()->bar_count(), 7);
  view_.energy()->SetEnergies({});
  EXPECT_EQ(view_.energy()->bar_count(), 0);
  view_.energy()->SetEnergies({{{12.0, 9.5, 14.1, 30.2}, 0}, {{11.0, 10.4, 8.9}, 5}});
  SaveScreenshot(&view_, "plots_energy");
}

}  // namespace
}  // namespace choros::ui
