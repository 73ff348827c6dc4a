// Numbers the interface shows follow the interface's locale: a decimal comma in Greek, like the
// spin boxes, a dot in English; the views re-render when the language switches while running. The
// graph legend is sized from its (longer) Greek texts.
#include "ui/util/number_format.h"
#include "core/motion/clip.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QChart>
#include <QComboBox>
#include <QFontMetrics>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QLocale>
#include <QSettings>

#include "tests/ui/test_support.h"
#include "tests/ui/views_test_util.h"
#include "ui/controllers/language.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/views/graph_view.h"
#include "ui/views/plots_view.h"
#include "ui/views/plots_view_style.h"
#include "ui/views/spectrum_plot.h"
#include "ui/views/timeline_view.h"
#include "ui/views/transport_bar.h"
#include "ui/views/viewport.h"

namespace choros::ui {
namespace {

const QLocale kGreek(QLocale::Greek, QLocale::Greece);
const QLocale kEnglish(QLocale::English, QLocale::UnitedStates);

// Sets the interface language and, for English, an English default locale whatever the machine's
// (InstallTranslator("en") takes the system locale, which may be Greek).
void UseLanguage(const QString& language) {
  ASSERT_EQ(InstallTranslator(language), language);
  if (language == QStringLiteral("en")) QLocale::setDefault(kEnglish);
}

// Puts the test binary's usual state back (English, the system locale) when a test ends.
struct RestoreLanguage {
  ~RestoreLanguage() { InstallTranslator(QStringLiteral("en")); }
};

TEST(NumberFormat, FixedDecimalsInTheGivenLocale) {
  EXPECT_EQ(FormatFixed(12.7667, 2, kGreek), QStringLiteral("12,77"));
  EXPECT_EQ(FormatFixed(12.7667, 2, kEnglish), QStringLiteral("12.77"));
  EXPECT_EQ(FormatFixed(1.6, 2, kGreek), QStringLiteral("1,60"));
  EXPECT_EQ(FormatFixed(3.0, 0, kGreek), QStringLiteral("3"));
  EXPECT_EQ(FormatFixed(-0.25, 2, kGreek), QStringLiteral("-0,25"));
  // No group separators: Greek groups with a dot, which would read as a decimal point.
  EXPECT_EQ(FormatFixed(12345.5, 1, kGreek), QStringLiteral("12345,5"));
  EXPECT_EQ(FormatFixed(12345.5, 1, kEnglish), QStringLiteral("12345.5"));
}

TEST(NumberFormat, SignificantDigitsDropTrailingZeros) {
  EXPECT_EQ(FormatSignificant(30.0, 4, kGreek), QStringLiteral("30"));
  EXPECT_EQ(FormatSignificant(29.97, 4, kGreek), QStringLiteral("29,97"));
  EXPECT_EQ(FormatSignificant(29.97, 4, kEnglish), QStringLiteral("29.97"));
  EXPECT_EQ(FormatSignificant(0.5, 6, kGreek), QStringLiteral("0,5"));
  EXPECT_EQ(FormatSignificant(56.1234, 3, kGreek), QStringLiteral("56,1"));
  EXPECT_EQ(FormatSignificant(1234.0, 6, kGreek), QStringLiteral("1234"));
}

TEST(NumberFormat, DefaultLocaleFollowsTheInterfaceLanguage) {
  const RestoreLanguage restore;
  UseLanguage(QStringLiteral("el"));
  EXPECT_EQ(FormatFixed(1.57, 2), QStringLiteral("1,57"));
  UseLanguage(QStringLiteral("en"));
  EXPECT_EQ(FormatFixed(1.57, 2), QStringLiteral("1.57"));
}

TEST(NumberFormat, TimelineClipAndPlayheadLabels) {
  const RestoreLanguage restore;
  TimelineView timeline;
  TimelineData data;
  data.frame_rate_hz = 30.0;
  TimelineTrack track;
  track.name = "take";
  track.frame_count = 400;
  track.clips.push_back({0, 0, 47});
  track.clips.push_back({1, 47, 400});
  data.tracks.push_back(track);
  timeline.SetData(data);
  timeline.SetPlayheadFrame(383);
  UseLanguage(QStringLiteral("el"));
  EXPECT_EQ(timeline.ClipLengthText(47), QStringLiteral("47 κ · 1,57 s"));
  EXPECT_EQ(timeline.PlayheadText(), QStringLiteral("383  12,77 s"));
  EXPECT_EQ(TimelineView::RulerSecondsText(2.5, 0.5), QStringLiteral("2,5 s"));
  EXPECT_EQ(TimelineView::RulerSecondsText(14.0), QStringLiteral("14 s"));
  UseLanguage(QStringLiteral("en"));
  EXPECT_EQ(timeline.ClipLengthText(47), QStringLiteral("47 f · 1.57 s"));
  EXPECT_EQ(timeline.PlayheadText(), QStringLiteral("383  12.77 s"));
  EXPECT_EQ(TimelineView::RulerSecondsText(2.5, 0.5), QStringLiteral("2.5 s"));
}

// Every text of the legend fits the rect it is drawn in, and every rect lies inside the panel.
void ExpectLegendFits(const GraphView& view) {
  const GraphLegendLayout layout = view.LegendLayout();
  QFont small = view.font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  const QFontMetrics metrics(small);
  ASSERT_EQ(layout.texts.size(), 8u);
  for (const GraphLegendLayout::Text& text : layout.texts) {
    SCOPED_TRACE(text.text.toStdString());
    EXPECT_GE(text.rect.width(), metrics.horizontalAdvance(text.text));
    EXPECT_TRUE(layout.panel.contains(text.rect))
        << text.rect.right() << " > " << layout.panel.right();
    EXPECT_GE(text.rect.height(), metrics.height());
  }
  EXPECT_TRUE(layout.panel.contains(layout.cost_bar));
  // Texts on one row never overlap (the range starts after the bar, the columns side by side).
  for (size_t i = 0; i < layout.texts.size(); ++i) {
    for (size_t j = i + 1; j < layout.texts.size(); ++j) {
      EXPECT_FALSE(layout.texts[i].rect.intersects(layout.texts[j].rect))
          << layout.texts[i].text.toStdString() << " / " << layout.texts[j].text.toStdString();
    }
    EXPECT_FALSE(layout.texts[i].rect.intersects(layout.cost_bar));
  }
}

GraphViewData SmallGraph() {
  GraphViewData graph;
  graph.max_degree = 4;
  for (int i = 0; i < 3; ++i) graph.nodes.push_back({i, 0, 48});
  graph.edges.push_back({0, 1, 3.4142, GraphEdgeOrigin::kAutomatic});
  graph.edges.push_back({1, 2, 56.123, GraphEdgeOrigin::kUser});
  graph.edges.push_back({2, 0, 20.5, GraphEdgeOrigin::kRelaxed});
  return graph;
}

TEST(NumberFormat, GraphLegendFitsItsGreekTexts) {
  const RestoreLanguage restore;
  GraphView view;
  ApplyDarkTheme(&view);
  view.resize(420, 360);
  view.SetGraph(SmallGraph());
  view.show();
  UseLanguage(QStringLiteral("el"));
  test::Pump(50);
  const GraphLegendLayout greek = view.LegendLayout();
  ASSERT_EQ(greek.texts.size(), 8u);
  EXPECT_EQ(greek.texts[3].text, QStringLiteral("προστέθηκε από τον χρήστη"));
  EXPECT_EQ(greek.texts[1].text, QStringLiteral("3,41 - 56,1"));
  ExpectLegendFits(view);
  SaveScreenshot(&view, "number_format_graph_legend_greek");
  UseLanguage(QStringLiteral("en"));
  test::Pump(50);
  EXPECT_EQ(view.LegendLayout().texts[1].text, QStringLiteral("3.41 - 56.1"));
  ExpectLegendFits(view);
  // The English legend is no wider than it must be for its own texts.
  EXPECT_LT(view.LegendLayout().panel.width(), greek.panel.width());
}

// In a dock too narrow for two columns of Greek samples the legend stacks them in one column
// instead of cutting them off, and stays inside the viewport.
TEST(NumberFormat, GraphLegendStacksInANarrowDock) {
  const RestoreLanguage restore;
  GraphView view;
  ApplyDarkTheme(&view);
  view.SetGraph(SmallGraph());
  view.resize(520, 420);
  view.show();
  UseLanguage(QStringLiteral("el"));
  test::Pump(50);
  GraphLegendLayout wide = view.LegendLayout();
  ASSERT_EQ(wide.texts.size(), 8u);
  EXPECT_EQ(wide.texts[2].rect.top(), wide.texts[3].rect.top());  // side by side
  const int two_column_width = wide.panel.width();
  view.resize(two_column_width, 420);  // the viewport is narrower than the widget (frame)
  test::Pump(50);
  const GraphLegendLayout narrow = view.LegendLayout();
  EXPECT_GT(narrow.texts[3].rect.top(), narrow.texts[2].rect.top());  // stacked
  EXPECT_LE(narrow.panel.right(), view.viewport()->width());
  EXPECT_GE(narrow.panel.top(), 0);
  ExpectLegendFits(view);
  SaveScreenshot(&view, "number_format_graph_legend_greek_narrow");
  UseLanguage(QStringLiteral("en"));
}

// The running editor: switching to Greek re-renders the viewport HUD, the transport counter, the
// timeline's playhead label and the spectrum title with a decimal comma, and English brings the
// dot back.
TEST(NumberFormat, LiveLanguageSwitchReformatsTheViews) {
  const RestoreLanguage restore;
  QSettings().remove(QLatin1String(kLanguageSettingKey));
  UseLanguage(QStringLiteral("en"));
  MainWindow window(test::QuietWindowOptions());
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(window.OpenInitial(QString()));
  ASSERT_TRUE(test::WaitForDance(window));
  window.document()->SetCurrentFrame(383);
  test::Pump(200);
  auto* viewport = window.findChild<Viewport*>();
  auto* transport = window.findChild<TransportBar*>();
  auto* timeline = window.findChild<TimelineView*>();
  auto* spectrum = window.findChild<SpectrumPlot*>();
  ASSERT_NE(viewport, nullptr);
  ASSERT_NE(transport, nullptr);
  ASSERT_NE(timeline, nullptr);
  ASSERT_NE(spectrum, nullptr);
  const double fps = window.document()->frame_rate_hz();
  const auto seconds = [&](double value, const QLocale& locale) {
    return FormatFixed(value, 2, locale);
  };
  const auto check = [&](const QLocale& locale) {
    const QString now = seconds(383 / fps, locale);
    ASSERT_GE(viewport->HudLines().size(), 4);
    EXPECT_TRUE(viewport->HudLines()[3].startsWith(now + QStringLiteral(" s")))
        << viewport->HudLines()[3].toStdString();
    EXPECT_TRUE(transport->counter_text().contains(
        now + QStringLiteral(" / ") + seconds(window.document()->frame_count() / fps, locale)))
        << transport->counter_text().toStdString();
    const int half_speed = transport->speed_box()->findData(0.5);
    ASSERT_GE(half_speed, 0);
    EXPECT_EQ(transport->speed_box()->itemText(half_speed),
              FormatSignificant(0.5, 3, locale) + QStringLiteral("×"));
    EXPECT_TRUE(timeline->PlayheadText().endsWith(now + QStringLiteral(" s")))
        << timeline->PlayheadText().toStdString();
    const SpectrumData& s = spectrum->spectrum();
    EXPECT_TRUE(spectrum->chart_view()->chart()->title().contains(
        seconds(s.ChosenPeriodSeconds(), locale) + QStringLiteral(" s")))
        << spectrum->chart_view()->chart()->title().toStdString();
    EXPECT_EQ(spectrum->chart_view()->chart()->locale().decimalPoint(), locale.decimalPoint());
    // The axes still have their numeric labels (a localized chart drops those whose format it
    // cannot read).
    int numeric_labels = 0;
    for (QGraphicsItem* item : spectrum->chart_view()->scene()->items()) {
      if (auto* text = dynamic_cast<QGraphicsTextItem*>(item);
          text != nullptr && text->isVisible()) {
        bool ok = false;
        locale.toDouble(text->toPlainText(), &ok);
        numeric_labels += ok ? 1 : 0;
      }
    }
    EXPECT_GE(numeric_labels, 6);
  };
  check(kEnglish);

  QAction* greek = window.findChild<QAction*>(QStringLiteral("language_el"));
  ASSERT_NE(greek, nullptr);
  greek->trigger();
  test::Pump(300);
  ASSERT_EQ(QLocale().decimalPoint(), QStringLiteral(","));
  check(kGreek);
  EXPECT_TRUE(spectrum->chart_view()->chart()->title().contains(QStringLiteral("περίοδος")));
  test::SaveScreenshot(window.GrabImage(), QStringLiteral("number_format_greek_switched"));

  QAction* english = window.findChild<QAction*>(QStringLiteral("language_en"));
  ASSERT_NE(english, nullptr);
  english->trigger();
  QLocale::setDefault(kEnglish);  // "en" takes the system locale; make it English here too
  for (QWidget* top : QApplication::topLevelWidgets()) {
    if (!top->testAttribute(Qt::WA_SetLocale)) top->unsetLocale();
  }
  test::Pump(300);
  check(kEnglish);
  QSettings().remove(QLatin1String(kLanguageSettingKey));
}

}  // namespace
}  // namespace choros::ui
