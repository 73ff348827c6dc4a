// FidelityMeter: measures how faithful every new dance is to its takes (core/synthesis/fidelity.h:
// joints moved, lean change, foot sliding, per-seam roughness) on a BackgroundJob thread once the
// Document has the result, and stores the report with it (Document::SetFidelity). The dance shows
// at once; its figures follow. At most one measurement runs: results arriving meanwhile (a boundary
// drag's stream) are not measured one by one, only the newest once the running one is over, and a
// measurement of a superseded result is dropped.
#pragma once

#include <QObject>

#include "ui/workers/background_job.h"

namespace choros {
struct PipelineResult;  // core/project/staged_pipeline.h
}  // namespace choros

namespace choros::ui {

class Document;

class FidelityMeter : public QObject {
  Q_OBJECT

 public:
  explicit FidelityMeter(Document* document, QObject* parent = nullptr);

  // True while the current dance's figures are still being measured.
  [[nodiscard]] bool running() const { return job_.running(); }

 signals:
  // The Document got the figures of its current dance.
  void measured();

 private:
  void MeasureCurrent();

  Document* document_;
  BackgroundJob job_;
  bool again_ = false;  // a newer result arrived while measuring
};

}  // namespace choros::ui
