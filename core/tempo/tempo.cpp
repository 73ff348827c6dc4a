#include "core/tempo/tempo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace choros::tempo {
namespace {

std::string FormatSeconds(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f s", seconds);
  return buffer;
}

}  // namespace

Status TempoSettings::Validate() const {
  if (Status s = excerpt.Validate(); !s) return s;
  if (Status s = onset.Validate(); !s) return s;
  if (Status s = estimator.Validate(); !s) return s;
  if (Status s = beats.Validate(); !s) return s;
  if (!std::isfinite(manual_bpm) || manual_bpm < 0.0 || manual_bpm > 1000.0) {
    return MakeError("manual tempo must be in (0, 1000] BPM (0 = estimate it)");
  }
  if (tempo_factor != 0.5 && tempo_factor != 1.0 && tempo_factor != 2.0) {
    return MakeError("tempo correction factor must be 0.5, 1 or 2");
  }
  if (!(min_duration_s >= 0.0)) return MakeError("minimum audio duration must be >= 0 seconds");
  return Status::Ok();
}

double RefineBpmFromBeats(const std::vector<double> &beat_times_s, double approximate_bpm) {
  if (beat_times_s.size() < 4 || !(approximate_bpm > 0.0)) return approximate_bpm;
  // Theil-Sen: the median of the pairwise slopes, robust to a few misplaced
  // beats at the ends. Pairs at least a quarter of the span apart (short pairs
  // carry little information).
  const double period_s = 60.0 / approximate_bpm;
  std::vector<double> index(beat_times_s.size());
  for (size_t i = 0; i < beat_times_s.size(); ++i) {
    index[i] = std::round((beat_times_s[i] - beat_times_s.front()) / period_s);
  }
  const double min_separation = std::max(1.0, std::floor(index.back() / 4.0));
  std::vector<double> slopes;
  for (size_t i = 0; i < index.size(); ++i) {
    for (size_t j = i + 1; j < index.size(); ++j) {
      if (index[j] - index[i] >= min_separation) {
        slopes.push_back((beat_times_s[j] - beat_times_s[i]) / (index[j] - index[i]));
      }
    }
  }
  if (slopes.empty()) return approximate_bpm;
  std::nth_element(slopes.begin(), slopes.begin() + slopes.size() / 2, slopes.end());
  const double slope_s = slopes[slopes.size() / 2];
  if (!(slope_s > 0.0)) return approximate_bpm;
  const double refined = 60.0 / slope_s;
  // A refinement is a small correction; anything larger means the beats are not
  // one grid.
  return std::abs(std::log(refined / approximate_bpm)) < 0.03 ? refined : approximate_bpm;
}

Result<TempoAnalysis> AnalyzeTempo(const AudioSignal &signal, const std::string &label,
                                   const TempoSettings &settings, const TaskContext &task) {
  if (Status valid = settings.Validate(); !valid) return valid.error();
  const double duration_s = signal.duration_s();
  if (duration_s < settings.min_duration_s) {
    return MakeFileError(label, 0, 0,
                         "audio is too short for tempo tracking: " + FormatSeconds(duration_s) +
                             " (at least " + FormatSeconds(settings.min_duration_s) + " needed)");
  }
  float peak = 0.0f;
  for (float s : signal.samples) peak = std::max(peak, std::abs(s));
  if (!(peak > 1e-5f)) {  // below -100 dBFS everywhere
    return MakeFileError(label, 0, 0, "no beats found: the audio is silent");
  }
  Result<OnsetEnvelope> envelope = ComputeOnsetEnvelope(signal, settings.onset, task.Sub(0.0, 0.7));
  if (!envelope) return envelope.error();
  // Mid-file excerpts start with sound, not silence: the first frames' rise is not an onset.
  if (signal.start_s > 0.0) {
    const auto lead =
        static_cast<size_t>(std::ceil(settings.onset.window_s * envelope->frame_rate_hz));
    for (size_t i = 0; i < std::min(lead, envelope->strength.size()); ++i)
      envelope->strength[i] = 0.0;
  }
  if (task.Cancelled()) return CancelledError();

  TempoAnalysis analysis;
  analysis.duration_s =
      signal.file_duration_s > 0.0 ? signal.file_duration_s : signal.start_s + duration_s;
  analysis.analysed_start_s = signal.start_s;
  analysis.analysed_duration_s = duration_s;
  double tracking_bpm = settings.manual_bpm;
  if (settings.manual_bpm > 0.0) {
    analysis.confidence = 1.0;
  } else {
    Result<TempoEstimate> estimate = EstimateTempo(*envelope, settings.estimator);
    if (!estimate) {
      return MakeFileError(label, 0, 0, "no beats found: " + estimate.error().message);
    }
    analysis.estimated_bpm = estimate->bpm;
    analysis.confidence = estimate->confidence;
    analysis.alternatives = estimate->alternatives;
    tracking_bpm = estimate->bpm * settings.tempo_factor;
  }
  task.Report(0.8);
  Result<std::vector<double>> beats = TrackBeats(*envelope, tracking_bpm, settings.beats);
  if (!beats) return MakeFileError(label, 0, 0, beats.error().message);
  analysis.beat_times_s = std::move(beats).value();
  for (double &t : analysis.beat_times_s) t += signal.start_s;
  analysis.bpm = settings.manual_bpm > 0.0
                     ? settings.manual_bpm
                     : RefineBpmFromBeats(analysis.beat_times_s, tracking_bpm);
  task.Report(1.0);
  return analysis;
}

Result<TempoAnalysis> AnalyzeTempoFile(const std::string &path, const TempoSettings &settings,
                                       const TaskContext &task) {
  if (Status valid = settings.Validate(); !valid) return valid.error();
  Result<AudioSignal> signal = ReadAudioMono(path, settings.excerpt);
  if (!signal) return signal.error();
  return AnalyzeTempo(*signal, path, settings, task);
}

}  // namespace choros::tempo
