// ExportDialog: File > Export Dance… options — file (format from the extension: .bvh, .gltf, .glb),
// scale, mesh and the frame range of the dance to write.
#pragma once

#include <QDialog>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace choros::ui {

struct ExportOptions {
  QString path;                 // .bvh, .gltf or .glb
  std::optional<double> scale;  // unset = the writer's default (lengths unchanged for BVH)
  bool mesh = true;             // glTF/GLB: a skinned stick figure
  int first_frame = 0;          // half-open range [first_frame, end_frame) of the dance
  int end_frame = -1;           // -1 = to the end
  [[nodiscard]] bool whole_dance(int frame_count) const {
    return first_frame == 0 && (end_frame < 0 || end_frame >= frame_count);
  }
};

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  ExportDialog(int frame_count, double frame_rate_hz, QWidget* parent = nullptr);

  void SetOptions(const ExportOptions& options);
  [[nodiscard]] ExportOptions options() const;

 protected:
  void changeEvent(QEvent* event) override;  // LanguageChange: Retranslate()

 private:
  void Retranslate();
  void Browse();
  void SyncFormat();
  void SyncRangeLabel();

  int frame_count_;
  double frame_rate_hz_;
  QLineEdit* path_ = nullptr;
  QComboBox* format_ = nullptr;
  QDoubleSpinBox* scale_ = nullptr;
  QCheckBox* mesh_ = nullptr;
  QSpinBox* first_frame_ = nullptr;
  QSpinBox* end_frame_ = nullptr;
  QLabel* range_label_ = nullptr;
  QPushButton* browse_ = nullptr;
  QPushButton* ok_ = nullptr;
  QLabel* file_label_ = nullptr;
  QLabel* format_label_ = nullptr;
  QLabel* scale_label_ = nullptr;
  QLabel* mesh_label_ = nullptr;
  QLabel* frames_label_ = nullptr;
};

}  // namespace choros::ui
