#include "ui/models/core_adapters.h"

#include <algorithm>
#include <cmath>

namespace choros::ui {

PipelineStage StageOf(ParameterGroup group) {
  return group == ParameterGroup::kSegmentation ? PipelineStage::kSegmentation
                                                : PipelineStage::kSynthesis;
}

void ApplyToSettings(const PipelineParameters& parameters, double frame_rate_hz,
                     PipelineSettings& settings) {
  const SegmentationParameters& s = parameters.segmentation;
  SegmentationSettings& seg = settings.segmentation;
  seg.periods = s.periods_override > 0 ? std::optional<int>(s.periods_override) : std::nullopt;
  seg.period_s = s.periods_override <= 0 && s.period_override_s > 0.0
                     ? std::optional<double>(s.period_override_s)
                     : std::nullopt;
  seg.tolerance = s.period_tolerance_fraction;
  seg.distance = s.distance == SegmentDistance::kLagMse ? choros::SegmentDistance::kLag
                                                        : choros::SegmentDistance::kResample;
  seg.free_start = s.free_start;
  seg.lead_in_speed = s.lead_in_speed;
  seg.period.min_period_s = s.min_period_s;
  seg.period.max_period_s = s.max_period_s;
  seg.step_weight = s.step_weight;
  SynthesisSettings& syn = settings.synthesis;
  syn.output_frames = parameters.output.LengthFrames(frame_rate_hz);  // 0 = all takes together
  syn.graph.max_degree = parameters.graph.max_degree;
  syn.graph.min_out_degree = parameters.graph.min_out_degree;
  syn.graph.heading_invariant = parameters.graph.heading_invariant;
  syn.walk.seed = parameters.walk.seed;
  syn.walk.start_pattern = parameters.walk.start_pattern >= 0
                               ? std::optional<int>(parameters.walk.start_pattern)
                               : std::nullopt;
  syn.walk.tie_break = parameters.walk.tie_break == WalkTieBreak::kSeededRandom
                           ? TieBreak::kSeededRandom
                           : TieBreak::kCheapest;
  static_assert(static_cast<int>(StitchTransition::kInertialize) ==
                    static_cast<int>(SeamTransition::kInertialize) &&
                static_cast<int>(StitchTransition::kRaisedCosine) ==
                    static_cast<int>(SeamTransition::kRaisedCosine) &&
                static_cast<int>(StitchTransition::kEulerLowPass) ==
                    static_cast<int>(SeamTransition::kEulerLowPass));
  syn.stitch.transition = static_cast<SeamTransition>(parameters.stitching.transition);
  syn.stitch.transition_s = parameters.stitching.transition_s;
  syn.walk.loop = parameters.walk.loop;
  syn.root_motion = parameters.output.root_motion;
  syn.stitch.denoise = parameters.stitching.denoise;
  syn.stitch.foot_lock = parameters.stitching.foot_lock;
  syn.stitch.root_orientation_cutoff_hz = parameters.stitching.root_orientation_cutoff_hz;
  syn.stitch.root_translation_cutoff_hz = parameters.stitching.root_translation_cutoff_hz;
  syn.stitch.joint_cutoff_hz = parameters.stitching.joint_cutoff_hz;
  syn.assembly.in_place = parameters.stitching.in_place;
  const BeatSyncParameters& b = parameters.beat_sync;
  if (b.has_music()) {
    MusicSettings music;
    music.path = b.music_path;
    music.beat_sync = b.enabled;
    if (b.bpm_override > 0.0) music.bpm = b.bpm_override;
    music.tempo_factor = b.tempo_factor;
    if (b.beats_per_pattern > 0) music.beats_per_pattern = b.beats_per_pattern;
    music.beat_locked = b.beat_locked;
    music.downbeat_s = b.downbeat_s;
    settings.music = music;
  } else if (settings.music && !settings.music->path.empty()) {
    settings.music.reset();  // a tempo without a file (from a CLI project) is kept
  }
  (void)parameters;
  (void)frame_rate_hz;
  (void)settings;
}

PipelineParameters FromSettings(const PipelineSettings& settings, double frame_rate_hz) {
  PipelineParameters p;
  const SegmentationSettings& seg = settings.segmentation;
  p.segmentation.periods_override = seg.periods.value_or(0);
  p.segmentation.period_override_s = seg.period_s.value_or(0.0);
  p.segmentation.period_tolerance_fraction = seg.tolerance;
  p.segmentation.distance = seg.distance == choros::SegmentDistance::kLag
                                ? SegmentDistance::kLagMse
                                : SegmentDistance::kResampleMse;
  p.segmentation.free_start = seg.free_start;
  p.segmentation.lead_in_speed = seg.lead_in_speed;
  p.segmentation.min_period_s = seg.period.min_period_s;
  p.segmentation.max_period_s = seg.period.max_period_s;
  p.segmentation.step_weight = seg.step_weight;
  const SynthesisSettings& syn = settings.synthesis;
  p.output.length_s =
      syn.output_frames > 0 && frame_rate_hz > 0.0 ? syn.output_frames / frame_rate_hz : 0.0;
  p.graph.max_degree = syn.graph.max_degree;
  p.graph.min_out_degree = syn.graph.min_out_degree;
  p.graph.heading_invariant = syn.graph.heading_invariant;
  p.walk.seed = static_cast<std::uint32_t>(syn.walk.seed);
  p.walk.start_pattern = syn.walk.start_pattern.value_or(-1);
  p.walk.tie_break = syn.walk.tie_break == TieBreak::kSeededRandom ? WalkTieBreak::kSeededRandom
                                                                   : WalkTieBreak::kCheapest;
  p.stitching.transition = static_cast<StitchTransition>(syn.stitch.transition);
  p.stitching.transition_s = syn.stitch.transition_s;
  p.walk.loop = syn.walk.loop;
  p.output.root_motion = syn.root_motion;
  p.stitching.denoise = syn.stitch.denoise;
  p.stitching.foot_lock = syn.stitch.foot_lock;
  p.stitching.root_orientation_cutoff_hz = syn.stitch.root_orientation_cutoff_hz;
  p.stitching.root_translation_cutoff_hz = syn.stitch.root_translation_cutoff_hz;
  p.stitching.joint_cutoff_hz = syn.stitch.joint_cutoff_hz;
  p.stitching.in_place = syn.assembly.in_place;
  if (settings.music && !settings.music->path.empty()) {
    const MusicSettings& music = *settings.music;
    p.beat_sync.music_path = music.path;
    p.beat_sync.enabled = music.beat_sync;
    p.beat_sync.bpm_override = music.bpm.value_or(0.0);
    p.beat_sync.tempo_factor = music.tempo_factor;
    p.beat_sync.beats_per_pattern = music.beats_per_pattern.value_or(0);
    p.beat_sync.beat_locked = music.beat_locked;
    p.beat_sync.downbeat_s = music.downbeat_s;
  }
  (void)settings;
  (void)frame_rate_hz;
  return p;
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
  (void)result;
  return energies;
}

}  // namespace choros::ui
