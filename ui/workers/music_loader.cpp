#include "ui/workers/music_loader.h"

#include <algorithm>
#include <cmath>

#include "core/project/pipeline.h"
#include "core/tempo/audio_file.h"

namespace choros::ui {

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
