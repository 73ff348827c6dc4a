// QualityPanel: how faithful the synthesised dance is to the recording (DanceQualityData, from
// core/synthesis/fidelity.h): joints moved, body lean change, foot sliding, planted frames, seam
// and knee speeds, each as a ratio to the takes, a percentage or degrees, in the interface locale;
// how many seams are rougher than the recording; and a button that jumps to the worst seam.
#pragma once

#include <QWidget>

#include "ui/data/view_data.h"

class QFormLayout;
class QLabel;
class QPushButton;

namespace choros::ui {

class QualityPanel : public QWidget {
  Q_OBJECT

 public:
  explicit QualityPanel(QWidget* parent = nullptr);

  // `has_dance` false: no dance yet; true with data.measured false: being measured.
  void SetData(DanceQualityData data, bool has_dance);
  [[nodiscard]] const DanceQualityData& data() const { return data_; }
  // The value text of each figure, in order (tests read them).
  [[nodiscard]] QStringList ValueTexts() const;
  [[nodiscard]] QString SummaryText() const;
  [[nodiscard]] QPushButton* jump_button() const { return jump_; }

 signals:
  void jumpToWorstSeamRequested();

 protected:
  void changeEvent(QEvent* event) override;  // new language or locale: texts and numbers again

 private:
  void Refresh();

  DanceQualityData data_;
  bool has_dance_ = false;
  QFormLayout* form_ = nullptr;
  QLabel* summary_ = nullptr;
  std::vector<QLabel*> names_;
  std::vector<QLabel*> values_;
  QPushButton* jump_ = nullptr;
};

}  // namespace choros::ui
