#include "ui/views/timeline_view.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>

#include "tests/analysis/synthetic_dance.h"
#include "tests/ui/test_support.h"
#include "tests/ui/views_test_util.h"
#include "ui/data/core_adapters.h"

namespace choros::ui {
namespace {

// Two takes (5 and 4 patterns, ids 0-4 and 5-8) and a dance of 10 walk entries.
TimelineData MakeSampleTimeline() {
  TimelineData data;
  data.frame_rate_hz = 30.0;
  TimelineTrack take_a{"siganos_take1", {}, 330, false, {}};
  int frame = 12;  // a lead-in that no pattern covers
  const int lengths_a[] = {62, 58, 66, 60, 64};
  for (int i = 0; i < 5; ++i) {
    take_a.clips.push_back({i, frame, frame + lengths_a[i]});
    frame += lengths_a[i];
  }
  TimelineTrack take_b{"siganos_take2", {}, 250, false, {}};
  frame = 0;
  const int lengths_b[] = {61, 63, 59, 62};
  for (int i = 0; i < 4; ++i) {
    take_b.clips.push_back({5 + i, frame, frame + lengths_b[i]});
    frame += lengths_b[i];
  }
  TimelineTrack dance{"Dance", {}, 0, true, {}};
  const int walk[] = {0, 1, 6, 7, 2, 3, 8, 5, 4, 0};
  frame = 0;
  for (int id : walk) {
    const int length = id < 5 ? lengths_a[id] : lengths_b[id - 5];
    if (frame > 0) dance.seam_frames.push_back(frame);
    dance.clips.push_back({id, frame, frame + length});
    frame += length;
  }
  dance.frame_count = frame;
  data.tracks = {take_a, take_b, dance};
  return data;
}

class TimelineViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ApplyDarkTheme(&view_);
    view_.resize(1200, 220);
    view_.SetData(MakeSampleTimeline());
    view_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view_));
  }
  TimelineView view_;
};

TEST_F(TimelineViewTest, HasOneRectPerClipInsideItsTrack) {
  const std::vector<TimelineView::ClipHit> hits = view_.ClipRects();
  ASSERT_EQ(hits.size(), 5u + 4u + 10u);
  for (const TimelineView::ClipHit& hit : hits) {
    const QRectF lane = view_.TrackRect(hit.track);
    EXPECT_GE(hit.rect.top(), lane.top());
    EXPECT_LE(hit.rect.bottom(), lane.bottom());
    EXPECT_GT(hit.rect.width(), 1.0);
  }
  // The first take's clips are adjacent: clip i ends where clip i+1 starts.
  EXPECT_DOUBLE_EQ(hits[0].rect.right(), hits[1].rect.left());
  EXPECT_EQ(hits[7].pattern_id, 7);
}

TEST_F(TimelineViewTest, ClickOnClipEmitsItsPatternId) {
  QSignalSpy clicked(&view_, &TimelineView::patternClicked);
  QSignalSpy scrubbed(&view_, &TimelineView::frameScrubbed);
  const std::vector<TimelineView::ClipHit> hits = view_.ClipRects();
  const TimelineView::ClipHit& third_of_take_b = hits[5 + 2];
  QTest::mouseClick(&view_, Qt::LeftButton, {}, third_of_take_b.rect.center().toPoint());
  ASSERT_EQ(clicked.count(), 1);
  EXPECT_EQ(clicked.at(0).at(0).toInt(), 7);
  EXPECT_EQ(view_.selected_pattern(), 7);
  EXPECT_EQ(scrubbed.count(), 0);
  // The dance track's clips carry the walk's pattern ids.
  const TimelineView::ClipHit& dance_third = hits[9 + 2];
  QTest::mouseClick(&view_, Qt::LeftButton, {}, dance_third.rect.center().toPoint());
  ASSERT_EQ(clicked.count(), 2);
  EXPECT_EQ(clicked.at(1).at(0).toInt(), 6);
  SaveScreenshot(&view_, "timeline_selected");
}

TEST_F(TimelineViewTest, DraggingTheRulerScrubsFrames) {
  QSignalSpy scrubbed(&view_, &TimelineView::frameScrubbed);
  const int y = 10;  // inside the ruler
  const QPoint start(static_cast<int>(view_.FrameToX(100)), y);
  const QPoint end(static_cast<int>(view_.FrameToX(250)), y);
  QTest::mousePress(&view_, Qt::LeftButton, {}, start);
  QTest::mouseMove(&view_, end);
  QTest::mouseRelease(&view_, Qt::LeftButton, {}, end);
  ASSERT_GE(scrubbed.count(), 2);
  EXPECT_NEAR(scrubbed.first().at(0).toInt(), 100, 1);
  EXPECT_NEAR(scrubbed.last().at(0).toInt(), 250, 1);
  EXPECT_EQ(view_.playhead_frame(), scrubbed.last().at(0).toInt());
  // Scrubbing never leaves the longest track.
  QTest::mousePress(&view_, Qt::LeftButton, {}, QPoint(view_.width() - 2, y));
  QTest::mouseRelease(&view_, Qt::LeftButton, {}, QPoint(view_.width() - 2, y));
  EXPECT_LE(view_.playhead_frame(), 619 - 1);  // the dance is 619 frames long
}

TEST_F(TimelineViewTest, WheelZoomKeepsTheFrameUnderTheCursorAndHomeViewsAll) {
  const double all_ppf = view_.pixels_per_frame();
  const double x = view_.FrameToX(300);
  QWheelEvent wheel(QPointF(x, 80), view_.mapToGlobal(QPointF(x, 80)), QPoint(), QPoint(0, 360),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&view_, &wheel);
  EXPECT_GT(view_.pixels_per_frame(), all_ppf * 1.5);
  EXPECT_NEAR(view_.XToFrame(x), 300.0, 0.5);
  const double first_before_scroll = view_.first_visible_frame();
  QWheelEvent scroll(QPointF(x, 80), view_.mapToGlobal(QPointF(x, 80)), QPoint(), QPoint(0, -120),
                     Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&view_, &scroll);
  EXPECT_GT(view_.first_visible_frame(), first_before_scroll);
  EXPECT_NEAR(view_.pixels_per_frame(), all_ppf * std::pow(1.25, 3), 1e-9);
  SaveScreenshot(&view_, "timeline_zoomed");
  QTest::keyClick(&view_, Qt::Key_Home);
  EXPECT_DOUBLE_EQ(view_.pixels_per_frame(), all_ppf);
  EXPECT_DOUBLE_EQ(view_.first_visible_frame(), 0.0);
  EXPECT_LE(view_.FrameToX(619), view_.width());
}

// Zoomed in past 10 s the ruler labels every half second: no two labels read the same.
TEST(TimelineRuler, LabelsNeverRepeatWhenZoomedIn) {
  QStringList labels;
  for (double t_s = 20.0; t_s <= 23.0; t_s += 0.5) {
    labels << TimelineView::RulerSecondsText(t_s, 0.5);
  }
  EXPECT_EQ(labels.join(QStringLiteral(", ")),
            QStringLiteral("20.0 s, 20.5 s, 21.0 s, 21.5 s, 22.0 s, 22.5 s, 23.0 s"));
  EXPECT_EQ(TimelineView::RulerSecondsText(0.2, 0.1), QStringLiteral("0.2 s"));
  EXPECT_EQ(TimelineView::RulerSecondsText(30.0, 5.0), QStringLiteral("30 s"));
}

// Ctrl+Wheel scrolls the zoomed view but never before 0 s.
TEST_F(TimelineViewTest, CtrlWheelNeverScrollsBeforeTheStart) {
  const double x = view_.FrameToX(100);
  QWheelEvent zoom(QPointF(x, 80), view_.mapToGlobal(QPointF(x, 80)), QPoint(), QPoint(0, 480),
                   Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&view_, &zoom);
  for (int i = 0; i < 20; ++i) {
    QWheelEvent scroll(QPointF(x, 80), view_.mapToGlobal(QPointF(x, 80)), QPoint(), QPoint(0, 120),
                       Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view_, &scroll);
  }
  EXPECT_DOUBLE_EQ(view_.first_visible_frame(), 0.0);
  EXPECT_NEAR(view_.XToFrame(view_.FrameToX(0)), 0.0, 1e-9);
}

TEST_F(TimelineViewTest, UpAndDownVisitTheBoundariesOfTheActiveTrack) {
  QSignalSpy scrubbed(&view_, &TimelineView::frameScrubbed);
  ASSERT_EQ(view_.ActiveTrack(), 2);  // the dance by default
  view_.SetPlayheadFrame(70);
  QTest::keyClick(&view_, Qt::Key_Down);
  EXPECT_EQ(view_.playhead_frame(), 62 + 58);  // end of walk entry 1
  QTest::keyClick(&view_, Qt::Key_Up);
  EXPECT_EQ(view_.playhead_frame(), 62);
  QTest::keyClick(&view_, Qt::Key_Up);
  EXPECT_EQ(view_.playhead_frame(), 0);
  QTest::keyClick(&view_, Qt::Key_Up);  // nothing before the first boundary
  EXPECT_EQ(view_.playhead_frame(), 0);
  ASSERT_EQ(scrubbed.count(), 3);
  EXPECT_EQ(scrubbed.at(0).at(0).toInt(), 120);

  view_.SetActiveTrack(0);  // the first take starts after a 12-frame lead-in
  view_.SetPlayheadFrame(0);
  view_.goToNextBoundary();
  EXPECT_EQ(view_.playhead_frame(), 12);
  view_.goToNextBoundary();
  EXPECT_EQ(view_.playhead_frame(), 74);
}

TEST_F(TimelineViewTest, BoundaryAtFindsTheNearestBoundaryWithinTolerance) {
  const double x = view_.FrameToX(12 + 62);
  const std::optional<TimelineView::BoundaryHit> hit = view_.BoundaryAt(x + 2, 0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->boundary, 1);
  EXPECT_EQ(hit->frame, 74);
  EXPECT_FALSE(view_.BoundaryAt(view_.FrameToX(100), 0).has_value());
}

TEST_F(TimelineViewTest, ScreenshotWithPinsSeamsAndPlayhead) {
  view_.SetPinnedPatterns({2, 6});
  view_.SetSelectedPattern(3);
  view_.SetPlayheadFrame(200);
  const QImage image = SaveScreenshot(&view_, "timeline");
  // The playhead colour is drawn at its frame.
  const int x = static_cast<int>(std::round(view_.FrameToX(200)));
  const QColor at_playhead = image.pixelColor(x, image.height() - 4);
  EXPECT_GT(at_playhead.red(), 200);
  EXPECT_LT(at_playhead.blue(), 120);
}

TEST(TimelineAdapter, OneTrackPerTakeWithGlobalPatternIds) {
  PipelineResult result;
  result.boundaries = {{10, 70, 130}, {0, 50, 100, 150}};
  const TimelineData data = MakeTimelineData({"a", "b"}, {140, 160}, 25.0, &result);
  ASSERT_EQ(data.tracks.size(), 2u);  // no dance: no synthesised track
  EXPECT_DOUBLE_EQ(data.frame_rate_hz, 25.0);
  ASSERT_EQ(data.tracks[1].clips.size(), 3u);
  EXPECT_EQ(data.tracks[0].clips[0].begin_frame, 10);
  EXPECT_EQ(data.tracks[1].clips[0].pattern_id, 2);  // take b's patterns follow take a's
  EXPECT_EQ(data.tracks[1].clips[2].end_frame, 150);
  EXPECT_EQ(data.tracks[1].frame_count, 160);
  EXPECT_TRUE(MakeTimelineData({"a"}, {140}, 25.0, nullptr).tracks[0].clips.empty());
}

TEST(TimelineTrimmed, LeadInAndTailAreTheFramesNoPatternCovers) {
  TimelineTrack take;
  take.frame_count = 300;
  take.clips = {TimelineClip{}, TimelineClip{}};
  take.clips[0].begin_frame = 40;
  take.clips[0].end_frame = 120;
  take.clips[1].begin_frame = 120;
  take.clips[1].end_frame = 250;
  TrimmedRanges r = TrimmedRangesOf(take);
  EXPECT_TRUE(r.has_lead_in());
  EXPECT_EQ(r.lead_in_end, 40);
  EXPECT_TRUE(r.has_tail());
  EXPECT_EQ(r.tail_begin, 250);
  take.clips[0].begin_frame = 0;
  take.clips[1].end_frame = 300;
  r = TrimmedRangesOf(take);
  EXPECT_FALSE(r.has_lead_in());
  EXPECT_FALSE(r.has_tail());
  take.synthesised = true;  // the dance has seams, not a lead-in
  take.clips[0].begin_frame = 40;
  EXPECT_FALSE(TrimmedRangesOf(take).has_lead_in());
  EXPECT_FALSE(TrimmedRangesOf(TimelineTrack{}).has_tail());
}

TEST(SpectrumAdapter, PeriodOfADecimatedTakeIsInSeconds) {
  // A 120 fps take is analysed at 30 fps: the spectrum's frames are analysed frames, so the
  // period the plot shows (frames / (rate * p)) must use the analysed rate.
  const std::shared_ptr<const Clip> take = test::MakeSwingClip(1440, 120.0);
  Result<Segmentation> segmentation = SegmentClip(*take, SegmentationSettings{});
  ASSERT_TRUE(segmentation.ok()) << segmentation.error().Format();
  ASSERT_GT(segmentation->decimation, 1);
  const SpectrumData data = MakeSpectrumData(*segmentation, take->frame_rate_hz);
  const double shown_period_s = data.frame_count / (data.frame_rate_hz * data.chosen_periods);
  const double true_period_s = take->duration_s() / segmentation->periods;
  EXPECT_NEAR(shown_period_s, true_period_s, 0.02 * true_period_s);
  EXPECT_NEAR(data.ChosenPeriodSeconds(), segmentation->nominal_period_frames / take->frame_rate_hz,
              1e-9);
  EXPECT_NEAR(data.ChosenPeriodSeconds(), true_period_s, 0.05 * true_period_s);
}

TEST(SpectrumAdapter, PeriodIsTheSegmentationsWhenFreeStartTrimmedALeadIn) {
  // 3 s of standing, then 1.2 s periods: bin p of the whole take means a longer period than the
  // one the segmentation cut, so the plot reports P^.
  testing::SyntheticDanceSettings s;
  s.periods = 10;
  s.period_s = 1.2;
  s.noise_deg = 0.3;
  s.lead_in_s = 3.0;
  const testing::SyntheticDance dance = testing::MakeSyntheticDance(s);
  SegmentationSettings settings;
  settings.free_start = true;
  Result<Segmentation> segmentation = SegmentClip(dance.clip, settings);
  ASSERT_TRUE(segmentation.ok()) << segmentation.error().Format();
  ASSERT_GT(segmentation->lead_in_frames, 60);
  const SpectrumData data = MakeSpectrumData(*segmentation, dance.clip.frame_rate_hz);
  EXPECT_NEAR(data.ChosenPeriodSeconds(), 1.2, 0.05);
  EXPECT_GT(data.PeriodSeconds(data.chosen_periods), 1.4);  // what the bin alone would say
}

}  // namespace
}  // namespace choros::ui
