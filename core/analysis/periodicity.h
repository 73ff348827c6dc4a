// Internal: autocorrelation of multichannel signals, used to confirm the period peak
// (period.cpp) and to weight joints by how periodic they are (signals.cpp).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace choros::internal {

// Normalised autocorrelation of the columns of `signal` taken together, for lags 0..max_lag:
//   r(l) = sum_c sum_t x_c(t) x_c(t + l) / sqrt(E_head(l) E_tail(l)),
// E_head(l) and E_tail(l) the energies of the first and last n - l frames (so a lag is not
// penalised for overlapping less). x_c is the column minus its centred moving average over
// `highpass_frames` frames (slow drift removed; <= 1 = only the mean removed). r(0) = 1; a lag
// without energy gives 0. max_lag is clamped to n - 1. Uses FFTW (planner under the shared lock).
std::vector<double> Autocorrelation(const Eigen::Ref<const Eigen::MatrixXd>& signal, int max_lag,
                                    int highpass_frames);

// x(t + d) - x(t - d) per column (clamped at the ends), d = max(1, round(0.1 s * rate)): a
// band-pass that whitens the pink spectrum of real motion (drift and random-walk posture changes
// vanish, noise above fps / (2 d) is damped) while a periodic motion keeps its period.
Eigen::MatrixXd VelocityForPeriodicity(const Eigen::Ref<const Eigen::MatrixXd>& signal,
                                       double rate_hz);

// Local maxima of r in [min_lag, max_lag] (r(l) > r(l-1) and r(l) >= r(l+1)) with r > 0, as lags.
std::vector<int> AutocorrelationPeaks(const std::vector<double>& r, int min_lag, int max_lag);

// Lag of the parabola vertex through (l-1, l, l+1), clamped to l +- 0.5.
double RefineLag(const std::vector<double>& r, int lag);

}  // namespace choros::internal
