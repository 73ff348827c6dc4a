#include "ui/dialogs/export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

#include "ui/util/number_format.h"

namespace choros::ui {

ExportDialog::ExportDialog(int frame_count, double frame_rate_hz, QWidget* parent)
    : QDialog(parent), frame_count_(frame_count), frame_rate_hz_(frame_rate_hz) {
  auto* form = new QFormLayout(this);
  const auto add_row = [this, form](QLabel*& label, auto* field) {
    label = new QLabel(this);
    form->addRow(label, field);
  };

  auto* file_row = new QHBoxLayout;
  path_ = new QLineEdit(this);
  path_->setObjectName(QStringLiteral("exportPath"));
  browse_ = new QPushButton(this);
  connect(browse_, &QPushButton::clicked, this, &ExportDialog::Browse);
  file_row->addWidget(path_, 1);
  file_row->addWidget(browse_);
  add_row(file_label_, file_row);

  format_ = new QComboBox(this);
  for (const char* ext : {"bvh", "gltf", "glb"})
    format_->addItem(QString(), QString::fromLatin1(ext));
  connect(format_, &QComboBox::currentIndexChanged, this, [this] {
    const QString ext = format_->currentData().toString();
    QFileInfo info(path_->text());
    if (!path_->text().isEmpty() && info.suffix().toLower() != ext) {
      path_->setText(info.path() + QLatin1Char('/') + info.completeBaseName() + QLatin1Char('.') +
                     ext);
    }
    mesh_->setEnabled(ext != QStringLiteral("bvh"));
  });
  add_row(format_label_, format_);

  scale_ = new QDoubleSpinBox(this);
  scale_->setDecimals(4);
  scale_->setRange(0.0, 1000.0);
  scale_->setSingleStep(0.01);
  add_row(scale_label_, scale_);

  mesh_ = new QCheckBox(this);
  mesh_->setChecked(true);
  // Only glTF carries a mesh; the format's signal keeps this in step from here on.
  mesh_->setEnabled(format_->currentData().toString() != QStringLiteral("bvh"));
  add_row(mesh_label_, mesh_);

  auto* range_row = new QHBoxLayout;
  first_frame_ = new QSpinBox(this);
  end_frame_ = new QSpinBox(this);
  first_frame_->setRange(0, std::max(0, frame_count - 1));
  end_frame_->setRange(1, std::max(1, frame_count));
  end_frame_->setValue(std::max(1, frame_count));
  range_label_ = new QLabel(this);
  range_row->addWidget(first_frame_);
  range_row->addWidget(new QLabel(QStringLiteral("–"), this));
  range_row->addWidget(end_frame_);
  range_row->addWidget(range_label_, 1);
  add_row(frames_label_, range_row);
  connect(first_frame_, &QSpinBox::valueChanged, this, &ExportDialog::SyncRangeLabel);
  connect(end_frame_, &QSpinBox::valueChanged, this, &ExportDialog::SyncRangeLabel);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    if (!path_->text().isEmpty() && first_frame_->value() < end_frame_->value()) accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
  connect(path_, &QLineEdit::textChanged, this, &ExportDialog::SyncFormat);
  Retranslate();
}

void ExportDialog::Retranslate() {
  setWindowTitle(tr("Export Dance"));
  browse_->setText(tr("Browse…"));
  file_label_->setText(tr("File:"));
  format_->setItemText(format_->findData(QStringLiteral("bvh")), tr("BVH (.bvh)"));
  format_->setItemText(format_->findData(QStringLiteral("gltf")), tr("glTF (.gltf + .bin)"));
  format_->setItemText(format_->findData(QStringLiteral("glb")), tr("glTF binary (.glb)"));
  format_label_->setText(tr("Format:"));
  scale_->setSpecialValueText(tr("Default"));
  scale_->setToolTip(
      tr("Multiplies every length (0.01: centimetres to metres). Default: the "
         "format's usual units"));
  scale_label_->setText(tr("Scale:"));
  mesh_->setText(tr("Include a skinned stick-figure mesh"));
  mesh_label_->setText(tr("Mesh:"));
  frames_label_->setText(tr("Frames:"));
  ok_->setText(tr("Export"));
  SyncRangeLabel();
}

void ExportDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QDialog::changeEvent(event);
}

void ExportDialog::Browse() {
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Export Dance"), path_->text(),
                                   tr("BVH (*.bvh);;glTF (*.gltf);;glTF binary (*.glb)"));
  if (!path.isEmpty()) path_->setText(path);
}

void ExportDialog::SyncFormat() {
  const int index = format_->findData(QFileInfo(path_->text()).suffix().toLower());
  if (index >= 0 && index != format_->currentIndex()) format_->setCurrentIndex(index);
}

void ExportDialog::SyncRangeLabel() {
  const int frames = std::max(0, end_frame_->value() - first_frame_->value());
  range_label_->setText(
      tr("%1 frames, %2 s").arg(frames).arg(FormatFixed(frames / frame_rate_hz_, 2)));
}

void ExportDialog::SetOptions(const ExportOptions& options) {
  path_->setText(options.path);
  scale_->setValue(options.scale.value_or(0.0));
  mesh_->setChecked(options.mesh);
  first_frame_->setValue(options.first_frame);
  end_frame_->setValue(options.end_frame < 0 ? frame_count_ : options.end_frame);
}

ExportOptions ExportDialog::options() const {
  ExportOptions options;
  options.path = path_->text();
  if (scale_->value() > 0.0) options.scale = scale_->value();
  options.mesh = mesh_->isChecked();
  options.first_frame = first_frame_->value();
  options.end_frame = end_frame_->value() >= frame_count_ ? -1 : end_frame_->value();
  return options;
}

}  // namespace choros::ui
