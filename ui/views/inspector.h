// Inspector: every pipeline parameter in group boxes (segmentation, motion graph, walk,
// stitching, output, beat sync) with units, defaults in the tooltips and a reset-to-defaults
// button per group. Edits take effect at once: each one emits settingsChanged with the whole
// parameter struct and the group that changed, so the document re-runs only the stages affected.
// setParameters() (undo, project load) updates the widgets without emitting.
//
// Widgets carry object names "<group>.<field>" (e.g. "graph.max_degree") for tests and styling;
// the group boxes are named "<group>" ("graph"), whatever the language.
#pragma once

#include <QScrollArea>
#include <vector>

#include "ui/models/pipeline_parameters.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QSpinBox;
class QVBoxLayout;

namespace choros::ui {

class Inspector : public QScrollArea {
  Q_OBJECT

 public:
  explicit Inspector(QWidget* parent = nullptr);

  void setParameters(const PipelineParameters& parameters);
  [[nodiscard]] const PipelineParameters& parameters() const { return parameters_; }
  // Frame rate of the takes: converts the output length between seconds and frames and bounds the
  // cutoffs by the Nyquist frequency.
  void setFrameRate(double frame_rate_hz);
  // Pattern ids the walk may start at (the start-pattern picker).
  void setPatternCount(int pattern_count);
  void setBeatSyncAvailable(bool available);
  // The beat sync group's read-out of the music's tempo ("" = no music).
  void setTempoInfo(const QString& text);
  [[nodiscard]] QGroupBox* group(ParameterGroup group) const;

  [[nodiscard]] QSize sizeHint() const override { return {300, 720}; }

 public slots:
  void resetGroup(choros::ui::ParameterGroup group);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void changeEvent(QEvent* event) override;

 signals:
  void settingsChanged(const choros::ui::PipelineParameters& parameters,
                       choros::ui::ParameterGroup changed_group);
  // After a language switch rewrote the texts: texts set from outside (the tempo read-out) are
  // to be built again in the new language and locale.
  void languageChanged();

 private:
  static QString resetToolTip(const QString& title);
  QGroupBox* addGroup(ParameterGroup group, const QString& title, const QString& tooltip);
  // Gives every form label the width of the longest one (measured anew after a language switch).
  static void alignLabels(QWidget* content);
  // Sets the minimum width to what the labels and fields need.
  void fitWidth();
  void buildSegmentation();
  void buildGraph();
  void buildWalk();
  void buildStitching();
  void buildOutput();
  void buildBeatSync();
  void writeWidgets();
  [[nodiscard]] PipelineParameters readWidgets() const;
  void onEdited();
  void browseMusic();

  PipelineParameters parameters_;
  double frame_rate_hz_ = 30.0;
  bool writing_ = false;  // widgets being set from parameters_: edits are not user edits
  QVBoxLayout* layout_ = nullptr;
  std::vector<QGroupBox*> groups_;  // indexed by ParameterGroup

  QSpinBox* periods_override_ = nullptr;
  QDoubleSpinBox* period_override_s_ = nullptr;
  QSpinBox* tolerance_percent_ = nullptr;
  QComboBox* distance_ = nullptr;
  QCheckBox* free_start_ = nullptr;
  QDoubleSpinBox* lead_in_speed_ = nullptr;
  QDoubleSpinBox* min_period_s_ = nullptr;
  QDoubleSpinBox* step_weight_ = nullptr;
  QDoubleSpinBox* max_period_s_ = nullptr;

  QSpinBox* max_degree_ = nullptr;
  QSpinBox* min_out_degree_ = nullptr;
  QCheckBox* heading_invariant_ = nullptr;

  QSpinBox* seed_ = nullptr;
  QComboBox* start_pattern_ = nullptr;
  QComboBox* tie_break_ = nullptr;
  QCheckBox* loop_ = nullptr;
  QComboBox* root_motion_ = nullptr;

  QComboBox* transition_ = nullptr;
  QDoubleSpinBox* transition_s_ = nullptr;
  QCheckBox* foot_lock_ = nullptr;
  QCheckBox* denoise_ = nullptr;
  QDoubleSpinBox* root_orientation_cutoff_hz_ = nullptr;
  QDoubleSpinBox* root_translation_cutoff_hz_ = nullptr;
  QDoubleSpinBox* joint_cutoff_hz_ = nullptr;
  QCheckBox* in_place_ = nullptr;

  QDoubleSpinBox* length_s_ = nullptr;
  QSpinBox* length_frames_ = nullptr;

  QLineEdit* music_path_ = nullptr;
  QCheckBox* sync_enabled_ = nullptr;
  QLabel* tempo_info_ = nullptr;
  QDoubleSpinBox* bpm_override_ = nullptr;
  QComboBox* tempo_factor_ = nullptr;
  QComboBox* mode_ = nullptr;
  QComboBox* beats_per_pattern_ = nullptr;
  QDoubleSpinBox* downbeat_s_ = nullptr;
};

}  // namespace choros::ui
