// Projects load their takes on a worker thread: opening a project with a big take keeps the UI
// thread's event loop running (the largest gap between 5 ms timer ticks while it loads is a small
// fraction of the load), the status bar shows one progress bar over all takes named after the
// project with a Cancel button, Cancel leaves the previous document exactly as it was, a second
// Open (or New Project) replaces a running one, moved takes are asked for before the load starts,
// and a broken take reports LoadClip's own error and changes nothing.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/project/staged_pipeline.h"
#include "tests/ui/test_support.h"
#include "ui/controllers/file_controller.h"
#include "ui/controllers/project_controller.h"
#include "ui/controllers/recompute_controller.h"
#include "ui/document/document.h"
#include "ui/document/project_mapping.h"
#include "ui/main_window.h"
#include "ui/views/task_status_widget.h"
#include "ui/workers/project_loader.h"

#include "core/io/clip_io.h"
#include "tests/io/chain_clip.h"

namespace choros::ui {
namespace {

constexpr int kBigFrames = 65000;  // x 78 channels: ~50 MB of BVH text
constexpr int kSmallFrames = 70;

// A project file of `takes` (paths) with a recognisable setting, written by ProjectController.
QString WriteProject(const QString& path, const QStringList& takes, double tolerance) {
  Document document;
  ProjectController projects(&document, nullptr);
  projects.SetRecoveryDir(QFileInfo(path).absoluteDir().filePath(QStringLiteral("recovery_w")));
  for (int t = 0; t < takes.size(); ++t) {
    const Take take{takes[t], test::MakeSwingClip(60)};
    if (t == 0) {
      document.ResetTakes(take);
    } else {
      document.AddTake(take);
    }
  }
  PipelineSettings settings = document.settings();
  settings.segmentation.tolerance = tolerance;
  document.SetSettings(settings, PipelineStage::kSegmentation);
  EXPECT_TRUE(projects.SaveAs(path));
  return path;
}

class ProjectLoadingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new QTemporaryDir();
    big_take_ = dir_->filePath(QStringLiteral("big_take.bvh"));
    ASSERT_TRUE(
        SaveClip(big_take_.toStdString(), testing::MakeChainClip(25, kBigFrames, 120.0)).ok());
    small_take_ =
        test::WriteTempFile(QStringLiteral("project_small.bvh"), test::SmallBvh(kSmallFrames));
    big_project_ = WriteProject(dir_->filePath(QStringLiteral("big.choros")),
                                {small_take_, big_take_}, kBigTolerance);
    small_project_ = WriteProject(dir_->filePath(QStringLiteral("small.choros")), {small_take_},
                                  kSmallTolerance);
    std::printf("[ project loading ] %s: %.1f MB\n", qPrintable(QFileInfo(big_take_).fileName()),
                static_cast<double>(QFileInfo(big_take_).size()) / 1e6);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }

  void SetUp() override {
    QSettings().remove(QStringLiteral("recentFiles"));
    window_ = std::make_unique<MainWindow>(test::QuietWindowOptions());
    window_->show();
    projects_ = window_->projects();
    projects_->SetRecoveryDir(recovery_dir_.path());  // per test: no recovery file of another
    projects_->hooks().ask_restore = [](const QString&) { return false; };
    projects_->hooks().ask_save_changes = [] { return ProjectController::SaveChoice::kDiscard; };
    projects_->hooks().locate_take = [](const QString&) { return QString(); };
    before_take_ = test::WriteTempFile(QStringLiteral("before.bvh"), test::SmallBvh(40));
    errors_.clear();
    messages_.clear();
    finished_.clear();
    QObject::connect(projects_, &ProjectController::errorOccurred,
                     [this](const QString&, const QString& message) { errors_ << message; });
    QObject::connect(projects_, &ProjectController::statusMessage,
                     [this](const QString& message) { messages_ << message; });
    QObject::connect(projects_, &ProjectController::loadFinished,
                     [this](const QString& path, bool ok) {
                       finished_ << QStringLiteral("%1 %2").arg(QFileInfo(path).fileName(),
                                                                ok ? "ok" : "failed");
                     });
  }
  void TearDown() override {
    test::WaitForLoads(*window_);
    window_.reset();
  }

  TaskStatusWidget* LoadStatus() {
    return window_->findChild<TaskStatusWidget*>(QStringLiteral("projectLoadStatus"));
  }
  void WaitForRecompute() {
    ASSERT_TRUE(test::WaitUntil([&] { return window_->recompute()->idle(); }, 60000));
  }
  void ExpectBigProjectOpen() {
    EXPECT_EQ(projects_->project_path(), QFileInfo(big_project_).absoluteFilePath());
    ASSERT_EQ(window_->document()->takes().size(), 2u);
    EXPECT_EQ(window_->document()->takes()[1].path, QFileInfo(big_take_).absoluteFilePath());
    EXPECT_EQ(window_->document()->takes()[1].clip->frame_count(), kBigFrames);
    EXPECT_EQ(window_->document()->takes()[0].clip->frame_count(), kSmallFrames);
    EXPECT_DOUBLE_EQ(window_->document()->settings().segmentation.tolerance, kBigTolerance);
    EXPECT_EQ(window_->document()->undo_stack()->count(), 0);
  }

  static constexpr double kBigTolerance = 0.31;
  static constexpr double kSmallTolerance = 0.17;
  static QTemporaryDir* dir_;
  static QString big_take_;
  static QString small_take_;
  static QString big_project_;
  static QString small_project_;
  std::unique_ptr<MainWindow> window_;
  ProjectController* projects_ = nullptr;
  QTemporaryDir recovery_dir_;
  QString before_take_;
  QStringList errors_;
  QStringList messages_;
  QStringList finished_;
};
QTemporaryDir* ProjectLoadingTest::dir_ = nullptr;
QString ProjectLoadingTest::big_take_;
QString ProjectLoadingTest::small_take_;
QString ProjectLoadingTest::big_project_;
QString ProjectLoadingTest::small_project_;

TEST_F(ProjectLoadingTest, BigProjectLoadsWhileTheEventLoopKeepsRunning) {
  // Baseline in this run: the same load on this thread, as ProjectController did before (the
  // faster of two; the first may pay for a cold page cache).
  Result<Project> parsed = LoadProject(big_project_.toStdString());
  ASSERT_TRUE(parsed.ok()) << parsed.error().Format();
  QElapsedTimer clock;
  double direct_s = 1e9;
  for (int run = 0; run < 2; ++run) {
    clock.start();
    const Result<LoadedProject> direct = LoadProjectForEditor(*parsed);
    direct_s = std::min(direct_s, static_cast<double>(clock.nsecsElapsed()) * 1e-9);
    ASSERT_TRUE(direct.ok()) << direct.error().Format();
  }

  ASSERT_TRUE(test::OpenAndWait(*window_, before_take_));
  WaitForRecompute();
  test::Pump(200);
  ASSERT_NE(LoadStatus(), nullptr);
  EXPECT_FALSE(LoadStatus()->isVisible());

  std::vector<qint64> ticks_ns;
  QTimer ticker;
  ticker.setInterval(5);
  QObject::connect(&ticker, &QTimer::timeout, [&] { ticks_ns.push_back(clock.nsecsElapsed()); });
  std::vector<double> fractions;
  bool status_shown = false;
  bool label_names_project = false;
  QObject::connect(
      projects_->loader(), &ProjectLoader::progressChanged, [&](double fraction, const QString&) {
        fractions.push_back(fraction);
        status_shown = status_shown || (LoadStatus()->isVisible() && LoadStatus()->busy_shown());
        label_names_project = label_names_project ||
                              LoadStatus()->label_text() == QStringLiteral("Loading big.choros…");
      });
  qint64 done_ns = -1;
  QEventLoop loop;
  QObject::connect(projects_, &ProjectController::loadFinished, [&](const QString&, bool) {
    if (done_ns >= 0) return;
    done_ns = clock.nsecsElapsed();
    loop.quit();
  });
  QTimer::singleShot(120000, &loop, &QEventLoop::quit);
  ticker.start();
  clock.restart();
  const qint64 start_ns = clock.nsecsElapsed();
  ASSERT_TRUE(window_->files()->OpenFile(big_project_));
  // Queued, not applied: the document still holds the take opened before.
  EXPECT_TRUE(projects_->loading());
  EXPECT_EQ(window_->document()->takes().size(), 1u);
  loop.exec();
  ticker.stop();
  ASSERT_GE(done_ns, 0) << "the load did not finish";
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join('\n').toStdString();
  EXPECT_EQ(finished_, QStringList{QStringLiteral("big.choros ok")});
  ExpectBigProjectOpen();
  EXPECT_TRUE(messages_.contains(QStringLiteral("Opened big.choros")))
      << messages_.join('\n').toStdString();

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
      "[ project loading ] on the UI thread %.3f s; on the worker %.3f s (x%.2f of it), %zu "
      "ticks, largest gap %.1f ms = %.3f of the load; %zu progress reports, last %.3f\n",
      direct_s, load_s, load_s / direct_s, points.size() - 2, gap_s * 1e3, gap_s / load_s,
      fractions.size(), fractions.empty() ? -1.0 : fractions.back());
  // A synchronous open is one gap as long as the load (ratio 1); here the loop keeps ticking.
  EXPECT_LT(gap_s / load_s, 0.3);
  EXPECT_GE(points.size(), 6u);
  EXPECT_TRUE(status_shown);
  EXPECT_TRUE(label_names_project);
  ASSERT_FALSE(fractions.empty());
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  // One bar over both takes: the small take's share is a sliver, so progress past it means the
  // big take's parse is reported too.
  if (load_s > 0.2) {
    EXPECT_GT(fractions.back(), 0.05);
  }
  test::Pump(20);
  EXPECT_FALSE(LoadStatus()->isVisible());
}

TEST_F(ProjectLoadingTest, CancelKeepsThePreviousDocument) {
  ASSERT_TRUE(test::OpenProjectAndWait(*projects_, small_project_));
  ASSERT_TRUE(test::OpenAndWait(*window_, before_take_, /*add=*/true));
  const std::string before = DocumentStateText(*window_->document());
  const Clip* displayed = window_->document()->displayed_clip();
  const int undo_count = window_->document()->undo_stack()->count();
  const bool dirty = projects_->dirty();
  ASSERT_EQ(window_->document()->takes().size(), 2u);
  ASSERT_GT(undo_count, 0);

  ASSERT_TRUE(window_->files()->OpenFile(big_project_));
  ASSERT_TRUE(test::WaitUntil([&] { return projects_->loader()->progress() > 0.0; }, 60000))
      << "no progress";
  ASSERT_TRUE(projects_->loading());
  ASSERT_TRUE(window_->files()->loading());
  ASSERT_TRUE(LoadStatus()->busy_shown());
  EXPECT_EQ(LoadStatus()->label_text(), QStringLiteral("Loading big.choros…"));
  // The status bar only (a window grab with the GL viewport could outlast the load).
  test::SaveScreenshot(window_->statusBar()->grab().toImage(),
                       QStringLiteral("project_loading_progress"));
  LoadStatus()->cancel_button()->click();
  EXPECT_FALSE(projects_->loading());
  test::Pump(50);
  EXPECT_FALSE(LoadStatus()->isVisible());
  test::Pump(1500);  // the cancelled worker stops at its next check; nothing arrives later
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join('\n').toStdString();
  EXPECT_EQ(finished_, QStringList{QStringLiteral("small.choros ok")});
  EXPECT_TRUE(messages_.contains(QStringLiteral("Loading big.choros cancelled")))
      << messages_.join('\n').toStdString();
  EXPECT_EQ(DocumentStateText(*window_->document()), before);
  EXPECT_EQ(window_->document()->displayed_clip(), displayed);
  EXPECT_EQ(window_->document()->undo_stack()->count(), undo_count);
  EXPECT_EQ(projects_->dirty(), dirty);
  EXPECT_EQ(projects_->project_path(), QFileInfo(small_project_).absoluteFilePath());
  EXPECT_FALSE(FileController::RecentFiles().contains(QFileInfo(big_project_).absoluteFilePath()));
}

TEST_F(ProjectLoadingTest, SecondOpenReplacesTheFirst) {
  ASSERT_TRUE(window_->files()->OpenFile(big_project_));
  ASSERT_TRUE(projects_->loading());
  ASSERT_TRUE(test::OpenAndWait(*window_, small_project_));
  test::Pump(1500);  // the superseded load has finished or stopped meanwhile and was dropped
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join('\n').toStdString();
  EXPECT_EQ(finished_, QStringList{QStringLiteral("small.choros ok")});
  EXPECT_EQ(projects_->project_path(), QFileInfo(small_project_).absoluteFilePath());
  ASSERT_EQ(window_->document()->takes().size(), 1u);
  EXPECT_EQ(window_->document()->frame_count(), kSmallFrames);
  EXPECT_DOUBLE_EQ(window_->document()->settings().segmentation.tolerance, kSmallTolerance);
  // Left alone, the big one opens completely.
  ASSERT_TRUE(test::OpenAndWait(*window_, big_project_));
  ExpectBigProjectOpen();
}

TEST_F(ProjectLoadingTest, NewProjectOrATakeCancelsAProjectLoad) {
  ASSERT_TRUE(test::OpenAndWait(*window_, before_take_));
  ASSERT_TRUE(projects_->OpenProject(big_project_));
  ASSERT_TRUE(projects_->loading());
  ASSERT_TRUE(projects_->NewProject());
  EXPECT_FALSE(projects_->loading());
  test::Pump(1500);
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join('\n').toStdString();
  EXPECT_TRUE(finished_.isEmpty()) << finished_.join('\n').toStdString();
  EXPECT_TRUE(window_->document()->takes().empty());
  EXPECT_TRUE(projects_->project_path().isEmpty());

  // A take opened while the project loads arrives first and wins.
  ASSERT_TRUE(projects_->OpenProject(big_project_));
  ASSERT_TRUE(test::OpenAndWait(*window_, before_take_));
  EXPECT_FALSE(projects_->loading());
  test::Pump(1500);
  EXPECT_TRUE(finished_.isEmpty()) << finished_.join('\n').toStdString();
  ASSERT_EQ(window_->document()->takes().size(), 1u);
  EXPECT_EQ(window_->document()->takes()[0].path, QFileInfo(before_take_).absoluteFilePath());
  EXPECT_TRUE(projects_->project_path().isEmpty());
}

// Moved takes are asked for on the UI thread before anything loads; a take that fails to load
// reports LoadClip's own error (file, line, column) and changes nothing.
TEST_F(ProjectLoadingTest, MovedTakesAreAskedFirstAndABrokenTakeChangesNothing) {
  QTemporaryDir dir;
  const QString moved_from = dir.filePath(QStringLiteral("gone.bvh"));
  const QString moved_to = dir.filePath(QStringLiteral("here.bvh"));
  QFile::copy(small_take_, moved_from);
  const QString project =
      WriteProject(dir.filePath(QStringLiteral("moved.choros")), {moved_from, big_take_}, 0.2);
  ASSERT_TRUE(QFile::rename(moved_from, moved_to));
  ASSERT_TRUE(test::OpenAndWait(*window_, before_take_));

  QStringList asked;
  bool loading_when_asked = true;
  projects_->hooks().locate_take = [&](const QString& missing) {
    asked << missing;
    loading_when_asked = projects_->loading();
    return moved_to;
  };
  ASSERT_TRUE(projects_->OpenProject(project));
  EXPECT_EQ(asked, QStringList{QFileInfo(moved_from).absoluteFilePath()});  // before returning
  EXPECT_FALSE(loading_when_asked);
  EXPECT_TRUE(projects_->loading());
  ASSERT_TRUE(test::WaitForProject(*projects_));
  ASSERT_EQ(window_->document()->takes().size(), 2u);
  EXPECT_EQ(window_->document()->takes()[0].path, QFileInfo(moved_to).absoluteFilePath());
  EXPECT_TRUE(projects_->dirty());  // the new place is saved with the next Save

  // A broken second take: the error LoadClip itself gives for it, and the document stays.
  QByteArray broken = test::SmallBvh(3);
  broken.replace("0 90 1 0 0 0 1 0 0", "0 90 1 0 zero 0 1 0 0");
  const QString bad = dir.filePath(QStringLiteral("broken.bvh"));
  {
    QFile file(bad);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(broken);
  }
  const Result<Clip> truth = LoadClip(bad.toStdString());
  ASSERT_FALSE(truth.ok());
  Error expected = truth.error();
  if (expected.file.empty()) expected.file = bad.toStdString();
  const QString broken_project =
      WriteProject(dir.filePath(QStringLiteral("broken.choros")), {small_take_, bad}, 0.2);
  ASSERT_TRUE(test::OpenAndWait(*window_, before_take_));
  const std::string state = DocumentStateText(*window_->document());
  errors_.clear();
  finished_.clear();
  EXPECT_FALSE(test::OpenProjectAndWait(*projects_, broken_project));
  ASSERT_EQ(errors_.size(), 1);
  EXPECT_EQ(errors_[0], QString::fromStdString(expected.Format()));
  EXPECT_TRUE(errors_[0].contains(QStringLiteral("broken.bvh:20:10"))) << errors_[0].toStdString();
  EXPECT_EQ(finished_, QStringList{QStringLiteral("broken.choros failed")});
  EXPECT_EQ(DocumentStateText(*window_->document()), state);
  EXPECT_TRUE(projects_->project_path().isEmpty());
}

// A recovery file newer than the project is offered once the project's takes arrived (not while
// they load), and restored through the same worker.
TEST_F(ProjectLoadingTest, RecoveryIsOfferedAfterTheLoadAndRestores) {
  ASSERT_TRUE(test::OpenProjectAndWait(*projects_, small_project_));
  PipelineSettings settings = window_->document()->settings();
  settings.segmentation.tolerance = 0.44;
  window_->document()->SetSettings(settings, PipelineStage::kSegmentation);
  window_->document()->SetTakeEdits(0, {30}, {});
  // Add Take is an undo step: the session has unsaved changes to autosave.
  ASSERT_TRUE(test::OpenAndWait(*window_, before_take_, /*add=*/true));
  ASSERT_TRUE(projects_->Autosave());
  const std::string edited = DocumentStateText(*window_->document());
  const QString recovery = projects_->AutosaveFile();
  ASSERT_TRUE(QFileInfo::exists(recovery));

  // Another session meanwhile: a take opened on its own starts a new project and discards this
  // one's unsaved changes (their recovery file with them); the recovery file a crashed session
  // left behind is what the project's next opening must offer, so it is put back.
  const QString kept = recovery + QStringLiteral(".kept");
  QFile::remove(kept);
  ASSERT_TRUE(QFile::copy(recovery, kept));
  ASSERT_TRUE(test::OpenAndWait(*window_, before_take_));
  QFile::remove(recovery);
  ASSERT_TRUE(QFile::rename(kept, recovery));
  int offers = 0;
  bool loading_when_offered = true;
  projects_->hooks().ask_restore = [&](const QString& file) {
    ++offers;
    loading_when_offered = projects_->loading();
    return file == recovery;
  };
  EXPECT_FALSE(projects_->OfferRecovery());  // this unsaved session has no recovery file
  ASSERT_TRUE(projects_->OpenProject(small_project_));
  EXPECT_FALSE(projects_->OfferRecovery());  // while the project loads: it offers its own later
  EXPECT_EQ(offers, 0);
  ASSERT_TRUE(test::WaitForProject(*projects_));
  EXPECT_EQ(offers, 1);
  EXPECT_FALSE(loading_when_offered);
  EXPECT_EQ(DocumentStateText(*window_->document()), edited);
  EXPECT_TRUE(projects_->dirty());
  EXPECT_EQ(finished_.mid(finished_.size() - 2),
            (QStringList{QStringLiteral("small.choros ok"),
                         QFileInfo(recovery).fileName() + QStringLiteral(" ok")}));
  EXPECT_TRUE(messages_.contains(QStringLiteral("Restored unsaved changes")))
      << messages_.join('\n').toStdString();
}

}  // namespace
}  // namespace choros::ui
