// View > Language switches the running editor: Greek menus, dock titles, inspector labels and
// status text at once, English again after switching back, the choice kept in QSettings.
#include <gtest/gtest.h>

#include <QAction>
#include <QCoreApplication>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QStatusBar>

#include "tests/ui/test_support.h"
#include "ui/controllers/editor_app.h"
#include "ui/controllers/language.h"
#include "ui/main_window.h"
#include "ui/views/inspector.h"

namespace choros::ui {
namespace {

QStringList MenuTitles(MainWindow& window) {
  QStringList titles;
  for (QAction* action : window.menuBar()->actions()) titles << action->text();
  return titles;
}

QStringList DockTitles(MainWindow& window) {
  QStringList titles;
  for (QDockWidget* dock : window.findChildren<QDockWidget*>()) titles << dock->windowTitle();
  titles.sort();
  return titles;
}

QStringList InspectorLabels(MainWindow& window) {
  QStringList labels;
  if (auto* inspector = window.findChild<Inspector*>()) {
    for (QLabel* label : inspector->findChildren<QLabel*>()) labels << label->text();
  }
  return labels;
}

QAction* LanguageAction(MainWindow& window, const QString& code) {
  return window.findChild<QAction*>(QStringLiteral("language_") + code);
}

TEST(LanguageSwitch, GreekAndBackWhileRunning) {
  QSettings().remove(QLatin1String(kLanguageSettingKey));
  ASSERT_EQ(InstallTranslator(QStringLiteral("en")), QStringLiteral("en"));
  MainWindowOptions options;
  options.restore_layout = false;
  options.error_dialogs = false;
  MainWindow window(options);
  window.resize(1400, 900);
  window.show();
  window.OpenInitial(QString());
  ASSERT_TRUE(WaitForPipeline(window, 120000));  // its status message would replace ours
  test::Pump(300);
  const QStringList english_menus = MenuTitles(window);
  const QStringList english_docks = DockTitles(window);
  const QStringList english_labels = InspectorLabels(window);
  ASSERT_EQ(english_menus.value(0), QStringLiteral("&File"));
  ASSERT_TRUE(english_docks.contains(QStringLiteral("Timeline")));
  ASSERT_TRUE(english_labels.contains(QStringLiteral("Free start")));
  window.statusBar()->showMessage(
      QCoreApplication::translate("choros::ui::RecomputeController", "Pipeline finished"));

  QAction* greek = LanguageAction(window, QStringLiteral("el"));
  ASSERT_NE(greek, nullptr);
  greek->trigger();
  test::Pump(200);
  EXPECT_EQ(CurrentLanguage(), QStringLiteral("el"));
  EXPECT_EQ(QSettings().value(QLatin1String(kLanguageSettingKey)).toString(), QStringLiteral("el"));
  const QStringList greek_menus = MenuTitles(window);
  ASSERT_GE(greek_menus.size(), 3);
  EXPECT_EQ(greek_menus[0], QStringLiteral("&Αρχείο"));
  EXPECT_EQ(greek_menus[1], QStringLiteral("&Επεξεργασία"));
  EXPECT_EQ(greek_menus[2], QStringLiteral("&Προβολή"));
  const QStringList greek_docks = DockTitles(window);
  EXPECT_TRUE(greek_docks.contains(QStringLiteral("Χρονολόγιο")))
      << greek_docks.join(',').toStdString();
  EXPECT_TRUE(greek_docks.contains(QStringLiteral("Επιθεωρητής")));
  EXPECT_TRUE(greek_docks.contains(QStringLiteral("Γράφος κίνησης")));
  EXPECT_FALSE(greek_docks.contains(QStringLiteral("Timeline")));
  const QStringList greek_labels = InspectorLabels(window);
  EXPECT_FALSE(greek_labels.contains(QStringLiteral("Free start")));
  EXPECT_NE(greek_labels, english_labels);
  EXPECT_NE(window.statusBar()->currentMessage(), QStringLiteral("Pipeline finished"));
  bool found_save = false;
  for (QAction* action : window.menuBar()->actions()[0]->menu()->actions()) {
    found_save = found_save || action->text() == QStringLiteral("&Αποθήκευση έργου");
  }
  EXPECT_TRUE(found_save);
  test::SaveScreenshot(window.GrabImage(), QStringLiteral("language_switched_greek"));

  QAction* english = LanguageAction(window, QStringLiteral("en"));
  ASSERT_NE(english, nullptr);
  english->trigger();
  test::Pump(200);
  EXPECT_EQ(CurrentLanguage(), QStringLiteral("en"));
  EXPECT_EQ(MenuTitles(window), english_menus);
  EXPECT_EQ(DockTitles(window), english_docks);
  EXPECT_EQ(InspectorLabels(window), english_labels);
  EXPECT_EQ(window.statusBar()->currentMessage(), QStringLiteral("Pipeline finished"));
  QSettings().remove(QLatin1String(kLanguageSettingKey));
}

TEST(LanguageSwitch, TemplatesKeepTheirArguments) {
  ASSERT_EQ(InstallTranslator(QStringLiteral("en")), QStringLiteral("en"));
  const QString english =
      QCoreApplication::translate("choros::ui::FileController", "Loaded %1").arg("a.bvh");
  ASSERT_EQ(english, QStringLiteral("Loaded a.bvh"));
  ASSERT_EQ(InstallTranslator(QStringLiteral("el")), QStringLiteral("el"));
  const QString greek = RetranslateText(english);
  EXPECT_NE(greek, english);
  EXPECT_TRUE(greek.contains(QStringLiteral("a.bvh"))) << greek.toStdString();
  EXPECT_EQ(RetranslateText(QStringLiteral("siganos_take1.bvh")),
            QStringLiteral("siganos_take1.bvh"));
  ASSERT_EQ(InstallTranslator(QStringLiteral("en")), QStringLiteral("en"));
  EXPECT_EQ(RetranslateText(greek), english);
}

}  // namespace
}  // namespace choros::ui
