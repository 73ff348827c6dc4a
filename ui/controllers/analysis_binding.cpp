#include "ui/controllers/analysis_binding.h"

#include <algorithm>

#include "core/project/staged_pipeline.h"
#include "ui/commands/edit_operations.h"
#include "ui/data/core_adapters.h"
#include "ui/data/quality_adapters.h"
#include "ui/document/document.h"
#include "ui/views/channel_plot.h"
#include "ui/views/energy_plot.h"
#include "ui/views/graph_view.h"
#include "ui/views/inspector.h"
#include "ui/views/plots_view.h"
#include "ui/views/spectrum_plot.h"
#include "ui/views/timeline_view.h"

namespace choros::ui {

AnalysisBinding::AnalysisBinding(Document* document, TimelineView* timeline, GraphView* graph,
                                 PlotsView* plots, Inspector* inspector, QObject* parent)
    : QObject(parent),
      document_(document),
      timeline_(timeline),
      graph_(graph),
      plots_(plots),
      inspector_(inspector) {
  connect(document_, &Document::takesChanged, this, &AnalysisBinding::refreshResult);
  connect(document_, &Document::resultChanged, this, &AnalysisBinding::refreshResult);
  connect(document_, &Document::currentTakeChanged, this, [this] {
    refreshSpectrum();
    refreshTimeline();
  });
  connect(document_, &Document::displayedClipChanged, this, &AnalysisBinding::refreshTimeline);
  connect(document_, &Document::fidelityChanged, this, &AnalysisBinding::refreshTimeline);
  connect(document_, &Document::currentFrameChanged, this, &AnalysisBinding::refreshFrame);
  connect(document_, &Document::selectedPatternChanged, this, &AnalysisBinding::refreshSelection);

  if (timeline_ != nullptr) {
    connect(timeline_, &TimelineView::frameScrubbed, document_, &Document::SetCurrentFrame);
    connect(timeline_, &TimelineView::patternClicked, document_, &Document::SetSelectedPattern);
  }
  if (graph_ != nullptr) {
    connect(graph_, &GraphView::nodeClicked, document_, &Document::SetSelectedPattern);
  }
  if (plots_ != nullptr) {
    connect(plots_->energy(), &EnergyPlot::pairClicked, document_, &Document::SetSelectedPattern);
    connect(document_, &Document::selectedJointChanged, plots_->channel(), &ChannelPlot::ShowJoint);
    connect(plots_->spectrum(), &SpectrumPlot::periodsPicked, this, [this](int periods) {
      PipelineSettings settings = document_->settings();
      settings.segmentation.periods = periods;
      settings.segmentation.period_s.reset();
      EditOperations::ChangeSettings(*document_, settings, PipelineStage::kSegmentation,
                                     EditOperations::SettingsText(SettingGroup::kSegmentation));
    });
    connect(plots_, &QTabWidget::currentChanged, this, [this] {
      if (stitching_plot_stale_) refreshStitchingPlot();
    });
  }
  if (inspector_ != nullptr) {
    inspector_->SetSettings(document_->settings());
    connect(inspector_, &Inspector::settingsChanged, this,
            [this](const PipelineSettings& settings, SettingGroup group) {
              // Undoable: one step per group, quick successive edits merge (ui/commands).
              EditOperations::ChangeSettings(*document_, settings, StageOf(group),
                                             EditOperations::SettingsText(group),
                                             static_cast<int>(group));
            });
  }
  refreshResult();
}

double AnalysisBinding::takeFrameRate() const {
  const Take* take = document_->current_take_ptr();
  return take != nullptr && take->clip ? take->clip->frame_rate_hz : 30.0;
}

void AnalysisBinding::refreshResult() {
  const std::shared_ptr<const PipelineResult>& result = document_->result();
  refreshTimeline();
  refreshSpectrum();
  int pattern_count = 0;
  if (result) {
    for (const std::vector<int>& b : result->boundaries) {
      pattern_count += std::max(0, static_cast<int>(b.size()) - 1);
    }
  }
  if (inspector_ != nullptr) {
    inspector_->SetFrameRate(takeFrameRate());
    inspector_->SetPatternCount(pattern_count);
  }
  if (graph_ != nullptr) {
    if (result && result->dance) {
      graph_->SetGraph(
          MakeGraphViewData(*result->dance, document_->settings().synthesis.graph.max_degree));
      graph_->SetWalk(result->dance->walk.patterns);
    } else {
      graph_->SetGraph({});
      graph_->SetWalk({});
    }
  }
  if (plots_ != nullptr) {
    plots_->energy()->SetEnergies(result ? MakePairEnergyData(*result)
                                         : std::vector<PairEnergyData>());
    stitching_plot_stale_ = true;
    refreshStitchingPlot();
  }
  refreshSelection(document_->selected_pattern());
  refreshFrame(document_->current_frame());
}

void AnalysisBinding::refreshTimeline() {
  if (timeline_ == nullptr) return;
  std::vector<std::string> names;
  std::vector<int> frame_counts;
  for (int t = 0; t < static_cast<int>(document_->takes().size()); ++t) {
    names.push_back(document_->TakeName(t).toStdString());
    const Take& take = document_->takes()[static_cast<size_t>(t)];
    frame_counts.push_back(take.clip ? take.clip->frame_count() : 0);
  }
  TimelineData data =
      MakeTimelineData(names, frame_counts, takeFrameRate(), document_->result().get());
  if (document_->result() && document_->result()->dance) {
    AddSeamQuality(*document_->result()->dance, document_->fidelity().get(), data);
  }
  const bool has_dance = !data.tracks.empty() && data.tracks.back().synthesised;
  timeline_->SetData(std::move(data));
  timeline_->SetActiveTrack(document_->showing_dance() && has_dance
                                ? static_cast<int>(document_->takes().size())
                                : document_->current_take());
  timeline_->SetPlayheadFrame(document_->current_frame());
}

void AnalysisBinding::refreshSpectrum() {
  if (plots_ == nullptr) return;
  const std::shared_ptr<const PipelineResult>& result = document_->result();
  const int take = document_->current_take();
  if (result && take >= 0 && take < static_cast<int>(result->segmentations.size())) {
    const SegmentationSettings& settings = document_->settings().segmentation;
    plots_->spectrum()->SetSpectrum(
        MakeSpectrumData(result->segmentations[static_cast<size_t>(take)], takeFrameRate(),
                         settings.periods.has_value() || settings.period_s.has_value()));
    return;
  }
  plots_->spectrum()->SetSpectrum({});
}

void AnalysisBinding::refreshStitchingPlot() {
  if (plots_ == nullptr) return;
  // Re-assembling the dance costs a fraction of a synthesis run: only when the tab is shown.
  if (plots_->currentWidget() != plots_->channel()) return;
  stitching_plot_stale_ = false;
  const std::shared_ptr<const PipelineResult>& result = document_->result();
  if (result && result->dance) {
    const std::shared_ptr<const Dance>& dance = result->dance;
    const SynthesisSettings& settings = document_->settings().synthesis;
    AssemblySettings assembly = settings.assembly;
    assembly.up_axis = settings.graph.up_axis;
    // "Before": the patterns as cut (the same cuts as the dance), every seam's step visible.
    assembly.seam_blend_s = 0.0;
    if (settings.stitch.transition == SeamTransition::kInertialize) {
      assembly.seam_search_s = settings.stitch.cut_search_s;
    }
    Result<AssembledDance> before =
        AssembleDance(dance->patterns, dance->walk.patterns, dance->clip.frame_count(),
                      settings.target_frames, assembly, TaskContext(), dance->sources.get());
    std::shared_ptr<const Clip> after(dance, &dance->clip);
    plots_->channel()->SetSignals(
        before.ok() ? std::make_shared<const Clip>(std::move(before.value().clip)) : nullptr, after,
        dance->seams);
    return;
  }
  plots_->channel()->SetSignals(nullptr, nullptr, {});
}

void AnalysisBinding::refreshFrame(int frame) {
  if (timeline_ != nullptr) timeline_->SetPlayheadFrame(frame);
  const bool dance = document_->showing_dance();
  if (plots_ != nullptr) plots_->channel()->SetPlayheadFrame(dance ? frame : -1);
  if (graph_ != nullptr) {
    int index = -1;
    const std::shared_ptr<const PipelineResult>& result = document_->result();
    if (dance && result && result->dance) {
      const std::vector<int>& seams = result->dance->seams;
      index = static_cast<int>(std::upper_bound(seams.begin(), seams.end(), frame) - seams.begin());
    }
    graph_->SetCurrentWalkIndex(index);
  }
}

void AnalysisBinding::refreshSelection(int pattern) {
  if (timeline_ != nullptr) timeline_->SetSelectedPattern(pattern);
  if (graph_ != nullptr) graph_->SetSelectedPattern(pattern);
}

}  // namespace choros::ui
