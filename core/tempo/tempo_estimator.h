// Global tempo of an onset envelope (one BPM for the whole excerpt).
//
// Method: the autocorrelation A(lag) of the detrended onset envelope over the
// whole excerpt, read through a comb for every candidate tempo on a 0.1 % log
// grid: with beat period tau,
//   on(tau)  = mean_k A(k tau),          k = 1..8 while k tau <= max_lag_s
//   off(tau) = mean_k A((k - 1/2) tau)
//   score    = prior(bpm) * max(0, on - off / 2)
// `on` rewards periodicity at tau and its multiples (precision grows with k),
// `off` penalises the half-tempo octave error (at twice the true period the
// half-period offsets land on real beats), and the log-Gaussian prior, centred
// on 120 BPM with a width of one octave, settles the remaining octave ambiguity
// the way listeners do. The best grid point is refined by a parabola.
#pragma once

#include <vector>

#include "core/base/result.h"
#include "core/tempo/onset_envelope.h"

namespace choros::tempo {

struct TempoEstimatorSettings {
  double bpm_min = 40.0;
  double bpm_max = 240.0;
  double prior_center_bpm = 120.0;
  double prior_width_octaves = 1.0;  // standard deviation of the log2-Gaussian prior
  double max_lag_s = 4.0;            // longest autocorrelation lag the comb reads
  double detrend_window_s = 1.0;     // moving-mean window subtracted from the envelope
  double smoothing_s = 0.01;         // Gaussian sigma applied to the envelope before correlating
  [[nodiscard]] Status Validate() const;
};

struct TempoCandidate {
  double bpm = 0.0;
  // Evidence (family comb x prior x octave score) relative to the chosen tempo; the chosen
  // family wins on its comb, so another family may exceed 1 on prior x octave alone.
  double score = 0.0;
};

struct TempoEstimate {
  double bpm = 0.0;
  // Periodicity of the onsets at the chosen beat period: on(tau) in [0, 1]; a
  // metronome gives ~1, dense music 0.2-0.6, noise ~0.
  double confidence = 0.0;
  std::vector<TempoCandidate> alternatives;  // other local maxima, strongest first (at most 4)
};

// Errors: invalid settings, an envelope too short for two periods of bpm_min,
// or one with no variation at all (silence).
Result<TempoEstimate> EstimateTempo(const OnsetEnvelope &envelope,
                                    const TempoEstimatorSettings &settings);

// The envelope minus its centred moving mean over `window_frames` (removes
// loudness drift).
std::vector<double> DetrendEnvelope(const std::vector<double> &strength, int window_frames);

}  // namespace choros::tempo
