// The viewport keeps the dancer in sight: switching between the take and the synthesised dance
// (which starts wherever its first pattern was danced) frames the dancer, pixels included.
#include <gtest/gtest.h>

#include <QColor>
#include <QImage>
#include <QTest>

#include "tests/ui/test_support.h"
#include "ui/document.h"
#include "ui/main_window.h"
#include "ui/views/viewport.h"

namespace choros::ui {
namespace {

#if CHOROS_HAVE_SAMPLE && CHOROS_HAVE_ANALYSIS && CHOROS_HAVE_SYNTHESIS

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
  const int take_pixels = ColouredPixels(viewport->grabFramebuffer());
  EXPECT_GT(take_pixels, 300) << "the take's dancer is not drawn";
  for (const int frame : {100, 500}) {
    window.document()->SetCurrentFrame(frame);
    window.document()->SetViewSource(ViewSource::kDance);
    test::Pump(100);
    EXPECT_FALSE(viewport->DancerOutOfView()) << "dance frame " << frame;
    EXPECT_GT(ColouredPixels(viewport->grabFramebuffer()), take_pixels / 3)
        << "the dancer is not in the picture at dance frame " << frame;
    window.document()->SetViewSource(ViewSource::kTake);
    test::Pump(100);
    EXPECT_FALSE(viewport->DancerOutOfView()) << "back on the take";
  }
}

#endif

}  // namespace
}  // namespace choros::ui
