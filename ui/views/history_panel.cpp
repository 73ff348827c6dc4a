#include "ui/views/history_panel.h"

namespace choros::ui {

HistoryPanel::HistoryPanel(QUndoStack* stack, QWidget* parent) : QUndoView(stack, parent) {
  setObjectName(QStringLiteral("historyPanel"));
  setEmptyLabel(tr("<Opened>"));
  setToolTip(
      tr("Every edit since the take or project was opened; click an entry to go back to it"));
}

}  // namespace choros::ui
