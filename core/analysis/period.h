// Number of periods from the FFT amplitude of the segmentation signal (ALGORITHM.md section 2).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/base/result.h"

namespace choros {

struct PeriodSettings {
  double min_period_s = 0.8;   // shortest period searched (upper end of the bin band)
  double max_period_s = 12.0;  // longest period searched (lower end of the bin band)
  // Autocorrelation confirmation [ours]. Real takes have a pink spectrum (slow drift and
  // posture changes), so the plain maximum of A(k) tends to the longest period allowed. With this
  // set, the period is the shortest lag in the band, at most n / 2, whose autocorrelation peak is
  // within `autocorrelation_margin` of the highest one (a multiple of the period correlates about
  // as well as the period, a mirrored half such as a walking step less); the FFT peak nearest to
  // that lag (within one bin) refines it. Without a positive autocorrelation peak in the band the
  // plain FFT maximum is used.
  bool confirm_with_autocorrelation = true;
  double autocorrelation_margin = 0.1;  // finite, in [0, 1]
  [[nodiscard]] Status Validate()
      const;  // finite, 0 < min_period_s < max_period_s, margin in [0, 1]
  friend bool operator==(const PeriodSettings&, const PeriodSettings&) = default;
};

struct SpectralPeak {
  int bin = 0;                 // k: exactly k cycles in the n analysed frames
  double cycles = 0.0;         // parabolic refinement of `bin`, fractional cycles
  double amplitude = 0.0;      // A(bin)
  double period_frames = 0.0;  // n / cycles
  // Highest autocorrelation r(l) at the lags of this bin, l in [n / (bin + 0.5), n / (bin - 0.5)]
  // (0 when none is computed): how well the motion repeats after one such period.
  double autocorrelation = 0.0;
};

struct Spectrum {
  int frame_count = 0;            // n
  std::vector<double> amplitude;  // A(k) = sum_i |X_i(k)| for k = 0..n/2 (channel means removed)
  int min_bin = 0;                // search band [min_bin, max_bin], inclusive
  int max_bin = 0;
  // p_fft: argmax of A over the band, or with confirm_with_autocorrelation the bin of the
  // autocorrelation-confirmed period.
  int peak_bin = 0;
  double refined_cycles = 0.0;         // c^ (parabolic interpolation around peak_bin)
  double nominal_period_frames = 0.0;  // P^ = n / c^
  double peak_autocorrelation = 0.0;   // SpectralPeak::autocorrelation of peak_bin
  int amplitude_peak_bin = 0;  // argmax of A over the band (equal to peak_bin without confirmation)
  // Other local maxima of A in the band (peak_bin excluded), strongest first, at most 8: typically
  // harmonics (the step instead of the whole figure) the user may pick instead.
  std::vector<SpectralPeak> alternatives;
  // r(l) for lags l = 0..size-1 analysed frames (empty without confirmation); see PeriodSettings.
  std::vector<double> autocorrelation;
};

// `signal` is frames x channels (e.g. PrepareSegmentationSignal). Errors (exact text):
//  - "the clip is too short: N frames (S s) cannot hold two periods of at least MIN s"
//  - "the clip is motionless: no spectral peak between MIN s and MAX s"
//  - with confirm_with_autocorrelation, when no lag of the band (up to half the clip) repeats but
//    a shorter one does clearly (r >= 0.5): "no period between MIN s and MAX s: the motion repeats
//    every S s, below the minimum period; lower the minimum period or set the period to S s"
//  - invalid settings, non-finite signal, frame rate not finite and > 0.
Result<Spectrum> EstimatePeriod(const Eigen::MatrixXd& signal, double frame_rate_hz,
                                const PeriodSettings& settings = {});

}  // namespace choros
