#include "ui/controllers/fidelity_meter.h"

#include <memory>

#include "core/project/staged_pipeline.h"
#include "ui/document/document.h"

#include "core/synthesis/fidelity.h"

namespace choros::ui {

FidelityMeter::FidelityMeter(Document* document, QObject* parent)
    : QObject(parent), document_(document) {
  connect(document_, &Document::resultChanged, this, &FidelityMeter::MeasureCurrent);
}

void FidelityMeter::MeasureCurrent() {
  if (job_.running()) {
    // The running measurement is not cancellable half-way: let it end, then measure the newest.
    again_ = true;
    return;
  }
  again_ = false;
  std::shared_ptr<const PipelineResult> result = document_->result();
  if (!result || !result->dance || document_->fidelity()) return;
  FidelitySettings settings;
  settings.up_axis = document_->settings().synthesis.graph.up_axis;
  auto report = std::make_shared<FidelityReport>();
  job_.Start(
      tr("Measuring the dance"),
      [result, settings, report](const TaskContext& task) {
        if (task.Cancelled()) return;
        const Dance& dance = *result->dance;
        *report =
            MeasureFidelity(dance.patterns.takes, dance.entries, dance.clip, dance.seams, settings);
      },
      [this, result, report] {
        // Stored only while `result` is still the document's (SetFidelity checks).
        const bool current = document_->result() == result;
        document_->SetFidelity(result.get(), report);
        if (current) emit measured();
        if (again_ || !current) MeasureCurrent();
      });
}

}  // namespace choros::ui
