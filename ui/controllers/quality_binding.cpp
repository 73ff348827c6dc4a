#include "ui/controllers/quality_binding.h"

#include <QAction>
#include <QPushButton>

#include "core/project/staged_pipeline.h"
#include "ui/data/quality_adapters.h"
#include "ui/document/document.h"
#include "ui/views/quality_panel.h"

namespace choros::ui {

QualityBinding::QualityBinding(Document* document, QualityPanel* panel, QObject* parent)
    : QObject(parent), document_(document), panel_(panel) {
  jump_ = new QAction(this);
  jump_->setObjectName(QStringLiteral("jumpToWorstSeamAction"));
  jump_->setShortcut(QKeySequence(Qt::ControlModifier | Qt::Key_J));
  jump_->setShortcutContext(Qt::WindowShortcut);
  Retranslate();
  connect(jump_, &QAction::triggered, this, &QualityBinding::jumpToWorstSeam);
  if (panel_ != nullptr) {
    connect(panel_, &QualityPanel::jumpToWorstSeamRequested, this,
            &QualityBinding::jumpToWorstSeam);
  }
  connect(document_, &Document::resultChanged, this, &QualityBinding::Refresh);
  connect(document_, &Document::fidelityChanged, this, &QualityBinding::Refresh);
  Refresh();
}

void QualityBinding::Retranslate() {
  jump_->setText(tr("Jump to &Worst Seam"));
  jump_->setToolTip(tr("Move the playhead to the roughest seam of the dance (%1)")
                        .arg(jump_->shortcut().toString(QKeySequence::NativeText)));
  if (panel_ != nullptr) panel_->jump_button()->setToolTip(jump_->toolTip());
}

int QualityBinding::WorstSeamFrame() const {
  const std::shared_ptr<const FidelityReport>& report = document_->fidelity();
  if (!report) return -1;
  const int worst = report->WorstSeam();
  if (worst < 0) return -1;
  return report->seams[static_cast<size_t>(worst)].frame;
}

void QualityBinding::jumpToWorstSeam() {
  const int frame = WorstSeamFrame();
  if (frame < 0) return;
  // The seam is a frame of the dance, not of a take.
  document_->SetViewSource(ViewSource::kDance);
  document_->SetCurrentFrame(frame);
}

void QualityBinding::Refresh() {
  jump_->setEnabled(WorstSeamFrame() >= 0);
  if (panel_ == nullptr) return;
  DanceQualityData data;
  const bool has_dance = document_->result() != nullptr && document_->result()->has_dance();
  if (has_dance && document_->fidelity()) data = MakeDanceQualityData(*document_->fidelity());
  panel_->SetData(std::move(data), has_dance);
}

}  // namespace choros::ui
