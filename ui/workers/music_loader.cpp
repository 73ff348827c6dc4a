#include "ui/workers/music_loader.h"

#include <algorithm>
#include <cmath>

#include "core/project/pipeline.h"
#include "core/tempo/audio_file.h"

namespace choros::ui {

WaveformPeaks WaveformPeaks::Build(const std::vector<float>& samples, double sample_rate_hz) {
  WaveformPeaks peaks;
  if (samples.empty() || !(sample_rate_hz > 0.0)) return peaks;
  peaks.sample_rate_hz_ = sample_rate_hz;
  peaks.sample_count_ = static_cast<long long>(samples.size());
  Level base;
  base.bin_samples = kBaseBinSamples;
  const size_t bins = (samples.size() + kBaseBinSamples - 1) / kBaseBinSamples;
  base.min.resize(bins);
  base.max.resize(bins);
  for (size_t bin = 0; bin < bins; ++bin) {
    const size_t begin = bin * kBaseBinSamples;
    const size_t end = std::min(samples.size(), begin + kBaseBinSamples);
    const auto [lo, hi] = std::minmax_element(samples.begin() + static_cast<long>(begin),
                                              samples.begin() + static_cast<long>(end));
    base.min[bin] = *lo;
    base.max[bin] = *hi;
  }
  peaks.levels_.push_back(std::move(base));
  while (peaks.levels_.back().min.size() > 1) {
    const Level& fine = peaks.levels_.back();
    Level coarse;
    coarse.bin_samples = fine.bin_samples * kLevelFactor;
    const size_t coarse_bins = (fine.min.size() + kLevelFactor - 1) / kLevelFactor;
    coarse.min.resize(coarse_bins);
    coarse.max.resize(coarse_bins);
    for (size_t bin = 0; bin < coarse_bins; ++bin) {
      const size_t begin = bin * kLevelFactor;
      const size_t end = std::min(fine.min.size(), begin + kLevelFactor);
      coarse.min[bin] = *std::min_element(fine.min.begin() + static_cast<long>(begin),
                                          fine.min.begin() + static_cast<long>(end));
      coarse.max[bin] = *std::max_element(fine.max.begin() + static_cast<long>(begin),
                                          fine.max.begin() + static_cast<long>(end));
    }
    peaks.levels_.push_back(std::move(coarse));
  }
  return peaks;
}

double WaveformPeaks::duration_s() const {
  return sample_rate_hz_ > 0.0 ? static_cast<double>(sample_count_) / sample_rate_hz_ : 0.0;
}

std::pair<float, float> WaveformPeaks::Range(double begin_s, double end_s) const {
  if (levels_.empty() || !(end_s > begin_s)) return {0.0F, 0.0F};
  const double first_sample = std::max(0.0, begin_s * sample_rate_hz_);
  const double end_sample = std::min(static_cast<double>(sample_count_), end_s * sample_rate_hz_);
  if (!(end_sample > first_sample)) return {0.0F, 0.0F};
  // The coarsest level whose bins are no wider than the range: at most ~2 * kLevelFactor bins.
  const double span = end_sample - first_sample;
  size_t level = 0;
  while (level + 1 < levels_.size() &&
         static_cast<double>(levels_[level + 1].bin_samples) <= span) {
    ++level;
  }
  const Level& l = levels_[level];
  const auto first_bin = static_cast<size_t>(first_sample / static_cast<double>(l.bin_samples));
  auto end_bin = static_cast<size_t>(std::ceil(end_sample / static_cast<double>(l.bin_samples)));
  end_bin = std::clamp(end_bin, first_bin + 1, l.min.size());
  if (first_bin >= l.min.size()) return {0.0F, 0.0F};
  float lo = l.min[first_bin];
  float hi = l.max[first_bin];
  for (size_t bin = first_bin + 1; bin < end_bin; ++bin) {
    lo = std::min(lo, l.min[bin]);
    hi = std::max(hi, l.max[bin]);
  }
  return {lo, hi};
}

Result<MusicData> LoadMusicData(const MusicSettings& music, const TaskContext& task,
                                const MusicData* reuse, MusicAnalysisCache* cache) {
  if (music.path.empty()) return MakeError("no music file given");
  if (Status valid = music.Validate(); !valid) return valid.error();
  const bool keep_waveform = reuse != nullptr && reuse->path == music.path && !reuse->peaks.empty();
  MusicData data;
  if (keep_waveform) {
    data.path = reuse->path;
    data.duration_s = reuse->duration_s;
    data.sample_rate_hz = reuse->sample_rate_hz;
    data.peaks = reuse->peaks;
  }
  // Decoded again for the analysis even when the waveform is kept: the samples are not held
  // between loads (a song is tens of megabytes of floats, its peaks a few hundred kilobytes).
  Result<tempo::AudioSignal> signal = tempo::ReadAudioMono(music.path);
  if (!signal) return signal.error();
  if (task.Cancelled()) return CancelledError();
  task.Report(0.25);
  if (!keep_waveform) {
    data.path = music.path;
    data.duration_s =
        signal->file_duration_s > 0.0 ? signal->file_duration_s : signal->duration_s();
    data.sample_rate_hz = signal->sample_rate_hz;
    data.peaks = WaveformPeaks::Build(signal->samples, signal->sample_rate_hz);
  }
  if (task.Cancelled()) return CancelledError();
  task.Report(0.3);
  // The same calls as tempo::AnalyzeTempoFile (which RunProject makes through AnalyzeMusic).
  const tempo::TempoSettings settings = MusicTempoSettings(music);
  if (Status valid = settings.Validate(); !valid) return valid.error();
  const TaskContext analysis_task = task.Sub(0.3, 1.0);
  auto analyse = [&]() -> Result<tempo::TempoAnalysis> {
    return tempo::AnalyzeTempo(*signal, music.path, settings, analysis_task);
  };
  if (cache != nullptr) {
    Result<std::shared_ptr<const MusicAnalysis>> shared =
        cache->GetOrCompute(music, analyse, analysis_task);
    if (!shared) return shared.error();
    data.analysis = std::move(shared).value();
  } else {
    Result<tempo::TempoAnalysis> tempo = analyse();
    if (!tempo) return tempo.error();
    data.analysis = MusicAnalysis::Of(music, std::move(tempo).value());
  }
  task.Report(1.0);
  return data;
}

std::vector<int> DownbeatIndices(const std::vector<double>& beat_times_s, double downbeat_s,
                                 int beats_per_pattern) {
  std::vector<int> indices;
  if (beats_per_pattern <= 0 || beat_times_s.empty()) return indices;
  int origin = 0;
  if (downbeat_s > 0.0) {
    const auto it = std::lower_bound(beat_times_s.begin(), beat_times_s.end(), downbeat_s);
    origin = static_cast<int>(it - beat_times_s.begin());
    if (origin == static_cast<int>(beat_times_s.size()) ||
        (origin > 0 && downbeat_s - beat_times_s[static_cast<size_t>(origin) - 1] <
                           beat_times_s[static_cast<size_t>(origin)] - downbeat_s)) {
      --origin;
    }
  }
  for (int i = origin % beats_per_pattern; i < static_cast<int>(beat_times_s.size());
       i += beats_per_pattern) {
    indices.push_back(i);
  }
  return indices;
}

}  // namespace choros::ui
