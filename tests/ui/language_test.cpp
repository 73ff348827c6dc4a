// The editor speaks Greek when the system locale or the Language setting says so.
#include "ui/controllers/language.h"

#include <gtest/gtest.h>

#include <QMenu>
#include <QMenuBar>
#include <QSettings>

#include "tests/ui/test_support.h"
#include "ui/main_window.h"

namespace choros::ui {
namespace {

TEST(Language, ResolvesSettingAndSystemLocale) {
  EXPECT_EQ(ResolveLanguage(QStringLiteral("system"), QStringLiteral("el_GR")),
            QStringLiteral("el"));
  EXPECT_EQ(ResolveLanguage(QStringLiteral("system"), QStringLiteral("de_DE")),
            QStringLiteral("en"));
  EXPECT_EQ(ResolveLanguage(QStringLiteral("en"), QStringLiteral("el_GR")), QStringLiteral("en"));
  EXPECT_EQ(ResolveLanguage(QStringLiteral("el"), QStringLiteral("C")), QStringLiteral("el"));
}

TEST(Language, GreekSettingGivesGreekMenus) {
  QSettings().setValue(QLatin1String(kLanguageSettingKey), QStringLiteral("el"));
  ASSERT_EQ(InstallTranslator(), QStringLiteral("el"));
  {
    MainWindowOptions options;
    options.restore_layout = false;
    options.error_dialogs = false;
    MainWindow window(options);
    window.resize(1400, 900);
    window.show();
    window.OpenInitial(QString());
    test::Pump(300);
    const QList<QAction*> menus = window.menuBar()->actions();
    ASSERT_GE(menus.size(), 3);
    EXPECT_EQ(menus[0]->text(), QStringLiteral("&Αρχείο"));
    EXPECT_EQ(menus[1]->text(), QStringLiteral("&Επεξεργασία"));
    EXPECT_EQ(menus[2]->text(), QStringLiteral("&Προβολή"));
    bool found_save = false;
    for (QAction* action : menus[0]->menu()->actions()) {
      found_save = found_save || action->text() == QStringLiteral("&Αποθήκευση έργου");
    }
    EXPECT_TRUE(found_save);
    menus[0]->menu()->popup(window.mapToGlobal(QPoint(10, 30)));
    test::Pump(200);
    test::SaveScreenshot(window.GrabImage(), QStringLiteral("greek_window"));
    test::SaveScreenshot(menus[0]->menu()->grab().toImage(), QStringLiteral("greek_file_menu"));
    menus[0]->menu()->close();
  }
  QSettings().remove(QLatin1String(kLanguageSettingKey));
  EXPECT_EQ(InstallTranslator(QStringLiteral("en")), QStringLiteral("en"));
  MainWindowOptions options;
  options.restore_layout = false;
  options.error_dialogs = false;
  MainWindow english(options);
  EXPECT_EQ(english.menuBar()->actions()[0]->text(), QStringLiteral("&File"));
}

}  // namespace
}  // namespace choros::ui
