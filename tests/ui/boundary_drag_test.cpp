// Boundary drags on the timeline of the real editor (sample dance, real pipeline): a plain drag
// pins the drop frame and the optimiser re-places the others (checked against the core solver),
// Alt-drag moves only that boundary, a drag is one undo step, Escape cancels, and an infeasible
// drop is refused with a message. BoundaryLimits' verdict is checked against
// SegmentationProblem::Solve.
#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <QUndoStack>
#include <algorithm>

#include "core/project/staged_pipeline.h"
#include "tests/ui/test_support.h"
#include "ui/commands/boundary_limits.h"
#include "ui/controllers/edit_controller.h"
#include "ui/controllers/recompute_controller.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/views/timeline_view.h"

#include "core/sample/sample_dance.h"

namespace choros::ui {
namespace {

class BoundaryDragTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>(test::QuietWindowOptions());
    window_->resize(1600, 1000);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    window_->activateWindow();
    ASSERT_TRUE(window_->OpenInitial(QString()));
    ASSERT_TRUE(test::WaitForDance(*window_));
    timeline_ = window_->findChild<TimelineView*>();
    ASSERT_NE(timeline_, nullptr);
    edits_ = window_->edits();
    document_ = window_->document();
    before_ = document_->result()->boundaries[0];
    ASSERT_GE(before_.size(), 8u);
  }

  [[nodiscard]] QPoint At(int frame) const {
    return QPoint(static_cast<int>(std::lround(timeline_->FrameToX(frame))),
                  static_cast<int>(timeline_->TrackRect(0).center().y()));
  }
  void Press(int frame, Qt::KeyboardModifiers modifiers = {}) {
    QTest::mousePress(timeline_, Qt::LeftButton, modifiers, At(frame));
  }
  // Moves in `steps` equal steps from `from` to `to` (no waiting in between: a burst).
  void MoveThrough(int from, int to, int steps) {
    for (int s = 1; s <= steps; ++s)
      QTest::mouseMove(timeline_, At(from + (to - from) * s / steps));
  }
  void Release(int frame, Qt::KeyboardModifiers modifiers = {}) {
    QTest::mouseRelease(timeline_, Qt::LeftButton, modifiers, At(frame));
  }
  [[nodiscard]] std::vector<int> Boundaries() const { return document_->result()->boundaries[0]; }
  [[nodiscard]] const Segmentation& SegmentationOfTake() const {
    return document_->result()->segmentations[0];
  }

  std::unique_ptr<MainWindow> window_;
  TimelineView* timeline_ = nullptr;
  EditController* edits_ = nullptr;
  Document* document_ = nullptr;
  std::vector<int> before_;
};

TEST_F(BoundaryDragTest, ResizeCursorOverABoundaryOnly) {
  // Hover moves sent to the timeline itself (QTest::mouseMove goes through the window system,
  // which under Xvfb may deliver a bare hover move to whichever widget last had the pointer).
  const auto hover = [&](QPoint at) {
    QMouseEvent move(QEvent::MouseMove, QPointF(at), timeline_->mapToGlobal(QPointF(at)),
                     Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QCoreApplication::sendEvent(timeline_, &move);
  };
  hover(At(before_[4]));
  EXPECT_EQ(timeline_->cursor().shape(), Qt::SizeHorCursor);
  hover(At((before_[4] + before_[5]) / 2));
  EXPECT_NE(timeline_->cursor().shape(), Qt::SizeHorCursor);
  // The take's first and last boundaries are not draggable.
  EXPECT_FALSE(timeline_->DraggableBoundaryAt(At(before_.front())).has_value());
  EXPECT_FALSE(timeline_->DraggableBoundaryAt(At(before_.back())).has_value());
  ASSERT_TRUE(timeline_->DraggableBoundaryAt(At(before_[4])).has_value());
  EXPECT_EQ(timeline_->DraggableBoundaryAt(At(before_[4]))->boundary, 4);
}

TEST_F(BoundaryDragTest, DragPinsTheDropFrameAndReoptimisesTheRest) {
  const int index = 5;
  const int target = before_[index] + 7;
  QSignalSpy results(document_, &Document::resultChanged);
  const int undo_count = document_->undo_stack()->count();
  Press(before_[index]);
  ASSERT_TRUE(timeline_->boundary_drag().has_value());
  MoveThrough(before_[index], target, 14);
  EXPECT_EQ(timeline_->boundary_drag()->frame, target);
  EXPECT_TRUE(timeline_->drag_feasible()) << timeline_->drag_feedback().toStdString();
  // Mid-drag: the pin is in the document and the recompute of the latest position lands.
  EXPECT_EQ(document_->pinned_boundaries()[0], std::vector<int>({target}));
  ASSERT_TRUE(test::WaitUntil(
      [&] {
        const std::vector<int> b = Boundaries();
        return window_->recompute()->idle() && std::count(b.begin(), b.end(), target) == 1;
      },
      60000));
  test::Pump(200);
  test::SaveScreenshot(window_->GrabImage(), QStringLiteral("boundary_drag_mid"));
  Release(target);
  EXPECT_FALSE(timeline_->boundary_drag().has_value());
  ASSERT_TRUE(test::WaitForDance(*window_));
  // One step, named after the drop frame.
  EXPECT_EQ(document_->undo_stack()->count(), undo_count + 1);
  EXPECT_EQ(document_->undo_stack()->text(undo_count),
            QStringLiteral("Move Boundary %1 to Frame %2").arg(index).arg(target));
  EXPECT_EQ(document_->pinned_boundaries()[0], std::vector<int>({target}));
  EXPECT_TRUE(document_->boundary_overrides()[0].empty());
  // Re-optimised: exactly the core optimiser's answer with this pin.
  SegmentationSettings settings = document_->settings().segmentation;
  settings.pinned_frames = {target};
  Result<Segmentation> truth = SegmentClip(*document_->takes()[0].clip, settings);
  ASSERT_TRUE(truth.ok()) << truth.error().Format();
  EXPECT_EQ(Boundaries(), truth->boundaries);
  EXPECT_NE(Boundaries(), before_);
  // Stale positions were dropped: fewer results reached the document than positions were pushed.
  EXPECT_LT(results.count(), 14);
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains(QStringLiteral("pinned at frame")))
      << window_->statusBar()->currentMessage().toStdString();
}

TEST_F(BoundaryDragTest, AltDragMovesOnlyThatBoundary) {
  const int index = 6;
  const int target = before_[index] - 5;
  Press(before_[index], Qt::AltModifier);
  ASSERT_TRUE(timeline_->boundary_drag().has_value());
  EXPECT_TRUE(timeline_->boundary_drag()->only_this);
  MoveThrough(before_[index], target, 5);
  Release(target, Qt::AltModifier);
  ASSERT_TRUE(test::WaitForDance(*window_));
  std::vector<int> expected = before_;
  expected[static_cast<size_t>(index)] = target;
  EXPECT_EQ(document_->boundary_overrides()[0], expected);
  EXPECT_TRUE(document_->pinned_boundaries()[0].empty());
  EXPECT_EQ(Boundaries(), expected);
  EXPECT_EQ(document_->undo_stack()->count(), 1);
  EXPECT_EQ(document_->undo_stack()->text(0),
            QStringLiteral("Move Only Boundary %1 to Frame %2").arg(index).arg(target));
}

TEST_F(BoundaryDragTest, OneUndoStepRestoresExactly) {
  const int index = 3;
  Press(before_[index]);
  MoveThrough(before_[index], before_[index] + 9, 9);
  MoveThrough(before_[index] + 9, before_[index] - 4, 13);
  Release(before_[index] - 4);
  ASSERT_TRUE(test::WaitForDance(*window_));
  ASSERT_EQ(document_->undo_stack()->count(), 1);
  ASSERT_NE(Boundaries(), before_);
  document_->undo_stack()->undo();
  EXPECT_TRUE(document_->pinned_boundaries()[0].empty());
  EXPECT_TRUE(document_->boundary_overrides()[0].empty());
  ASSERT_TRUE(test::WaitForDance(*window_));
  EXPECT_EQ(Boundaries(), before_);
  // And redo brings the drop back.
  document_->undo_stack()->redo();
  EXPECT_EQ(document_->pinned_boundaries()[0], std::vector<int>({before_[index] - 4}));
  // Two drags are two steps.
  ASSERT_TRUE(test::WaitForDance(*window_));
  const std::vector<int> after_first = Boundaries();
  Press(after_first[7]);
  MoveThrough(after_first[7], after_first[7] + 3, 3);
  Release(after_first[7] + 3);
  EXPECT_EQ(document_->undo_stack()->count(), 2);
}

TEST_F(BoundaryDragTest, EscapeCancelsTheDrag) {
  const int index = 4;
  Press(before_[index]);
  MoveThrough(before_[index], before_[index] + 6, 6);
  EXPECT_EQ(document_->pinned_boundaries()[0], std::vector<int>({before_[index] + 6}));
  QSignalSpy dropped(timeline_, &TimelineView::boundaryDropped);
  QTest::keyClick(timeline_, Qt::Key_Escape);
  EXPECT_FALSE(timeline_->boundary_drag().has_value());
  EXPECT_EQ(window_->statusBar()->currentMessage(), QStringLiteral("Boundary drag cancelled"));
  Release(before_[index] + 6);
  EXPECT_EQ(dropped.count(), 0);
  // Nothing left behind: no pin, no history, the segmentation as before.
  EXPECT_TRUE(document_->pinned_boundaries()[0].empty());
  EXPECT_EQ(document_->undo_stack()->count(), 0);
  ASSERT_TRUE(test::WaitForDance(*window_));
  EXPECT_EQ(Boundaries(), before_);
}

// Drop, undo, then a drag cancelled with Escape: the redo entry and the whole stack are as they
// were before the drag (a drag touches the history only at its drop).
TEST_F(BoundaryDragTest, CancelledDragKeepsTheRedoHistory) {
  const int index = 3;
  Press(before_[index]);
  MoveThrough(before_[index], before_[index] + 5, 5);
  Release(before_[index] + 5);
  ASSERT_TRUE(test::WaitForDance(*window_));
  QUndoStack* stack = document_->undo_stack();
  ASSERT_EQ(stack->count(), 1);
  const QString step = stack->text(0);
  stack->undo();
  ASSERT_TRUE(test::WaitForDance(*window_));
  ASSERT_EQ(Boundaries(), before_);
  ASSERT_TRUE(stack->canRedo());
  const int clean_index = stack->cleanIndex();

  Press(before_[index + 2]);
  MoveThrough(before_[index + 2], before_[index + 2] - 6, 6);
  QTest::keyClick(timeline_, Qt::Key_Escape);
  Release(before_[index + 2] - 6);
  EXPECT_EQ(stack->count(), 1);
  EXPECT_EQ(stack->index(), 0);
  EXPECT_EQ(stack->cleanIndex(), clean_index);
  EXPECT_TRUE(stack->canRedo());
  EXPECT_EQ(stack->text(0), step);
  EXPECT_TRUE(document_->pinned_boundaries()[0].empty());
  ASSERT_TRUE(test::WaitForDance(*window_));
  EXPECT_EQ(Boundaries(), before_);
  // The redo entry still works.
  stack->redo();
  EXPECT_EQ(document_->pinned_boundaries()[0], std::vector<int>({before_[index] + 5}));
}

TEST_F(BoundaryDragTest, BoundaryStaysBetweenItsNeighbours) {
  const int index = 5;
  Press(before_[index]);
  MoveThrough(before_[index], before_[index + 1] + 40, 4);
  EXPECT_EQ(timeline_->boundary_drag()->frame, before_[index + 1] - 1);
  MoveThrough(before_[index + 1] + 40, before_[index - 1] - 40, 4);
  EXPECT_EQ(timeline_->boundary_drag()->frame, before_[index - 1] + 1);
  QTest::keyClick(timeline_, Qt::Key_Escape);
  Release(before_[index]);
  EXPECT_EQ(document_->undo_stack()->count(), 0);
}

TEST_F(BoundaryDragTest, InfeasibleDropIsRefusedWithAMessage) {
  QSignalSpy errors(window_.get(), &MainWindow::errorShown);
  QSignalSpy messages(edits_, &EditController::statusMessage);
  const Segmentation segmentation =
      SegmentationOfTake();  // a copy: the result is replaced when the dance is recomputed
  ASSERT_FALSE(document_->settings().segmentation.free_start);
  // Pinning boundary 1 three frames after the take start leaves a first period far shorter than
  // L_min: no segmentation has a boundary there.
  const int target = before_[0] + 3;
  ASSERT_LT(target - before_[0], segmentation.min_length);
  Press(before_[1]);
  MoveThrough(before_[1], before_[1] - 4, 2);  // feasible first: pushed
  EXPECT_TRUE(timeline_->drag_feasible());
  MoveThrough(before_[1] - 4, target, 6);
  EXPECT_FALSE(timeline_->drag_feasible());
  EXPECT_TRUE(timeline_->drag_feedback().startsWith(QStringLiteral("Cannot drop here")));
  Release(target);
  ASSERT_GE(messages.count(), 1);
  const QString message = messages.last().at(0).toString();
  EXPECT_TRUE(message.startsWith(QStringLiteral("Boundary 1 not moved: no segmentation into")))
      << message.toStdString();
  EXPECT_TRUE(message.contains(QString::number(target))) << message.toStdString();
  EXPECT_EQ(window_->statusBar()->currentMessage(), message);
  // The document is as before: no pin, no step, no pipeline error.
  EXPECT_TRUE(document_->pinned_boundaries()[0].empty());
  EXPECT_EQ(document_->undo_stack()->count(), 0);
  ASSERT_TRUE(test::WaitForDance(*window_));
  EXPECT_EQ(Boundaries(), before_);
  EXPECT_EQ(errors.count(), 0);

  // Alt-drag: the pattern before boundary 2 would be shorter than L_min.
  const int short_frame = before_[1] + segmentation.min_length - 1;
  ASSERT_LT(short_frame, before_[2]);
  Press(before_[2], Qt::AltModifier);
  MoveThrough(before_[2], short_frame, 5);
  Release(short_frame, Qt::AltModifier);
  const QString alt_message = messages.last().at(0).toString();
  EXPECT_TRUE(alt_message.contains(QStringLiteral("shorter than the shortest period")))
      << alt_message.toStdString();
  EXPECT_TRUE(document_->boundary_overrides()[0].empty());
  EXPECT_EQ(document_->undo_stack()->count(), 0);
}

// BoundaryLimits::CheckPins says "feasible" exactly when the core solver finds a segmentation.
void ExpectSameVerdictAsSolver(bool free_start, double lead_in_s = 0.0) {
  SampleDanceSettings dance;
  dance.lead_in_s = lead_in_s;
  Result<SampleDance> sample = GenerateSampleDance(dance);
  ASSERT_TRUE(sample.ok());
  const Clip& clip = sample->clip;
  SegmentationSettings settings;
  settings.free_start = free_start;
  Result<SegmentationProblem> problem = SegmentationProblem::Build(clip, settings);
  ASSERT_TRUE(problem.ok()) << problem.error().Format();
  Result<Segmentation> plain = problem->Solve({});
  ASSERT_TRUE(plain.ok());
  if (lead_in_s > 0.0) {
    ASSERT_GT(plain->lead_in_frames, plain->max_length) << "the case needs a trimmed lead-in";
  }
  const int n = clip.frame_count();
  int infeasible = 0;
  int checked = 0;
  const auto check = [&](const std::vector<int>& pins) {
    const bool solver = problem->Solve(pins).ok();
    const QString reason = BoundaryLimits::CheckPins(*plain, settings, n, pins);
    EXPECT_EQ(reason.isEmpty(), solver)
        << "pins " << pins.front() << (pins.size() > 1 ? "+" : "") << " " << reason.toStdString();
    infeasible += solver ? 0 : 1;
    ++checked;
  };
  for (int pin = 0; pin <= n; pin += 7) check({pin});
  const int period = plain->min_length;
  for (int a = 0; a < 4 * period; a += 9) {
    for (int gap = period / 2; gap < 3 * period; gap += 11) check({a, a + gap});
  }
  check({-1});
  check({n + 1});
  // Both verdicts occur, so the comparison means something.
  EXPECT_GT(infeasible, 10);
  EXPECT_LT(infeasible, checked - 10);
}

TEST(BoundaryLimits, PinVerdictMatchesTheSolver) { ExpectSameVerdictAsSolver(false); }

TEST(BoundaryLimits, PinVerdictMatchesTheSolverWithFreeStart) { ExpectSameVerdictAsSolver(true); }

// 4 s of standing that free start trims: pins there are refused, and the period counts the
// optimiser tries are those of the danced span.
TEST(BoundaryLimits, PinVerdictMatchesTheSolverWithATrimmedLeadIn) {
  ExpectSameVerdictAsSolver(true, 4.0);
  SampleDanceSettings dance;
  dance.lead_in_s = 4.0;
  Result<SampleDance> sample = GenerateSampleDance(dance);
  ASSERT_TRUE(sample.ok());
  SegmentationSettings settings;
  settings.free_start = true;
  Result<Segmentation> plain = SegmentClip(sample->clip, settings);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(BoundaryLimits::CheckPins(*plain, settings, sample->clip.frame_count(), {30}),
            QStringLiteral("frame 30 lies in the lead-in that is trimmed (frames 0 to %1)")
                .arg(plain->lead_in_frames));
}

// A refused pin names the period count the track shows when the optimiser may keep it, not
// whichever candidate happens to sit in the middle of the list.
TEST(BoundaryLimits, RefusalNamesTheCurrentPeriodCount) {
  Segmentation segmentation;
  segmentation.periods = 14;
  segmentation.candidate_periods = {14, 15};
  segmentation.min_length = 60;
  segmentation.max_length = 90;
  segmentation.decimation = 1;
  segmentation.spectrum.frame_count = 1000;
  const QString reason = BoundaryLimits::CheckPins(segmentation, {}, 1000, {10});
  EXPECT_EQ(reason, QStringLiteral("no segmentation into 14 periods of 60 to 90 frames has a "
                                   "boundary at every pinned frame (10)"));
  // A count the optimiser no longer tries is not named.
  segmentation.periods = 13;
  segmentation.candidate_periods = {14, 15, 16};
  EXPECT_TRUE(BoundaryLimits::CheckPins(segmentation, {}, 1000, {10})
                  .startsWith(QStringLiteral("no segmentation into 15 periods")));
}

// With clip frames after the last whole analysis frame, the period ending at the clip end may be
// one analysis frame shorter than L_max at most (as the optimiser allows), so the verdict on a pin
// next to the end matches the solver on a decimated take.
TEST(BoundaryLimits, PinVerdictMatchesTheSolverOnADecimatedTake) {
  SampleDanceSettings dance;
  dance.frame_rate_hz = 120.0;
  dance.periods = 6;
  Result<SampleDance> sample = GenerateSampleDance(dance);
  ASSERT_TRUE(sample.ok());
  const Clip clip = sample->clip.Slice({0, sample->clip.frame_count() - 2});
  SegmentationSettings settings;
  Result<SegmentationProblem> problem = SegmentationProblem::Build(clip, settings);
  ASSERT_TRUE(problem.ok()) << problem.error().Format();
  ASSERT_EQ(problem->decimation(), 4);
  Result<Segmentation> plain = problem->Solve({});
  ASSERT_TRUE(plain.ok());
  const int n = clip.frame_count();
  int infeasible = 0;
  for (int pin = n - 3 * plain->max_length; pin <= n; pin += 4) {
    const bool solver = problem->Solve({pin}).ok();
    EXPECT_EQ(BoundaryLimits::CheckPins(*plain, settings, n, {pin}).isEmpty(), solver)
        << pin << " " << BoundaryLimits::CheckPins(*plain, settings, n, {pin}).toStdString()
        << " n " << n << " lead " << plain->lead_in_frames << " tail " << plain->tail_frames;
    infeasible += solver ? 0 : 1;
  }
  EXPECT_GT(infeasible, 0);
}

TEST(BoundaryLimits, ManualMoveKeepsBothPatternsInBounds) {
  EXPECT_TRUE(BoundaryLimits::CheckManualMove(20, 30, 0, 25, 50).isEmpty());
  EXPECT_TRUE(BoundaryLimits::CheckManualMove(20, 30, 0, 20, 50).isEmpty());  // both inclusive
  EXPECT_TRUE(BoundaryLimits::CheckManualMove(20, 30, 0, 30, 50).isEmpty());
  EXPECT_EQ(BoundaryLimits::CheckManualMove(20, 30, 0, 19, 50),
            QStringLiteral(
                "the pattern before it would be 19 frames, shorter than the shortest period (20)"));
  EXPECT_EQ(BoundaryLimits::CheckManualMove(20, 30, 0, 31, 50),
            QStringLiteral(
                "the pattern after it would be 19 frames, shorter than the shortest period (20)"));
  EXPECT_EQ(BoundaryLimits::CheckManualMove(20, 30, 0, 31, 55),
            QStringLiteral(
                "the pattern before it would be 31 frames, longer than the longest period (30)"));
  EXPECT_TRUE(BoundaryLimits::CheckManualMove(0, 0, 0, 3, 50).isEmpty());  // no bounds known
}

}  // namespace
}  // namespace choros::ui
