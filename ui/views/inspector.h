// Inspector: the pipeline settings, generated from the settings table (core/project/settings.h).
// One group box per SettingGroup in pipeline order, one row per table entry with a label, in table
// order: a check box (bools), a combo box (choices, pattern ids) or a spin box whose range, step,
// decimals, unit and "auto" text come from the entry; the tooltip is the entry's help with its
// range and default. A reset button per group puts the group back to its defaults. The editor-only
// rows (the music file and the tempo read-out, the output length in seconds) are not settings.
//
// Edits take effect at once: each one emits settingsChanged with the whole PipelineSettings and the
// first group that changed, so the document re-runs only the stages affected. SetSettings() (undo,
// project load) updates the widgets without emitting.
//
// A setting's widget is named by its key ("synthesis.graph.max_degree"), a group box by
// SettingGroupName ("graph"), whatever the language. On QEvent::LanguageChange every text is built
// again from the table through QCoreApplication::translate("SettingTable", ...).
#pragma once

#include <QScrollArea>
#include <string_view>
#include <vector>

#include "core/project/settings.h"

class QFormLayout;
class QGroupBox;
class QLabel;
class QLineEdit;
class QToolButton;
class QVBoxLayout;

namespace choros::ui {

class Inspector : public QScrollArea {
  Q_OBJECT

 public:
  explicit Inspector(QWidget* parent = nullptr);

  void SetSettings(const PipelineSettings& settings);
  [[nodiscard]] const PipelineSettings& settings() const { return settings_; }
  // Frame rate of the takes: converts the output length between seconds and frames and bounds the
  // frequencies (unit Hz) by the Nyquist frequency.
  void SetFrameRate(double frame_rate_hz);
  // Pattern ids the walk may start at (the lists of ui_pattern_id settings).
  void SetPatternCount(int pattern_count);
  void SetBeatSyncAvailable(bool available);
  // The beat sync group's read-out of the music's tempo ("" = no music).
  void SetTempoInfo(const QString& text);
  [[nodiscard]] QGroupBox* Group(SettingGroup group) const;
  // The widget of a table entry and its row label; nullptr when the entry is not shown.
  [[nodiscard]] QWidget* Field(const SettingSpec& spec) const;
  [[nodiscard]] QLabel* FieldLabel(const SettingSpec& spec) const;
  // The value a field's widget shows, as the table's type (monostate: its auto state).
  [[nodiscard]] SettingValue FieldValue(const SettingSpec& spec) const;

  [[nodiscard]] QSize sizeHint() const override { return {300, 720}; }

 public slots:
  void resetGroup(choros::SettingGroup group);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void changeEvent(QEvent* event) override;

 signals:
  void settingsChanged(const choros::PipelineSettings& settings,
                       choros::SettingGroup changed_group);
  // After a language switch rewrote the texts: texts set from outside (the tempo read-out) are
  // to be built again in the new language and locale.
  void languageChanged();

 private:
  // One table entry's row.
  struct Row {
    const SettingSpec* spec = nullptr;
    QWidget* field = nullptr;
    QLabel* label = nullptr;
    QWidget* seconds = nullptr;  // ui_seconds_label: the companion spin box in seconds
    QLabel* seconds_label = nullptr;
  };
  struct GroupBox {
    QGroupBox* box = nullptr;
    QToolButton* reset = nullptr;
  };

  void AddGroup(SettingGroup group);
  void AddRow(const SettingSpec& spec, QFormLayout* form);
  void AddMusicRows(QFormLayout* form);
  [[nodiscard]] const Row* RowOf(std::string_view key) const;
  // Every text from the table and this class, in the current language.
  void Retranslate();
  // The spin box's range and step from the entry (and the frame rate).
  void ApplyRange(const Row& row);
  void FillChoices(const Row& row);
  // Gives every form label the width of the longest one (measured anew after a language switch).
  static void AlignLabels(QWidget* content);
  // Sets the minimum width to what the labels and fields need.
  void FitWidth();
  void WriteWidgets();
  void WriteField(const Row& row);
  void OnEdited(const Row& row);
  void OnSecondsEdited(const Row& row);
  void OnMusicPathEdited();
  // `next` with the table's rules between entries applied after `edited` changed: the settings it
  // excludes go back to their defaults, a crossed ui_below bound moves the other setting.
  void ApplyRules(const SettingSpec& edited, PipelineSettings& next) const;
  void Commit(const PipelineSettings& next);
  void BrowseMusic();
  [[nodiscard]] bool HasMusic() const;

  PipelineSettings settings_;
  double frame_rate_hz_ = 30.0;
  int pattern_count_ = 0;
  bool writing_ = false;  // widgets being set from settings_: edits are not user edits
  QVBoxLayout* layout_ = nullptr;
  std::vector<GroupBox> groups_;  // indexed by SettingGroup
  std::vector<Row> rows_;         // table order
  QLineEdit* music_path_ = nullptr;
  QToolButton* browse_ = nullptr;
  QLabel* music_label_ = nullptr;
  QLabel* tempo_info_ = nullptr;
  QLabel* tempo_label_ = nullptr;
  QString tempo_text_;  // set from outside; "" = no music
};

}  // namespace choros::ui
