#include "ui/views/quality_panel.h"

#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/util/number_format.h"

namespace choros::ui {
namespace {

constexpr int kFigureCount = 9;

}  // namespace

QualityPanel::QualityPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("qualityPanel"));
  auto* layout = new QVBoxLayout(this);
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("qualitySummary"));
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  form_ = new QFormLayout();
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  for (int i = 0; i < kFigureCount; ++i) {
    auto* name = new QLabel(this);
    auto* value = new QLabel(this);
    value->setObjectName(QStringLiteral("qualityValue%1").arg(i));
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    names_.push_back(name);
    values_.push_back(value);
    form_->addRow(name, value);
  }
  layout->addLayout(form_);
  jump_ = new QPushButton(this);
  jump_->setObjectName(QStringLiteral("jumpToWorstSeam"));
  connect(jump_, &QPushButton::clicked, this, &QualityPanel::jumpToWorstSeamRequested);
  layout->addWidget(jump_, 0, Qt::AlignLeft);
  layout->addStretch(1);
  Refresh();
}

void QualityPanel::SetData(DanceQualityData data, bool has_dance) {
  data_ = std::move(data);
  has_dance_ = has_dance;
  Refresh();
}

QStringList QualityPanel::ValueTexts() const {
  QStringList texts;
  for (const QLabel* value : values_) texts << value->text();
  return texts;
}

QString QualityPanel::SummaryText() const { return summary_->text(); }

void QualityPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange) Refresh();
  QWidget::changeEvent(event);
}

void QualityPanel::Refresh() {
  // Names, their explanations and the values, rebuilt from tr() so they follow the language.
  const QString names[kFigureCount] = {
      tr("Joints moved"), tr("Joints moved away from seams"),
      tr("Lean change"),  tr("Lean change (95%)"),
      tr("Foot sliding"), tr("Planted frames"),
      tr("Seam speed"),   tr("Seam acceleration"),
      tr("Knee speed"),
  };
  const QString tips[kFigureCount] = {
      tr("Largest joint deviation from the recorded pose each frame was copied from, "
         "root-relative and heading-aligned, median frame, in % of body height"),
      tr("The same deviation, 95th percentile of the frames more than 0.3 s from any seam: there "
         "the dance should be the recording"),
      tr("Change of body lean (root to head against up) from the recorded frame, median"),
      tr("Change of body lean from the recorded frame, 95th percentile"),
      tr("Mean horizontal speed of a foot on the floor, dance over recording (1× = as the "
         "recording)"),
      tr("Share of frames with a foot on the floor, dance over recording"),
      tr("99.5th percentile of joint speed near seams over the recording's"),
      tr("99.5th percentile of joint acceleration near seams over the recording's"),
      tr("99.5th percentile of knee angular speed over the recording's"),
  };
  const QString none = QStringLiteral("–");
  const auto ratio = [](double value) { return tr("%1×").arg(FormatFixed(value, 2)); };
  const auto percent = [](double value) {
    return tr("%1 % of body height").arg(FormatFixed(value, 2));
  };
  const auto degrees = [](double value) { return tr("%1°").arg(FormatFixed(value, 1)); };
  const QString values[kFigureCount] = {
      percent(data_.joints_moved_pct), percent(data_.joints_moved_far_pct),
      degrees(data_.lean_change_deg),  degrees(data_.lean_change_p95_deg),
      ratio(data_.foot_sliding_ratio), ratio(data_.planted_ratio),
      ratio(data_.seam_speed_ratio),   ratio(data_.seam_acceleration_ratio),
      ratio(data_.knee_speed_ratio),
  };
  for (int i = 0; i < kFigureCount; ++i) {
    names_[static_cast<size_t>(i)]->setText(names[i]);
    names_[static_cast<size_t>(i)]->setToolTip(tips[i]);
    values_[static_cast<size_t>(i)]->setToolTip(tips[i]);
    values_[static_cast<size_t>(i)]->setText(data_.measured ? values[i] : none);
  }
  if (!has_dance_) {
    summary_->setText(tr("No dance yet."));
  } else if (!data_.measured) {
    summary_->setText(tr("Measuring the dance…"));
  } else {
    const int rough = data_.rough_seam_count();
    summary_->setText(rough == 0
                          ? tr("All %1 seams as smooth as the recording.").arg(data_.seams.size())
                          : tr("%1 of %2 seams rougher than the recording (red on the "
                               "timeline).")
                                .arg(rough)
                                .arg(data_.seams.size()));
  }
  jump_->setText(tr("Jump to Worst Seam"));
  jump_->setEnabled(data_.measured && data_.worst_seam >= 0);
}

}  // namespace choros::ui
