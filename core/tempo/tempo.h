// Tempo and beats of a piece of music: the one entry point the CLI and the
// editor call.
//
// Pipeline: decode (ReadAudioMono) -> onset envelope (spectral flux on a
// log-mel spectrogram) -> global tempo (comb over the envelope's
// autocorrelation with a log-Gaussian prior at 120 BPM, half-tempo penalty) ->
// optional manual tempo or x2 / /2 correction -> beat phase by dynamic
// programming (Ellis 2007) -> the reported BPM is refined by a robust
// (Theil-Sen) line through the tracked beats (their period over the whole
// excerpt, far finer than the envelope's 5 ms grid).
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/tempo/audio_file.h"
#include "core/tempo/beat_tracker.h"
#include "core/tempo/onset_envelope.h"
#include "core/tempo/tempo_estimator.h"

namespace choros::tempo {

struct TempoSettings {
  AudioReadOptions excerpt;  // analyse only part of the file (default: all of it)
  OnsetSettings onset;
  TempoEstimatorSettings estimator;
  BeatTrackerSettings beats;
  double manual_bpm = 0.0;      // > 0: use this tempo instead of estimating one
                                // (beats still tracked)
  double tempo_factor = 1.0;    // octave correction of the estimate: 0.5, 1 or 2
  double min_duration_s = 4.0;  // shorter audio is rejected ("too short")
  [[nodiscard]] Status Validate() const;
};

struct TempoAnalysis {
  double bpm = 0.0;            // final tempo (after correction / manual override and refinement)
  double estimated_bpm = 0.0;  // the estimator's tempo before any correction (0 when manual)
  double confidence = 0.0;     // in [0, 1], see TempoEstimate::confidence (1 for a manual tempo)
  std::vector<double> beat_times_s;  // in file time (seconds from the start of the file)
  std::vector<TempoCandidate> alternatives;
  double duration_s = 0.0;        // of the whole file
  double analysed_start_s = 0.0;  // the analysed excerpt, in file time
  double analysed_duration_s = 0.0;
};

// `label` names the audio in errors (usually its path).
Result<TempoAnalysis> AnalyzeTempo(const AudioSignal &signal, const std::string &label,
                                   const TempoSettings &settings, const TaskContext &task = {});

// Reads `path` (settings.excerpt selects a part) and analyses it. Errors name
// the file.
Result<TempoAnalysis> AnalyzeTempoFile(const std::string &path, const TempoSettings &settings,
                                       const TaskContext &task = {});

// Beats-per-minute from beat times: the robust (Theil-Sen) slope through (beat
// index, time), indices counted in periods of `approximate_bpm` so skipped
// beats do not bias it. Returns `approximate_bpm` when fewer than 4 beats are
// given.
double RefineBpmFromBeats(const std::vector<double> &beat_times_s, double approximate_bpm);

}  // namespace choros::tempo
