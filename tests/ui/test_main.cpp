// main() of test_ui: a QApplication (widgets need one) with throw-away settings, then GoogleTest.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "ui/controllers/editor_app.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Never touch the user's settings (recent files, layout).
  QTemporaryDir settings_dir;
  qputenv("XDG_CONFIG_HOME", settings_dir.path().toLocal8Bit());
  QStandardPaths::setTestModeEnabled(true);
  QApplication app(argc, argv);
  choros::ui::InitEditorApplication(app);
  QApplication::setOrganizationName(QStringLiteral("ChorosTest"));
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_dir.path());
  QSettings().clear();
  return RUN_ALL_TESTS();
}
