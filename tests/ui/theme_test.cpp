// The editor's dark theme (InitEditorApplication, which test_main applies): disabled texts read as
// disabled.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QImage>
#include <QMenu>
#include <QTest>
#include <algorithm>

#include "tests/ui/test_support.h"

namespace choros::ui {
namespace {

// The brightest pixel (HSV value, 0-255) inside `rect` of `image`.
int BrightestValue(const QImage& image, const QRect& rect) {
  int brightest = 0;
  const QRect inside = rect.intersected(image.rect());
  for (int y = inside.top(); y <= inside.bottom(); ++y) {
    for (int x = inside.left(); x <= inside.right(); ++x) {
      brightest = std::max(brightest, image.pixelColor(x, y).value());
    }
  }
  return brightest;
}

// Fusion etches disabled menu texts with the palette's Light colour, which the dark theme must set
// too (the light theme's white made disabled items as bright as enabled ones).
TEST(EditorTheme, DisabledMenuItemsAreDimmerThanEnabledOnes) {
  QMenu menu;
  QAction* enabled = menu.addAction(QStringLiteral("Export Dance..."));
  QAction* disabled = menu.addAction(QStringLiteral("Remove Music"));
  disabled->setEnabled(false);
  menu.popup(QPoint(100, 100));
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&menu));
  test::Pump(50);
  const QImage image = menu.grab().toImage();
  test::SaveScreenshot(image, QStringLiteral("theme_menu_disabled_item"));
  const int enabled_value = BrightestValue(image, menu.actionGeometry(enabled));
  const int disabled_value = BrightestValue(image, menu.actionGeometry(disabled));
  EXPECT_GT(enabled_value, 180);
  // The disabled text is the theme's disabled grey (0x6e6e74, value 116), nothing brighter.
  EXPECT_LT(disabled_value, 140) << "enabled " << enabled_value;
  menu.close();
}

}  // namespace
}  // namespace choros::ui
