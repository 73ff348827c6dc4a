#include "core/tempo/beat_tracker.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace choros::tempo {

Status BeatTrackerSettings::Validate() const {
  if (!(tightness > 0.0)) return MakeError("beat tracker tightness must be > 0");
  if (!(trim_fraction >= 0.0 && trim_fraction < 1.0)) {
    return MakeError("beat tracker trim fraction must be in [0, 1)");
  }
  return Status::Ok();
}

Result<std::vector<double>> TrackBeats(const OnsetEnvelope &envelope, double bpm,
                                       const BeatTrackerSettings &settings) {
  if (Status valid = settings.Validate(); !valid) return valid.error();
  if (!std::isfinite(bpm) || bpm <= 0.0) return MakeError("beat tracking needs a tempo > 0 BPM");
  const double fps = envelope.frame_rate_hz;
  const auto n = static_cast<long>(envelope.strength.size());
  const double period = 60.0 * fps / bpm;
  if (!(fps > 0.0) || period < 2.0)
    return MakeError("beat period is shorter than two envelope frames");
  if (n < 2) return MakeError("no beats found");

  // Normalise by the standard deviation, then smooth with a Gaussian of sigma =
  // period / 32.
  const double mean = std::accumulate(envelope.strength.begin(), envelope.strength.end(), 0.0) / n;
  double var = 0.0;
  for (double v : envelope.strength) var += (v - mean) * (v - mean);
  const double stddev = std::sqrt(var / n);
  if (!(stddev > 1e-12)) return MakeError("no beats found");
  const long radius = static_cast<long>(std::ceil(period));
  std::vector<double> kernel(static_cast<size_t>(2 * radius + 1));
  for (long k = -radius; k <= radius; ++k) {
    const double z = k * 32.0 / period;
    kernel[k + radius] = std::exp(-0.5 * z * z);
  }
  std::vector<double> local(static_cast<size_t>(n), 0.0);
  for (long i = 0; i < n; ++i) {
    double sum = 0.0;
    const long lo = std::max(0L, i - radius), hi = std::min(n - 1, i + radius);
    for (long j = lo; j <= hi; ++j) sum += kernel[j - i + radius] * envelope.strength[j];
    local[i] = sum / stddev;
  }
  const double local_max = *std::max_element(local.begin(), local.end());
  if (!(local_max > 0.0)) return MakeError("no beats found");

  // cumulative[i]: best score of a beat sequence ending with a beat at frame i.
  const long min_gap = std::max(1L, static_cast<long>(std::lround(period / 2.0)));
  const long max_gap = static_cast<long>(std::lround(2.0 * period));
  std::vector<double> cumulative(static_cast<size_t>(n));
  std::vector<long> backlink(static_cast<size_t>(n), -1);
  bool first_beat = true;
  for (long i = 0; i < n; ++i) {
    double best = 0.0;
    long best_prev = -1;
    bool have_best = false;
    for (long gap = min_gap; gap <= max_gap; ++gap) {
      // A predecessor before the start is virtual: score 0, no backlink (so a
      // chain can start at the first onset without paying for a short interval
      // to frame 0).
      const double log_ratio = std::log(gap / period);
      const double previous = i - gap >= 0 ? cumulative[i - gap] : 0.0;
      const double candidate = previous - settings.tightness * log_ratio * log_ratio;
      if (!have_best || candidate > best) {
        best = candidate;
        best_prev = i - gap >= 0 ? i - gap : -1;
        have_best = true;
      }
    }
    // Before the first real onset there is nothing to link to: start fresh
    // chains.
    if (first_beat && local[i] < 0.01 * local_max) {
      best = 0.0;
      best_prev = -1;
    } else {
      first_beat = false;
    }
    cumulative[i] = local[i] + best;
    backlink[i] = best_prev;
  }

  // The last beat: the latest local maximum of the cumulative score above half
  // their median.
  std::vector<long> peaks;
  for (long i = 1; i + 1 < n; ++i) {
    if (cumulative[i] > cumulative[i - 1] && cumulative[i] >= cumulative[i + 1]) peaks.push_back(i);
  }
  if (peaks.empty()) return MakeError("no beats found");
  std::vector<double> peak_values;
  for (long p : peaks) peak_values.push_back(cumulative[p]);
  std::nth_element(peak_values.begin(), peak_values.begin() + peak_values.size() / 2,
                   peak_values.end());
  const double threshold = 0.5 * peak_values[peak_values.size() / 2];
  long last = peaks.back();
  for (auto it = peaks.rbegin(); it != peaks.rend(); ++it) {
    if (cumulative[*it] >= threshold) {
      last = *it;
      break;
    }
  }
  std::vector<long> frames;
  for (long i = last; i >= 0; i = backlink[i]) frames.push_back(i);
  std::reverse(frames.begin(), frames.end());

  // Trim weak beats at both ends (silence or fades).
  double sum_squares = 0.0;
  for (long f : frames) sum_squares += local[f] * local[f];
  const double trim = settings.trim_fraction * std::sqrt(sum_squares / frames.size());
  size_t begin = 0, end = frames.size();
  while (begin < end && local[frames[begin]] < trim) ++begin;
  while (end > begin && local[frames[end - 1]] < trim) --end;
  if (end - begin < 2) return MakeError("no beats found");

  // Sub-frame position: vertex of the parabola through the smoothed onset
  // around each beat.
  std::vector<double> times;
  times.reserve(end - begin);
  for (size_t k = begin; k < end; ++k) {
    const long f = frames[k];
    double position = static_cast<double>(f);
    if (f > 0 && f + 1 < n) {
      const double a = local[f - 1], b = local[f], c = local[f + 1];
      const double denom = a - 2.0 * b + c;
      if (denom < 0.0) position += std::clamp(0.5 * (a - c) / denom, -0.5, 0.5);
    }
    times.push_back(envelope.TimeOfFrame(position));
  }
  return times;
}

}  // namespace choros::tempo
