// The viewport keeps the dancer in sight: switching between the take and the synthesised dance
// (which starts wherever its first pattern was danced) frames the dancer, pixels included.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QColor>
#include <QImage>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QTimer>
#include <QWheelEvent>

#include "core/motion/clip.h"
#include "tests/ui/test_support.h"
#include "ui/controllers/export_controller.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/views/viewport.h"

namespace choros::ui {
namespace {

// Pixels of the rendered viewport in strong colour: the bones (orange/blue), the trajectory
// (cyan). Background and grid are grey.
int ColouredPixels(const QImage& image) {
  int count = 0;
  for (int y = 0; y < image.height(); y += 2) {
    for (int x = 0; x < image.width(); x += 2) {
      const QColor c = image.pixelColor(x, y);
      if (c.hsvSaturationF() > 0.45 && c.valueF() > 0.35) ++count;
    }
  }
  return count;
}

TEST(ViewportFraming, SwitchingToTheDanceFramesTheDancer) {
  MainWindow window(test::QuietWindowOptions());
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.OpenInitial(QString()));
  ASSERT_TRUE(test::WaitForDance(window));
  auto* viewport = window.findChild<Viewport*>();
  ASSERT_NE(viewport, nullptr);
  if (!viewport->gl_ready()) GTEST_SKIP() << "no OpenGL: " << viewport->gl_error().toStdString();
  test::Pump(100);
  EXPECT_FALSE(viewport->DancerOutOfView());
  const int take_pixels = ColouredPixels(viewport->GrabFramebuffer());
  EXPECT_GT(take_pixels, 300) << "the take's dancer is not drawn";
  for (const int frame : {100, 500}) {
    window.document()->SetCurrentFrame(frame);
    window.document()->SetViewSource(ViewSource::kDance);
    test::Pump(100);
    EXPECT_FALSE(viewport->DancerOutOfView()) << "dance frame " << frame;
    EXPECT_GT(ColouredPixels(viewport->GrabFramebuffer()), take_pixels / 3)
        << "the dancer is not in the picture at dance frame " << frame;
    window.document()->SetViewSource(ViewSource::kTake);
    test::Pump(100);
    EXPECT_FALSE(viewport->DancerOutOfView()) << "back on the take";
  }
}

// Window shortcuts work from number fields that do not use the key: F after typing in the frame
// field frames the dancer, Ctrl+E with the inspector's Override spin box focused opens Export; F
// with a joint selected centres the joint and keeps the whole body in view.
TEST(ViewportFraming, ShortcutsWorkFromNumberFieldsAndFKeepsTheBodyInView) {
  MainWindow window(test::QuietWindowOptions());
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.activateWindow();
  ASSERT_TRUE(window.OpenInitial(QString()));
  ASSERT_TRUE(test::WaitForDance(window));
  auto* viewport = window.findChild<Viewport*>();
  ASSERT_NE(viewport, nullptr);
  test::Pump(100);
  viewport->FrameSelected();
  const float whole_body_distance = viewport->camera().distance();
  ASSERT_EQ(viewport->camera_actions()[0]->shortcut(), QKeySequence(Qt::Key_F));

  // A hand (the last joint far from the root): select it, zoom in, type a frame, press F.
  const int joint = window.document()->current_take_ptr()->clip->skeleton.joint_count() - 1;
  window.document()->SetSelectedJoint(joint);
  for (int i = 0; i < 10; ++i) {
    QWheelEvent zoom(QPointF(200, 200), viewport->mapToGlobal(QPointF(200, 200)), QPoint(),
                     QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(viewport, &zoom);
  }
  const float zoomed = viewport->camera().distance();
  ASSERT_LT(zoomed, whole_body_distance * 0.8f);
  auto* frame_box = window.findChild<QSpinBox*>(QStringLiteral("frameBox"));
  ASSERT_NE(frame_box, nullptr);
  frame_box->setFocus();
  QTest::keyClicks(frame_box, QStringLiteral("12"));
  QTest::keyClick(frame_box, Qt::Key_F);
  test::Pump(50);
  EXPECT_GT(viewport->camera().distance(), zoomed * 1.2f) << "F from the frame field did nothing";
  EXPECT_GE(viewport->camera().distance(), whole_body_distance * 0.9f)
      << "F on a joint must keep the whole body in view";

  // Ctrl+E with a spin box focused: the Export action runs (its dialog is closed at once).
  auto* override_box = window.findChild<QSpinBox*>(QStringLiteral("segmentation.periods"));
  ASSERT_NE(override_box, nullptr);
  override_box->setFocus();
  QAction* export_action = window.exports()->export_dance_action();
  ASSERT_TRUE(export_action->isEnabled());
  QSignalSpy exported(export_action, &QAction::triggered);
  QTimer::singleShot(200, [] {
    if (QWidget* modal = QApplication::activeModalWidget()) modal->close();
  });
  QTest::keyClick(override_box, Qt::Key_E, Qt::ControlModifier);
  EXPECT_EQ(exported.count(), 1);
}

}  // namespace
}  // namespace choros::ui
