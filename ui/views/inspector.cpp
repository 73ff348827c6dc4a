#include "ui/views/inspector.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QScrollBar>
#include <QSpinBox>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <climits>
#include <cmath>

namespace choros::ui {
namespace {

// A text of the settings table in the current language.
QString TableText(std::string_view text) {
  if (text.empty()) return {};
  const QByteArray source(text.data(), static_cast<qsizetype>(text.size()));
  return QCoreApplication::translate("SettingTable", source.constData());
}

// `x` as a value of the entry's type.
SettingValue MakeValue(const SettingSpec& spec, double x) {
  switch (spec.type()) {
    case SettingType::kBool:
      return x != 0.0;
    case SettingType::kChoice:
    case SettingType::kInt:
      return static_cast<std::int64_t>(std::llround(x));
    case SettingType::kUnsigned:
      return static_cast<std::uint64_t>(std::max<long long>(0, std::llround(x)));
    case SettingType::kDouble:
      return x;
  }
  return x;
}

bool IsInteger(const SettingSpec& spec) {
  return spec.type() == SettingType::kInt || spec.type() == SettingType::kUnsigned;
}

bool IsCombo(const SettingSpec& spec) {
  return spec.type() == SettingType::kChoice || !spec.choices.empty() || spec.ui_pattern_id;
}

bool IsCheck(const SettingSpec& spec) {
  return spec.type() == SettingType::kBool && !IsCombo(spec);
}

// A spin box's values, in display units (the value times ui_scale).
struct SpinRange {
  double lo = 0.0;      // the lowest valid value
  double hi = 0.0;      // the highest value offered
  double bottom = 0.0;  // the widget's minimum: lo, or below it the optional's auto state
  double tick = 1.0;    // the smallest displayed difference
};

SpinRange RangeOf(const SettingSpec& spec, double frame_rate_hz) {
  SpinRange r;
  const double scale = spec.ui_scale;
  r.tick = IsInteger(spec) ? 1.0 : std::pow(10.0, -spec.ui_decimals);
  double hi = std::min(spec.max, spec.ui_max);
  // Frequencies above the Nyquist frequency of the takes filter nothing.
  if (spec.unit == "Hz" && frame_rate_hz > 0.0) hi = std::min(spec.max, frame_rate_hz / 2.0);
  if (!std::isfinite(hi)) hi = IsInteger(spec) ? INT_MAX : 1e6;
  r.hi = hi * scale;
  if (spec.max_open && r.hi >= spec.max * scale) r.hi = spec.max * scale - r.tick;
  const double unbounded_lo = spec.type() == SettingType::kUnsigned ? 0.0 : -r.hi;
  r.lo = std::isfinite(spec.min) ? spec.min * scale : unbounded_lo;
  if (spec.min_open) r.lo += r.tick;
  if (IsInteger(spec)) {
    r.hi = std::min<double>(r.hi, INT_MAX);
    r.lo = std::max<double>(r.lo, INT_MIN + 1.0);
  }
  r.bottom = r.lo;
  if (spec.optional()) {
    r.bottom = spec.min_open ? spec.min * scale : r.lo - std::max(spec.ui_step, r.tick);
  }
  return r;
}

QString UnitSuffix(const SettingSpec& spec) {
  return spec.unit.empty() ? QString() : QLatin1Char(' ') + TableText(spec.unit);
}

QString Number(double display_value, int decimals) {
  return QLocale().toString(display_value, 'f', decimals);
}

}  // namespace

Inspector::Inspector(QWidget* parent) : QScrollArea(parent) {
  auto* content = new QWidget();
  layout_ = new QVBoxLayout(content);
  layout_->setContentsMargins(6, 6, 6, 6);
  layout_->setSpacing(8);
  groups_.resize(kSettingGroupCount);
  writing_ = true;  // setting up the widgets' ranges and texts is not an edit
  for (int g = 0; g < kSettingGroupCount; ++g) AddGroup(static_cast<SettingGroup>(g));
  layout_->addStretch(1);
  for (QWidget* field : content->findChildren<QWidget*>()) {
    if (qobject_cast<QAbstractSpinBox*>(field) != nullptr ||
        qobject_cast<QComboBox*>(field) != nullptr) {
      field->installEventFilter(this);
    }
  }
  setWidget(content);
  setWidgetResizable(true);
  setFrameShape(QFrame::NoFrame);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  Retranslate();
  AlignLabels(content);
  FitWidth();
  writing_ = false;
  WriteWidgets();
}

QGroupBox* Inspector::Group(SettingGroup g) const { return groups_[static_cast<size_t>(g)].box; }

const Inspector::Row* Inspector::RowOf(std::string_view key) const {
  for (const Row& row : rows_) {
    if (row.spec->key == key) return &row;
  }
  return nullptr;
}

QWidget* Inspector::Field(const SettingSpec& spec) const {
  const Row* row = RowOf(spec.key);
  return row != nullptr ? row->field : nullptr;
}

QLabel* Inspector::FieldLabel(const SettingSpec& spec) const {
  const Row* row = RowOf(spec.key);
  return row != nullptr ? row->label : nullptr;
}

void Inspector::AddGroup(SettingGroup g) {
  auto* box = new QGroupBox();
  box->setObjectName(QLatin1String(SettingGroupName(g)));
  auto* outer = new QVBoxLayout(box);
  outer->setContentsMargins(8, 8, 8, 8);
  outer->setSpacing(4);
  // The reset button sits in the title row (top-right corner), kept there by eventFilter.
  auto* reset = new QToolButton(box);
  reset->setObjectName(QStringLiteral("reset.%1").arg(QLatin1String(SettingGroupName(g))));
  reset->setIcon(style()->standardIcon(QStyle::SP_BrowserReload));
  reset->setIconSize(QSize(14, 14));
  reset->setAutoRaise(true);
  connect(reset, &QToolButton::clicked, this, [this, g] { resetGroup(g); });
  box->installEventFilter(this);
  auto* form = new QFormLayout();
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);
  form->setHorizontalSpacing(8);
  form->setVerticalSpacing(4);
  outer->addLayout(form);
  layout_->addWidget(box);
  groups_[static_cast<size_t>(g)] = {box, reset};
  if (g == SettingGroup::kBeatSync) AddMusicRows(form);
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (spec.group == g && spec.in_inspector()) AddRow(spec, form);
  }
}

void Inspector::AddRow(const SettingSpec& spec, QFormLayout* form) {
  Row row;
  row.spec = &spec;
  const QString name = QString::fromUtf8(spec.key.data(), static_cast<qsizetype>(spec.key.size()));
  if (!spec.ui_seconds_label.empty()) {
    // The same setting in seconds, above it: a view of the frames at the takes' frame rate.
    auto* seconds = new QDoubleSpinBox();
    seconds->setObjectName(name + QStringLiteral(".seconds"));
    seconds->setDecimals(2);
    seconds->setKeyboardTracking(false);
    seconds->setAccelerated(true);
    row.seconds = seconds;
    row.seconds_label = new QLabel();
    form->addRow(row.seconds_label, seconds);
  }
  if (IsCheck(spec)) {
    auto* check = new QCheckBox();
    row.field = check;
  } else if (IsCombo(spec)) {
    row.field = new QComboBox();
  } else if (IsInteger(spec)) {
    auto* spin = new QSpinBox();
    spin->setKeyboardTracking(false);  // emit on Enter / focus out / arrows, not per keystroke
    spin->setAccelerated(true);
    row.field = spin;
  } else {
    auto* spin = new QDoubleSpinBox();
    spin->setDecimals(spec.ui_decimals);
    spin->setKeyboardTracking(false);
    spin->setAccelerated(true);
    row.field = spin;
  }
  row.field->setObjectName(name);
  row.label = new QLabel();
  row.label->setBuddy(row.field);
  form->addRow(row.label, row.field);
  rows_.push_back(row);
  const size_t index = rows_.size() - 1;
  const auto edited = [this, index] { OnEdited(rows_[index]); };
  if (auto* check = qobject_cast<QCheckBox*>(row.field)) {
    connect(check, &QCheckBox::toggled, this, edited);
  } else if (auto* combo = qobject_cast<QComboBox*>(row.field)) {
    connect(combo, &QComboBox::currentIndexChanged, this, edited);
  } else if (auto* spin = qobject_cast<QSpinBox*>(row.field)) {
    connect(spin, &QSpinBox::valueChanged, this, edited);
  } else if (auto* dspin = qobject_cast<QDoubleSpinBox*>(row.field)) {
    connect(dspin, &QDoubleSpinBox::valueChanged, this, edited);
  }
  if (auto* seconds = qobject_cast<QDoubleSpinBox*>(row.seconds)) {
    connect(seconds, &QDoubleSpinBox::valueChanged, this,
            [this, index] { OnSecondsEdited(rows_[index]); });
  }
  ApplyRange(row);
  if (IsCombo(spec)) FillChoices(row);
}

void Inspector::AddMusicRows(QFormLayout* form) {
  music_path_ = new QLineEdit();
  music_path_->setObjectName("beat_sync.music_path");
  music_path_->setClearButtonEnabled(true);
  browse_ = new QToolButton();
  browse_->setText(QStringLiteral("…"));
  connect(browse_, &QToolButton::clicked, this, &Inspector::BrowseMusic);
  auto* line = new QHBoxLayout();
  line->setSpacing(2);
  line->addWidget(music_path_, 1);
  line->addWidget(browse_);
  music_label_ = new QLabel();
  form->addRow(music_label_, line);
  tempo_info_ = new QLabel();
  tempo_info_->setObjectName("beat_sync.tempo");
  tempo_info_->setWordWrap(true);
  tempo_info_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  tempo_label_ = new QLabel();
  form->addRow(tempo_label_, tempo_info_);
  connect(music_path_, &QLineEdit::editingFinished, this, &Inspector::OnMusicPathEdited);
  connect(music_path_, &QLineEdit::textChanged, this, [this](const QString& text) {
    if (text.isEmpty()) OnMusicPathEdited();  // the clear button
  });
}

void Inspector::ApplyRange(const Row& row) {
  const SettingSpec& spec = *row.spec;
  const SpinRange r = RangeOf(spec, frame_rate_hz_);
  if (auto* spin = qobject_cast<QSpinBox*>(row.field)) {
    spin->setRange(static_cast<int>(r.bottom), static_cast<int>(r.hi));
    spin->setSingleStep(std::max(1, static_cast<int>(std::lround(spec.ui_step))));
  } else if (auto* dspin = qobject_cast<QDoubleSpinBox*>(row.field)) {
    dspin->setRange(r.bottom, r.hi);
    dspin->setSingleStep(spec.ui_step);
  }
  if (auto* seconds = qobject_cast<QDoubleSpinBox*>(row.seconds)) {
    seconds->setRange(0.0, std::floor(r.hi / std::max(frame_rate_hz_, 1.0)));
    seconds->setSingleStep(1.0);
  }
}

void Inspector::FillChoices(const Row& row) {
  auto* combo = qobject_cast<QComboBox*>(row.field);
  if (combo == nullptr) return;
  const SettingSpec& spec = *row.spec;
  combo->clear();
  if (spec.ui_pattern_id) {
    combo->addItem(TableText(spec.auto_text), -1);
    for (int id = 0; id < pattern_count_; ++id) combo->addItem(QStringLiteral("P%1").arg(id), id);
  } else if (spec.type() == SettingType::kChoice) {
    for (size_t i = 0; i < spec.choices.size(); ++i) {
      combo->addItem(TableText(spec.choices[i].label), static_cast<int>(i));
    }
  } else {
    for (const SettingChoice& choice : spec.choices) {
      combo->addItem(TableText(choice.label), choice.value);
    }
  }
}

void Inspector::Retranslate() {
  // Group titles and what each group decides, in pipeline order (SettingGroup).
  const QString titles[kSettingGroupCount] = {tr("Segmentation"), tr("Motion graph"),
                                              tr("Walk"),         tr("Stitching"),
                                              tr("Output"),       tr("Beat sync")};
  const QString tips[kSettingGroupCount] = {
      tr("How each take is cut into motion patterns (one per period)"),
      tr("Which transitions between patterns the walk may take"),
      tr("The snake walk that orders the patterns of the new dance"),
      tr("How the seams between patterns are hidden; away from seams the dance is the recording"),
      tr("Length of the synthesised dance, and how its file carries the travel"),
      tr("Resample the patterns so the dance follows the music's tempo")};
  for (int g = 0; g < kSettingGroupCount; ++g) {
    const GroupBox& group = groups_[static_cast<size_t>(g)];
    group.box->setTitle(titles[g]);
    group.box->setToolTip(tips[g]);
    group.reset->setToolTip(
        tr("Reset the %1 parameters to their defaults").arg(titles[g].toLower()));
  }
  const bool was_writing = writing_;
  writing_ = true;  // refilling the lists is not an edit
  for (const Row& row : rows_) {
    const SettingSpec& spec = *row.spec;
    row.label->setText(TableText(spec.label));
    if (auto* check = qobject_cast<QCheckBox*>(row.field))
      check->setText(TableText(spec.check_text));
    if (auto* spin = qobject_cast<QAbstractSpinBox*>(row.field)) {
      if (spec.optional() || spec.special_min) spin->setSpecialValueText(TableText(spec.auto_text));
    }
    if (auto* spin = qobject_cast<QSpinBox*>(row.field)) spin->setSuffix(UnitSuffix(spec));
    if (auto* dspin = qobject_cast<QDoubleSpinBox*>(row.field)) dspin->setSuffix(UnitSuffix(spec));
    if (auto* combo = qobject_cast<QComboBox*>(row.field)) {
      // In place: refilling would change the selection and build the popup a fresh window has not.
      if (spec.ui_pattern_id) {
        combo->setItemText(0, TableText(spec.auto_text));
      } else {
        for (int i = 0; i < combo->count() && i < static_cast<int>(spec.choices.size()); ++i) {
          combo->setItemText(i, TableText(spec.choices[static_cast<size_t>(i)].label));
        }
      }
    }
    // The tooltip: the help, the range offered and the default.
    QStringList tip{TableText(spec.help)};
    if (qobject_cast<QAbstractSpinBox*>(row.field) != nullptr) {
      const SpinRange r = RangeOf(spec, frame_rate_hz_);
      tip << tr("Range: %1 to %2%3")
                 .arg(Number(r.lo, spec.ui_decimals), Number(r.hi, spec.ui_decimals),
                      UnitSuffix(spec));
    }
    const SettingValue fallback = DefaultSettingValue(spec);
    QString default_text;
    if (std::holds_alternative<std::monostate>(fallback) ||
        (spec.special_min && SettingValueNumber(fallback) == spec.min)) {
      default_text = TableText(spec.auto_text);
    } else if (IsCheck(spec)) {
      default_text = std::get<bool>(fallback) ? tr("on") : tr("off");
    } else if (spec.type() == SettingType::kChoice) {
      default_text =
          TableText(spec.choices[static_cast<size_t>(SettingValueNumber(fallback))].label);
    } else if (!spec.choices.empty()) {
      for (const SettingChoice& choice : spec.choices) {
        if (choice.value == SettingValueNumber(fallback)) default_text = TableText(choice.label);
      }
    } else {
      default_text =
          Number(SettingValueNumber(fallback) * spec.ui_scale, spec.ui_decimals) + UnitSuffix(spec);
    }
    tip << tr("Default: %1").arg(default_text);
    row.field->setToolTip(tip.join(QLatin1Char('\n')));
    if (row.seconds != nullptr) {
      row.seconds_label->setText(TableText(spec.ui_seconds_label));
      auto* seconds = qobject_cast<QDoubleSpinBox*>(row.seconds);
      seconds->setSuffix(QLatin1Char(' ') + TableText("s"));
      seconds->setSpecialValueText(TableText(spec.auto_text));
      seconds->setToolTip(row.field->toolTip());
    }
  }
  writing_ = was_writing;
  music_label_->setText(tr("Music"));
  music_path_->setPlaceholderText(tr("no music: File > Load Music"));
  music_path_->setToolTip(QStringLiteral("%1\n%2").arg(
      tr("Audio file whose beats the dance follows"), tr("Default: %1").arg(tr("none"))));
  browse_->setToolTip(tr("Choose a music file"));
  tempo_label_->setText(tr("Tempo"));
  tempo_info_->setToolTip(tr("The tempo the dance follows and the tracker's estimate"));
  tempo_info_->setText(tempo_text_.isEmpty() ? tr("no music") : tempo_text_);
}

void Inspector::AlignLabels(QWidget* content) {
  // One label column width for every group, so the fields line up down the whole inspector.
  const QList<QFormLayout*> forms = content->findChildren<QFormLayout*>();
  std::vector<QWidget*> labels;
  for (QFormLayout* form : forms) {
    for (int row = 0; row < form->rowCount(); ++row) {
      QLayoutItem* item = form->itemAt(row, QFormLayout::LabelRole);
      if (item != nullptr && item->widget() != nullptr) labels.push_back(item->widget());
    }
  }
  int label_width = 0;
  for (QWidget* label : labels) {
    label->setMinimumWidth(0);  // measure the text, not the width set for the last language
    label_width = std::max(label_width, label->sizeHint().width());
  }
  for (QWidget* label : labels) label->setMinimumWidth(label_width);
}

void Inspector::FitWidth() {
  // Never narrower than the labels and fields need: the horizontal scroll bar is off, so clip
  // nothing. The dock follows this minimum, also when a language switch lengthens the labels.
  QWidget* content = widget();
  // Right after new texts the layouts still hold the old sizes (their update is posted): measure
  // each group, then the column of groups.
  for (const GroupBox& group : groups_) group.box->layout()->activate();
  content->layout()->invalidate();
  content->layout()->activate();
  setMinimumWidth(content->minimumSizeHint().width() + verticalScrollBar()->sizeHint().width());
}

void Inspector::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && widget() != nullptr) {
    Retranslate();
    // A combo box measures its items once and keeps that size (also for the minimum size the
    // inspector's width comes from): with the new, longer item texts it would cut them. A style
    // change is what makes it measure again.
    for (QComboBox* combo : widget()->findChildren<QComboBox*>()) {
      QEvent style_change(QEvent::StyleChange);
      QCoreApplication::sendEvent(combo, &style_change);
    }
    AlignLabels(widget());
    FitWidth();
    emit languageChanged();
  }
  QScrollArea::changeEvent(event);
}

bool Inspector::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Wheel) {
    // Scrolling the panel must not edit the field under the cursor: only a focused field takes
    // the wheel, otherwise the panel scrolls.
    auto* field = qobject_cast<QWidget*>(watched);
    if (field != nullptr && !field->hasFocus() &&
        (qobject_cast<QAbstractSpinBox*>(field) != nullptr ||
         qobject_cast<QComboBox*>(field) != nullptr)) {
      QCoreApplication::sendEvent(viewport(), event);
      return true;
    }
  }
  if (event->type() == QEvent::Resize || event->type() == QEvent::Show) {
    if (auto* box = qobject_cast<QGroupBox*>(watched)) {
      if (auto* reset = box->findChild<QToolButton*>(QString(), Qt::FindDirectChildrenOnly)) {
        reset->adjustSize();
        reset->move(box->width() - reset->width() - 2, 0);
        reset->raise();
      }
    }
  }
  return QScrollArea::eventFilter(watched, event);
}

void Inspector::SetTempoInfo(const QString& text) {
  tempo_text_ = text;
  tempo_info_->setText(text.isEmpty() ? tr("no music") : text);
}

void Inspector::BrowseMusic() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Music for beat sync"), music_path_->text(),
                                   tr("Audio (*.wav *.flac *.ogg *.mp3 *.aiff);;All files (*)"));
  if (path.isEmpty()) return;
  music_path_->setText(path);
  OnMusicPathEdited();
}

void Inspector::SetSettings(const PipelineSettings& settings) {
  settings_ = settings;
  WriteWidgets();
}

void Inspector::SetFrameRate(double frame_rate_hz) {
  if (!(frame_rate_hz > 0.0) || frame_rate_hz == frame_rate_hz_) return;
  frame_rate_hz_ = frame_rate_hz;
  writing_ = true;
  for (const Row& row : rows_) ApplyRange(row);
  writing_ = false;
  Retranslate();  // the ranges in the tooltips
  WriteWidgets();
}

void Inspector::SetPatternCount(int pattern_count) {
  pattern_count_ = std::max(0, pattern_count);
  writing_ = true;
  for (const Row& row : rows_) {
    if (row.spec->ui_pattern_id) FillChoices(row);
  }
  writing_ = false;
  WriteWidgets();
}

void Inspector::SetBeatSyncAvailable(bool available) {
  Group(SettingGroup::kBeatSync)->setVisible(available);
}

bool Inspector::HasMusic() const { return settings_.music && !settings_.music->path.empty(); }

SettingValue Inspector::FieldValue(const SettingSpec& spec) const {
  const Row* row = RowOf(spec.key);
  if (row == nullptr) return std::monostate{};
  if (auto* check = qobject_cast<QCheckBox*>(row->field)) return check->isChecked();
  if (auto* combo = qobject_cast<QComboBox*>(row->field)) {
    const double data = combo->currentData().toDouble();
    if (spec.ui_pattern_id && data < 0.0) return std::monostate{};
    return MakeValue(spec, data);
  }
  double shown = 0.0;
  if (auto* spin = qobject_cast<QSpinBox*>(row->field)) shown = spin->value();
  if (auto* dspin = qobject_cast<QDoubleSpinBox*>(row->field)) shown = dspin->value();
  const SpinRange r = RangeOf(spec, frame_rate_hz_);
  if (spec.optional() && shown < r.bottom + r.tick / 2) return std::monostate{};
  // Between the auto state and the lowest valid value (a typed 5 BPM): the lowest valid value.
  shown = std::clamp(shown, r.lo, std::max(r.lo, r.hi));
  return MakeValue(spec, shown / spec.ui_scale);
}

void Inspector::WriteField(const Row& row) {
  const SettingSpec& spec = *row.spec;
  const SettingValue value = spec.Get(settings_);
  const bool unset = std::holds_alternative<std::monostate>(value);
  if (auto* check = qobject_cast<QCheckBox*>(row.field)) {
    check->setChecked(!unset && SettingValueNumber(value) != 0.0);
  } else if (auto* combo = qobject_cast<QComboBox*>(row.field)) {
    const double data = unset ? -1.0 : SettingValueNumber(value);
    int index = combo->findData(spec.type() == SettingType::kChoice || spec.ui_pattern_id
                                    ? QVariant(static_cast<int>(data))
                                    : QVariant(data));
    if (index < 0 && spec.ui_pattern_id) {
      // A pattern id beyond the current list (e.g. before the segmentation ran): keep it visible.
      combo->addItem(QStringLiteral("P%1").arg(static_cast<int>(data)), static_cast<int>(data));
      index = combo->count() - 1;
    }
    combo->setCurrentIndex(std::max(0, index));
  } else {
    const SpinRange r = RangeOf(spec, frame_rate_hz_);
    const double shown = unset ? r.bottom : SettingValueNumber(value) * spec.ui_scale;
    if (auto* spin = qobject_cast<QSpinBox*>(row.field)) {
      spin->setValue(static_cast<int>(std::clamp<double>(std::round(shown), INT_MIN, INT_MAX)));
    }
    if (auto* dspin = qobject_cast<QDoubleSpinBox*>(row.field)) dspin->setValue(shown);
  }
  if (auto* seconds = qobject_cast<QDoubleSpinBox*>(row.seconds)) {
    seconds->setValue(unset ? 0.0 : SettingValueNumber(value) / frame_rate_hz_);
  }
  bool enabled = !spec.access.music || HasMusic();
  if (enabled && !spec.ui_enabled_by.empty()) {
    const SettingSpec* gate = FindSetting(spec.ui_enabled_by);
    enabled = gate != nullptr && SettingValueNumber(gate->Get(settings_)) != 0.0;
  }
  row.field->setEnabled(enabled);
  if (row.seconds != nullptr) row.seconds->setEnabled(enabled);
}

void Inspector::WriteWidgets() {
  const bool was_writing = writing_;
  writing_ = true;
  for (const Row& row : rows_) WriteField(row);
  music_path_->setText(HasMusic() ? QString::fromStdString(settings_.music->path) : QString());
  writing_ = was_writing;
}

void Inspector::OnEdited(const Row& row) {
  if (writing_) return;
  const SettingSpec& spec = *row.spec;
  if (spec.access.music && !HasMusic()) return;  // disabled: only a programmatic change
  PipelineSettings next = settings_;
  spec.Set(next, FieldValue(spec));
  ApplyRules(spec, next);
  Commit(next);
}

void Inspector::OnSecondsEdited(const Row& row) {
  if (writing_) return;
  const SettingSpec& spec = *row.spec;
  const double seconds = qobject_cast<QDoubleSpinBox*>(row.seconds)->value();
  PipelineSettings next = settings_;
  spec.Set(next, MakeValue(spec, std::round(seconds * frame_rate_hz_)));
  Commit(next);
}

void Inspector::OnMusicPathEdited() {
  if (writing_) return;
  const std::string path = music_path_->text().trimmed().toStdString();
  PipelineSettings next = settings_;
  if (path.empty()) {
    // Resetting to no file; a tempo without a file (from a CLI project) is kept.
    if (next.music && !next.music->path.empty()) next.music.reset();
  } else {
    if (!next.music) next.music.emplace();
    next.music->path = path;
  }
  Commit(next);
}

void Inspector::ApplyRules(const SettingSpec& edited, PipelineSettings& next) const {
  // Two ways to say one thing (the period count and the period length): the edited one wins.
  if (!std::holds_alternative<std::monostate>(edited.Get(next))) {
    for (const SettingSpec& other : PipelineSettingTable()) {
      if (other.key == edited.cli_excludes || other.cli_excludes == edited.key) {
        other.Set(next, DefaultSettingValue(other));
      }
    }
  }
  // lower < upper (lower <= upper for integers): whichever end moved, the other follows.
  const auto keep_order = [&](const SettingSpec& lower, const SettingSpec& upper,
                              bool lower_moved) {
    const double gap = IsInteger(lower) ? 0.0 : lower.ui_step / lower.ui_scale;
    const double a = SettingValueNumber(lower.Get(next)), b = SettingValueNumber(upper.Get(next));
    if (IsInteger(lower) ? a <= b : a < b) return;
    const SpinRange upper_range = RangeOf(upper, frame_rate_hz_);
    const SpinRange lower_range = RangeOf(lower, frame_rate_hz_);
    const double upper_max = upper_range.hi / upper.ui_scale;
    if (lower_moved && a + gap <= upper_max) {
      upper.Set(next, MakeValue(upper, a + gap));
    } else {
      lower.Set(next, MakeValue(lower, std::max(b - gap, lower_range.lo / lower.ui_scale)));
    }
  };
  if (!edited.ui_below.empty()) {
    if (const SettingSpec* upper = FindSetting(edited.ui_below)) keep_order(edited, *upper, true);
  }
  for (const SettingSpec& lower : PipelineSettingTable()) {
    if (lower.ui_below == edited.key) keep_order(lower, edited, false);
  }
}

void Inspector::Commit(const PipelineSettings& next) {
  std::optional<SettingGroup> changed = FirstChangedGroup(settings_, next);
  settings_ = next;
  WriteWidgets();  // reflects the rules' adjustments
  if (changed) emit settingsChanged(settings_, *changed);
}

void Inspector::resetGroup(SettingGroup g) {
  PipelineSettings next = settings_;
  ResetGroup(next, g);
  if (next == settings_) return;
  settings_ = next;
  WriteWidgets();
  emit settingsChanged(settings_, g);
}

}  // namespace choros::ui
