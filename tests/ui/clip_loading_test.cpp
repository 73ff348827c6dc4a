// Takes load on a worker thread: opening a big BVH keeps the UI thread's event loop running (the
// largest gap between 5 ms timer ticks while it loads is a small fraction of the load itself),
// the status bar shows the file and its progress with a Cancel button, Cancel leaves the document
// with its previous takes, a second Open replaces a running one, Add Take queues behind an Open,
// and a GLB (Assimp) cancels the same way.
#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/ui/test_support.h"
#include "ui/controllers/file_controller.h"
#include "ui/controllers/project_controller.h"
#include "ui/controllers/recompute_controller.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/views/task_status_widget.h"
#include "ui/workers/clip_loader.h"

#include "core/io/clip_io.h"
#include "tests/io/chain_clip.h"

namespace choros::ui {
namespace {

constexpr int kBigFrames = 80000;  // x 78 channels: ~60 MB of BVH text

class ClipLoadingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new QTemporaryDir();
    big_ = dir_->filePath(QStringLiteral("big_take.bvh"));
    ASSERT_TRUE(SaveClip(big_.toStdString(), testing::MakeChainClip(25, kBigFrames, 120.0)).ok());
    std::printf("[ clip loading ] %s: %.1f MB\n", qPrintable(QFileInfo(big_).fileName()),
                static_cast<double>(QFileInfo(big_).size()) / 1e6);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }

  void SetUp() override {
    window_ = std::make_unique<MainWindow>(test::QuietWindowOptions());
    window_->show();
    small_ = test::WriteTempFile(QStringLiteral("small_before.bvh"), test::SmallBvh(40));
    other_ = test::WriteTempFile(QStringLiteral("small_other.bvh"), test::SmallBvh(70));
    QSettings().remove(QStringLiteral("recentFiles"));
    errors_.clear();
    // Load errors only (the tiny takes' recompute may fail: too short for two periods).
    QObject::connect(window_->files(), &FileController::errorOccurred,
                     [this](const QString&, const QString& message) { errors_ << message; });
  }
  // The small take's recompute done, so only the load runs during a measurement.
  void WaitForRecompute() {
    ASSERT_TRUE(test::WaitUntil([&] { return window_->recompute()->idle(); }, 60000));
  }
  void TearDown() override {
    test::WaitForLoads(*window_);
    window_.reset();
  }

  TaskStatusWidget* LoadStatus() {
    return window_->findChild<TaskStatusWidget*>(QStringLiteral("loadStatus"));
  }
  ClipLoader* loader() { return window_->files()->loader(); }

  static QTemporaryDir* dir_;
  static QString big_;
  std::unique_ptr<MainWindow> window_;
  QString small_;
  QString other_;
  QStringList errors_;
};
QTemporaryDir* ClipLoadingTest::dir_ = nullptr;
QString ClipLoadingTest::big_;

TEST_F(ClipLoadingTest, BigBvhLoadsWhileTheEventLoopKeepsRunning) {
  // Baseline in this run: the same load on this thread, as FileController did before.
  // (The faster of two, the first may pay for a cold page cache.)
  QElapsedTimer clock;
  double direct_s = 1e9;
  for (int run = 0; run < 2; ++run) {
    clock.start();
    const Result<Clip> direct = LoadClip(big_.toStdString());
    direct_s = std::min(direct_s, static_cast<double>(clock.nsecsElapsed()) * 1e-9);
    ASSERT_TRUE(direct.ok()) << direct.error().Format();
  }

  ASSERT_TRUE(test::OpenAndWait(*window_, small_));
  WaitForRecompute();
  test::Pump(200);
  ASSERT_NE(LoadStatus(), nullptr);
  EXPECT_FALSE(LoadStatus()->isVisible());

  // The real event loop runs while the take loads; a 5 ms timer ticks in it.
  std::vector<qint64> ticks_ns;
  QTimer ticker;
  ticker.setInterval(5);
  QObject::connect(&ticker, &QTimer::timeout, [&] { ticks_ns.push_back(clock.nsecsElapsed()); });
  std::vector<double> fractions;
  bool status_shown = false;
  bool label_names_file = false;
  QObject::connect(loader(), &ClipLoader::progressChanged, [&](double fraction, const QString&) {
    fractions.push_back(fraction);
    status_shown = status_shown || (LoadStatus()->isVisible() && LoadStatus()->busy_shown());
    label_names_file =
        label_names_file || LoadStatus()->label_text().contains(QStringLiteral("big_take.bvh"));
  });
  qint64 done_ns = -1;
  QEventLoop loop;
  QObject::connect(loader(), &ClipLoader::busyChanged, [&](bool busy) {
    if (busy || done_ns >= 0) return;
    done_ns = clock.nsecsElapsed();
    loop.quit();
  });
  QTimer::singleShot(120000, &loop, &QEventLoop::quit);
  ticker.start();
  clock.restart();
  test::StartEventTiming();
  const qint64 start_ns = clock.nsecsElapsed();
  ASSERT_TRUE(window_->files()->OpenFile(big_));
  loop.exec();
  const test::SlowestEvent slowest = test::StopEventTiming();
  ticker.stop();
  ASSERT_GE(done_ns, 0) << "the load did not finish";
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join('\n').toStdString();
  ASSERT_EQ(window_->document()->takes().size(), 1u);
  EXPECT_EQ(window_->document()->frame_count(), kBigFrames);
  EXPECT_EQ(window_->document()->takes()[0].path, QFileInfo(big_).absoluteFilePath());

  std::vector<qint64> points = {start_ns};
  for (qint64 t : ticks_ns) {
    if (t < done_ns) points.push_back(t);
  }
  points.push_back(done_ns);
  qint64 largest_gap_ns = 0;
  for (size_t i = 1; i < points.size(); ++i) {
    largest_gap_ns = std::max(largest_gap_ns, points[i] - points[i - 1]);
  }
  const double load_s = static_cast<double>(done_ns - start_ns) * 1e-9;
  const double gap_s = static_cast<double>(largest_gap_ns) * 1e-9;
  std::printf(
      "[ clip loading ] on the UI thread %.3f s; on the worker %.3f s (x%.2f of it), %zu ticks, "
      "largest gap %.1f ms = %.3f of the load; %zu progress reports\n",
      direct_s, load_s, load_s / direct_s, points.size() - 2, gap_s * 1e3, gap_s / load_s,
      fractions.size());
  std::printf("[ clip loading ] slowest event %lld ms: %s\n%s\n",
              static_cast<long long>(slowest.ms), qPrintable(slowest.what),
              qPrintable(slowest.slow.join('\n')));
  // A synchronous load is one gap as long as the load (ratio 1); here the loop keeps ticking
  // (measured 0.03-0.15 on a loaded 2-core machine; the bound leaves room for scheduling noise).
  EXPECT_LT(gap_s / load_s, 0.3);
  EXPECT_GE(points.size(), 6u);
  // Progress was shown: the status widget with the file's name, non-decreasing fractions.
  EXPECT_TRUE(status_shown);
  EXPECT_TRUE(label_names_file);
  ASSERT_FALSE(fractions.empty());
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  // Polled every 50 ms; the worker passes 5% of the file within a few ms of starting.
  if (load_s > 0.1) {
    EXPECT_GT(fractions.back(), 0.0);
  }
  test::Pump(20);
  EXPECT_FALSE(LoadStatus()->isVisible());
}

TEST_F(ClipLoadingTest, CancelLeavesThePreviousTakes) {
  ASSERT_TRUE(test::OpenAndWait(*window_, small_));
  ASSERT_TRUE(test::OpenAndWait(*window_, other_, /*add=*/true));
  const Clip* before = window_->document()->displayed_clip();
  const int undo_count = window_->document()->undo_stack()->count();
  ASSERT_EQ(window_->document()->takes().size(), 2u);

  ASSERT_TRUE(window_->files()->OpenFile(big_));
  // Cancel from the status bar once the worker is parsing (Cancel wins whenever the result has
  // not been delivered yet: delivery happens only in this thread's event loop).
  ASSERT_TRUE(test::WaitUntil([&] { return loader()->progress() > 0.0; }, 60000)) << "no progress";
  ASSERT_TRUE(window_->files()->loading());
  ASSERT_TRUE(LoadStatus()->busy_shown());
  EXPECT_TRUE(LoadStatus()->label_text().contains(QStringLiteral("big_take.bvh")));
  LoadStatus()->cancel_button()->click();
  EXPECT_FALSE(window_->files()->loading());
  test::Pump(50);
  EXPECT_FALSE(LoadStatus()->isVisible());
  // The cancelled worker stops at its next check; nothing arrives later either.
  test::Pump(1500);
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join('\n').toStdString();
  ASSERT_EQ(window_->document()->takes().size(), 2u);
  EXPECT_EQ(window_->document()->takes()[0].path, QFileInfo(small_).absoluteFilePath());
  EXPECT_EQ(window_->document()->takes()[1].path, QFileInfo(other_).absoluteFilePath());
  EXPECT_EQ(window_->document()->displayed_clip(), before);
  EXPECT_EQ(window_->document()->undo_stack()->count(), undo_count);
  EXPECT_FALSE(FileController::RecentFiles().contains(QFileInfo(big_).absoluteFilePath()));
}

TEST_F(ClipLoadingTest, SecondOpenReplacesTheRunningOne) {
  ASSERT_TRUE(window_->files()->OpenFile(big_));
  ASSERT_TRUE(window_->files()->OpenFile(other_));
  ASSERT_TRUE(test::WaitForLoads(*window_));
  test::Pump(1500);  // the superseded load has finished meanwhile and was dropped
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join('\n').toStdString();
  ASSERT_EQ(window_->document()->takes().size(), 1u);
  EXPECT_EQ(window_->document()->takes()[0].path, QFileInfo(other_).absoluteFilePath());
  EXPECT_EQ(window_->document()->frame_count(), 70);
}

// File > New Project while a take loads: the new, empty project stays empty (the load is void).
TEST_F(ClipLoadingTest, NewProjectCancelsAPendingLoad) {
  ProjectController* projects = window_->projects();
  projects->SetRecoveryDir(dir_->filePath(QStringLiteral("recovery_new_project")));
  projects->hooks().ask_save_changes = [] { return ProjectController::SaveChoice::kDiscard; };
  ASSERT_TRUE(test::OpenAndWait(*window_, small_));
  ASSERT_TRUE(window_->files()->OpenFile(big_));
  ASSERT_TRUE(window_->files()->loading());
  ASSERT_TRUE(projects->NewProject());
  EXPECT_FALSE(window_->files()->loading());
  test::Pump(1500);  // the cancelled worker finishes or stops; nothing is delivered
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join('\n').toStdString();
  EXPECT_TRUE(window_->document()->takes().empty());
}

TEST_F(ClipLoadingTest, AddTakeWaitsBehindOpenAndAFailureDropsTheRest) {
  ASSERT_TRUE(window_->files()->OpenFile(small_));
  ASSERT_TRUE(window_->files()->AddTakeFile(other_));
  ASSERT_TRUE(test::WaitForLoads(*window_));
  ASSERT_EQ(window_->document()->takes().size(), 2u);
  EXPECT_EQ(window_->document()->takes()[1].path, QFileInfo(other_).absoluteFilePath());
  // Add Take is one undo step, as before.
  window_->document()->undo_stack()->undo();
  EXPECT_EQ(window_->document()->takes().size(), 1u);
  window_->document()->undo_stack()->redo();
  EXPECT_EQ(window_->document()->takes().size(), 2u);

  // A broken take in a batch: its error (file, line, column), and the takes after it are dropped.
  QByteArray broken = test::SmallBvh(3);
  broken.replace("0 90 1 0 0 0 1 0 0", "0 90 1 0 zero 0 1 0 0");
  const QString bad = test::WriteTempFile(QStringLiteral("broken_take.bvh"), broken);
  ASSERT_TRUE(window_->files()->AddTakeFile(bad));
  ASSERT_TRUE(window_->files()->AddTakeFile(small_));
  ASSERT_TRUE(test::WaitForLoads(*window_));
  ASSERT_EQ(errors_.size(), 1);
  EXPECT_TRUE(errors_[0].contains(QStringLiteral("broken_take.bvh:20:10")))
      << errors_[0].toStdString();
  EXPECT_EQ(window_->document()->takes().size(), 2u);
}

TEST_F(ClipLoadingTest, AssimpFormatCancelsAndLoads) {
  // A 13 MB GLB (read by Assimp, ~10x slower per byte than BVH; ~0.8 s here).
  const QString glb = dir_->filePath(QStringLiteral("long_take.glb"));
  SaveOptions save;
  save.mesh = false;
  ASSERT_TRUE(SaveClip(glb.toStdString(), testing::MakeChainClip(20, 40000, 120.0), save).ok());
  const Result<Clip> direct = LoadClip(glb.toStdString());
  ASSERT_TRUE(direct.ok()) << direct.error().Format();
  ASSERT_TRUE(test::OpenAndWait(*window_, small_));
  const Clip* before = window_->document()->displayed_clip();
  ASSERT_TRUE(window_->files()->OpenFile(glb));
  ASSERT_TRUE(test::WaitUntil(
      [&] { return LoadStatus()->busy_shown() && LoadStatus()->progress_bar()->fraction() > 0.0; },
      60000))
      << "no progress shown";
  test::SaveScreenshot(window_->GrabImage(), QStringLiteral("clip_loading_progress"));
  window_->files()->CancelLoading();
  test::Pump(1000);
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join('\n').toStdString();
  EXPECT_EQ(window_->document()->displayed_clip(), before);
  // And loads when left alone.
  ASSERT_TRUE(test::OpenAndWait(*window_, glb));
  EXPECT_EQ(window_->document()->frame_count(), direct->frame_count());
}

}  // namespace
}  // namespace choros::ui
