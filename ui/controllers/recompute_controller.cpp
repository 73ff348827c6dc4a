#include "ui/controllers/recompute_controller.h"

#include <algorithm>

#include "core/project/staged_pipeline.h"
#include "ui/document/document.h"

namespace choros::ui {

RecomputeController::RecomputeController(Document* document, QObject* parent,
                                         PipelineWorker::Runner runner)
    : QObject(parent),
      document_(document),
      worker_(std::make_unique<PipelineWorker>(nullptr, std::move(runner))),
      fidelity_(new FidelityMeter(document, this)) {
  submit_timer_.setSingleShot(true);
  submit_timer_.setInterval(0);
  connect(&submit_timer_, &QTimer::timeout, this, &RecomputeController::Submit);
  connect(document_, &Document::recomputeRequested, this, &RecomputeController::Request);
  // No take left means no recompute to drop the cached segmentations of the old ones: free them.
  connect(document_, &Document::takesChanged, this, [this] {
    if (document_->takes().empty()) worker_->ReleaseCaches();
  });

  connect(worker_.get(), &PipelineWorker::progressed, this, [this](quint64 generation, double f) {
    if (generation != generation_) return;
    emit progressChanged(f, QString::fromUtf8(PipelineStageLabel(running_stage_)));
  });
  connect(worker_.get(), &PipelineWorker::finished, this,
          [this](quint64 generation, std::shared_ptr<const PipelineResult> result) {
            if (generation != generation_) return;  // stale: a newer request is on its way
            last_error_.clear();
            QString message = tr("Pipeline finished");
            if (result->has_dance()) {
              message = tr("Dance synthesised: %1 frames").arg(result->dance_clip()->frame_count());
            }
            for (const std::string& note : result->notes) {
              message += QStringLiteral(" · ") + QString::fromStdString(note);
            }
            document_->SetPipelineResult(std::move(result));
            emit statusMessage(message);
            SetBusy(false);
          });
  connect(worker_.get(), &PipelineWorker::failed, this,
          [this](quint64 generation, const QString& message) {
            if (generation != generation_) return;
            last_error_ = message;
            emit failed(message);
            emit statusMessage(tr("Recompute failed: %1").arg(message));
            SetBusy(false);
          });
  connect(worker_.get(), &PipelineWorker::cancelled, this, [this](quint64 generation) {
    if (generation != generation_) return;
    emit statusMessage(tr("Recompute cancelled"));
    SetBusy(false);
  });
}

RecomputeController::~RecomputeController() = default;

void RecomputeController::Request(PipelineStage first_stage) {
  pending_stage_ = std::min(pending_stage_, first_stage);
  submit_timer_.start();
  SetBusy(true);
}

void RecomputeController::Submit() {
  if (document_->takes().empty()) {
    pending_stage_ = PipelineStage::kDone;
    SetBusy(false);
    return;
  }
  running_stage_ = pending_stage_;
  PipelineInput input = document_->MakePipelineInput(pending_stage_);
  running_stage_ = input.first_stage;
  pending_stage_ = PipelineStage::kDone;
  generation_ = worker_->Submit(std::move(input));
  emit progressChanged(0.0, QString::fromUtf8(PipelineStageLabel(running_stage_)));
}

void RecomputeController::Cancel() {
  if (submit_timer_.isActive()) {
    submit_timer_.stop();
    pending_stage_ = PipelineStage::kDone;
  }
  worker_->Cancel();
  if (!worker_->busy()) SetBusy(false);
}

void RecomputeController::SetBusy(bool busy) {
  if (busy == busy_) return;
  busy_ = busy;
  emit busyChanged(busy);
  if (!busy) emit becameIdle();
}

}  // namespace choros::ui
