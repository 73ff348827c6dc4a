#include "ui/data/core_adapters.h"

#include <algorithm>
#include <cmath>

namespace choros::ui {

PipelineStage StageOf(SettingGroup group) {
  return group == SettingGroup::kSegmentation ? PipelineStage::kSegmentation
                                              : PipelineStage::kSynthesis;
}

TimelineData MakeTimelineData(const std::vector<std::string>& take_names,
                              const std::vector<int>& take_frame_counts, double frame_rate_hz,
                              const PipelineResult* result) {
  TimelineData data;
  data.frame_rate_hz = frame_rate_hz > 0.0 ? frame_rate_hz : 30.0;
  for (size_t t = 0; t < take_names.size(); ++t) {
    TimelineTrack track;
    track.name = take_names[t];
    track.frame_count = t < take_frame_counts.size() ? take_frame_counts[t] : 0;
    if (result != nullptr && t < result->boundaries.size()) {
      const std::vector<int>& b = result->boundaries[t];
      for (size_t k = 1; k < b.size(); ++k) {
        const int id = result->PatternIdOf(static_cast<int>(t), static_cast<int>(k - 1));
        track.clips.push_back({id, b[k - 1], b[k]});
      }
    }
    data.tracks.push_back(std::move(track));
  }
  if (result != nullptr && result->dance) {
    const Dance& dance = *result->dance;
    TimelineTrack track;
    track.name = "Dance";
    track.synthesised = true;
    track.frame_count = dance.clip.frame_count();
    track.seam_frames = dance.seams;
    const std::vector<int>& walk = dance.walk.patterns;
    for (size_t i = 0; i < walk.size(); ++i) {
      const int begin =
          i == 0 ? 0 : (i - 1 < dance.seams.size() ? dance.seams[i - 1] : track.frame_count);
      const int end = i < dance.seams.size() ? dance.seams[i] : track.frame_count;
      if (end > begin) track.clips.push_back({walk[i], begin, end});
    }
    data.tracks.push_back(std::move(track));
  }
  return data;
}

GraphViewData MakeGraphViewData(const Dance& dance, int max_degree) {
  GraphViewData data;
  data.max_degree = max_degree;
  const MotionGraph& graph = dance.graph;
  for (const Pattern& pattern : dance.patterns.patterns) {
    const bool excluded = pattern.id < static_cast<int>(graph.excluded.size()) &&
                          graph.excluded[static_cast<size_t>(pattern.id)];
    data.nodes.push_back({pattern.id, pattern.take, pattern.frames.size(), excluded});
  }
  for (const GraphEdge& edge : graph.edges) {
    GraphEdgeOrigin origin = GraphEdgeOrigin::kAutomatic;
    if (edge.origin == EdgeOrigin::kRelaxed) origin = GraphEdgeOrigin::kRelaxed;
    if (edge.origin == EdgeOrigin::kUser) origin = GraphEdgeOrigin::kUser;
    data.edges.push_back({edge.from, edge.to, edge.cost, origin});
  }
  return data;
}

SpectrumData MakeSpectrumData(const Segmentation& segmentation, double frame_rate_hz,
                              bool period_overridden) {
  const Spectrum& spectrum = segmentation.spectrum;
  SpectrumData data;
  data.amplitude = spectrum.amplitude;
  data.frame_count = spectrum.frame_count;
  // The spectrum is over the analysed frames: a decimated take (120 fps analysed at 30 fps) has
  // frame_count / decimation of them, at frame_rate_hz / decimation.
  data.frame_rate_hz = frame_rate_hz / std::max(1, segmentation.decimation);
  data.search_begin_cycles = spectrum.min_bin;
  data.search_end_cycles = spectrum.max_bin + 1;  // inclusive band -> half-open
  data.chosen_periods = segmentation.periods;
  data.nominal_period_s =
      frame_rate_hz > 0.0 ? segmentation.nominal_period_frames / frame_rate_hz : 0.0;
  if (spectrum.peak_bin != segmentation.periods && spectrum.peak_bin > 0) {
    data.alternative_periods.push_back(spectrum.peak_bin);  // the FFT's own choice stays pickable
  }
  for (const SpectralPeak& peak : spectrum.alternatives) {
    if (peak.bin != segmentation.periods) data.alternative_periods.push_back(peak.bin);
  }
  data.tallest_periods = spectrum.amplitude_peak_bin;
  data.fft_periods = spectrum.peak_bin;
  using Choice = SpectrumData::Choice;
  if (period_overridden) {
    data.choice = Choice::kOverride;
  } else if (spectrum.peak_bin != spectrum.amplitude_peak_bin) {
    data.choice = Choice::kRepeats;
  } else if (segmentation.periods != spectrum.peak_bin) {
    data.choice = Choice::kSegmentation;
  }
  return data;
}

std::vector<PairEnergyData> MakePairEnergyData(const PipelineResult& result) {
  std::vector<PairEnergyData> energies;
  for (size_t t = 0; t < result.segmentations.size(); ++t) {
    energies.push_back({result.segmentations[t].pair_energies,
                        std::max(result.PatternIdOf(static_cast<int>(t), 0), 0)});
  }
  return energies;
}

}  // namespace choros::ui
