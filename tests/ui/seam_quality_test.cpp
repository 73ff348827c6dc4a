// Seam quality the animator can see: each new dance is measured against its takes off the UI
// thread, seams rougher than the recording are marked red on the timeline with their figures, the
// feet's planted frames are strips under the dance track, the Dance Quality panel lists the figures
// in the interface locale, and Playback > Jump to Worst Seam moves the playhead there.
#include <gtest/gtest.h>

#include <QAction>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>

#include "core/project/staged_pipeline.h"
#include "tests/ui/test_support.h"
#include "tests/ui/views_test_util.h"
#include "ui/controllers/language.h"
#include "ui/controllers/quality_binding.h"
#include "ui/controllers/recompute_controller.h"
#include "ui/document/document.h"
#include "ui/views/quality_panel.h"
#include "ui/views/timeline_view.h"

#include "core/synthesis/fidelity.h"

namespace choros::ui {
namespace {

// One take of 4 patterns and a dance of 6 walk entries (seams at 60, 120, ... 300), 360 frames;
// the seam at 180 is rough. The left foot is planted in [0, 90), the right one in [200, 300).
TimelineData MakeMeasuredTimeline() {
  TimelineData data;
  data.frame_rate_hz = 30.0;
  TimelineTrack take;
  take.name = "take";
  take.frame_count = 240;
  for (int i = 0; i < 4; ++i) take.clips.push_back({i, 60 * i, 60 * (i + 1)});
  TimelineTrack dance;
  dance.name = "Dance";
  dance.synthesised = true;
  dance.frame_count = 360;
  const int walk[] = {0, 1, 2, 3, 0, 1};
  for (int i = 0; i < 6; ++i) {
    dance.clips.push_back({walk[i], 60 * i, 60 * (i + 1)});
    if (i > 0) dance.seam_frames.push_back(60 * i);
  }
  data.tracks = {take, dance};
  for (int seam : dance.seam_frames) {
    const bool rough = seam == 180;
    data.seam_quality.push_back({seam, rough ? 2.5 : 0.6, rough ? 1.75 : 0.8, 1.2, rough});
  }
  data.foot_contacts[0].assign(360, 0);
  data.foot_contacts[1].assign(360, 0);
  std::fill(data.foot_contacts[0].begin(), data.foot_contacts[0].begin() + 90, 1);
  std::fill(data.foot_contacts[1].begin() + 200, data.foot_contacts[1].begin() + 300, 1);
  return data;
}

bool Reddish(QRgb rgb) { return qRed(rgb) > 180 && qGreen(rgb) < 110 && qBlue(rgb) < 110; }
bool Greenish(QRgb rgb) { return qGreen(rgb) > 150 && qRed(rgb) < 140; }

TEST(SeamQualityTimeline, RoughSeamsAreRedWithTheirFiguresInTheToolTip) {
  ASSERT_EQ(InstallTranslator(QStringLiteral("en")), QStringLiteral("en"));
  TimelineView view;
  ApplyDarkTheme(&view);
  view.resize(1100, 180);
  view.SetData(MakeMeasuredTimeline());
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  const QImage image = SaveScreenshot(&view, "seam_quality_timeline");
  const QRectF lane = view.TrackRect(1);
  const int rough_x = static_cast<int>(std::round(view.FrameToX(180)));
  const int plain_x = static_cast<int>(std::round(view.FrameToX(120)));
  // The rough seam's marker is red, a plain one's is not.
  EXPECT_TRUE(Reddish(image.pixel(rough_x, static_cast<int>(lane.top()) + 3)));
  EXPECT_FALSE(Reddish(image.pixel(plain_x, static_cast<int>(lane.top()) + 3)));
  EXPECT_TRUE(Reddish(image.pixel(rough_x, static_cast<int>(lane.bottom()) - 3)));

  const std::optional<int> hit = view.SeamQualityAt(QPointF(rough_x + 2, lane.center().y()));
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(*hit, 2);
  const QString tip = view.SeamToolTip(view.data().seam_quality[2]);
  EXPECT_TRUE(tip.contains(QStringLiteral("frame 180"))) << tip.toStdString();
  EXPECT_TRUE(tip.contains(QStringLiteral("rougher"))) << tip.toStdString();
  EXPECT_TRUE(tip.contains(QStringLiteral("2.50"))) << tip.toStdString();
  EXPECT_TRUE(tip.contains(QStringLiteral("1.75"))) << tip.toStdString();
  EXPECT_FALSE(view.SeamQualityAt(QPointF(view.FrameToX(150), lane.center().y())).has_value());
}

TEST(SeamQualityTimeline, AStripPerFootShowsThePlantedFrames) {
  TimelineView view;
  ApplyDarkTheme(&view);
  TimelineData data = MakeMeasuredTimeline();
  const TimelineData without = [&] {
    TimelineData d = data;
    d.foot_contacts = {};
    return d;
  }();
  view.SetData(without);
  const int plain_height = view.sizeHint().height();
  EXPECT_TRUE(view.ContactStripRect(0).isEmpty());
  view.SetData(data);
  EXPECT_GT(view.sizeHint().height(), plain_height);  // room for the strips
  view.resize(1100, view.sizeHint().height());
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  const QRectF left = view.ContactStripRect(0);
  const QRectF right = view.ContactStripRect(1);
  ASSERT_FALSE(left.isEmpty());
  ASSERT_FALSE(right.isEmpty());
  EXPECT_GE(left.top(), view.TrackRect(1).bottom());
  EXPECT_GE(right.top(), left.bottom());
  EXPECT_LE(right.bottom(), view.height());
  const QImage image = SaveScreenshot(&view, "seam_quality_contacts");
  const auto pixel = [&](const QRectF& strip, int frame) {
    return image.pixel(static_cast<int>(view.FrameToX(frame + 0.5)),
                       static_cast<int>(strip.center().y()));
  };
  EXPECT_TRUE(Greenish(pixel(left, 40)));
  EXPECT_FALSE(Greenish(pixel(left, 150)));
  EXPECT_TRUE(Greenish(pixel(right, 250)));
  EXPECT_FALSE(Greenish(pixel(right, 40)));
}

TEST(QualityPanel, ListsTheFiguresWithUnitsInTheInterfaceLocale) {
  ASSERT_EQ(InstallTranslator(QStringLiteral("el")), QStringLiteral("el"));
  {
    QualityPanel panel;
    ApplyDarkTheme(&panel);
    panel.resize(360, 380);
    EXPECT_FALSE(panel.jump_button()->isEnabled());
    DanceQualityData data;
    data.measured = true;
    data.joints_moved_pct = 0.84;
    data.joints_moved_far_pct = 0.31;
    data.lean_change_deg = 1.26;
    data.lean_change_p95_deg = 4.5;
    data.foot_sliding_ratio = 1.05;
    data.planted_ratio = 0.97;
    data.seam_speed_ratio = 1.02;
    data.seam_acceleration_ratio = 1.4;
    data.knee_speed_ratio = 0.9;
    data.seams = {{60, 0.5, 0.7, 1.0, false}, {120, 2.0, 1.4, 1.1, true}};
    data.worst_seam = 1;
    panel.SetData(data, true);
    panel.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
    const QStringList values = panel.ValueTexts();
    ASSERT_EQ(values.size(), 9);
    EXPECT_TRUE(values[0].startsWith(QStringLiteral("0,84 %"))) << values[0].toStdString();
    EXPECT_EQ(values[2], QStringLiteral("1,3°"));
    EXPECT_EQ(values[4], QStringLiteral("1,05×"));
    EXPECT_EQ(values[5], QStringLiteral("0,97×"));
    EXPECT_EQ(values[7], QStringLiteral("1,40×"));
    // Every text of the panel is Greek.
    EXPECT_FALSE(panel.SummaryText().contains(QStringLiteral("seams")))
        << panel.SummaryText().toStdString();
    EXPECT_TRUE(panel.SummaryText().contains(QStringLiteral("1")))
        << panel.SummaryText().toStdString();
    EXPECT_NE(panel.jump_button()->text(), QStringLiteral("Jump to Worst Seam"));
    for (QLabel* label : panel.findChildren<QLabel*>()) {
      EXPECT_FALSE(label->text().contains(QStringLiteral("Joints"))) << label->text().toStdString();
      EXPECT_FALSE(label->text().contains(QStringLiteral("speed"))) << label->text().toStdString();
    }
    ASSERT_TRUE(panel.jump_button()->isEnabled());
    QSignalSpy jump(&panel, &QualityPanel::jumpToWorstSeamRequested);
    panel.jump_button()->click();
    EXPECT_EQ(jump.count(), 1);
    SaveScreenshot(&panel, "quality_panel_greek");

    TimelineView view;
    view.SetData(MakeMeasuredTimeline());
    const QString tip = view.SeamToolTip(view.data().seam_quality[2]);
    EXPECT_TRUE(tip.contains(QStringLiteral("2,50"))) << tip.toStdString();
    EXPECT_FALSE(tip.contains(QStringLiteral("rougher"))) << tip.toStdString();
  }
  ASSERT_EQ(InstallTranslator(QStringLiteral("en")), QStringLiteral("en"));
}

// The dance arrives first; its figures follow from a worker, so the result never waits for them.
TEST(DanceQuality, EachNewDanceIsMeasuredOffTheUiThreadAndJumpGoesToTheWorstSeam) {
  ASSERT_EQ(InstallTranslator(QStringLiteral("en")), QStringLiteral("en"));
  MainWindow window(test::QuietWindowOptions());
  window.resize(1500, 950);
  window.show();
  Document* document = window.document();
  bool measured_at_arrival = true;
  QObject::connect(document, &Document::resultChanged, &window, [&] {
    if (document->result() && document->result()->has_dance()) {
      measured_at_arrival = document->fidelity() != nullptr;
    }
  });
  ASSERT_TRUE(window.OpenInitial(QString()));
  ASSERT_TRUE(test::WaitForDance(window));
  EXPECT_FALSE(measured_at_arrival);
  ASSERT_NE(document->fidelity(), nullptr);
  const Dance& dance = *document->result()->dance;
  const FidelityReport& report = *document->fidelity();
  EXPECT_EQ(report.seams.size(), dance.seams.size());
  EXPECT_GT(report.planted_ratio, 0.0);

  // The timeline has the figures of every seam and the dance's contacts.
  auto* timeline = window.findChild<TimelineView*>();
  ASSERT_NE(timeline, nullptr);
  EXPECT_EQ(timeline->data().seam_quality.size(), dance.seams.size());
  EXPECT_EQ(timeline->data().foot_contacts[0].size(), dance.contacts[0].size());
  test::Pump(100);
  // Both strips fit in the timeline as docked.
  EXPECT_LE(timeline->ContactStripRect(1).bottom(), timeline->height())
      << timeline->ContactStripRect(1).bottom() << " > " << timeline->height();

  // The panel lists them.
  auto* panel = window.findChild<QualityPanel*>();
  ASSERT_NE(panel, nullptr);
  EXPECT_TRUE(panel->data().measured);
  EXPECT_NE(panel->ValueTexts().value(0), QStringLiteral("–"));

  // Playback > Jump to Worst Seam, with its shortcut in the tool tip.
  QAction* jump = window.findChild<QAction*>(QStringLiteral("jumpToWorstSeamAction"));
  ASSERT_NE(jump, nullptr);
  EXPECT_TRUE(jump->toolTip().contains(QStringLiteral("Ctrl+J"))) << jump->toolTip().toStdString();
  bool in_playback_menu = false;
  for (QAction* menu : window.menuBar()->actions()) {
    if (menu->text() == QStringLiteral("&Playback") && menu->menu()->actions().contains(jump)) {
      in_playback_menu = true;
    }
  }
  EXPECT_TRUE(in_playback_menu);
  const int worst = report.WorstSeam();
  ASSERT_GE(worst, 0);
  const int worst_frame = report.seams[static_cast<size_t>(worst)].frame;
  document->SetViewSource(ViewSource::kTake);
  document->SetCurrentFrame(0);
  ASSERT_TRUE(jump->isEnabled());
  jump->trigger();
  EXPECT_TRUE(document->showing_dance());
  EXPECT_EQ(document->current_frame(), worst_frame);
  test::Pump(200);
  EXPECT_EQ(timeline->playhead_frame(), worst_frame);
  // The panel's button does the same.
  document->SetCurrentFrame(0);
  panel->jump_button()->click();
  EXPECT_EQ(document->current_frame(), worst_frame);
  test::SaveScreenshot(window.GrabImage(), QStringLiteral("dance_quality_window"));

  // A new dance clears the old figures until its own arrive.
  document->SetSettings(document->settings(), PipelineStage::kSynthesis);
  ASSERT_TRUE(test::WaitUntil([&] { return !window.recompute()->idle(); }, 5000));
  ASSERT_TRUE(test::WaitForDance(window));
  EXPECT_NE(document->fidelity(), nullptr);
}

// A real take: the salsa dance's seams are measured, and rough ones (if any) marked.
TEST(DanceQuality, RealSalsaTakeGetsItsFigures) {
  const QString path =
      QStringLiteral(CHOROS_SHARED_DIR "/data/cmu-salsa-outworldz/61_01_scaled.bvh");
  if (!QFile::exists(path)) GTEST_SKIP() << "no " << path.toStdString();
  ASSERT_EQ(InstallTranslator(QStringLiteral("en")), QStringLiteral("en"));
  MainWindow window(test::QuietWindowOptions());
  window.resize(1500, 950);
  window.show();
  ASSERT_TRUE(test::OpenAndWait(window, path));
  ASSERT_TRUE(test::WaitForDance(window, 240000));
  ASSERT_NE(window.document()->fidelity(), nullptr);
  const FidelityReport& report = *window.document()->fidelity();
  EXPECT_EQ(report.seams.size(), window.document()->result()->dance->seams.size());
  auto* timeline = window.findChild<TimelineView*>();
  ASSERT_NE(timeline, nullptr);
  EXPECT_TRUE(timeline->data().has_contacts());
  std::printf(
      "salsa 61_01: moved %.2f %%, lean %.2f deg, sliding %.2fx, planted %.2fx, "
      "%d of %zu seams rough\n",
      report.joints_moved_pct, report.lean_change_deg, report.foot_sliding_ratio,
      report.planted_ratio,
      static_cast<int>(std::count_if(report.seams.begin(), report.seams.end(),
                                     [](const SeamQuality& s) { return s.rough(); })),
      report.seams.size());
  window.findChild<QAction*>(QStringLiteral("jumpToWorstSeamAction"))->trigger();
  test::Pump(300);
  test::SaveScreenshot(window.GrabImage(), QStringLiteral("dance_quality_salsa"));
}

}  // namespace
}  // namespace choros::ui
