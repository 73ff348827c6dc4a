#include "ui/views/inspector.h"
#include "core/project/staged_pipeline.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QToolButton>
#include <QTranslator>
#include <QUndoStack>
#include <QWheelEvent>
#include <cmath>
#include <string>

#include "tests/ui/views_test_util.h"
#include "ui/controllers/analysis_binding.h"
#include "ui/document/document.h"

namespace choros::ui {
namespace {

QString Tr(std::string_view text) {
  return QCoreApplication::translate("SettingTable", std::string(text).c_str());
}

// The settings with a music file, so that the music entries are editable.
PipelineSettings WithMusic() {
  PipelineSettings settings;
  settings.music.emplace();
  settings.music->path = "/music/syrtos.wav";
  return settings;
}

// Changes the widget of one entry the way a user would: toggles a check box, picks the next item,
// steps a spin box (down when it is at its maximum).
void EditWidget(QWidget* field) {
  if (auto* check = qobject_cast<QCheckBox*>(field)) {
    check->setChecked(!check->isChecked());
  } else if (auto* combo = qobject_cast<QComboBox*>(field)) {
    combo->setCurrentIndex((combo->currentIndex() + 1) % combo->count());
  } else if (auto* spin = qobject_cast<QSpinBox*>(field)) {
    spin->stepBy(spin->value() < spin->maximum() ? 1 : -1);
  } else if (auto* dspin = qobject_cast<QDoubleSpinBox*>(field)) {
    dspin->stepBy(dspin->value() < dspin->maximum() ? 1 : -1);
  }
}

class InspectorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ApplyDarkTheme(&inspector_);
    inspector_.resize(330, 980);
    inspector_.SetFrameRate(30.0);
    inspector_.SetPatternCount(9);
    inspector_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&inspector_));
  }
  template <typename W>
  W* Find(const char* name) {
    W* widget = inspector_.findChild<W*>(name);
    EXPECT_NE(widget, nullptr) << name;
    return widget;
  }
  // The last settingsChanged of the spy.
  static PipelineSettings Last(const QSignalSpy& spy) {
    return spy.last().at(0).value<PipelineSettings>();
  }
  static SettingGroup LastGroup(const QSignalSpy& spy) {
    return spy.last().at(1).value<SettingGroup>();
  }
  Inspector inspector_;
};

// Every table entry with a label has a widget in its group, labelled from the table, showing the
// default, offering only valid values and explaining itself in its tooltip.
TEST_F(InspectorTest, EveryLabelledTableEntryHasAWidgetThatAgreesWithTheTable) {
  inspector_.SetSettings(WithMusic());
  int shown = 0;
  for (const SettingSpec& spec : PipelineSettingTable()) {
    const std::string key(spec.key);
    QWidget* field = inspector_.Field(spec);
    if (!spec.in_inspector()) {
      EXPECT_EQ(field, nullptr) << key << " has no label but a widget";
      continue;
    }
    ++shown;
    ASSERT_NE(field, nullptr) << key << " has a label but no widget";
    EXPECT_EQ(field->objectName().toStdString(), key);
    ASSERT_NE(inspector_.FieldLabel(spec), nullptr) << key;
    EXPECT_EQ(inspector_.FieldLabel(spec)->text(), Tr(spec.label)) << key;
    EXPECT_TRUE(inspector_.Group(spec.group)->isAncestorOf(field)) << key << " outside its group";
    EXPECT_TRUE(field->isEnabled()) << key;
    // The tooltip: the help, the unit, the default.
    const QString tip = field->toolTip();
    EXPECT_TRUE(tip.contains(Tr(spec.help))) << key << ": " << tip.toStdString();
    if (!spec.unit.empty()) {
      EXPECT_TRUE(tip.contains(Tr(spec.unit))) << key << ": " << tip.toStdString();
    }
    EXPECT_TRUE(tip.contains(QStringLiteral("Default: "))) << key << ": " << tip.toStdString();
    // The default, as the widget shows it.
    const SettingValue fallback = DefaultSettingValue(spec);
    EXPECT_TRUE(inspector_.FieldValue(spec) == fallback) << key;
    const bool auto_shown = std::holds_alternative<std::monostate>(fallback) ||
                            (spec.special_min && SettingValueNumber(fallback) == spec.min);
    if (auto* check = qobject_cast<QCheckBox*>(field)) {
      EXPECT_EQ(check->text(), Tr(spec.check_text)) << key;
      EXPECT_EQ(check->isChecked(), std::get<bool>(fallback)) << key;
    } else if (auto* combo = qobject_cast<QComboBox*>(field)) {
      if (spec.ui_pattern_id) {
        EXPECT_EQ(combo->count(), 1 + 9) << key;
        EXPECT_EQ(combo->itemText(0), Tr(spec.auto_text)) << key;
      } else {
        ASSERT_EQ(combo->count(), static_cast<int>(spec.choices.size())) << key;
        for (int i = 0; i < combo->count(); ++i) {
          EXPECT_EQ(combo->itemText(i), Tr(spec.choices[static_cast<size_t>(i)].label)) << key;
        }
        // Every item is a valid value.
        for (int i = 0; i < combo->count(); ++i) {
          combo->setCurrentIndex(i);
          EXPECT_EQ(CheckSettingValue(spec, inspector_.FieldValue(spec)), "")
              << key << " item " << i;
        }
      }
      if (auto_shown) {
        EXPECT_EQ(combo->currentText(), Tr(spec.auto_text)) << key;
      }
    } else {
      auto* spin = qobject_cast<QAbstractSpinBox*>(field);
      ASSERT_NE(spin, nullptr) << key << ": not a check box, list or spin box";
      EXPECT_TRUE(tip.contains(QStringLiteral("Range: "))) << key << ": " << tip.toStdString();
      if (auto_shown) {
        EXPECT_EQ(spin->text(), Tr(spec.auto_text)) << key;
      } else {
        const double tick = std::pow(10.0, -spec.ui_decimals) / spec.ui_scale;
        EXPECT_NEAR(SettingValueNumber(inspector_.FieldValue(spec)), SettingValueNumber(fallback),
                    tick / 2)
            << key;
      }
      double minimum = 0.0, maximum = 0.0, step = 0.0, tick = 1.0;
      const auto set = [&](double value) {
        if (auto* s = qobject_cast<QSpinBox*>(field)) {
          s->setValue(static_cast<int>(value));
        } else {
          qobject_cast<QDoubleSpinBox*>(field)->setValue(value);
        }
      };
      if (auto* s = qobject_cast<QSpinBox*>(field)) {
        minimum = s->minimum(), maximum = s->maximum(), step = s->singleStep();
      } else {
        auto* d = qobject_cast<QDoubleSpinBox*>(field);
        minimum = d->minimum(), maximum = d->maximum(), step = d->singleStep();
        tick = std::pow(10.0, -d->decimals());
        EXPECT_EQ(d->decimals(), spec.ui_decimals) << key;
      }
      EXPECT_DOUBLE_EQ(step, std::max(spec.ui_step, tick)) << key;
      // The largest value offered: valid, and the table's bound where the table has one.
      EXPECT_LE(maximum / spec.ui_scale, spec.ui_max) << key;
      if (std::isfinite(spec.max) && !std::isfinite(spec.ui_max)) {
        EXPECT_NEAR(maximum / spec.ui_scale, spec.max, tick / spec.ui_scale * 1.01) << key;
      }
      set(maximum);
      EXPECT_EQ(CheckSettingValue(spec, inspector_.FieldValue(spec)), "") << key << " at maximum";
      // The smallest: the auto state of an optional (then one tick up is valid), else valid, and
      // a tick below it would not be.
      set(minimum);
      if (spec.optional()) {
        EXPECT_TRUE(std::holds_alternative<std::monostate>(inspector_.FieldValue(spec))) << key;
        EXPECT_EQ(spin->text(), Tr(spec.auto_text)) << key;
        set(minimum + std::max(step, tick));
        EXPECT_EQ(CheckSettingValue(spec, inspector_.FieldValue(spec)), "") << key;
      } else {
        const SettingValue lowest = inspector_.FieldValue(spec);
        EXPECT_EQ(CheckSettingValue(spec, lowest), "") << key << " at minimum";
        // The value is what the widget shows (not raised to a valid one behind its back).
        EXPECT_NEAR(SettingValueNumber(lowest) * spec.ui_scale, minimum, tick / 2) << key;
        if (std::isfinite(spec.min) && spec.type() == SettingType::kDouble) {
          const double below = SettingValueNumber(lowest) - tick / spec.ui_scale;
          EXPECT_NE(CheckSettingValue(spec, SettingValue(below)), "") << key;
        }
      }
      inspector_.SetSettings(WithMusic());
    }
  }
  EXPECT_GE(shown, 30);
  SaveScreenshot(&inspector_, "inspector");
}

// Through the widgets into the document: each edit changes exactly its key, re-runs from its
// group and is one undo step.
TEST(InspectorDocument, EachWidgetChangesExactlyItsKeyInOneUndoStep) {
  Document document;
  Inspector inspector;
  AnalysisBinding binding(&document, nullptr, nullptr, nullptr, &inspector);
  // The editor keeps the inspector in step with the document (EditController::RefreshInspector).
  QObject::connect(&document, &Document::settingsChanged, &inspector, [&] {
    if (!(document.settings() == inspector.settings())) inspector.SetSettings(document.settings());
  });
  document.SetSettings(WithMusic(), PipelineStage::kSynthesis);
  ASSERT_TRUE(inspector.settings() == document.settings());
  inspector.SetPatternCount(9);  // as if segmented (the binding set the document's 0)
  QUndoStack* stack = document.undo_stack();
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (!spec.in_inspector()) continue;
    const std::string key(spec.key);
    const PipelineSettings before = document.settings();
    const int steps = stack->index();
    EditWidget(inspector.Field(spec));
    const PipelineSettings after = document.settings();
    EXPECT_EQ(stack->index(), steps + 1) << key << ": not one undo step";
    EXPECT_FALSE(spec.Get(before) == spec.Get(after)) << key << " did not change";
    for (const SettingSpec& other : PipelineSettingTable()) {
      if (&other == &spec) continue;
      EXPECT_TRUE(other.Get(before) == other.Get(after))
          << "editing " << key << " changed " << other.key;
    }
    ASSERT_TRUE(after.music.has_value()) << key;
    EXPECT_EQ(after.music->path, before.music->path) << key;
    EXPECT_EQ(FirstChangedGroup(before, after), spec.group) << key;
    EXPECT_TRUE(ValidateSettings(after).ok()) << key;
    stack->undo();
    EXPECT_TRUE(document.settings() == before) << key << ": undo did not restore it";
    EXPECT_TRUE(inspector.FieldValue(spec) == spec.Get(before)) << key << ": widget not restored";
  }
}

// The texts come from the table through the translator, again on every language change.
TEST(InspectorLanguage, RetranslatesEveryTableTextOnLanguageChange) {
  class Marking : public QTranslator {
   public:
    QString translate(const char* context, const char* source, const char*, int) const override {
      if (QByteArray(context) != "SettingTable" || *source == '\0') return {};
      return QStringLiteral("[%1]").arg(QString::fromUtf8(source));
    }
    bool isEmpty() const override { return false; }
  };
  Inspector inspector;
  const SettingSpec* tolerance = FindSetting("segmentation.tolerance");
  ASSERT_NE(tolerance, nullptr);
  Marking marking;
  QCoreApplication::installTranslator(&marking);
  // The application's LanguageChange, then the one it posts to each top-level widget.
  for (int i = 0; i < 3; ++i) QCoreApplication::processEvents();
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (!spec.in_inspector()) continue;
    EXPECT_EQ(inspector.FieldLabel(spec)->text(), QStringLiteral("[%1]").arg(spec.label.data()))
        << spec.key;
    EXPECT_TRUE(inspector.Field(spec)->toolTip().startsWith(QStringLiteral("[")));
    if (auto* combo = qobject_cast<QComboBox*>(inspector.Field(spec))) {
      EXPECT_TRUE(combo->itemText(0).startsWith(QStringLiteral("["))) << spec.key;
    }
  }
  EXPECT_TRUE(qobject_cast<QAbstractSpinBox*>(inspector.Field(*tolerance))
                  ->text()
                  .endsWith(QStringLiteral("[%]")));
  QCoreApplication::removeTranslator(&marking);
  for (int i = 0; i < 3; ++i) QCoreApplication::processEvents();
  EXPECT_EQ(inspector.FieldLabel(*tolerance)->text(), QStringLiteral("Tolerance"));
}

TEST_F(InspectorTest, EachEditEmitsTheNewValueAndItsGroup) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  Find<QSpinBox>("synthesis.graph.max_degree")->setValue(6);
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(Last(changed).synthesis.graph.max_degree, 6);
  EXPECT_EQ(LastGroup(changed), SettingGroup::kGraph);

  Find<QDoubleSpinBox>("segmentation.tolerance")->setValue(30);
  ASSERT_EQ(changed.count(), 2);
  EXPECT_DOUBLE_EQ(Last(changed).segmentation.tolerance, 0.3);
  EXPECT_EQ(LastGroup(changed), SettingGroup::kSegmentation);

  Find<QComboBox>("synthesis.walk.tie_break")->setCurrentIndex(1);
  EXPECT_EQ(Last(changed).synthesis.walk.tie_break, TieBreak::kSeededRandom);
  Find<QComboBox>("synthesis.walk.start_pattern")->setCurrentIndex(4);
  EXPECT_EQ(Last(changed).synthesis.walk.start_pattern, 3);
  EXPECT_EQ(LastGroup(changed), SettingGroup::kWalk);

  Find<QDoubleSpinBox>("segmentation.step_weight")->setValue(0.15);
  EXPECT_DOUBLE_EQ(Last(changed).segmentation.step_weight, 0.15);
  Find<QComboBox>("synthesis.stitching.transition")->setCurrentIndex(2);
  EXPECT_EQ(Last(changed).synthesis.stitch.transition, SeamTransition::kEulerLowPass);
  EXPECT_EQ(LastGroup(changed), SettingGroup::kStitching);
  EXPECT_TRUE(inspector_.settings() == Last(changed));
  EXPECT_TRUE(ValidateSettings(inspector_.settings()).ok());
}

TEST_F(InspectorTest, TypingAValueEmitsOnceOnEnter) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  QSpinBox* seed = Find<QSpinBox>("synthesis.walk.seed");
  seed->setFocus();
  seed->selectAll();
  QTest::keyClicks(seed, "1234");
  EXPECT_EQ(changed.count(), 0);  // no re-run per keystroke
  QTest::keyClick(seed, Qt::Key_Return);
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(Last(changed).synthesis.walk.seed, 1234u);
}

TEST_F(InspectorTest, PeriodCountAndPeriodLengthExcludeEachOther) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  Find<QDoubleSpinBox>("segmentation.period_s")->setValue(2.5);
  EXPECT_EQ(Last(changed).segmentation.period_s, 2.5);
  Find<QSpinBox>("segmentation.periods")->setValue(12);
  EXPECT_EQ(Last(changed).segmentation.periods, 12);
  EXPECT_FALSE(Last(changed).segmentation.period_s.has_value());
  EXPECT_EQ(Find<QDoubleSpinBox>("segmentation.period_s")->text(), "Auto");
  // p = 1 is not offered: one period cannot be segmented; one step up from Auto is 2.
  inspector_.SetSettings(PipelineSettings());
  Find<QSpinBox>("segmentation.periods")->stepUp();
  EXPECT_EQ(Last(changed).segmentation.periods, 2);
  Find<QSpinBox>("segmentation.periods")->stepDown();
  EXPECT_FALSE(Last(changed).segmentation.periods.has_value());
}

TEST_F(InspectorTest, TheFftBandStaysNonEmptyWhicheverEndMoves) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  Find<QDoubleSpinBox>("segmentation.min_period_s")->setValue(20.0);
  EXPECT_DOUBLE_EQ(Last(changed).segmentation.period.min_period_s, 20.0);
  EXPECT_GT(Last(changed).segmentation.period.max_period_s, 20.0);
  Find<QDoubleSpinBox>("segmentation.max_period_s")->setValue(5.0);
  EXPECT_DOUBLE_EQ(Last(changed).segmentation.period.max_period_s, 5.0);
  EXPECT_LT(Last(changed).segmentation.period.min_period_s, 5.0);
  EXPECT_TRUE(ValidateSettings(Last(changed)).ok());
  // k_min <= D likewise.
  Find<QSpinBox>("synthesis.graph.max_degree")->setValue(3);
  Find<QSpinBox>("synthesis.graph.min_out_degree")->setValue(5);
  EXPECT_EQ(Last(changed).synthesis.graph.min_out_degree, 5);
  EXPECT_EQ(Last(changed).synthesis.graph.max_degree, 5);
  EXPECT_TRUE(ValidateSettings(Last(changed)).ok());
}

TEST_F(InspectorTest, OutputLengthConvertsBetweenFramesAndSeconds) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  Find<QSpinBox>("synthesis.output_frames")->setValue(900);
  ASSERT_GE(changed.count(), 1);
  EXPECT_EQ(Last(changed).synthesis.output_frames, 900);
  EXPECT_EQ(LastGroup(changed), SettingGroup::kOutput);
  EXPECT_DOUBLE_EQ(Find<QDoubleSpinBox>("synthesis.output_frames.seconds")->value(), 30.0);
  Find<QDoubleSpinBox>("synthesis.output_frames.seconds")->setValue(10.0);
  EXPECT_EQ(Find<QSpinBox>("synthesis.output_frames")->value(), 300);
  EXPECT_EQ(Last(changed).synthesis.output_frames, 300);
}

TEST_F(InspectorTest, ResetRestoresOneGroupOnly) {
  PipelineSettings edited;
  edited.synthesis.graph.max_degree = 4;
  edited.synthesis.stitch.joint_cutoff_hz = 2.0;
  inspector_.SetSettings(edited);
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  EXPECT_EQ(changed.count(), 0);  // SetSettings is not an edit
  EXPECT_EQ(Find<QSpinBox>("synthesis.graph.max_degree")->value(), 4);
  auto* reset = inspector_.Group(SettingGroup::kGraph)->findChild<QToolButton*>();
  ASSERT_NE(reset, nullptr);
  reset->click();
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(LastGroup(changed), SettingGroup::kGraph);
  EXPECT_EQ(Last(changed).synthesis.graph.max_degree,
            PipelineSettings().synthesis.graph.max_degree);
  EXPECT_DOUBLE_EQ(Last(changed).synthesis.stitch.joint_cutoff_hz, 2.0);
  reset->click();  // already at defaults: nothing to re-run
  EXPECT_EQ(changed.count(), 1);
}

// Projects store the root's orientation and translation cutoffs apart; the inspector shows and
// edits each (it used to write one value into both).
TEST_F(InspectorTest, KeepsTheTwoRootCutoffsApart) {
  PipelineSettings p;
  p.synthesis.stitch.root_orientation_cutoff_hz = 2.5;
  p.synthesis.stitch.root_translation_cutoff_hz = 1.75;
  inspector_.SetSettings(p);
  auto* orientation = Find<QDoubleSpinBox>("synthesis.stitching.root_orientation_cutoff_hz");
  auto* translation = Find<QDoubleSpinBox>("synthesis.stitching.root_translation_cutoff_hz");
  EXPECT_DOUBLE_EQ(orientation->value(), 2.5);
  EXPECT_DOUBLE_EQ(translation->value(), 1.75);
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  translation->setValue(4.0);
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(LastGroup(changed), SettingGroup::kStitching);
  EXPECT_DOUBLE_EQ(Last(changed).synthesis.stitch.root_orientation_cutoff_hz, 2.5);
  EXPECT_DOUBLE_EQ(Last(changed).synthesis.stitch.root_translation_cutoff_hz, 4.0);
}

TEST_F(InspectorTest, BeatSyncFieldsNeedMusic) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  QSpinBox* beats = Find<QSpinBox>("music.beats_per_pattern");
  EXPECT_FALSE(beats->isEnabled());
  QLineEdit* music = Find<QLineEdit>("beat_sync.music_path");
  music->setText("/music/syrtos.wav");
  emit music->editingFinished();
  ASSERT_EQ(changed.count(), 1);
  ASSERT_TRUE(Last(changed).music.has_value());
  EXPECT_EQ(Last(changed).music->path, "/music/syrtos.wav");
  EXPECT_EQ(LastGroup(changed), SettingGroup::kBeatSync);
  EXPECT_TRUE(beats->isEnabled());
  beats->setValue(4);
  EXPECT_EQ(Last(changed).music->beats_per_pattern, 4);
  // Without the beat, the beat grid's settings do nothing: disabled.
  Find<QCheckBox>("music.beat_sync")->setChecked(false);
  EXPECT_FALSE(beats->isEnabled());
  EXPECT_TRUE(Find<QDoubleSpinBox>("music.bpm")->isEnabled());
  // A tempo below the tracker's range is raised to its floor; clearing the file removes the music.
  Find<QCheckBox>("music.beat_sync")->setChecked(true);
  Find<QDoubleSpinBox>("music.bpm")->setValue(19.7);
  EXPECT_EQ(Last(changed).music->bpm, 20.0);
  music->clear();
  EXPECT_FALSE(Last(changed).music.has_value());
  EXPECT_FALSE(beats->isEnabled());
}

TEST_F(InspectorTest, WheelOverAnUnfocusedFieldDoesNotEditIt) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  QSpinBox* degree = Find<QSpinBox>("synthesis.graph.max_degree");
  const int before = degree->value();
  const QPointF center = QPointF(degree->rect().center());
  QWheelEvent wheel(center, degree->mapToGlobal(center), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(degree, &wheel);
  EXPECT_EQ(degree->value(), before);
  EXPECT_EQ(changed.count(), 0);
  inspector_.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&inspector_));
  degree->setFocus();
  ASSERT_TRUE(degree->hasFocus());
  QWheelEvent focused_wheel(center, degree->mapToGlobal(center), QPoint(), QPoint(0, 120),
                            Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(degree, &focused_wheel);
  EXPECT_EQ(degree->value(), before + 1);
  EXPECT_EQ(changed.count(), 1);
}

}  // namespace
}  // namespace choros::ui
