#include "ui/views/history_panel.h"

#include <QEvent>

namespace choros::ui {

HistoryPanel::HistoryPanel(QUndoStack* stack, QWidget* parent) : QUndoView(stack, parent) {
  setObjectName(QStringLiteral("historyPanel"));
  Retranslate();
}

void HistoryPanel::Retranslate() {
  setEmptyLabel(tr("<Opened>"));
  setToolTip(
      tr("Every edit since the take or project was opened; click an entry to go back to it"));
}

void HistoryPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QUndoView::changeEvent(event);
}

}  // namespace choros::ui
