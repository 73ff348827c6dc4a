// The default layout (a 1600x1000 window on a 1600x1000 screen, the sample dance) in English and in
// Greek, started so or switched live: nothing elided or cut, the window stays on the screen.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QChart>
#include <QComboBox>
#include <QDockWidget>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QGuiApplication>
#include <QLabel>
#include <QPushButton>
#include <QScreen>
#include <QSettings>

#include "tests/ui/test_support.h"
#include "ui/controllers/language.h"
#include "ui/editor_app.h"
#include "ui/main_window.h"
#include "ui/views/channel_plot.h"
#include "ui/views/energy_plot.h"
#include "ui/views/plots_view.h"
#include "ui/views/plots_view_style.h"
#include "ui/views/spectrum_plot.h"

namespace choros::ui {
namespace {

constexpr QSize kDefaultSize(1600, 1000);

// Every text Qt Charts laid out in `view` that it had to elide ("1…", "distance …").
QStringList ElidedChartTexts(const MarkedChartView* view) {
  QStringList elided;
  for (const QGraphicsItem* item : view->scene()->items()) {
    if (!item->isVisible()) continue;
    QString text;
    if (const auto* rich = dynamic_cast<const QGraphicsTextItem*>(item)) {
      text = rich->toPlainText();
    } else if (const auto* simple = dynamic_cast<const QGraphicsSimpleTextItem*>(item)) {
      text = simple->text();
    }
    if (text.contains(QChar(0x2026)) || text.contains(QStringLiteral("..."))) elided << text;
  }
  return elided;
}

// A label whose text does not fit: wider than it is (one line), or taller wrapped than it is.
QString CutLabel(const QLabel* label) {
  if (label == nullptr || !label->isVisible() || label->text().isEmpty()) return {};
  const int needed_height = label->wordWrap() ? label->heightForWidth(label->contentsRect().width())
                                              : label->sizeHint().height();
  const bool too_wide = !label->wordWrap() && label->minimumSizeHint().width() > label->width();
  if (too_wide || needed_height > label->height() + 1) {
    return QStringLiteral("'%1': %2x%3 needs width %4 height %5")
        .arg(label->text())
        .arg(label->width())
        .arg(label->height())
        .arg(label->minimumSizeHint().width())
        .arg(needed_height);
  }
  return {};
}

class DefaultLayout : public ::testing::Test {
 protected:
  void TearDown() override {
    InstallTranslator(QStringLiteral("en"));
    QSettings().remove(QLatin1String(kLanguageSettingKey));
  }
  // A window of the default layout, the sample synthesised, in `language`.
  std::unique_ptr<MainWindow> Open(const QString& language) {
    EXPECT_EQ(InstallTranslator(language), language);
    auto window = std::make_unique<MainWindow>(test::QuietWindowOptions());
    window->resize(kDefaultSize);
    window->show();
    EXPECT_TRUE(window->OpenInitial(QString()));
    EXPECT_TRUE(test::WaitForDance(*window));
    test::Pump(300);
    return window;
  }
};

// Every tick label and title of the three plots is shown whole at the default size (they were
// "1…", "10…", "distance …").
TEST_F(DefaultLayout, PlotTextsAreNotElided) {
  for (const QString& language : {QStringLiteral("en"), QStringLiteral("el")}) {
    SCOPED_TRACE(language.toStdString());
    std::unique_ptr<MainWindow> window = Open(language);
    auto* plots = window->findChild<PlotsView*>();
    ASSERT_NE(plots, nullptr);
    const std::pair<QWidget*, MarkedChartView*> tabs[] = {
        {plots->spectrum(), plots->spectrum()->chart_view()},
        {plots->channel(), plots->channel()->chart_view()},
        {plots->energy(), plots->energy()->chart_view()},
    };
    for (const auto& [tab, view] : tabs) {
      plots->setCurrentWidget(tab);
      test::Pump(300);
      SCOPED_TRACE(tab->metaObject()->className());
      ASSERT_FALSE(view->chart()->series().isEmpty());
      EXPECT_EQ(ElidedChartTexts(view).join(QStringLiteral(" | ")).toStdString(), "");
      for (const QLabel* label : tab->findChildren<QLabel*>()) {
        EXPECT_EQ(CutLabel(label).toStdString(), "");
      }
      test::SaveScreenshot(plots->grab().toImage(),
                           QStringLiteral("default_layout_%1_%2")
                               .arg(language, QString::fromLatin1(tab->metaObject()->className())
                                                  .section(QStringLiteral("::"), -1)));
    }
    if (language == QStringLiteral("en")) {
      test::SaveScreenshot(window->GrabImage(), QStringLiteral("default_layout_en"));
    }
  }
}

// The Stitching plot keeps the channel the user picked when the language changes.
TEST_F(DefaultLayout, LanguageSwitchKeepsTheStitchingChannel) {
  std::unique_ptr<MainWindow> window = Open(QStringLiteral("en"));
  auto* plots = window->findChild<PlotsView*>();
  ASSERT_NE(plots, nullptr);
  plots->setCurrentWidget(plots->channel());
  test::Pump(200);
  QComboBox* picker = plots->channel()->channel_picker();
  ASSERT_GT(picker->count(), 8);
  const int default_channel = plots->channel()->channel();
  const int picked_index = picker->currentIndex() == 7 ? 8 : 7;
  picker->setCurrentIndex(picked_index);
  const int picked = plots->channel()->channel();
  ASSERT_NE(picked, default_channel);
  ASSERT_EQ(picked, picker->itemData(picked_index).toInt());
  for (const QString& language : {QStringLiteral("el"), QStringLiteral("en")}) {
    SwitchLanguage(language);
    ASSERT_TRUE(WaitForPipeline(*window, 60000));
    test::Pump(300);
    EXPECT_EQ(plots->channel()->channel(), picked) << language.toStdString();
    EXPECT_EQ(picker->currentIndex(), picked_index) << language.toStdString();
  }
}

// Greek texts are longer: switching to Greek and back leaves the window as wide as the screen
// (it grew to 1655 px and stayed so), every dock's title bar buttons on it, the Dance Quality
// button whole.
TEST_F(DefaultLayout, GreekSwitchKeepsTheWindowOnTheScreen) {
  std::unique_ptr<MainWindow> window = Open(QStringLiteral("en"));
  // The Stitching plot fills its summary once shown: its Greek sentence widened the plots dock.
  auto* plots = window->findChild<PlotsView*>();
  ASSERT_NE(plots, nullptr);
  plots->setCurrentWidget(plots->channel());
  test::Pump(300);
  const QRect screen = window->screen()->availableGeometry();
  ASSERT_GE(screen.width(), kDefaultSize.width());
  const auto check = [&](const char* when) {
    SCOPED_TRACE(when);
    EXPECT_EQ(window->width(), kDefaultSize.width());
    EXPECT_LE(window->minimumSizeHint().width(), kDefaultSize.width());
    for (QDockWidget* dock : window->findChildren<QDockWidget*>()) {
      if (!dock->isVisible()) continue;
      const QRect in_window(dock->mapTo(window.get(), QPoint(0, 0)), dock->size());
      EXPECT_TRUE(window->rect().contains(in_window)) << dock->objectName().toStdString() << " at "
                                                      << in_window.x() << "+" << in_window.width();
      for (QAbstractButton* button :
           dock->findChildren<QAbstractButton*>(QString(), Qt::FindDirectChildrenOnly)) {
        const QRect b(button->mapTo(window.get(), QPoint(0, 0)), button->size());
        EXPECT_TRUE(window->rect().contains(b)) << dock->objectName().toStdString();
      }
    }
    auto* jump = window->findChild<QPushButton*>(QStringLiteral("jumpToWorstSeam"));
    ASSERT_NE(jump, nullptr);
    EXPECT_GE(jump->width(), jump->sizeHint().width()) << jump->text().toStdString();
    EXPECT_TRUE(jump->parentWidget()->rect().contains(jump->geometry()));
  };
  check("English");
  SwitchLanguage(QStringLiteral("el"));
  test::Pump(400);
  ASSERT_EQ(CurrentLanguage(), QStringLiteral("el"));
  check("switched to Greek");
  test::SaveScreenshot(window->GrabImage(), QStringLiteral("default_layout_greek_switched"));
  SwitchLanguage(QStringLiteral("en"));
  test::Pump(400);
  check("back to English");
  test::SaveScreenshot(window->GrabImage(), QStringLiteral("default_layout_english_again"));
}

}  // namespace
}  // namespace choros::ui
