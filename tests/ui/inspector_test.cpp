#include "ui/views/inspector.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QToolButton>
#include <QWheelEvent>

#include "tests/ui/views_test_util.h"
#include "ui/models/core_adapters.h"

namespace choros::ui {
namespace {

class InspectorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ApplyDarkTheme(&inspector_);
    inspector_.resize(330, 980);
    inspector_.setFrameRate(30.0);
    inspector_.setPatternCount(9);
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
  static PipelineParameters Last(const QSignalSpy& spy) {
    return spy.last().at(0).value<PipelineParameters>();
  }
  static ParameterGroup LastGroup(const QSignalSpy& spy) {
    return spy.last().at(1).value<ParameterGroup>();
  }
  Inspector inspector_;
};

TEST_F(InspectorTest, ShowsTheDocumentedDefaults) {
  EXPECT_EQ(inspector_.parameters(), PipelineParameters());
  EXPECT_TRUE(PipelineParameters().Validate().ok());
  EXPECT_EQ(Find<QSpinBox>("segmentation.periods_override")->text(), "Auto");
  EXPECT_EQ(Find<QSpinBox>("segmentation.tolerance")->value(), 20);
  EXPECT_DOUBLE_EQ(Find<QDoubleSpinBox>("segmentation.min_period_s")->value(), 0.8);
  EXPECT_DOUBLE_EQ(Find<QDoubleSpinBox>("segmentation.max_period_s")->value(), 12.0);
  EXPECT_EQ(Find<QDoubleSpinBox>("segmentation.step_weight")->text(), "Off");
  EXPECT_DOUBLE_EQ(Find<QDoubleSpinBox>("segmentation.lead_in_speed")->value(), 0.3);
  EXPECT_TRUE(Find<QDoubleSpinBox>("segmentation.lead_in_speed")->isEnabled())
      << "the lead-in and tail are trimmed with or without free start";
  EXPECT_EQ(Find<QSpinBox>("graph.max_degree")->value(), 10);
  EXPECT_EQ(Find<QSpinBox>("graph.min_out_degree")->value(), 1);
  EXPECT_EQ(Find<QComboBox>("stitching.transition")->currentData().toInt(),
            static_cast<int>(StitchTransition::kInertialize));
  EXPECT_DOUBLE_EQ(Find<QDoubleSpinBox>("stitching.transition_s")->value(), 0.3);
  EXPECT_TRUE(Find<QCheckBox>("stitching.foot_lock")->isChecked());
  EXPECT_FALSE(Find<QCheckBox>("stitching.denoise")->isChecked());
  EXPECT_DOUBLE_EQ(Find<QDoubleSpinBox>("stitching.root_orientation_cutoff_hz")->value(), 3.0);
  EXPECT_DOUBLE_EQ(Find<QDoubleSpinBox>("stitching.root_translation_cutoff_hz")->value(), 3.0);
  EXPECT_DOUBLE_EQ(Find<QDoubleSpinBox>("stitching.joint_cutoff_hz")->value(), 6.0);
  EXPECT_TRUE(
      Find<QDoubleSpinBox>("stitching.joint_cutoff_hz")->toolTip().contains("Default: 6.00 Hz"));
  EXPECT_EQ(Find<QComboBox>("walk.start_pattern")->count(), 1 + 9);
  SaveScreenshot(&inspector_, "inspector");
}

TEST_F(InspectorTest, EachEditEmitsTheNewValueAndItsGroup) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  Find<QSpinBox>("graph.max_degree")->setValue(6);
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(Last(changed).graph.max_degree, 6);
  EXPECT_EQ(LastGroup(changed), ParameterGroup::kGraph);

  Find<QSpinBox>("segmentation.tolerance")->setValue(30);
  ASSERT_EQ(changed.count(), 2);
  EXPECT_DOUBLE_EQ(Last(changed).segmentation.period_tolerance_fraction, 0.3);
  EXPECT_EQ(LastGroup(changed), ParameterGroup::kSegmentation);

  Find<QDoubleSpinBox>("stitching.joint_cutoff_hz")->setValue(4.5);
  EXPECT_DOUBLE_EQ(Last(changed).stitching.joint_cutoff_hz, 4.5);
  EXPECT_EQ(LastGroup(changed), ParameterGroup::kStitching);

  Find<QComboBox>("walk.tie_break")->setCurrentIndex(1);
  EXPECT_EQ(Last(changed).walk.tie_break, WalkTieBreak::kSeededRandom);
  Find<QComboBox>("walk.start_pattern")->setCurrentIndex(4);
  EXPECT_EQ(Last(changed).walk.start_pattern, 3);
  EXPECT_EQ(LastGroup(changed), ParameterGroup::kWalk);

  Find<QCheckBox>("graph.heading_invariant")->setChecked(true);
  EXPECT_TRUE(Last(changed).graph.heading_invariant);
  EXPECT_EQ(changed.count(), 6);

  Find<QDoubleSpinBox>("segmentation.step_weight")->setValue(0.15);
  ASSERT_EQ(changed.count(), 7);
  EXPECT_DOUBLE_EQ(Last(changed).segmentation.step_weight, 0.15);
  EXPECT_EQ(LastGroup(changed), ParameterGroup::kSegmentation);

  Find<QCheckBox>("segmentation.free_start")->setChecked(true);
  ASSERT_EQ(changed.count(), 8);
  EXPECT_TRUE(Last(changed).segmentation.free_start);
  EXPECT_TRUE(Find<QDoubleSpinBox>("segmentation.lead_in_speed")->isEnabled());
  Find<QDoubleSpinBox>("segmentation.lead_in_speed")->setValue(0.5);
  ASSERT_EQ(changed.count(), 9);
  EXPECT_DOUBLE_EQ(Last(changed).segmentation.lead_in_speed, 0.5);
  EXPECT_EQ(LastGroup(changed), ParameterGroup::kSegmentation);
  EXPECT_EQ(inspector_.parameters(), Last(changed));
  EXPECT_TRUE(inspector_.parameters().Validate().ok());

  // The stitching settings reach the core settings through the adapters.
  Find<QComboBox>("stitching.transition")->setCurrentIndex(2);
  EXPECT_EQ(Last(changed).stitching.transition, StitchTransition::kEulerLowPass);
  EXPECT_EQ(LastGroup(changed), ParameterGroup::kStitching);
  Find<QDoubleSpinBox>("stitching.transition_s")->setValue(0.2);
  Find<QCheckBox>("stitching.foot_lock")->setChecked(false);
  Find<QCheckBox>("stitching.denoise")->setChecked(true);
  PipelineSettings core;
  ApplyToSettings(Last(changed), 30.0, core);
  EXPECT_EQ(core.synthesis.stitch.transition, SeamTransition::kEulerLowPass);
  EXPECT_DOUBLE_EQ(core.synthesis.stitch.transition_s, 0.2);
  EXPECT_FALSE(core.synthesis.stitch.foot_lock);
  EXPECT_TRUE(core.synthesis.stitch.denoise);
  EXPECT_EQ(FromSettings(core, 30.0).stitching, Last(changed).stitching);
}

TEST_F(InspectorTest, TypingAValueEmitsOnceOnEnter) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  QSpinBox* seed = Find<QSpinBox>("walk.seed");
  seed->setFocus();
  seed->selectAll();
  QTest::keyClicks(seed, "1234");
  EXPECT_EQ(changed.count(), 0);  // no re-run per keystroke
  QTest::keyClick(seed, Qt::Key_Return);
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(Last(changed).walk.seed, 1234u);
}

TEST_F(InspectorTest, PeriodCountAndPeriodLengthExcludeEachOther) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  Find<QDoubleSpinBox>("segmentation.period_override_s")->setValue(2.5);
  EXPECT_DOUBLE_EQ(Last(changed).segmentation.period_override_s, 2.5);
  Find<QSpinBox>("segmentation.periods_override")->setValue(12);
  EXPECT_EQ(Last(changed).segmentation.periods_override, 12);
  EXPECT_DOUBLE_EQ(Last(changed).segmentation.period_override_s, 0.0);
  EXPECT_EQ(Find<QDoubleSpinBox>("segmentation.period_override_s")->text(), "Auto");
  // p = 1 is skipped: one period cannot be segmented.
  inspector_.setParameters(PipelineParameters());
  Find<QSpinBox>("segmentation.periods_override")->stepUp();
  EXPECT_EQ(Last(changed).segmentation.periods_override, 2);
}

TEST_F(InspectorTest, OutputLengthConvertsBetweenFramesAndSeconds) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  Find<QSpinBox>("output.length_frames")->setValue(900);
  ASSERT_GE(changed.count(), 1);
  EXPECT_DOUBLE_EQ(Last(changed).output.length_s, 30.0);
  EXPECT_EQ(LastGroup(changed), ParameterGroup::kOutput);
  Find<QDoubleSpinBox>("output.length_s")->setValue(10.0);
  EXPECT_EQ(Find<QSpinBox>("output.length_frames")->value(), 300);
}

TEST_F(InspectorTest, ResetRestoresOneGroupOnly) {
  PipelineParameters edited;
  edited.graph.max_degree = 4;
  edited.stitching.joint_cutoff_hz = 2.0;
  inspector_.setParameters(edited);
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  EXPECT_EQ(changed.count(), 0);  // setParameters is not an edit
  EXPECT_EQ(Find<QSpinBox>("graph.max_degree")->value(), 4);
  auto* reset = inspector_.group(ParameterGroup::kGraph)->findChild<QToolButton*>();
  ASSERT_NE(reset, nullptr);
  reset->click();
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(LastGroup(changed), ParameterGroup::kGraph);
  EXPECT_EQ(Last(changed).graph.max_degree, 10);
  EXPECT_DOUBLE_EQ(Last(changed).stitching.joint_cutoff_hz, 2.0);
  reset->click();  // already at defaults: nothing to re-run
  EXPECT_EQ(changed.count(), 1);
}

// Projects store the root's orientation and translation cutoffs apart; the inspector shows and
// edits each (it used to write one value into both).
TEST_F(InspectorTest, KeepsTheTwoRootCutoffsApart) {
  PipelineParameters p;
  p.stitching.root_orientation_cutoff_hz = 2.5;
  p.stitching.root_translation_cutoff_hz = 1.75;
  inspector_.setParameters(p);
  QDoubleSpinBox* orientation = Find<QDoubleSpinBox>("stitching.root_orientation_cutoff_hz");
  QDoubleSpinBox* translation = Find<QDoubleSpinBox>("stitching.root_translation_cutoff_hz");
  EXPECT_DOUBLE_EQ(orientation->value(), 2.5);
  EXPECT_DOUBLE_EQ(translation->value(), 1.75);
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  translation->setValue(4.0);
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(LastGroup(changed), ParameterGroup::kStitching);
  EXPECT_DOUBLE_EQ(Last(changed).stitching.root_orientation_cutoff_hz, 2.5);
  EXPECT_DOUBLE_EQ(Last(changed).stitching.root_translation_cutoff_hz, 4.0);
  PipelineSettings settings;
  ApplyToSettings(Last(changed), 30.0, settings);
  EXPECT_DOUBLE_EQ(settings.synthesis.stitch.root_orientation_cutoff_hz, 2.5);
  EXPECT_DOUBLE_EQ(settings.synthesis.stitch.root_translation_cutoff_hz, 4.0);
  EXPECT_EQ(FromSettings(settings, 30.0).stitching, Last(changed).stitching);
}

TEST_F(InspectorTest, BeatSyncFieldsNeedMusic) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  EXPECT_FALSE(Find<QComboBox>("beat_sync.beats_per_pattern")->isEnabled());
  QLineEdit* music = Find<QLineEdit>("beat_sync.music_path");
  music->setText("/music/syrtos.wav");
  emit music->editingFinished();
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(Last(changed).beat_sync.music_path, "/music/syrtos.wav");
  EXPECT_EQ(LastGroup(changed), ParameterGroup::kBeatSync);
  QComboBox* beats = Find<QComboBox>("beat_sync.beats_per_pattern");
  EXPECT_TRUE(beats->isEnabled());
  beats->setCurrentIndex(beats->findData(4));
  EXPECT_EQ(Last(changed).beat_sync.beats_per_pattern, 4);
}

TEST_F(InspectorTest, WheelOverAnUnfocusedFieldDoesNotEditIt) {
  QSignalSpy changed(&inspector_, &Inspector::settingsChanged);
  QSpinBox* degree = Find<QSpinBox>("graph.max_degree");
  const QPointF center = QPointF(degree->rect().center());
  QWheelEvent wheel(center, degree->mapToGlobal(center), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(degree, &wheel);
  EXPECT_EQ(degree->value(), 10);
  EXPECT_EQ(changed.count(), 0);
  inspector_.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&inspector_));
  degree->setFocus();
  ASSERT_TRUE(degree->hasFocus());
  QWheelEvent focused_wheel(center, degree->mapToGlobal(center), QPoint(), QPoint(0, 120),
                            Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(degree, &focused_wheel);
  EXPECT_EQ(degree->value(), 11);
  EXPECT_EQ(changed.count(), 1);
}

TEST(PipelineParameters, ValidateNamesTheBadField) {
  PipelineParameters p;
  p.graph.min_out_degree = 11;
  ASSERT_FALSE(p.Validate().ok());
  EXPECT_EQ(p.Validate().error().message, "k_min must lie between 1 and the maximum degree D.");
  p = {};
  p.segmentation.min_period_s = 20.0;
  EXPECT_FALSE(p.Validate().ok());
  p = {};
  p.beat_sync.beats_per_pattern = 5;
  EXPECT_FALSE(p.Validate().ok());
  p = {};
  p.stitching.root_translation_cutoff_hz = 0.0;
  EXPECT_FALSE(p.Validate().ok());
}

TEST(PipelineParameters, FirstChangedGroupFollowsPipelineOrder) {
  PipelineParameters a;
  PipelineParameters b;
  EXPECT_FALSE(FirstChangedGroup(a, b).has_value());
  b.stitching.in_place = true;
  EXPECT_EQ(FirstChangedGroup(a, b), ParameterGroup::kStitching);
  b.graph.max_degree = 3;
  EXPECT_EQ(FirstChangedGroup(a, b), ParameterGroup::kGraph);
  EXPECT_EQ(a.output.LengthFrames(30.0), 0);  // auto
  a.output.length_s = 2.0;
  EXPECT_EQ(a.output.LengthFrames(29.97), 60);
}

TEST(PipelineParameters, MapOntoTheCoreSettingsAndBack) {
  const PipelineSettings core_defaults;
  EXPECT_EQ(FromSettings(core_defaults, 30.0), PipelineParameters())
      << "UI defaults drifted from the core settings' defaults";
  PipelineParameters p;
  p.segmentation.periods_override = 12;
  p.segmentation.distance = SegmentDistance::kLagMse;
  p.segmentation.step_weight = 0.4;
  p.segmentation.lead_in_speed = 0.45;
  p.graph.max_degree = 6;
  p.walk.start_pattern = 3;
  p.walk.tie_break = WalkTieBreak::kSeededRandom;
  p.stitching.root_orientation_cutoff_hz = 2.5;
  p.stitching.root_translation_cutoff_hz = 2.0;
  p.stitching.in_place = true;
  p.output.length_s = 20.0;
  PipelineSettings settings;
  ApplyToSettings(p, 30.0, settings);
  EXPECT_EQ(settings.segmentation.periods, 12);
  EXPECT_FALSE(settings.segmentation.period_s.has_value());
  EXPECT_EQ(settings.segmentation.distance, choros::SegmentDistance::kLag);
  EXPECT_DOUBLE_EQ(settings.segmentation.step_weight, 0.4);
  EXPECT_DOUBLE_EQ(settings.segmentation.lead_in_speed, 0.45);
  EXPECT_EQ(settings.synthesis.output_frames, 600);
  EXPECT_EQ(settings.synthesis.graph.max_degree, 6);
  EXPECT_EQ(settings.synthesis.walk.start_pattern, 3);
  // The two root cutoffs stay apart (one field used to overwrite both).
  EXPECT_DOUBLE_EQ(settings.synthesis.stitch.root_orientation_cutoff_hz, 2.5);
  EXPECT_DOUBLE_EQ(settings.synthesis.stitch.root_translation_cutoff_hz, 2.0);
  EXPECT_TRUE(settings.synthesis.assembly.in_place);
  EXPECT_TRUE(settings.synthesis.Validate().ok());
  EXPECT_EQ(FromSettings(settings, 30.0), p);
  EXPECT_EQ(StageOf(ParameterGroup::kSegmentation), PipelineStage::kSegmentation);
  EXPECT_EQ(StageOf(ParameterGroup::kStitching), PipelineStage::kSynthesis);
}

}  // namespace
}  // namespace choros::ui
