// Onset strength envelope: how much new spectral energy appears at each
// instant. This is the novelty signal both the tempo estimator and the beat
// tracker work on.
//
// Method (spectral flux on a log-mel spectrogram, as in Ellis 2007 and
// librosa's onset_strength): centred Hann frames of ~23 ms every ~5 ms,
// magnitude spectrum (FFTW), 64 triangular mel bands from 30 Hz to min(11 kHz,
// Nyquist), power in dB floored 80 dB below the loudest cell, then the
// half-wave rectified frame-to-frame increase averaged over bands.
#pragma once

#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/tempo/audio_file.h"

namespace choros::tempo {

struct OnsetSettings {
  double hop_s = 0.005;     // envelope sample spacing, seconds (rounded to whole
                            // audio samples)
  double window_s = 0.023;  // analysis window, seconds (rounded to an even sample count)
  int mel_bands = 64;
  double min_frequency_hz = 30.0;
  double max_frequency_hz = 11000.0;  // clamped to the Nyquist frequency
  double dynamic_range_db = 80.0;
  [[nodiscard]] Status Validate() const;
};

struct OnsetEnvelope {
  // strength[i] describes the audio around time i / frame_rate_hz (relative to
  // the signal start).
  std::vector<double> strength;
  double frame_rate_hz = 0.0;

  [[nodiscard]] double TimeOfFrame(double frame) const { return frame / frame_rate_hz; }
};

// Fails only on invalid settings, an empty signal or cancellation.
Result<OnsetEnvelope> ComputeOnsetEnvelope(const AudioSignal &signal, const OnsetSettings &settings,
                                           const TaskContext &task = {});

}  // namespace choros::tempo
