// RecomputeController: turns Document::recomputeRequested into pipeline runs on the worker thread.
// Requests within one event-loop turn are merged (earliest stage wins); results of superseded
// requests are dropped; the current result is handed to the Document, and its dance's fidelity
// figures follow from a FidelityMeter.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>

#include "ui/controllers/fidelity_meter.h"
#include "ui/workers/pipeline_worker.h"

namespace choros::ui {

class Document;

class RecomputeController : public QObject {
  Q_OBJECT

 public:
  // `runner` as in PipelineWorker (default: the real pipeline).
  RecomputeController(Document* document, QObject* parent = nullptr,
                      PipelineWorker::Runner runner = {});
  ~RecomputeController() override;

  [[nodiscard]] bool busy() const { return busy_; }
  // False while a request is merged but not yet submitted, running, or its dance being measured.
  [[nodiscard]] bool idle() const {
    return !busy_ && !submit_timer_.isActive() && !fidelity_->running();
  }
  [[nodiscard]] QString last_error() const { return last_error_; }
  PipelineWorker* worker() { return worker_.get(); }
  FidelityMeter* fidelity_meter() { return fidelity_; }

 public slots:
  void Request(choros::PipelineStage first_stage);
  void Cancel();

 signals:
  void busyChanged(bool busy);
  void progressChanged(double fraction, const QString& label);
  // Human-readable outcome of the last run ("Dance synthesised: 900 frames", errors, notes).
  void statusMessage(const QString& message);
  void failed(const QString& message);
  // Emitted when a run finished, failed or was cancelled and nothing else is queued.
  void becameIdle();

 private:
  void Submit();
  void SetBusy(bool busy);

  Document* document_;
  std::unique_ptr<PipelineWorker> worker_;
  FidelityMeter* fidelity_ = nullptr;  // a child
  QTimer submit_timer_;
  PipelineStage pending_stage_ = PipelineStage::kDone;
  PipelineStage running_stage_ = PipelineStage::kDone;
  quint64 generation_ = 0;
  bool busy_ = false;
  QString last_error_;
};

}  // namespace choros::ui
