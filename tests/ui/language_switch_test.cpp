// View > Language switches the running editor through QEvent::LanguageChange: every text of the
// window (actions, menus, docks, labels, buttons, tabs, tool tips, chart texts) is then what a
// window opened in that language shows, English again after switching back, the choice kept in
// QSettings.
#include <gtest/gtest.h>

#include <QAbstractAxis>
#include <QAbstractSeries>
#include <QAction>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOptionComboBox>
#include <QStyleOptionGroupBox>
#include <QTabWidget>
#include <QToolButton>
#include <QUndoView>
#include <map>
#include <memory>
#include <string>

#include "tests/ui/test_support.h"
#include "ui/controllers/language.h"
#include "ui/editor_app.h"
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

// Where `object` sits under `root`: class and name (or rank among same-class siblings) of each
// ancestor, so the same widget of two identically built windows gets the same key.
QString ObjectKey(const QObject* object, const QObject* root) {
  QStringList parts;
  for (const QObject* o = object; o != nullptr && o != root; o = o->parent()) {
    QString part = QString::fromLatin1(o->metaObject()->className());
    if (!o->objectName().isEmpty()) {
      part += QLatin1Char('#') + o->objectName();
    } else if (o->parent() != nullptr) {
      int rank = 0;
      for (const QObject* sibling : o->parent()->children()) {
        if (sibling == o) break;
        if (sibling->metaObject() == o->metaObject() && sibling->objectName().isEmpty()) ++rank;
      }
      part += QLatin1Char('[') + QString::number(rank) + QLatin1Char(']');
    }
    parts.prepend(part);
  }
  return parts.join(QLatin1Char('/'));
}

void AddChartTexts(const QString& key, QChart* chart, std::map<QString, QString>& texts) {
  texts[key + QStringLiteral(":chartTitle")] = chart->title();
  int i = 0;
  for (const QAbstractAxis* axis : chart->axes()) {
    texts[key + QStringLiteral(":axis%1").arg(i++)] = axis->titleText();
  }
  i = 0;
  for (const QAbstractSeries* series : chart->series()) {
    texts[key + QStringLiteral(":series%1").arg(i++)] = series->name();
  }
}

// Every text `root` and its descendants show, by ObjectKey and slot: actions' texts and tool
// tips, menu titles, window (dock) titles, tool tips, labels, buttons, group boxes, tabs, combo
// box items, spin box affixes and chart texts of every widget not hidden itself. Generic: no list
// of expected strings.
std::map<QString, QString> VisibleTexts(QWidget& root) {
  std::map<QString, QString> texts;
  QList<QObject*> objects = root.findChildren<QObject*>();
  objects.prepend(&root);
  for (QObject* object : objects) {
    const QString key = ObjectKey(object, &root);
    if (auto* action = qobject_cast<QAction*>(object)) {
      texts[key + QStringLiteral(":text")] = action->text();
      texts[key + QStringLiteral(":toolTip")] = action->toolTip();
      texts[key + QStringLiteral(":statusTip")] = action->statusTip();
      continue;
    }
    auto* widget = qobject_cast<QWidget*>(object);
    if (widget == nullptr) continue;
    auto* menu = qobject_cast<QMenu*>(widget);
    // A hidden widget (an idle progress label, the music track without music) shows nothing; its
    // text is set again before it appears. Menus are popups, hidden until opened.
    if (menu == nullptr && widget->isHidden()) continue;
    texts[key + QStringLiteral(":windowTitle")] = widget->windowTitle();
    texts[key + QStringLiteral(":toolTip")] = widget->toolTip();
    if (menu != nullptr) {
      texts[key + QStringLiteral(":title")] = menu->title();
    } else if (auto* label = qobject_cast<QLabel*>(widget)) {
      texts[key + QStringLiteral(":text")] = label->text();
    } else if (auto* button = qobject_cast<QAbstractButton*>(widget)) {
      texts[key + QStringLiteral(":text")] = button->text();
    } else if (auto* group = qobject_cast<QGroupBox*>(widget)) {
      texts[key + QStringLiteral(":title")] = group->title();
    } else if (auto* tabs = qobject_cast<QTabWidget*>(widget)) {
      for (int i = 0; i < tabs->count(); ++i) {
        texts[key + QStringLiteral(":tab%1").arg(i)] = tabs->tabText(i);
        texts[key + QStringLiteral(":tabToolTip%1").arg(i)] = tabs->tabToolTip(i);
      }
    } else if (auto* combo = qobject_cast<QComboBox*>(widget)) {
      for (int i = 0; i < combo->count(); ++i) {
        texts[key + QStringLiteral(":item%1").arg(i)] = combo->itemText(i);
      }
    } else if (auto* undo_view = qobject_cast<QUndoView*>(widget)) {
      texts[key + QStringLiteral(":emptyLabel")] = undo_view->emptyLabel();
    } else if (auto* chart_view = qobject_cast<QChartView*>(widget)) {
      if (chart_view->chart() != nullptr) AddChartTexts(key, chart_view->chart(), texts);
    }
    if (auto* spin = qobject_cast<QAbstractSpinBox*>(widget)) {
      texts[key + QStringLiteral(":specialValueText")] = spin->specialValueText();
      if (auto* d = qobject_cast<QDoubleSpinBox*>(widget)) {
        texts[key + QStringLiteral(":suffix")] = d->prefix() + QStringLiteral("|") + d->suffix();
      } else if (auto* i = qobject_cast<QSpinBox*>(widget)) {
        texts[key + QStringLiteral(":suffix")] = i->prefix() + QStringLiteral("|") + i->suffix();
      }
    }
  }
  return texts;
}

// The texts of `actual` that differ from `expected`, one per line. A slot one window lacks counts
// as empty: widgets made on first use (a combo box's popup) have no texts.
std::string TextDifferences(const std::map<QString, QString>& actual,
                            const std::map<QString, QString>& expected) {
  std::map<QString, std::pair<QString, QString>> both;
  for (const auto& [key, text] : actual) both[key].first = text;
  for (const auto& [key, text] : expected) both[key].second = text;
  QStringList lines;
  for (const auto& [key, texts] : both) {
    if (texts.first != texts.second) {
      lines << QStringLiteral("%1: '%2', expected '%3'").arg(key, texts.first, texts.second);
    }
  }
  return lines.join(QLatin1Char('\n')).toStdString();
}

// A window in the current language with the sample synthesised, as the tests compare it.
std::unique_ptr<MainWindow> OpenSampleWindow() {
  auto window = std::make_unique<MainWindow>(test::QuietWindowOptions());
  window->resize(1400, 900);
  window->show();
  EXPECT_TRUE(window->OpenInitial(QString()));
  EXPECT_TRUE(test::WaitForDance(*window));
  test::Pump(300);
  window->statusBar()->clearMessage();  // "Pipeline finished" arrives in the fresh window only
  return window;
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
  // A message in the previous language is not left standing.
  EXPECT_EQ(window.statusBar()->currentMessage(), QString());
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
  QSettings().remove(QLatin1String(kLanguageSettingKey));
}

// English -> Greek -> English while running: after each switch every text of the window is what a
// window opened in that language shows.
TEST(LanguageSwitch, EveryTextMatchesAFreshWindowInThatLanguage) {
  ASSERT_EQ(InstallTranslator(QStringLiteral("en")), QStringLiteral("en"));
  std::unique_ptr<MainWindow> window = OpenSampleWindow();
  const std::map<QString, QString> english = VisibleTexts(*window);
  ASSERT_GT(english.size(), 300u);

  SwitchLanguage(QStringLiteral("el"));
  test::Pump(200);
  const std::map<QString, QString> switched = VisibleTexts(*window);
  EXPECT_NE(switched, english);
  {
    std::unique_ptr<MainWindow> fresh = OpenSampleWindow();  // opened in Greek
    EXPECT_EQ(TextDifferences(switched, VisibleTexts(*fresh)), "");
  }

  SwitchLanguage(QStringLiteral("en"));
  test::Pump(200);
  EXPECT_EQ(TextDifferences(VisibleTexts(*window), english), "");
  QSettings().remove(QLatin1String(kLanguageSettingKey));
}

// Started in Greek, switched to English: the same texts as a window opened in English. Two English
// sources share one Greek text ("Motion Graph", the dock, and "Motion graph", the inspector's
// group, are both "Γράφος κίνησης"); mapping the Greek back gave one of them the other's English.
TEST(LanguageSwitch, GreekStartSwitchedToEnglishMatchesAFreshEnglishWindow) {
  ASSERT_EQ(InstallTranslator(QStringLiteral("el")), QStringLiteral("el"));
  std::unique_ptr<MainWindow> window = OpenSampleWindow();
  SwitchLanguage(QStringLiteral("en"));
  test::Pump(200);
  const std::map<QString, QString> switched = VisibleTexts(*window);
  {
    std::unique_ptr<MainWindow> fresh = OpenSampleWindow();
    EXPECT_EQ(TextDifferences(switched, VisibleTexts(*fresh)), "");
  }
  auto* dock = window->findChild<QDockWidget*>(QStringLiteral("graphDock"));
  ASSERT_NE(dock, nullptr);
  EXPECT_EQ(dock->windowTitle(), QStringLiteral("Motion Graph"));
  EXPECT_EQ(dock->toggleViewAction()->text(), QStringLiteral("Motion Graph"));
  QSettings().remove(QLatin1String(kLanguageSettingKey));
}

// "Motion graph" (the inspector's group) and "Motion Graph" (the main window's dock) are both
// "Γράφος κίνησης": started in Greek, English again gives each its own source back.
TEST(LanguageSwitch, GreekStartGivesSharedTextsTheirOwnEnglish) {
  ASSERT_EQ(InstallTranslator(QStringLiteral("el")), QStringLiteral("el"));
  {
    MainWindow window(test::QuietWindowOptions());
    window.show();
    test::Pump(200);
    auto* inspector = window.findChild<Inspector*>();
    auto* dock = window.findChild<QDockWidget*>(QStringLiteral("graphDock"));
    ASSERT_NE(inspector, nullptr);
    ASSERT_NE(dock, nullptr);
    QGroupBox* graph_group = inspector->Group(SettingGroup::kGraph);
    const QString shared = QStringLiteral("Γράφος κίνησης");
    ASSERT_EQ(graph_group->title(), shared);
    ASSERT_EQ(dock->windowTitle(), shared);
    EXPECT_EQ(graph_group->objectName(), QStringLiteral("graph"));  // not named by its title

    SwitchLanguage(QStringLiteral("en"));
    test::Pump(100);
    EXPECT_EQ(graph_group->title(), QStringLiteral("Motion graph"));
    EXPECT_EQ(dock->windowTitle(), QStringLiteral("Motion Graph"));
    EXPECT_EQ(dock->toggleViewAction()->text(), QStringLiteral("Motion Graph"));
    // The reset button names its group in the new language too.
    auto* reset = graph_group->findChild<QToolButton*>(QString(), Qt::FindDirectChildrenOnly);
    ASSERT_NE(reset, nullptr);
    EXPECT_EQ(reset->toolTip(),
              QStringLiteral("Reset the motion graph parameters to their defaults"));

    // And round again: each keeps its source.
    SwitchLanguage(QStringLiteral("el"));
    test::Pump(100);
    EXPECT_EQ(graph_group->title(), shared);
    EXPECT_EQ(dock->windowTitle(), shared);
    SwitchLanguage(QStringLiteral("en"));
    test::Pump(100);
    EXPECT_EQ(graph_group->title(), QStringLiteral("Motion graph"));
    EXPECT_EQ(dock->windowTitle(), QStringLiteral("Motion Graph"));
  }
  QSettings().remove(QLatin1String(kLanguageSettingKey));
}

// Spin boxes format their numbers in the language's locale from the moment of the switch.
TEST(LanguageSwitch, SpinBoxesFollowTheNewLocale) {
  ASSERT_EQ(InstallTranslator(QStringLiteral("en")), QStringLiteral("en"));
  {
    MainWindow window(test::QuietWindowOptions());
    window.show();
    test::Pump(100);
    auto* spin = window.findChild<QDoubleSpinBox*>(QStringLiteral("segmentation.min_period_s"));
    ASSERT_NE(spin, nullptr);
    ASSERT_DOUBLE_EQ(spin->value(), 0.8);
    const QString english = QLocale::system().toString(0.8, 'f', 2);
    EXPECT_EQ(spin->text(), english + QStringLiteral(" s"));

    SwitchLanguage(QStringLiteral("el"));
    test::Pump(100);
    EXPECT_EQ(spin->locale().decimalPoint(), QStringLiteral(","));
    EXPECT_EQ(spin->text(), QStringLiteral("0,80 s"));
    EXPECT_DOUBLE_EQ(spin->value(), 0.8);
    // What the user types is read in the new locale too.
    auto* edit = spin->findChild<QLineEdit*>();
    ASSERT_NE(edit, nullptr);
    edit->setText(QStringLiteral("1,25 s"));
    spin->interpretText();
    EXPECT_DOUBLE_EQ(spin->value(), 1.25);

    SwitchLanguage(QStringLiteral("en"));
    test::Pump(100);
    EXPECT_EQ(spin->text(), QLocale::system().toString(1.25, 'f', 2) + QStringLiteral(" s"));
    EXPECT_DOUBLE_EQ(spin->value(), 1.25);
  }
  QSettings().remove(QLatin1String(kLanguageSettingKey));
}

// Every inspector text that does not fit where it is drawn: "label: needs N px, has M px".
QStringList ClippedInspectorTexts(Inspector& inspector) {
  QStringList clipped;
  // The horizontal scroll bar is off: content wider than the view is cut off at the right.
  if (inspector.widget()->width() > inspector.viewport()->width()) {
    clipped << QStringLiteral("inspector content: needs %1 px, has %2 px")
                   .arg(inspector.widget()->width())
                   .arg(inspector.viewport()->width());
  }
  // Nor may the dock (or the window) be narrower than the inspector.
  for (QWidget* w = inspector.parentWidget(); w != nullptr; w = w->parentWidget()) {
    const QRect inside(inspector.mapTo(w, QPoint(0, 0)), inspector.size());
    if (!w->rect().contains(inside)) {
      clipped << QStringLiteral("inspector: %1 px wide, %2 has %3 px")
                     .arg(inspector.width())
                     .arg(w->metaObject()->className())
                     .arg(w->width() - inside.left());
    }
  }
  for (QFormLayout* form : inspector.findChildren<QFormLayout*>()) {
    for (int row = 0; row < form->rowCount(); ++row) {
      QLayoutItem* item = form->itemAt(row, QFormLayout::LabelRole);
      auto* label = item != nullptr ? qobject_cast<QLabel*>(item->widget()) : nullptr;
      if (label == nullptr) continue;
      const int needed = label->fontMetrics().horizontalAdvance(label->text());
      const int has = label->contentsRect().width();
      if (needed > has)
        clipped
            << QStringLiteral("%1: needs %2 px, has %3 px").arg(label->text()).arg(needed).arg(has);
    }
  }
  for (QCheckBox* check : inspector.findChildren<QCheckBox*>()) {
    if (check->sizeHint().width() > check->width()) {
      clipped << QStringLiteral("%1: needs %2 px, has %3 px")
                     .arg(check->text())
                     .arg(check->sizeHint().width())
                     .arg(check->width());
    }
  }
  // A combo box shows its current text in its edit field; any item may become the current one.
  for (QComboBox* combo : inspector.findChildren<QComboBox*>()) {
    QStyleOptionComboBox option;
    option.initFrom(combo);
    option.editable = combo->isEditable();
    const QRect field = combo->style()->subControlRect(QStyle::CC_ComboBox, &option,
                                                       QStyle::SC_ComboBoxEditField, combo);
    for (int i = 0; i < combo->count(); ++i) {
      const int needed = combo->fontMetrics().horizontalAdvance(combo->itemText(i));
      if (needed > field.width()) {
        clipped << QStringLiteral("%1 (item of %2): needs %3 px, has %4 px")
                       .arg(combo->itemText(i), combo->objectName())
                       .arg(needed)
                       .arg(field.width());
      }
    }
  }
  for (QGroupBox* box : inspector.findChildren<QGroupBox*>()) {
    QStyleOptionGroupBox option;
    option.initFrom(box);
    option.text = box->title();
    option.textAlignment = box->alignment();
    option.subControls = QStyle::SC_GroupBoxLabel | QStyle::SC_GroupBoxFrame;
    const QRect title =
        box->style()->subControlRect(QStyle::CC_GroupBox, &option, QStyle::SC_GroupBoxLabel, box);
    const int needed = title.left() + box->fontMetrics().horizontalAdvance(box->title());
    auto* reset = box->findChild<QToolButton*>(QString(), Qt::FindDirectChildrenOnly);
    const int has = reset != nullptr ? reset->geometry().left() : box->width();
    if (needed > has)
      clipped << QStringLiteral("%1 (title): needs %2 px, has %3 px")
                     .arg(box->title())
                     .arg(needed)
                     .arg(has);
  }
  return clipped;
}

// Greek labels are longer: at the default window size none is cut off, whether the editor started
// in Greek or switched to it while running.
TEST(LanguageSwitch, GreekInspectorTextsFitAtTheDefaultSize) {
  for (const bool switched : {false, true}) {
    SCOPED_TRACE(switched ? "switched to Greek" : "started in Greek");
    ASSERT_EQ(InstallTranslator(switched ? QStringLiteral("en") : QStringLiteral("el")),
              switched ? QStringLiteral("en") : QStringLiteral("el"));
    MainWindow window(test::QuietWindowOptions());  // its default size
    window.show();
    test::Pump(200);
    auto* inspector = window.findChild<Inspector*>();
    ASSERT_NE(inspector, nullptr);
    if (switched) {
      EXPECT_EQ(ClippedInspectorTexts(*inspector).join(QStringLiteral("; ")).toStdString(), "");
      test::SaveScreenshot(window.grab().toImage(), QStringLiteral("inspector_english"));
      SwitchLanguage(QStringLiteral("el"));
      test::Pump(200);
    }
    ASSERT_EQ(inspector->Group(SettingGroup::kSegmentation)->title(),
              QStringLiteral("Τμηματοποίηση"));
    EXPECT_EQ(ClippedInspectorTexts(*inspector).join(QStringLiteral("; ")).toStdString(), "");
    test::SaveScreenshot(window.grab().toImage(), switched
                                                      ? QStringLiteral("inspector_greek_switched")
                                                      : QStringLiteral("inspector_greek"));
    window.close();
  }
  ASSERT_EQ(InstallTranslator(QStringLiteral("en")), QStringLiteral("en"));
  QSettings().remove(QLatin1String(kLanguageSettingKey));
}

}  // namespace
}  // namespace choros::ui
