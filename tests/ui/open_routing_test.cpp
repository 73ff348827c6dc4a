// Every way of opening a file sends .choros projects to the project loader and motion files to the
// take loader: File > Open, drag and drop onto the window, the command line
// (MainWindow::OpenInitial as app/main.cpp calls it, and the real executable), and File > Open
// Recent (at most 10 entries; a missing file is removed with a message).
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMimeData>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QUrl>

#include "core/project/staged_pipeline.h"
#include "tests/ui/test_support.h"
#include "ui/commands/document_commands.h"
#include "ui/controllers/file_controller.h"
#include "ui/controllers/project_controller.h"
#include "ui/document/document.h"
#include "ui/main_window.h"

namespace choros::ui {
namespace {

QString WriteFile(const QString& path, const QByteArray& bytes) {
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::WriteOnly));
  file.write(bytes);
  return path;
}

// A folder with two takes and a project of take a with a recognisable setting.
struct Files {
  QTemporaryDir dir;
  QString take_a;
  QString take_b;
  QString project;
  static constexpr double kTolerance = 0.27;

  Files() {
    take_a = WriteFile(dir.filePath(QStringLiteral("a.bvh")), test::SmallBvh(120));
    take_b = WriteFile(dir.filePath(QStringLiteral("b.bvh")), test::SmallBvh(90));
    Document document;
    ProjectController projects(&document, nullptr);
    projects.SetRecoveryDir(dir.filePath(QStringLiteral("recovery")));
    document.ResetTakes(Take{take_a, test::MakeSwingClip(120)});
    PipelineSettings settings = document.settings();
    settings.segmentation.tolerance = kTolerance;
    document.SetSettings(settings, PipelineStage::kSegmentation);
    project = dir.filePath(QStringLiteral("dance.choros"));
    EXPECT_TRUE(projects.SaveAs(project));
  }
};

class OpenRoutingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    QSettings().remove(QStringLiteral("recentFiles"));
    window_ = std::make_unique<MainWindow>(test::QuietWindowOptions());
    projects_ = window_->projects();
    projects_->SetRecoveryDir(files_.dir.filePath(QStringLiteral("recovery")));
    projects_->hooks().ask_restore = [](const QString&) { return false; };
    projects_->hooks().ask_save_changes = [] { return ProjectController::SaveChoice::kDiscard; };
  }

  void ExpectProjectOpen() {
    EXPECT_EQ(projects_->project_path(), files_.project);
    ASSERT_EQ(window_->document()->takes().size(), 1u);
    EXPECT_EQ(window_->document()->takes()[0].path, files_.take_a);
    EXPECT_DOUBLE_EQ(window_->document()->settings().segmentation.tolerance, Files::kTolerance);
  }
  void ExpectTakeOpen(const QString& take) {
    EXPECT_TRUE(projects_->project_path().isEmpty());
    ASSERT_EQ(window_->document()->takes().size(), 1u);
    EXPECT_EQ(window_->document()->takes()[0].path, take);
  }
  void Drop(const QStringList& paths) {
    auto* mime = new QMimeData;
    QList<QUrl> urls;
    for (const QString& path : paths) urls << QUrl::fromLocalFile(path);
    mime->setUrls(urls);
    QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &enter);
    EXPECT_TRUE(enter.isAccepted());
    QDropEvent drop(QPointF(50, 50), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &drop);
    delete mime;
    EXPECT_TRUE(test::WaitForLoads(*window_));
  }

  Files files_;
  std::unique_ptr<MainWindow> window_;
  ProjectController* projects_ = nullptr;
};

TEST_F(OpenRoutingTest, FileOpenRoutesProjectsAndTakes) {
  QString filter;
  QString chosen = files_.project;
  window_->files()->SetOpenDialog([&](const QString& f) {
    filter = f;
    return chosen;
  });
  window_->files()->open_action()->trigger();
  ASSERT_TRUE(test::WaitForLoads(*window_));
  EXPECT_TRUE(filter.startsWith(QStringLiteral("Projects and takes (*.choros *.bvh")))
      << filter.toStdString();
  ExpectProjectOpen();
  chosen = files_.take_b;
  window_->files()->open_action()->trigger();
  ASSERT_TRUE(test::WaitForLoads(*window_));
  ExpectTakeOpen(files_.take_b);
  chosen.clear();  // cancelled: nothing changes
  window_->files()->open_action()->trigger();
  EXPECT_FALSE(window_->files()->loading());
  ExpectTakeOpen(files_.take_b);
}

// Opening a take while a project is open starts a new project: the project's music, seed and
// other settings are gone; File > Add Take keeps them.
TEST_F(OpenRoutingTest, OpeningATakeStartsANewProject) {
  const QString project = files_.dir.filePath(QStringLiteral("with_music.choros"));
  {
    Document document;
    ProjectController projects(&document, nullptr);
    projects.SetRecoveryDir(files_.dir.filePath(QStringLiteral("recovery")));
    document.ResetTakes(Take{files_.take_a, test::MakeSwingClip(120)});
    PipelineSettings settings = document.settings();
    settings.segmentation.tolerance = Files::kTolerance;
    settings.synthesis.walk.seed = 4242;
    MusicSettings music;
    music.bpm = 100.0;
    music.downbeat_s = 0.75;
    settings.music = music;
    document.SetSettings(settings, PipelineStage::kSegmentation);
    ASSERT_TRUE(projects.SaveAs(project));
  }
  const PipelineSettings defaults;
  ASSERT_TRUE(window_->files()->OpenFile(project));
  ASSERT_TRUE(test::WaitForLoads(*window_));
  ASSERT_TRUE(window_->document()->settings().music.has_value());
  EXPECT_EQ(window_->document()->settings().synthesis.walk.seed, 4242u);
  // Add Take: the same project, its settings kept.
  ASSERT_TRUE(window_->files()->AddTakeFile(files_.take_b));
  ASSERT_TRUE(test::WaitForLoads(*window_));
  EXPECT_EQ(window_->document()->takes().size(), 2u);
  EXPECT_TRUE(window_->document()->settings().music.has_value());
  EXPECT_EQ(projects_->project_path(), QFileInfo(project).absoluteFilePath());
  // Open of a take: a new project with the default settings.
  ASSERT_TRUE(window_->files()->OpenFile(files_.take_b));
  ASSERT_TRUE(test::WaitForLoads(*window_));
  ExpectTakeOpen(files_.take_b);
  const PipelineSettings& now = window_->document()->settings();
  EXPECT_FALSE(now.music.has_value());
  EXPECT_EQ(now.synthesis.walk.seed, defaults.synthesis.walk.seed);
  EXPECT_DOUBLE_EQ(now.segmentation.tolerance, defaults.segmentation.tolerance);
}

// The title names the project file with Qt's modified marker: "dance.choros[*] — Choros".
TEST_F(OpenRoutingTest, TitleNamesTheProjectAndShowsUnsavedChanges) {
  ASSERT_TRUE(window_->files()->OpenFile(files_.project));
  ASSERT_TRUE(test::WaitForLoads(*window_));
  EXPECT_EQ(window_->windowTitle(), QStringLiteral("dance.choros[*] — Choros"));
  EXPECT_FALSE(window_->isWindowModified());
  PipelineSettings settings = window_->document()->settings();
  settings.synthesis.walk.seed += 1;
  window_->document()->undo_stack()->push(new SetSettingsCommand(
      window_->document(), settings, PipelineStage::kSynthesis, QStringLiteral("seed")));
  EXPECT_TRUE(window_->isWindowModified());
  EXPECT_EQ(window_->windowTitle(), QStringLiteral("dance.choros[*] — Choros"));
  window_->document()->undo_stack()->undo();
  EXPECT_FALSE(window_->isWindowModified());
  // A take on its own: its name, the marker too.
  ASSERT_TRUE(window_->files()->OpenFile(files_.take_b));
  ASSERT_TRUE(test::WaitForLoads(*window_));
  EXPECT_TRUE(window_->windowTitle().startsWith(QStringLiteral("b")))
      << window_->windowTitle().toStdString();
  EXPECT_TRUE(window_->windowTitle().endsWith(QStringLiteral("[*] — Choros")))
      << window_->windowTitle().toStdString();
}

TEST_F(OpenRoutingTest, DropRoutesProjectsAndTakes) {
  Drop({files_.project});
  ExpectProjectOpen();
  Drop({files_.take_b});
  ExpectTakeOpen(files_.take_b);
  // Further dropped files are added as takes; a project cannot be one.
  QSignalSpy errors(window_.get(), &MainWindow::errorShown);
  Drop({files_.take_a, files_.take_b});
  EXPECT_EQ(window_->document()->takes().size(), 2u);
  Drop({files_.take_a, files_.project});
  int refusals = 0;
  for (const QList<QVariant>& error : errors) {
    refusals += error.at(1).toString().contains(QStringLiteral("is a Choros project")) ? 1 : 0;
  }
  EXPECT_EQ(refusals, 1);
  EXPECT_EQ(window_->document()->takes().size(), 1u);
}

TEST_F(OpenRoutingTest, CommandLineRoutesProjectsAndTakes) {
  ASSERT_TRUE(window_->OpenInitial(QStringList{files_.project}));
  ASSERT_TRUE(test::WaitForLoads(*window_));
  ExpectProjectOpen();
  ASSERT_TRUE(window_->OpenInitial(QStringList{files_.take_a, files_.take_b}));
  ASSERT_TRUE(test::WaitForLoads(*window_));
  ASSERT_EQ(window_->document()->takes().size(), 2u);
  EXPECT_EQ(window_->document()->takes()[1].path, files_.take_b);
}

// The executable itself: `choros --screenshot OUT project.choros` loads the project; a broken
// .choros file is reported by the project loader, not the take reader.
TEST_F(OpenRoutingTest, ExecutableOpensAProjectFromTheCommandLine) {
  const auto run = [](const QStringList& arguments) {
    QProcess process;
    process.start(QStringLiteral(CHOROS_BINARY_DIR "/bin/choros"), arguments);
    EXPECT_TRUE(process.waitForStarted(10000));
    EXPECT_TRUE(process.waitForFinished(170000));
    return std::make_pair(process.exitCode(),
                          QString::fromLocal8Bit(process.readAllStandardError()));
  };
  const QString out = files_.dir.filePath(QStringLiteral("shot.png"));
  const auto [ok_code, ok_text] =
      run({QStringLiteral("--screenshot"), out, QStringLiteral("--size"), QStringLiteral("800x600"),
           files_.project});
  EXPECT_FALSE(ok_text.contains(QStringLiteral("Cannot open"))) << ok_text.toStdString();
  EXPECT_TRUE(QFile::exists(out)) << ok_text.toStdString();
  const QString broken =
      WriteFile(files_.dir.filePath(QStringLiteral("broken.choros")), QByteArray("{ not json"));
  const auto [bad_code, bad_text] = run({QStringLiteral("--screenshot"), out, broken});
  EXPECT_EQ(bad_code, 1);
  EXPECT_TRUE(bad_text.contains(QStringLiteral("Cannot open the project")))
      << bad_text.toStdString();
}

TEST_F(OpenRoutingTest, RecentFilesListBothKeepTenAndDropMissingOnes) {
  ASSERT_TRUE(test::OpenAndWait(*window_, files_.take_b));
  ASSERT_TRUE(test::OpenAndWait(*window_, files_.project));
  QStringList recent = FileController::RecentFiles();
  ASSERT_GE(recent.size(), 2);
  EXPECT_EQ(recent[0], files_.project);
  EXPECT_EQ(recent[1], files_.take_b);
  // Save As puts the new project on top.
  const QString copy = files_.dir.filePath(QStringLiteral("copy.choros"));
  ASSERT_TRUE(projects_->SaveAs(copy));
  EXPECT_EQ(FileController::RecentFiles().front(), copy);
  // At most ten, newest first.
  for (int i = 0; i < 12; ++i) {
    const QString path = files_.dir.filePath(QStringLiteral("t%1.bvh").arg(i));
    WriteFile(path, test::SmallBvh(60));
    ASSERT_TRUE(test::OpenAndWait(*window_, path));
  }
  recent = FileController::RecentFiles();
  ASSERT_EQ(recent.size(), 10);
  EXPECT_EQ(recent.front(), files_.dir.filePath(QStringLiteral("t11.bvh")));

  // The menu opens projects through the project loader.
  QMenu* menu = window_->files()->recent_menu();
  QStringList with_project = recent;
  with_project.prepend(files_.project);
  QSettings().setValue(QStringLiteral("recentFiles"), with_project);
  QMetaObject::invokeMethod(menu, "aboutToShow");
  ASSERT_FALSE(menu->actions().isEmpty());
  EXPECT_EQ(menu->actions()[0]->toolTip(), files_.project);
  menu->actions()[0]->trigger();
  ASSERT_TRUE(test::WaitForLoads(*window_));
  ExpectProjectOpen();

  // A file that disappeared: removed from the list, with a message; the document stays.
  const QString gone = files_.dir.filePath(QStringLiteral("t5.bvh"));
  ASSERT_TRUE(QFile::remove(gone));
  QMetaObject::invokeMethod(menu, "aboutToShow");
  QAction* entry = nullptr;
  for (QAction* action : menu->actions()) {
    if (action->toolTip() == gone) entry = action;
  }
  ASSERT_NE(entry, nullptr);
  QSignalSpy errors(window_.get(), &MainWindow::errorShown);
  entry->trigger();
  ASSERT_GE(errors.count(), 1);
  EXPECT_EQ(errors.first().at(1).toString(),
            QStringLiteral("%1 no longer exists; it was removed from the recent files").arg(gone));
  EXPECT_FALSE(FileController::RecentFiles().contains(gone));
  ExpectProjectOpen();
}

}  // namespace
}  // namespace choros::ui
