#include "core/tempo/onset_envelope.h"

#include "core/base/fftw_lock.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>

namespace choros::tempo {
namespace {

// FFTW's planner is not thread-safe; plans are created and destroyed under the
// process-wide lock shared with the other modules.
std::mutex &FftwPlannerMutex() { return choros::FftwPlannerMutex(); }

double HzToMel(double hz) { return 2595.0 * std::log10(1.0 + hz / 700.0); }
double MelToHz(double mel) { return 700.0 * (std::pow(10.0, mel / 2595.0) - 1.0); }

// Triangular mel filters over the FFT bins: weights[band] holds (bin, weight)
// pairs.
struct MelFilter {
  std::vector<std::pair<int, float>> taps;
};

std::vector<MelFilter> MakeMelFilters(int bands, int fft_size, double sample_rate_hz, double min_hz,
                                      double max_hz) {
  const int bins = fft_size / 2 + 1;
  const double mel_lo = HzToMel(min_hz), mel_hi = HzToMel(max_hz);
  std::vector<double> edges_hz(static_cast<size_t>(bands) + 2);
  for (int i = 0; i < bands + 2; ++i) {
    edges_hz[i] = MelToHz(mel_lo + (mel_hi - mel_lo) * i / (bands + 1));
  }
  std::vector<MelFilter> filters(static_cast<size_t>(bands));
  for (int b = 0; b < bands; ++b) {
    const double lo = edges_hz[b], mid = edges_hz[b + 1], hi = edges_hz[b + 2];
    for (int k = 0; k < bins; ++k) {
      const double f = k * sample_rate_hz / fft_size;
      double w = 0.0;
      if (f > lo && f <= mid) w = (f - lo) / (mid - lo);
      if (f > mid && f < hi) w = (hi - f) / (hi - mid);
      if (w > 0.0) filters[b].taps.emplace_back(k, static_cast<float>(w));
    }
    // Low bands can be narrower than one bin: give them the nearest bin so no
    // band is empty.
    if (filters[b].taps.empty()) {
      const int nearest =
          std::clamp(static_cast<int>(std::lround(mid * fft_size / sample_rate_hz)), 0, bins - 1);
      filters[b].taps.emplace_back(nearest, 1.0f);
    }
  }
  return filters;
}

}  // namespace

Status OnsetSettings::Validate() const {
  if (!(hop_s > 0.0 && hop_s <= 0.1)) return MakeError("onset hop must be in (0, 0.1] seconds");
  if (!(window_s >= hop_s && window_s <= 0.5)) {
    return MakeError("onset window must be between the hop and 0.5 seconds");
  }
  if (mel_bands < 1 || mel_bands > 512) return MakeError("onset mel bands must be in [1, 512]");
  if (!(min_frequency_hz >= 0.0 && max_frequency_hz > min_frequency_hz)) {
    return MakeError("onset frequency range must satisfy 0 <= min < max (Hz)");
  }
  if (!(dynamic_range_db > 0.0)) return MakeError("onset dynamic range must be > 0 dB");
  return Status::Ok();
}

Result<OnsetEnvelope> ComputeOnsetEnvelope(const AudioSignal &signal, const OnsetSettings &settings,
                                           const TaskContext &task) {
  if (Status valid = settings.Validate(); !valid) return valid.error();
  if (signal.samples.empty() || !(signal.sample_rate_hz > 0.0)) {
    return MakeError("onset envelope needs a non-empty signal with a positive sample rate");
  }
  const double sr = signal.sample_rate_hz;
  const int hop = std::max(1, static_cast<int>(std::lround(settings.hop_s * sr)));
  // An even window of the requested length (not rounded up to a power of two: a
  // centred window's leading edge sees an onset early, so a longer window would
  // bias beats early).
  const int fft_size =
      std::max(16, 2 * static_cast<int>(std::lround(settings.window_s * sr / 2.0)));
  const int bins = fft_size / 2 + 1;
  const double max_hz = std::min(settings.max_frequency_hz, sr / 2.0);
  const double min_hz = std::min(settings.min_frequency_hz, max_hz / 2.0);
  const std::vector<MelFilter> filters =
      MakeMelFilters(settings.mel_bands, fft_size, sr, min_hz, max_hz);

  std::vector<float> window(static_cast<size_t>(fft_size));
  for (int i = 0; i < fft_size; ++i) {
    window[i] = static_cast<float>(0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / fft_size));
  }
  float *in = fftwf_alloc_real(static_cast<size_t>(fft_size));
  fftwf_complex *out = fftwf_alloc_complex(static_cast<size_t>(bins));
  fftwf_plan plan;
  {
    std::lock_guard<std::mutex> lock(FftwPlannerMutex());
    plan = fftwf_plan_dft_r2c_1d(fft_size, in, out, FFTW_ESTIMATE);
  }

  const auto n = static_cast<long>(signal.samples.size());
  const long frames = n / hop + 1;
  const int bands = settings.mel_bands;
  std::vector<float> mel_db(static_cast<size_t>(frames * bands));
  std::vector<float> power(static_cast<size_t>(bins));
  float max_db = -1000.0f;
  bool cancelled = false;
  for (long f = 0; f < frames; ++f) {
    if (f % 2048 == 0) {
      if (task.Cancelled()) {
        cancelled = true;
        break;
      }
      task.Report(static_cast<double>(f) / frames);
    }
    const long first = f * hop - fft_size / 2;  // centred frames
    for (int i = 0; i < fft_size; ++i) {
      const long s = first + i;
      in[i] = (s >= 0 && s < n) ? signal.samples[s] * window[i] : 0.0f;
    }
    fftwf_execute(plan);
    for (int k = 0; k < bins; ++k) power[k] = out[k][0] * out[k][0] + out[k][1] * out[k][1];
    for (int b = 0; b < bands; ++b) {
      float e = 0.0f;
      for (const auto &[bin, w] : filters[b].taps) e += w * power[bin];
      const float db = 10.0f * std::log10(std::max(e, 1e-12f));
      mel_db[f * bands + b] = db;
      max_db = std::max(max_db, db);
    }
  }
  {
    std::lock_guard<std::mutex> lock(FftwPlannerMutex());
    fftwf_destroy_plan(plan);
  }
  fftwf_free(in);
  fftwf_free(out);
  if (cancelled) return CancelledError();

  const float floor_db = max_db - static_cast<float>(settings.dynamic_range_db);
  for (float &v : mel_db) v = std::max(v, floor_db);
  OnsetEnvelope envelope;
  envelope.frame_rate_hz = sr / hop;
  envelope.strength.assign(static_cast<size_t>(frames), 0.0);
  // Before the first frame is silence (the floor), so sound at time 0 is an onset too.
  for (long f = 0; f < frames; ++f) {
    double flux = 0.0;
    for (int b = 0; b < bands; ++b) {
      const float previous = f > 0 ? mel_db[(f - 1) * bands + b] : floor_db;
      flux += std::max(0.0f, mel_db[f * bands + b] - previous);
    }
    envelope.strength[f] = flux / bands;
  }
  task.Report(1.0);
  return envelope;
}

}  // namespace choros::tempo
