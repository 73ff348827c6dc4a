// main() of test_ui: a QApplication (widgets need one) with throw-away settings, then GoogleTest.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "tests/ui/test_support.h"
#include "ui/editor_app.h"

namespace {

// Times every top-level event so responsiveness tests can name the slowest one.
class TimingApplication : public QApplication {
 public:
  using QApplication::QApplication;
  bool notify(QObject* receiver, QEvent* event) override {
    if (depth_ > 0 && event->type() != QEvent::Paint) return QApplication::notify(receiver, event);
    ++depth_;
    QElapsedTimer clock;
    clock.start();
    const bool handled = QApplication::notify(receiver, event);
    choros::ui::test::RecordEvent(clock.nsecsElapsed(), receiver, event);
    --depth_;
    return handled;
  }

 private:
  int depth_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Never touch the user's settings (recent files, layout).
  QTemporaryDir settings_dir;
  qputenv("XDG_CONFIG_HOME", settings_dir.path().toLocal8Bit());
  QStandardPaths::setTestModeEnabled(true);
  TimingApplication app(argc, argv);
  choros::ui::InitEditorApplication(app);
  QApplication::setOrganizationName(QStringLiteral("ChorosTest"));
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_dir.path());
  QSettings().clear();
  return RUN_ALL_TESTS();
}
