// HistoryPanel: the undo history (Edit > Undo / Redo as a list). Clicking an entry jumps there;
// the first entry is the state after the last Open.
#pragma once

#include <QUndoView>

class QUndoStack;

namespace choros::ui {

class HistoryPanel : public QUndoView {
  Q_OBJECT

 public:
  explicit HistoryPanel(QUndoStack* stack, QWidget* parent = nullptr);

 protected:
  void changeEvent(QEvent* event) override;  // LanguageChange: Retranslate()

 private:
  void Retranslate();
};

}  // namespace choros::ui
