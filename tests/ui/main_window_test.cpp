// The main window: opening takes, errors that keep the previous take, drag and drop, recent files,
// the saved dock layout and a screenshot of every panel.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDockWidget>
#include <QDropEvent>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QSet>
#include <QSettings>
#include <QUrl>

#include "core/motion/clip.h"
#include "tests/ui/test_support.h"
#include "ui/controllers/file_controller.h"
#include "ui/controllers/recompute_controller.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/views/transport_bar.h"
#include "ui/views/viewport.h"

namespace choros::ui {
namespace {

// Number of distinct colours in a sparse sample of the image (a blank panel has one or two).
int DistinctColors(const QImage& image) {
  QSet<QRgb> colors;
  for (int y = 0; y < image.height(); y += 7) {
    for (int x = 0; x < image.width(); x += 7) colors.insert(image.pixel(x, y));
  }
  return static_cast<int>(colors.size());
}

TEST(MainWindow, StartsEmptyAndSaysSo) {
  MainWindow window(test::QuietWindowOptions());
  window.show();
  EXPECT_EQ(window.windowTitle(), QStringLiteral("Choros"));
  EXPECT_EQ(window.document()->frame_count(), 0);
  EXPECT_FALSE(window.transport()->isEnabled());
}

TEST(MainWindow, OpeningTheSampleShowsItInTitleAndHud) {
  MainWindow window(test::QuietWindowOptions());
  window.resize(1200, 800);
  window.show();
  ASSERT_TRUE(window.OpenInitial(QString()));
  EXPECT_GT(window.document()->frame_count(), 100);
  EXPECT_TRUE(window.windowTitle().contains(QStringLiteral("sample")))
      << window.windowTitle().toStdString();
  if (window.viewport() != nullptr) {
    const QStringList hud = window.viewport()->HudLines();
    ASSERT_GE(hud.size(), 3);
    EXPECT_TRUE(hud[0].contains(QStringLiteral("sample"))) << hud[0].toStdString();
    EXPECT_EQ(hud[2], QStringLiteral("Frame 0 / %1").arg(window.document()->frame_count()));
  }
}

TEST(MainWindow, OpensABvhAndRemembersItInRecentFiles) {
  MainWindow window(test::QuietWindowOptions());
  window.show();
  const QString path = test::WriteTempFile(QStringLiteral("small_take.bvh"), test::SmallBvh(40));
  ASSERT_TRUE(test::OpenAndWait(window, path));
  EXPECT_EQ(window.document()->frame_count(), 40);
  EXPECT_TRUE(window.windowTitle().startsWith(QStringLiteral("small_take.bvh")))
      << window.windowTitle().toStdString();
  ASSERT_FALSE(FileController::RecentFiles().isEmpty());
  EXPECT_TRUE(FileController::RecentFiles().first().endsWith(QStringLiteral("small_take.bvh")));
}

TEST(MainWindow, BadBvhShowsErrorWithFileAndLineAndKeepsThePreviousTake) {
  MainWindow window(test::QuietWindowOptions());
  window.show();
  const QString good = test::WriteTempFile(QStringLiteral("good.bvh"), test::SmallBvh(25));
  ASSERT_TRUE(test::OpenAndWait(window, good));
  // Its recompute reports (25 frames are too short for two periods) before the errors are counted.
  ASSERT_TRUE(test::WaitUntil([&] { return window.recompute()->idle(); }, 60000));
  test::Pump(20);
  const Clip* before = window.document()->displayed_clip();

  QByteArray broken = test::SmallBvh(3);
  broken.replace("0 90 1 0 0 0 1 0 0",
                 "0 90 1 0 zero 0 1 0 0");  // line 20, column 10: a bad number
  const QString bad = test::WriteTempFile(QStringLiteral("broken.bvh"), broken);
  QStringList errors;
  QObject::connect(&window, &MainWindow::errorShown,
                   [&](const QString&, const QString& message) { errors << message; });
  EXPECT_FALSE(test::OpenAndWait(window, bad));

  ASSERT_EQ(errors.size(), 1);
  EXPECT_TRUE(errors[0].contains(QStringLiteral("broken.bvh:20:10"))) << errors[0].toStdString();
  EXPECT_EQ(window.document()->displayed_clip(), before);
  EXPECT_EQ(window.document()->frame_count(), 25);
  EXPECT_TRUE(window.windowTitle().startsWith(QStringLiteral("good.bvh")));
}

TEST(MainWindow, MissingFileIsReportedByName) {
  MainWindow window(test::QuietWindowOptions());
  QStringList errors;
  QObject::connect(&window, &MainWindow::errorShown,
                   [&](const QString&, const QString& message) { errors << message; });
  EXPECT_FALSE(test::OpenAndWait(window, QStringLiteral("/nonexistent/nowhere.bvh")));
  ASSERT_EQ(errors.size(), 1);
  EXPECT_TRUE(errors[0].contains(QStringLiteral("nowhere.bvh"))) << errors[0].toStdString();
}

TEST(MainWindow, DroppingFilesOpensTheFirstAndAddsTheRest) {
  MainWindow window(test::QuietWindowOptions());
  window.show();
  const QString a = test::WriteTempFile(QStringLiteral("drop_a.bvh"), test::SmallBvh(30));
  const QString b = test::WriteTempFile(QStringLiteral("drop_b.bvh"), test::SmallBvh(50));
  QMimeData data;
  data.setUrls({QUrl::fromLocalFile(a), QUrl::fromLocalFile(b)});
  QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(100, 100), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &drop);
  ASSERT_TRUE(test::WaitForLoads(window));
  ASSERT_EQ(window.document()->takes().size(), 2u);
  EXPECT_EQ(window.document()->TakeName(0), QStringLiteral("drop_a.bvh"));
  EXPECT_EQ(window.document()->TakeName(1), QStringLiteral("drop_b.bvh"));
  EXPECT_EQ(window.document()->frame_count(), 30);
}

TEST(MainWindow, DockLayoutIsRestoredOnTheNextRun) {
  QSettings().remove(QStringLiteral("mainWindow"));
  MainWindowOptions options = test::QuietWindowOptions();
  options.restore_layout = true;
  {
    MainWindow first(options);
    first.show();
    QDockWidget* dock = first.AddDock(new QLabel(QStringLiteral("probe")), QStringLiteral("Probe"),
                                      QStringLiteral("probeDock"), Qt::RightDockWidgetArea);
    test::Pump(50);
    dock->setFloating(false);
    first.addDockWidget(Qt::LeftDockWidgetArea, dock);
    dock->hide();
    first.close();
  }
  MainWindow second(options);
  QDockWidget* dock = second.AddDock(new QLabel(QStringLiteral("probe")), QStringLiteral("Probe"),
                                     QStringLiteral("probeDock"), Qt::RightDockWidgetArea);
  // Docks are created before the layout is restored; redo it as a new window would.
  ASSERT_TRUE(
      second.restoreState(QSettings().value(QStringLiteral("mainWindow/state")).toByteArray()));
  second.show();
  test::Pump(50);
  EXPECT_FALSE(dock->isVisible());
  EXPECT_EQ(second.dockWidgetArea(dock), Qt::LeftDockWidgetArea);
  // And the View > Panels menu lists it.
  bool listed = false;
  for (QAction* action : second.panels_menu()->actions()) {
    listed = listed || action == dock->toggleViewAction();
  }
  EXPECT_TRUE(listed);
}

TEST(MainWindow, ScreenshotsOfEveryPanel) {
  MainWindow window(test::QuietWindowOptions());
  window.resize(1400, 880);
  window.show();
  std::shared_ptr<const Clip> clip = test::MakeSwingClip(120);
  window.document()->ResetTakes(Take{QString(), clip});
  window.document()->SetCurrentFrame(37);
  ASSERT_TRUE(test::WaitUntil([&] { return window.recompute()->idle(); }, 60000));
  test::Pump(200);

  const QImage whole = window.GrabImage();
  test::SaveScreenshot(whole, QStringLiteral("main_window"));
  EXPECT_GT(DistinctColors(whole), 20);

  const QImage transport = window.transport()->grab().toImage();
  test::SaveScreenshot(transport, QStringLiteral("transport_bar"));
  EXPECT_GT(DistinctColors(transport), 4);

  if (window.viewport() != nullptr && window.viewport()->gl_ready()) {
    const QImage view = window.viewport()->GrabFramebuffer();
    test::SaveScreenshot(view, QStringLiteral("viewport"));
    // Gradient, grid, shaded bones and HUD text: many colours, not a cleared screen.
    EXPECT_GT(DistinctColors(view), 40);
  } else {
    const QImage message = window.viewport_widget()->grab().toImage();
    test::SaveScreenshot(message, QStringLiteral("viewport_unavailable"));
  }
}

}  // namespace
}  // namespace choros::ui
