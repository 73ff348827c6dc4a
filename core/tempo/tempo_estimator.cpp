#include "core/tempo/tempo_estimator.h"

#include <algorithm>
#include <cmath>

namespace choros::tempo {
namespace {

constexpr double kGridStep = 0.001;  // log-grid spacing of candidate tempi (natural log units)
constexpr int kMaxHarmonics = 8;
constexpr double kFamilyShortestLagS = 0.125;  // family members span [0.125 s, 4 s)
constexpr int kFamilyMembers = 5;
constexpr double kHalfTempoTolerance = 0.7;

// Linear interpolation of the autocorrelation at a fractional lag (0 outside
// the table).
double Interpolate(const std::vector<double> &acf, double lag) {
  if (lag < 0.0) return 0.0;
  const auto i = static_cast<size_t>(lag);
  if (i + 1 >= acf.size()) return 0.0;
  const double frac = lag - static_cast<double>(i);
  return acf[i] * (1.0 - frac) + acf[i + 1] * frac;
}

struct Comb {
  double on = 0.0;
  double off = 0.0;
};

Comb ReadComb(const std::vector<double> &acf, double period_frames) {
  const double max_lag = static_cast<double>(acf.size() - 2);
  Comb comb;
  int count = 0;
  for (int k = 1; k <= kMaxHarmonics && k * period_frames <= max_lag; ++k) {
    comb.on += Interpolate(acf, k * period_frames);
    comb.off += Interpolate(acf, (k - 0.5) * period_frames);
    ++count;
  }
  if (count > 0) {
    comb.on /= count;
    comb.off /= count;
  }
  return comb;
}

// Octave-invariant metrical comb: the mean of A over the period's octave family
// {2^m p0 : m = 0..4} with p0 in [kFamilyShortestLagS, 2 kFamilyShortestLagS).
// Periods that are not a power-of-two multiple of the music's beat grid (3/2,
// 5/4, 4/3 of the beat) include off-grid members and score low.
double FamilyScore(const std::vector<double> &acf, double period_frames, double base_lo_frames) {
  double p0 = period_frames;
  while (p0 >= 2.0 * base_lo_frames) p0 /= 2.0;
  while (p0 < base_lo_frames) p0 *= 2.0;
  double sum = 0.0;
  for (int m = 0; m < kFamilyMembers; ++m) sum += Interpolate(acf, p0 * (1 << m));
  return sum / kFamilyMembers;
}

// Periodicity at the period minus a penalty when the half-period offsets are
// nearly as strong (then the period is twice the real beat: a metronome at 180
// BPM is not 90 BPM).
double OctaveScore(const std::vector<double> &acf, double period_frames) {
  const Comb comb = ReadComb(acf, period_frames);
  return std::max(0.0, comb.on - std::max(0.0, comb.off - kHalfTempoTolerance * comb.on));
}

// Sub-grid position of a peak of `values` at `index` (vertex of the parabola
// through 3 points).
double RefinePeak(const std::vector<double> &values, int index) {
  if (index <= 0 || index + 1 >= static_cast<int>(values.size())) return index;
  const double a = values[index - 1], b = values[index], c = values[index + 1];
  const double denom = a - 2.0 * b + c;
  if (!(denom < 0.0)) return index;
  return index + std::clamp(0.5 * (a - c) / denom, -0.5, 0.5);
}

std::vector<double> GaussianSmooth(const std::vector<double> &values, double sigma_frames) {
  if (!(sigma_frames > 0.0)) return values;
  const long radius = static_cast<long>(std::ceil(3.0 * sigma_frames));
  std::vector<double> kernel(static_cast<size_t>(2 * radius + 1));
  for (long k = -radius; k <= radius; ++k) {
    kernel[k + radius] = std::exp(-0.5 * (k / sigma_frames) * (k / sigma_frames));
  }
  const auto n = static_cast<long>(values.size());
  std::vector<double> out(values.size(), 0.0);
  for (long i = 0; i < n; ++i) {
    double sum = 0.0, weight = 0.0;
    for (long k = std::max(-radius, -i); k <= radius && i + k < n; ++k) {
      sum += kernel[k + radius] * values[i + k];
      weight += kernel[k + radius];
    }
    out[i] = sum / weight;
  }
  return out;
}

}  // namespace

Status TempoEstimatorSettings::Validate() const {
  if (!(bpm_min >= 10.0 && bpm_max > bpm_min && bpm_max <= 1000.0)) {
    return MakeError("tempo range must satisfy 10 <= bpm-min < bpm-max <= 1000 BPM");
  }
  if (!(prior_center_bpm > 0.0) || !(prior_width_octaves > 0.0)) {
    return MakeError("tempo prior centre (BPM) and width (octaves) must be > 0");
  }
  if (!(max_lag_s > 0.0) || !(detrend_window_s > 0.0)) {
    return MakeError("tempo max lag and detrend window must be > 0 seconds");
  }
  if (!(smoothing_s >= 0.0)) return MakeError("tempo envelope smoothing must be >= 0 seconds");
  return Status::Ok();
}

std::vector<double> DetrendEnvelope(const std::vector<double> &strength, int window_frames) {
  const auto n = static_cast<long>(strength.size());
  std::vector<double> prefix(static_cast<size_t>(n) + 1, 0.0);
  for (long i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + strength[i];
  const long half = std::max(1, window_frames / 2);
  std::vector<double> out(static_cast<size_t>(n));
  for (long i = 0; i < n; ++i) {
    const long lo = std::max(0L, i - half), hi = std::min(n, i + half + 1);
    out[i] = strength[i] - (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
  }
  return out;
}

Result<TempoEstimate> EstimateTempo(const OnsetEnvelope &envelope,
                                    const TempoEstimatorSettings &settings) {
  if (Status valid = settings.Validate(); !valid) return valid.error();
  const double fps = envelope.frame_rate_hz;
  const auto n = static_cast<long>(envelope.strength.size());
  const double longest_period_frames = 60.0 * fps / settings.bpm_min;
  if (!(fps > 0.0) || n < static_cast<long>(2.0 * longest_period_frames) + 2) {
    return MakeError(
        "onset envelope is too short to estimate a tempo (need "
        "two beats at bpm-min)");
  }
  // Detrended, then smoothed by a Gaussian (timing jitter of real playing; also
  // keeps the narrow autocorrelation peaks of clicks readable at fractional
  // lags).
  const std::vector<double> detrended = DetrendEnvelope(
      envelope.strength, static_cast<int>(std::lround(settings.detrend_window_s * fps)));
  const std::vector<double> x = GaussianSmooth(detrended, settings.smoothing_s * fps);

  // Autocorrelation, normalised so A(0) = 1 and corrected for the shrinking
  // overlap at long lags.
  const long max_lag =
      std::min(n - 1, std::max(static_cast<long>(std::ceil(settings.max_lag_s * fps)),
                               static_cast<long>(std::ceil(2.0 * longest_period_frames))) +
                          2);
  double energy = 0.0;
  for (double v : x) energy += v * v;
  energy /= static_cast<double>(n);
  if (!(energy > 1e-12)) return MakeError("onset envelope has no variation (silence)");
  std::vector<double> acf(static_cast<size_t>(max_lag) + 1, 0.0);
  for (long lag = 0; lag <= max_lag; ++lag) {
    double sum = 0.0;
    for (long i = lag; i < n; ++i) sum += x[i] * x[i - lag];
    acf[lag] = sum / static_cast<double>(n - lag) / energy;
  }

  // Stage 1, metrical family: the octave-invariant comb F over one octave of
  // base periods.
  const double base_lo_frames = kFamilyShortestLagS * fps;
  const int family_count = static_cast<int>(std::floor(std::log(2.0) / kGridStep));
  std::vector<double> family(static_cast<size_t>(family_count));
  for (int i = 0; i < family_count; ++i) {
    family[i] = FamilyScore(acf, base_lo_frames * std::exp(i * kGridStep), base_lo_frames);
  }
  const int best_family =
      static_cast<int>(std::max_element(family.begin(), family.end()) - family.begin());
  const double base_period_frames =
      base_lo_frames * std::exp(RefinePeak(family, best_family) * kGridStep);

  // Stage 2, octave: among the family's tempi in range, the best prior * (on -
  // half-tempo penalty).
  const auto prior = [&](double bpm) {
    const double octaves =
        std::log2(bpm / settings.prior_center_bpm) / settings.prior_width_octaves;
    return std::exp(-0.5 * octaves * octaves);
  };
  const auto octave_score = [&](double bpm) {
    return prior(bpm) * OctaveScore(acf, 60.0 * fps / bpm);
  };
  std::vector<TempoCandidate> octaves;
  for (double period = base_period_frames; 60.0 * fps / period >= settings.bpm_min; period *= 2.0) {
    const double bpm = 60.0 * fps / period;
    if (bpm <= settings.bpm_max) octaves.push_back({bpm, octave_score(bpm)});
  }
  if (octaves.empty()) {  // a range narrower than an octave that misses the
                          // family: best in range
    double best_bpm = settings.bpm_min, best_score = -1.0;
    for (double bpm = settings.bpm_min; bpm <= settings.bpm_max; bpm *= std::exp(kGridStep)) {
      const double score = FamilyScore(acf, 60.0 * fps / bpm, base_lo_frames) * prior(bpm);
      if (score > best_score) {
        best_score = score;
        best_bpm = bpm;
      }
    }
    octaves.push_back({best_bpm, octave_score(best_bpm)});
  }
  std::sort(octaves.begin(), octaves.end(),
            [](const TempoCandidate &a, const TempoCandidate &b) { return a.score > b.score; });
  if (!(octaves.front().score > 0.0) || !(family[best_family] > 0.0)) {
    return MakeError("onset envelope has no periodicity");
  }

  // Stage 3, precision: the peak of the long comb within +-2 % of the chosen
  // tempo.
  const double chosen = octaves.front().bpm;
  const int steps = static_cast<int>(std::ceil(0.02 / kGridStep));
  std::vector<double> fine(static_cast<size_t>(2 * steps + 1));
  for (int i = -steps; i <= steps; ++i) {
    fine[i + steps] = ReadComb(acf, 60.0 * fps / (chosen * std::exp(i * kGridStep))).on;
  }
  const int fine_best = static_cast<int>(std::max_element(fine.begin(), fine.end()) - fine.begin());
  TempoEstimate estimate;
  estimate.bpm = chosen * std::exp((RefinePeak(fine, fine_best) - steps) * kGridStep);
  estimate.confidence = std::clamp(fine[fine_best], 0.0, 1.0);

  // Alternatives: the other octaves, then the best tempo of the runner-up
  // family.
  const double best_score = octaves.front().score;
  for (size_t i = 1; i < octaves.size(); ++i) {
    estimate.alternatives.push_back({octaves[i].bpm, octaves[i].score / best_score});
  }
  int runner_up = -1;
  for (int i = 0; i < family_count; ++i) {
    const int prev = (i + family_count - 1) % family_count, next = (i + 1) % family_count;
    if (family[i] < family[prev] || family[i] < family[next]) continue;
    const double distance = std::abs(i - best_family) * kGridStep;
    if (std::min(distance, std::log(2.0) - distance) < 0.03) continue;
    if (runner_up < 0 || family[i] > family[runner_up]) runner_up = i;
  }
  if (runner_up >= 0) {
    double best_bpm = 0.0, best_alt = -1.0;
    for (double period = base_lo_frames * std::exp(runner_up * kGridStep);
         60.0 * fps / period >= settings.bpm_min; period *= 2.0) {
      const double bpm = 60.0 * fps / period;
      if (bpm <= settings.bpm_max && octave_score(bpm) > best_alt) {
        best_alt = octave_score(bpm);
        best_bpm = bpm;
      }
    }
    // Scores compare family * octave evidence, so another family's tempo is weighed fairly.
    const double family_ratio = family[runner_up] / family[best_family];
    if (best_bpm > 0.0) {
      estimate.alternatives.push_back({best_bpm, family_ratio * best_alt / best_score});
    }
  }
  std::sort(estimate.alternatives.begin(), estimate.alternatives.end(),
            [](const TempoCandidate &a, const TempoCandidate &b) { return a.score > b.score; });
  if (estimate.alternatives.size() > 4) estimate.alternatives.resize(4);
  return estimate;
}

}  // namespace choros::tempo
