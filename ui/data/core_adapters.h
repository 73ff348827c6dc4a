// Conversions between the core / pipeline types and the analysis views' plain data, so the views
// stay testable without a pipeline run and the main window wires them with one call each.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/project/settings.h"
#include "core/project/staged_pipeline.h"
#include "ui/data/view_data.h"

namespace choros::ui {

// The stage a change of `group` re-runs (segmentation changes re-run everything).
PipelineStage StageOf(SettingGroup group);

// One track per take (its patterns as clips) and, with a dance, a synthesised track.
TimelineData MakeTimelineData(const std::vector<std::string>& take_names,
                              const std::vector<int>& take_frame_counts, double frame_rate_hz,
                              const PipelineResult* result);

GraphViewData MakeGraphViewData(const Dance& dance, int max_degree);
// `period_overridden`: the settings fixed p or the period length (SegmentationSettings::periods /
// period_s), so the plot says p is the user's rather than the spectrum's.
SpectrumData MakeSpectrumData(const Segmentation& segmentation, double frame_rate_hz,
                              bool period_overridden = false);
// Per take: the pair energies of its segmentation with the id of its first pattern.
std::vector<PairEnergyData> MakePairEnergyData(const PipelineResult& result);

}  // namespace choros::ui
