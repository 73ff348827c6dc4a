#include "ui/data/music_data.h"

#include <algorithm>
#include <cmath>

namespace choros::ui {

WaveformPeaks WaveformPeaks::Build(const std::vector<float>& samples, double sample_rate_hz) {
  WaveformPeaks peaks;
  if (samples.empty() || !(sample_rate_hz > 0.0)) return peaks;
  peaks.sample_rate_hz_ = sample_rate_hz;
  peaks.sample_count_ = static_cast<long long>(samples.size());
  Level base;
  base.bin_samples = kBaseBinSamples;
  const size_t bins = (samples.size() + kBaseBinSamples - 1) / kBaseBinSamples;
  base.min.resize(bins);
  base.max.resize(bins);
  for (size_t bin = 0; bin < bins; ++bin) {
    const size_t begin = bin * kBaseBinSamples;
    const size_t end = std::min(samples.size(), begin + kBaseBinSamples);
    const auto [lo, hi] = std::minmax_element(samples.begin() + static_cast<long>(begin),
                                              samples.begin() + static_cast<long>(end));
    base.min[bin] = *lo;
    base.max[bin] = *hi;
  }
  peaks.levels_.push_back(std::move(base));
  while (peaks.levels_.back().min.size() > 1) {
    const Level& fine = peaks.levels_.back();
    Level coarse;
    coarse.bin_samples = fine.bin_samples * kLevelFactor;
    const size_t coarse_bins = (fine.min.size() + kLevelFactor - 1) / kLevelFactor;
    coarse.min.resize(coarse_bins);
    coarse.max.resize(coarse_bins);
    for (size_t bin = 0; bin < coarse_bins; ++bin) {
      const size_t begin = bin * kLevelFactor;
      const size_t end = std::min(fine.min.size(), begin + kLevelFactor);
      coarse.min[bin] = *std::min_element(fine.min.begin() + static_cast<long>(begin),
                                          fine.min.begin() + static_cast<long>(end));
      coarse.max[bin] = *std::max_element(fine.max.begin() + static_cast<long>(begin),
                                          fine.max.begin() + static_cast<long>(end));
    }
    peaks.levels_.push_back(std::move(coarse));
  }
  return peaks;
}

double WaveformPeaks::duration_s() const {
  return sample_rate_hz_ > 0.0 ? static_cast<double>(sample_count_) / sample_rate_hz_ : 0.0;
}

std::pair<float, float> WaveformPeaks::Range(double begin_s, double end_s) const {
  if (levels_.empty() || !(end_s > begin_s)) return {0.0F, 0.0F};
  const double first_sample = std::max(0.0, begin_s * sample_rate_hz_);
  const double end_sample = std::min(static_cast<double>(sample_count_), end_s * sample_rate_hz_);
  if (!(end_sample > first_sample)) return {0.0F, 0.0F};
  // The coarsest level whose bins are no wider than the range: at most ~2 * kLevelFactor bins.
  const double span = end_sample - first_sample;
  size_t level = 0;
  while (level + 1 < levels_.size() &&
         static_cast<double>(levels_[level + 1].bin_samples) <= span) {
    ++level;
  }
  const Level& l = levels_[level];
  const auto first_bin = static_cast<size_t>(first_sample / static_cast<double>(l.bin_samples));
  auto end_bin = static_cast<size_t>(std::ceil(end_sample / static_cast<double>(l.bin_samples)));
  end_bin = std::clamp(end_bin, first_bin + 1, l.min.size());
  if (first_bin >= l.min.size()) return {0.0F, 0.0F};
  float lo = l.min[first_bin];
  float hi = l.max[first_bin];
  for (size_t bin = first_bin + 1; bin < end_bin; ++bin) {
    lo = std::min(lo, l.min[bin]);
    hi = std::max(hi, l.max[bin]);
  }
  return {lo, hi};
}

}  // namespace choros::ui
