// QualityBinding: keeps the QualityPanel in step with the Document's dance and its fidelity
// figures, and owns Playback > Jump to Worst Seam (Ctrl+J; also the panel's button), which shows
// the dance and moves the playhead to its roughest seam.
#pragma once

#include <QObject>

class QAction;

namespace choros::ui {

class Document;
class QualityPanel;

class QualityBinding : public QObject {
  Q_OBJECT

 public:
  // `panel` may be null (the action alone). Document and panel must outlive `this`.
  QualityBinding(Document* document, QualityPanel* panel, QObject* parent = nullptr);

  [[nodiscard]] QAction* jump_action() const { return jump_; }
  // Sets the action's (and the panel button's) tool tip and text with tr() again (the main window
  // calls it on a language change, after the panel retranslated itself).
  void Retranslate();
  // The first frame after the dance's roughest seam; -1 without a measured dance or seams.
  [[nodiscard]] int WorstSeamFrame() const;

 public slots:
  void jumpToWorstSeam();

 private:
  void Refresh();

  Document* document_;
  QualityPanel* panel_;
  QAction* jump_ = nullptr;
};

}  // namespace choros::ui
