// Playback and the transport: frames advance in real time, the editor's keys, loop and speed.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QSlider>
#include <QSpinBox>
#include <QTest>

#include "core/project/staged_pipeline.h"
#include "tests/ui/test_support.h"
#include "ui/controllers/playback_controller.h"
#include "ui/controllers/recompute_controller.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/views/transport_bar.h"

namespace choros::ui {
namespace {

class TransportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    MainWindowOptions options;
    options.restore_layout = false;
    options.error_dialogs = false;
    // No pipeline: these tests are about playback only.
    options.runner = [](const PipelineInput&, const TaskContext&) {
      return Result<PipelineResult>(PipelineResult{});
    };
    window_ = std::make_unique<MainWindow>(options);
    window_->resize(1000, 700);
    window_->show();
    window_->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    document()->ResetTakes(Take{QString(), test::MakeSwingClip(300)});
    ASSERT_TRUE(test::WaitUntil([&] { return window_->recompute()->idle(); }, 5000));
  }
  Document* document() { return window_->document(); }
  PlaybackController* playback() { return window_->playback(); }
  void Key(Qt::Key key, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QTest::keyClick(window_.get(), key, modifiers);
    QApplication::processEvents();
  }
  std::unique_ptr<MainWindow> window_;
};

// The slider has its own row: with every dock open at a laptop size it still spans the central
// area (on one row with the controls it shrank to a stub).
TEST_F(TransportTest, FrameSliderSpansTheCentralAreaWithDocksOpen) {
  window_->resize(1280, 800);
  test::Pump(200);
  QWidget* central = window_->centralWidget();
  ASSERT_NE(central, nullptr);
  EXPECT_GT(window_->transport()->slider()->width(), central->width() - 40);
  EXPECT_GT(window_->transport()->slider()->width(), 300);
  test::SaveScreenshot(window_->transport()->grab().toImage(), QStringLiteral("transport_docks"));
}

TEST_F(TransportTest, PlaybackAdvancesFramesAtTheClipRate) {
  playback()->Play();
  test::Pump(1000);
  playback()->Pause();
  // 1 s at 30 fps; generous bounds for a loaded machine, but it must be moving and not racing.
  EXPECT_GE(document()->current_frame(), 15);
  EXPECT_LE(document()->current_frame(), 36);
}

TEST_F(TransportTest, SpeedPresetScalesPlayback) {
  window_->transport()->speed_box()->setCurrentIndex(
      window_->transport()->speed_box()->findData(2.0));
  EXPECT_DOUBLE_EQ(playback()->speed(), 2.0);
  playback()->Play();
  test::Pump(1000);
  playback()->Pause();
  EXPECT_GE(document()->current_frame(), 40);
  EXPECT_LE(document()->current_frame(), 70);
}

TEST_F(TransportTest, SpaceTogglesPlayAndArrowsStep) {
  Key(Qt::Key_Space);
  EXPECT_TRUE(playback()->playing());
  Key(Qt::Key_Space);
  EXPECT_FALSE(playback()->playing());
  document()->SetCurrentFrame(10);
  Key(Qt::Key_Right);
  EXPECT_EQ(document()->current_frame(), 11);
  Key(Qt::Key_Left);
  Key(Qt::Key_Left);
  EXPECT_EQ(document()->current_frame(), 9);
  Key(Qt::Key_Right, Qt::ShiftModifier);
  EXPECT_EQ(document()->current_frame(), 299);
  Key(Qt::Key_Left, Qt::ShiftModifier);
  EXPECT_EQ(document()->current_frame(), 0);
}

TEST_F(TransportTest, JklShuttle) {
  Key(Qt::Key_L);
  EXPECT_TRUE(playback()->playing());
  EXPECT_DOUBLE_EQ(playback()->rate(), 1.0);
  Key(Qt::Key_L);
  EXPECT_DOUBLE_EQ(playback()->rate(), 2.0);
  Key(Qt::Key_L);
  EXPECT_DOUBLE_EQ(playback()->rate(), 4.0);
  Key(Qt::Key_L);
  EXPECT_DOUBLE_EQ(playback()->rate(), 4.0);
  Key(Qt::Key_K);
  EXPECT_FALSE(playback()->playing());
  document()->SetCurrentFrame(200);
  Key(Qt::Key_J);
  EXPECT_DOUBLE_EQ(playback()->rate(), -1.0);
  Key(Qt::Key_J);
  EXPECT_DOUBLE_EQ(playback()->rate(), -2.0);
  test::Pump(400);
  Key(Qt::Key_K);
  EXPECT_LT(document()->current_frame(), 200);  // went backwards
  EXPECT_GT(document()->current_frame(), 150);
}

TEST_F(TransportTest, LoopWrapsAndNoLoopStopsAtTheEnd) {
  playback()->SetLoop(false);
  document()->SetCurrentFrame(290);
  playback()->Play();
  ASSERT_TRUE(test::WaitUntil([&] { return !playback()->playing(); }, 3000));
  EXPECT_EQ(document()->current_frame(), 299);

  playback()->SetLoop(true);
  document()->SetCurrentFrame(295);
  playback()->Play();
  ASSERT_TRUE(test::WaitUntil([&] { return document()->current_frame() < 100; }, 3000));
  EXPECT_TRUE(playback()->playing());
  playback()->Pause();
}

TEST_F(TransportTest, UpDownJumpBetweenPatternBoundaries) {
  PipelineResult result;
  result.boundaries = {{0, 70, 140, 210, 300}};
  document()->SetPipelineResult(std::make_shared<const PipelineResult>(result));
  document()->SetCurrentFrame(100);
  Key(Qt::Key_Down);
  EXPECT_EQ(document()->current_frame(), 140);
  Key(Qt::Key_Down);
  EXPECT_EQ(document()->current_frame(), 210);
  Key(Qt::Key_Up);
  Key(Qt::Key_Up);
  EXPECT_EQ(document()->current_frame(), 70);
  EXPECT_EQ(document()->current_pattern(), 1);
}

TEST_F(TransportTest, SliderAndCounterFollowTheFrame) {
  document()->SetCurrentFrame(123);
  EXPECT_EQ(window_->transport()->slider()->value(), 123);
  EXPECT_EQ(window_->transport()->frame_box()->value(), 123);
  EXPECT_TRUE(window_->transport()->counter_text().contains(QStringLiteral("/ 300")))
      << window_->transport()->counter_text().toStdString();
  EXPECT_TRUE(window_->transport()->counter_text().contains(QStringLiteral("4.10 / 10.00 s")))
      << window_->transport()->counter_text().toStdString();
  window_->transport()->slider()->setValue(42);
  EXPECT_EQ(document()->current_frame(), 42);
}

TEST_F(TransportTest, TooltipsShowShortcuts) {
  EXPECT_TRUE(playback()->play_pause_action()->toolTip().contains(QStringLiteral("Space")));
  EXPECT_TRUE(playback()->to_end_action()->toolTip().contains(QStringLiteral("Shift+Right")));
  EXPECT_TRUE(playback()->shuttle_back_action()->toolTip().contains(QStringLiteral("(J)")));
}

}  // namespace
}  // namespace choros::ui
