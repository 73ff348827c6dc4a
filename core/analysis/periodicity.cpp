#include "core/analysis/periodicity.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "core/base/fftw_lock.h"

namespace choros::internal {
namespace {

// Smallest size >= n whose prime factors are 2, 3 and 5 (fast FFTW sizes).
int FastSize(int n) {
  for (int size = std::max(1, n);; ++size) {
    int rest = size;
    for (int p : {2, 3, 5}) {
      while (rest % p == 0) rest /= p;
    }
    if (rest == 1) return size;
  }
}

}  // namespace

std::vector<double> Autocorrelation(const Eigen::Ref<const Eigen::MatrixXd>& signal, int max_lag,
                                    int highpass_frames) {
  const int n = static_cast<int>(signal.rows());
  const int m = static_cast<int>(signal.cols());
  max_lag = std::clamp(max_lag, 0, std::max(0, n - 1));
  std::vector<double> r(static_cast<size_t>(max_lag + 1), 0.0);
  if (n == 0 || m == 0) return r;
  const int padded = FastSize(n + max_lag);  // no circular wrap for lags <= max_lag
  const int bins = padded / 2 + 1;
  double* real = fftw_alloc_real(static_cast<size_t>(padded));
  fftw_complex* spectrum = fftw_alloc_complex(static_cast<size_t>(bins));
  fftw_plan forward, backward;
  {
    std::lock_guard<std::mutex> lock(FftwPlannerMutex());
    forward = fftw_plan_dft_r2c_1d(padded, real, spectrum, FFTW_ESTIMATE);
    backward = fftw_plan_dft_c2r_1d(padded, spectrum, real, FFTW_ESTIMATE);
  }
  std::vector<double> power(static_cast<size_t>(bins), 0.0);
  std::vector<double> energy_prefix(static_cast<size_t>(n + 1), 0.0);  // sum over columns of x^2
  std::vector<double> x(static_cast<size_t>(n)), prefix(static_cast<size_t>(n + 1));
  for (int c = 0; c < m; ++c) {
    prefix[0] = 0.0;
    for (int t = 0; t < n; ++t)
      prefix[static_cast<size_t>(t + 1)] = prefix[static_cast<size_t>(t)] + signal(t, c);
    const int half = highpass_frames > 1 ? highpass_frames / 2 : n;
    for (int t = 0; t < n; ++t) {
      const int a = std::max(0, t - half), b = std::min(n, t + half + 1);
      x[static_cast<size_t>(t)] =
          signal(t, c) -
          (prefix[static_cast<size_t>(b)] - prefix[static_cast<size_t>(a)]) / (b - a);
    }
    std::fill(real, real + padded, 0.0);
    for (int t = 0; t < n; ++t) {
      real[t] = x[static_cast<size_t>(t)];
      energy_prefix[static_cast<size_t>(t + 1)] +=
          x[static_cast<size_t>(t)] * x[static_cast<size_t>(t)];
    }
    fftw_execute(forward);
    for (int k = 0; k < bins; ++k)
      power[static_cast<size_t>(k)] +=
          spectrum[k][0] * spectrum[k][0] + spectrum[k][1] * spectrum[k][1];
  }
  for (int k = 0; k < bins; ++k) {
    spectrum[k][0] = power[static_cast<size_t>(k)];
    spectrum[k][1] = 0.0;
  }
  fftw_execute(backward);
  // energy_prefix holds per-frame energies; turn it into a running sum.
  for (int t = 0; t < n; ++t)
    energy_prefix[static_cast<size_t>(t + 1)] += energy_prefix[static_cast<size_t>(t)];
  const double total = energy_prefix[static_cast<size_t>(n)];
  for (int l = 0; l <= max_lag; ++l) {
    const double head = energy_prefix[static_cast<size_t>(n - l)];
    const double tail = total - energy_prefix[static_cast<size_t>(l)];
    const double denominator = std::sqrt(head * tail);
    r[static_cast<size_t>(l)] =
        denominator > 1e-300 * padded ? real[l] / padded / denominator : 0.0;
  }
  {
    std::lock_guard<std::mutex> lock(FftwPlannerMutex());
    fftw_destroy_plan(forward);
    fftw_destroy_plan(backward);
  }
  fftw_free(real);
  fftw_free(spectrum);
  return r;
}

Eigen::MatrixXd VelocityForPeriodicity(const Eigen::Ref<const Eigen::MatrixXd>& signal,
                                       double rate_hz) {
  const Eigen::Index n = signal.rows();
  const Eigen::Index d = std::max<Eigen::Index>(1, std::lround(0.1 * rate_hz));
  Eigen::MatrixXd out(n, signal.cols());
  for (Eigen::Index t = 0; t < n; ++t) {
    out.row(t) = signal.row(std::min(n - 1, t + d)) - signal.row(std::max<Eigen::Index>(0, t - d));
  }
  return out;
}

std::vector<int> AutocorrelationPeaks(const std::vector<double>& r, int min_lag, int max_lag) {
  std::vector<int> peaks;
  const int last = static_cast<int>(r.size()) - 2;
  for (int l = std::max(1, min_lag); l <= std::min(max_lag, last); ++l) {
    const double here = r[static_cast<size_t>(l)];
    if (here > 0.0 && here > r[static_cast<size_t>(l - 1)] && here >= r[static_cast<size_t>(l + 1)])
      peaks.push_back(l);
  }
  return peaks;
}

double RefineLag(const std::vector<double>& r, int lag) {
  if (lag < 1 || lag + 1 >= static_cast<int>(r.size())) return lag;
  const double ym = r[static_cast<size_t>(lag - 1)], y0 = r[static_cast<size_t>(lag)],
               yp = r[static_cast<size_t>(lag + 1)];
  const double denominator = ym - 2.0 * y0 + yp;
  if (!(std::abs(denominator) > 0.0)) return lag;
  return lag + std::clamp(0.5 * (ym - yp) / denominator, -0.5, 0.5);
}

}  // namespace choros::internal
