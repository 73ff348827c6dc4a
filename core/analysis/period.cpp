#include "core/analysis/period.h"

#include "core/analysis/periodicity.h"
#include "core/base/fftw_lock.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <numbers>
#include <string>

namespace choros {
namespace {

std::string FormatSeconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", seconds);
  return text;
}

// FFTW's planner is not thread-safe (only execution is): one process-wide lock for every module.
std::mutex& PlannerMutex() { return FftwPlannerMutex(); }

// Autocorrelation confirmation without a peak in the band: a peak at least this high at a lag
// shorter than the band (but at least kShortestRepeatS) means the motion's period is below the
// band.
constexpr double kShortestRepeatS = 0.25;
constexpr double kClearRepeatCorrelation = 0.5;

// Vertex offset of the parabola through (-1, ym), (0, y0), (1, yp), clamped to [-0.5, 0.5].
double ParabolicOffset(double ym, double y0, double yp) {
  const double denominator = ym - 2.0 * y0 + yp;
  if (!(std::abs(denominator) > 0.0)) return 0.0;
  return std::clamp(0.5 * (ym - yp) / denominator, -0.5, 0.5);
}

}  // namespace

Status PeriodSettings::Validate() const {
  if (!std::isfinite(min_period_s) || !std::isfinite(max_period_s) || min_period_s <= 0.0) {
    return MakeError("period band: min and max period must be finite and > 0 s");
  }
  if (min_period_s >= max_period_s) {
    return MakeError("period band: min period (" + FormatSeconds(min_period_s) +
                     " s) must be shorter than max period (" + FormatSeconds(max_period_s) + " s)");
  }
  if (!std::isfinite(autocorrelation_margin) || autocorrelation_margin < 0.0 ||
      autocorrelation_margin > 1.0) {
    return MakeError("the autocorrelation margin must be between 0 and 1");
  }
  return Status::Ok();
}

Result<Spectrum> EstimatePeriod(const Eigen::MatrixXd& signal, double frame_rate_hz,
                                const PeriodSettings& settings) {
  if (Status s = settings.Validate(); !s) return s.error();
  if (!std::isfinite(frame_rate_hz) || frame_rate_hz <= 0.0) {
    return MakeError("frame rate must be finite and > 0 Hz");
  }
  if (signal.cols() == 0) return MakeError("the signal has no channels");
  if (!signal.allFinite()) return MakeError("the signal contains non-finite values");
  const int n = static_cast<int>(signal.rows());
  const double duration_s = n / frame_rate_hz;
  // The longest period searched must span at least two frames, or no bin up to Nyquist (n / 2)
  // lies in the band. Checked first, so the bin bounds below fit an int.
  if (!(settings.max_period_s * frame_rate_hz >= 2.0)) {
    return MakeError("the frame rate is too low for the period band: one frame every " +
                     FormatSeconds(1.0 / frame_rate_hz) + " s, so the longest period searched (" +
                     FormatSeconds(settings.max_period_s) + " s) spans fewer than 2 frames");
  }
  // Bin k = k cycles in n frames: period n / k frames = n / (k fps) seconds. Clamped to Nyquist
  // in double, before the conversion to int.
  const int bins = n / 2 + 1;
  const int max_bin = static_cast<int>(
      std::min<double>(bins - 1, std::floor(n / (frame_rate_hz * settings.min_period_s) + 1e-9)));
  const int min_bin =
      std::max(2, static_cast<int>(std::ceil(n / (frame_rate_hz * settings.max_period_s) - 1e-9)));
  if (max_bin < 2 || max_bin < min_bin) {
    return MakeError("the clip is too short: " + std::to_string(n) + " frames (" +
                     FormatSeconds(duration_s) + " s) cannot hold two periods of at least " +
                     FormatSeconds(settings.min_period_s) + " s");
  }

  // One channel at a time through one plan: memory a few frames long whatever the channel count
  // (all channels at once took four frames x channels buffers, 218 MB for an hour at 30 fps).
  // Sums run over the channels in the same order as before, so the figures are the same.
  const int m = static_cast<int>(signal.cols());
  struct FftwFree {
    void operator()(void* p) const { fftw_free(p); }
  };
  const std::unique_ptr<double, FftwFree> in(fftw_alloc_real(static_cast<size_t>(n)));
  const std::unique_ptr<double, FftwFree> windowed_in(fftw_alloc_real(static_cast<size_t>(n)));
  const std::unique_ptr<fftw_complex, FftwFree> out(fftw_alloc_complex(static_cast<size_t>(bins)));
  const std::unique_ptr<fftw_complex, FftwFree> windowed_out(
      fftw_alloc_complex(static_cast<size_t>(bins)));
  if (!in || !windowed_in || !out || !windowed_out) {
    return MakeError("not enough memory for the spectrum of " + std::to_string(n) + " frames");
  }
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    plan = fftw_plan_dft_r2c_1d(n, in.get(), out.get(), FFTW_ESTIMATE);
  }
  if (plan == nullptr) return MakeError("the FFT of " + std::to_string(n) + " frames failed");
  // Hann window, used only to refine peak positions: with the rectangular window the parabola
  // through |X| is biased by up to a third of a bin.
  std::vector<double> hann(static_cast<size_t>(n));
  for (int t = 0; t < n; ++t) {
    hann[static_cast<size_t>(t)] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * t / n);
  }
  std::vector<double> windowed(static_cast<size_t>(bins), 0.0);
  Spectrum spectrum;
  spectrum.frame_count = n;
  spectrum.amplitude.assign(static_cast<size_t>(bins), 0.0);
  double total_energy = 0.0;
  for (int c = 0; c < m; ++c) {
    const double mean = signal.col(c).mean();
    for (int t = 0; t < n; ++t) {
      in.get()[t] = signal(t, c) - mean;
      windowed_in.get()[t] = hann[static_cast<size_t>(t)] * in.get()[t];
    }
    fftw_execute(plan);
    fftw_execute_dft_r2c(plan, windowed_in.get(), windowed_out.get());
    for (int k = 0; k < bins; ++k) {
      const fftw_complex& x = windowed_out.get()[k];
      windowed[static_cast<size_t>(k)] += std::hypot(x[0], x[1]);
      const fftw_complex& y = out.get()[k];
      spectrum.amplitude[static_cast<size_t>(k)] += std::hypot(y[0], y[1]);
    }
    for (int t = 0; t < n; ++t) total_energy += in.get()[t] * in.get()[t];
  }
  {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    fftw_destroy_plan(plan);
  }

  const int hi = std::min(max_bin, bins - 1);
  spectrum.min_bin = min_bin;
  spectrum.max_bin = hi;
  const std::vector<double>& a = spectrum.amplitude;
  int peak = min_bin;
  for (int k = min_bin; k <= hi; ++k) {
    if (a[static_cast<size_t>(k)] > a[static_cast<size_t>(peak)]) peak = k;
  }
  // Motionless: an RMS below 1e-6 degrees (or no amplitude at all in the band).
  const double rms = std::sqrt(total_energy / (static_cast<double>(n) * m));
  if (rms < 1e-6 || !(a[static_cast<size_t>(peak)] > 1e-9 * n)) {
    return MakeError("the clip is motionless: no spectral peak between " +
                     FormatSeconds(settings.min_period_s) + " s and " +
                     FormatSeconds(settings.max_period_s) + " s");
  }
  auto refine = [&](int k) {
    SpectralPeak p;
    p.bin = k;
    p.amplitude = a[static_cast<size_t>(k)];
    // Parabola through the log of the windowed amplitudes (exact for a Gaussian peak shape).
    const auto log_w = [&](int bin) {
      return std::log(std::max(windowed[static_cast<size_t>(bin)], 1e-300));
    };
    const double offset =
        (k > 0 && k + 1 < bins) ? ParabolicOffset(log_w(k - 1), log_w(k), log_w(k + 1)) : 0.0;
    // Kept inside the band: at its edge the parabola can point past it (1.5 cycles at min_bin 2,
    // a period of two thirds of the clip that no two periods can cover).
    p.cycles = std::clamp(k + offset, static_cast<double>(min_bin),
                          static_cast<double>(std::max(min_bin, hi)));
    p.period_frames = n / p.cycles;
    return p;
  };
  spectrum.amplitude_peak_bin = peak;
  std::vector<int> local_maxima;  // of A in the band, the argmax included
  for (int k = min_bin; k <= hi; ++k) {
    const double left = k > 0 ? a[static_cast<size_t>(k - 1)] : 0.0;
    const double right = k + 1 < bins ? a[static_cast<size_t>(k + 1)] : 0.0;
    const double here = a[static_cast<size_t>(k)];
    if (k == peak || (here > left && here >= right)) local_maxima.push_back(k);
  }
  SpectralPeak main_peak = refine(peak);
  if (settings.confirm_with_autocorrelation) {
    const int min_lag =
        std::max(2, static_cast<int>(std::ceil(settings.min_period_s * frame_rate_hz - 1e-9)));
    const int max_lag =
        std::min(n / 2, static_cast<int>(std::floor(settings.max_period_s * frame_rate_hz + 1e-9)));
    const int highpass = static_cast<int>(std::lround(settings.max_period_s * frame_rate_hz));
    spectrum.autocorrelation = internal::Autocorrelation(
        internal::VelocityForPeriodicity(signal, frame_rate_hz), max_lag + 1, highpass);
    const std::vector<double>& r = spectrum.autocorrelation;
    const std::vector<int> lags = internal::AutocorrelationPeaks(r, min_lag, max_lag);
    if (lags.empty()) {
      // Nothing repeats within the band. A motion that repeats clearly at a shorter lag (a run
      // cycle of 0.73 s against the 0.8 s default) would otherwise get the FFT maximum at the band
      // edge: a period the motion does not have. Say what the motion does instead.
      const int shortest =
          std::max(2, static_cast<int>(std::lround(kShortestRepeatS * frame_rate_hz)));
      for (int lag : internal::AutocorrelationPeaks(r, shortest, min_lag - 1)) {
        if (r[static_cast<size_t>(lag)] < kClearRepeatCorrelation) continue;
        const double seconds = internal::RefineLag(r, lag) / frame_rate_hz;
        return MakeError(
            "no period between " + FormatSeconds(settings.min_period_s) + " s and " +
            FormatSeconds(max_lag / frame_rate_hz) + " s: the motion repeats every " +
            FormatSeconds(seconds) +
            " s, below the minimum period; lower the minimum period or set the period to " +
            FormatSeconds(seconds) + " s");
      }
    }
    double best = 0.0;
    for (int lag : lags) best = std::max(best, r[static_cast<size_t>(lag)]);
    for (int lag : lags) {
      if (r[static_cast<size_t>(lag)] < best - settings.autocorrelation_margin) continue;
      // The shortest lag that correlates about as well as the best one.
      const double cycles = n / internal::RefineLag(r, lag);
      int nearest = -1;
      for (int k : local_maxima) {
        if (std::abs(k - cycles) <= 1.0 &&
            (nearest < 0 || std::abs(k - cycles) < std::abs(nearest - cycles)))
          nearest = k;
      }
      if (nearest >= 0) {
        main_peak = refine(nearest);
      } else {
        main_peak.bin = std::clamp(static_cast<int>(std::lround(cycles)), min_bin, hi);
        main_peak.amplitude = a[static_cast<size_t>(main_peak.bin)];
        main_peak.cycles = cycles;
        main_peak.period_frames = n / cycles;
      }
      break;
    }
  }
  // Highest r at the lags of bin k.
  const auto bin_autocorrelation = [&](int k) {
    const std::vector<double>& r = spectrum.autocorrelation;
    if (r.empty()) return 0.0;
    const int lo = std::max(1, static_cast<int>(std::ceil(n / (k + 0.5))));
    const int hi_lag =
        std::min(static_cast<int>(r.size()) - 1, static_cast<int>(std::floor(n / (k - 0.5))));
    double best = lo <= hi_lag ? r[static_cast<size_t>(lo)] : 0.0;
    for (int l = lo; l <= hi_lag; ++l) best = std::max(best, r[static_cast<size_t>(l)]);
    return best;
  };
  main_peak.autocorrelation = bin_autocorrelation(main_peak.bin);
  spectrum.peak_bin = main_peak.bin;
  spectrum.refined_cycles = main_peak.cycles;
  spectrum.nominal_period_frames = main_peak.period_frames;
  spectrum.peak_autocorrelation = main_peak.autocorrelation;
  for (int k : local_maxima) {
    if (k == main_peak.bin) continue;
    SpectralPeak alternative = refine(k);
    alternative.autocorrelation = bin_autocorrelation(k);
    spectrum.alternatives.push_back(alternative);
  }
  std::stable_sort(
      spectrum.alternatives.begin(), spectrum.alternatives.end(),
      [](const SpectralPeak& x, const SpectralPeak& y) { return x.amplitude > y.amplitude; });
  if (spectrum.alternatives.size() > 8) spectrum.alternatives.resize(8);
  return spectrum;
}

}  // namespace choros
