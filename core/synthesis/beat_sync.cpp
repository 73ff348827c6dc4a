#include "core/synthesis/beat_sync.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace choros {
namespace {

constexpr std::array<int, 8> kBeatsPerPatternChoices = {1, 2, 3, 4, 6, 8, 12, 16};

// Beat i on the music clock: tracked when available, else extrapolated at the BPM.
double BeatTime(const MusicTiming& music, long i) {
  const double period_s = 60.0 / music.bpm;
  const auto n = static_cast<long>(music.beat_times_s.size());
  if (i < 0) return music.beat_times_s.front() + static_cast<double>(i) * period_s;
  if (i >= n) return music.beat_times_s.back() + static_cast<double>(i - n + 1) * period_s;
  return music.beat_times_s[static_cast<size_t>(i)];
}

// The beat index nearest to `time_s` on the (extrapolated) beat grid.
long NearestBeat(const MusicTiming& music, double time_s) {
  const auto n = static_cast<long>(music.beat_times_s.size());
  const double period_s = 60.0 / music.bpm;
  if (time_s <= music.beat_times_s.front()) {
    return static_cast<long>(std::lround((time_s - music.beat_times_s.front()) / period_s));
  }
  if (time_s >= music.beat_times_s.back()) {
    return n - 1 + static_cast<long>(std::lround((time_s - music.beat_times_s.back()) / period_s));
  }
  long best = 0;
  for (long i = 1; i < n; ++i) {
    if (std::abs(music.beat_times_s[i] - time_s) < std::abs(music.beat_times_s[best] - time_s)) {
      best = i;
    }
  }
  return best;
}

// Half-width of the window, in beats, inside which a tracked beat counts as on the grid when the
// constant grid's phase is fitted: wide enough for tracker jitter, narrow enough that an off-beat
// or a pickup in an intro does not pull the grid.
constexpr double kPhaseWindowBeats = 0.1;

// Origin (seconds) of the constant grid of one pattern every b beats (60 / bpm s per beat) that
// fits the tracked beats in [0, span_s] best. First the beat phase: the one holding the most beats
// within kPhaseWindowBeats of a grid line (their mean). Then which of the b
// beats starts a pattern: the one whose pattern starts have the most tracked beats within that
// window (tracked beats have gaps), the earliest on ties. Every tracked beat is used when none
// lies in the span. Requires at least one beat.
double FitGridOrigin(const MusicTiming& music, int b, double span_s) {
  const double beat_s = 60.0 / music.bpm;
  std::vector<double> in_span;
  for (double t : music.beat_times_s) {
    if (t >= 0.0 && t <= span_s) in_span.push_back(t);
  }
  const std::vector<double>& beats = in_span.empty() ? music.beat_times_s : in_span;
  // Phases in [0, 1) beats, sorted, then repeated shifted by one beat so a window may wrap.
  std::vector<double> phases;
  phases.reserve(2 * beats.size());
  for (double t : beats) {
    const double phase = t / beat_s - std::floor(t / beat_s);
    phases.push_back(phase >= 1.0 ? 0.0 : phase);
  }
  std::sort(phases.begin(), phases.end());
  const size_t n = phases.size();
  for (size_t i = 0; i < n; ++i) phases.push_back(phases[i] + 1.0);
  // Sliding window [phases[i], phases[i] + 2 w]: most beats inside, then the tightest.
  size_t best_begin = 0, best_count = 0;
  double best_width = 1e300;
  size_t end = 0;
  for (size_t i = 0; i < n; ++i) {
    end = std::max(end, i);
    while (end + 1 < 2 * n && end + 1 < i + n &&
           phases[end + 1] - phases[i] <= 2.0 * kPhaseWindowBeats) {
      ++end;
    }
    const size_t count = end - i + 1;
    const double width = phases[end] - phases[i];
    if (count > best_count || (count == best_count && width < best_width)) {
      best_begin = i;
      best_count = count;
      best_width = width;
    }
  }
  double sum = 0.0;
  for (size_t i = best_begin; i < best_begin + best_count; ++i) sum += phases[i];
  const double phase_s = (sum / static_cast<double>(best_count)) * beat_s;
  // The grid line nearest the first beat in the span, then the best of the b pattern phases.
  const double first_s = phase_s + std::round((beats.front() - phase_s) / beat_s) * beat_s;
  const double window_s = kPhaseWindowBeats * beat_s;
  const double pattern_s = b * beat_s;
  double best_origin_s = first_s;
  int best_hits = -1;
  for (int k = 0; k < b; ++k) {
    const double origin_s = first_s + k * beat_s;
    int hits = 0;
    for (double t = origin_s; t <= beats.back() + window_s; t += pattern_s) {
      const auto it = std::lower_bound(beats.begin(), beats.end(), t - window_s);
      if (it != beats.end() && *it <= t + window_s) ++hits;
    }
    if (hits > best_hits) {
      best_hits = hits;
      best_origin_s = origin_s;
    }
  }
  return best_origin_s;
}

Status ValidateTiming(const MusicTiming& music) {
  if (!std::isfinite(music.bpm) || music.bpm <= 0.0) {
    return MakeError("beat sync needs a tempo > 0 BPM");
  }
  if (!std::isfinite(music.duration_s) || music.duration_s < 0.0) {
    return MakeError("music duration must be a finite number of seconds >= 0");
  }
  for (size_t i = 0; i < music.beat_times_s.size(); ++i) {
    if (!std::isfinite(music.beat_times_s[i]) ||
        (i > 0 && music.beat_times_s[i] <= music.beat_times_s[i - 1])) {
      return MakeError("beat times must be finite and strictly increasing");
    }
  }
  return Status::Ok();
}

}  // namespace

Status BeatSyncSettings::Validate() const {
  if (beats_per_pattern < 0 || beats_per_pattern > 64) {
    return MakeError("beats per pattern must be 0 (automatic) or 1..64");
  }
  if (!std::isfinite(downbeat_s)) return MakeError("downbeat must be a finite time in seconds");
  if (downbeat_s > kMaxDownbeatSeconds) {
    return MakeError("downbeat must be at most " +
                     std::to_string(static_cast<int>(kMaxDownbeatSeconds)) + " s (10 hours)");
  }
  if (downbeat_s >= 0.0 && downbeat_beat >= 0) {
    return MakeError("give the downbeat either in seconds or as a beat index, not both");
  }
  if (!std::isfinite(length_s) || length_s < 0.0) {
    return MakeError("output length must be a finite number of seconds >= 0 (0 = music length)");
  }
  return Status::Ok();
}

int ChooseBeatsPerPattern(double mean_pattern_frames, double frame_rate_hz, double bpm) {
  assert(mean_pattern_frames > 0.0 && frame_rate_hz > 0.0 && bpm > 0.0);
  const double beat_frames = 60.0 * frame_rate_hz / bpm;
  int best = kBeatsPerPatternChoices.front();
  double best_distance = 1e300;
  for (int b : kBeatsPerPatternChoices) {
    const double distance = std::abs(std::log(b * beat_frames / mean_pattern_frames));
    if (distance < best_distance) {
      best_distance = distance;
      best = b;
    }
  }
  return best;
}

Result<BeatSyncPlan> PlanBeatSync(const MusicTiming& music, double mean_pattern_frames,
                                  double frame_rate_hz, const BeatSyncSettings& settings) {
  if (Status valid = settings.Validate(); !valid) return valid.error();
  if (Status valid = ValidateTiming(music); !valid) return valid.error();
  if (!std::isfinite(frame_rate_hz) || frame_rate_hz <= 0.0) {
    return MakeError("beat sync needs a frame rate > 0 Hz");
  }
  if (!std::isfinite(mean_pattern_frames) || mean_pattern_frames <= 0.0) {
    return MakeError("beat sync needs a mean pattern length > 0 frames");
  }
  const auto beat_count = static_cast<long>(music.beat_times_s.size());
  if (settings.beat_locked && beat_count < 2) {
    return MakeError("beat-locked sync needs at least 2 tracked beats");
  }
  if (settings.downbeat_beat >= 0 && settings.downbeat_beat >= beat_count) {
    return MakeError("downbeat beat index " + std::to_string(settings.downbeat_beat) +
                     " is out of range (" + std::to_string(beat_count) + " beats tracked)");
  }

  BeatSyncPlan plan;
  plan.beats_per_pattern =
      settings.beats_per_pattern > 0
          ? settings.beats_per_pattern
          : ChooseBeatsPerPattern(mean_pattern_frames, frame_rate_hz, music.bpm);
  const int b = plan.beats_per_pattern;
  plan.pattern_period_frames = b * 60.0 * frame_rate_hz / music.bpm;
  plan.stretch = plan.pattern_period_frames / mean_pattern_frames;
  const double length_s = settings.length_s > 0.0 ? settings.length_s : music.duration_s;
  plan.output_frames = static_cast<int>(std::lround(length_s * frame_rate_hz));
  if (plan.output_frames < 1) return MakeError("beat sync output is shorter than one frame");
  if (plan.pattern_period_frames < 2.0) {
    return MakeError("pattern period is shorter than 2 frames: use fewer beats per pattern");
  }

  const double period = plan.pattern_period_frames;
  // boundary(j): output frame of the j-th grid point (j may be negative: before the downbeat).
  std::function<long(long)> boundary;
  // j: a grid index at or next to the first grid point after frame 0, computed directly so that
  // a far downbeat costs nothing (the loops below then move it by at most a step or two).
  long j = 0;
  if (settings.beat_locked) {
    long phi = 0;
    if (settings.downbeat_beat >= 0) phi = settings.downbeat_beat;
    if (settings.downbeat_s >= 0.0) phi = NearestBeat(music, settings.downbeat_s);
    plan.downbeat_s = BeatTime(music, phi);
    boundary = [&music, phi, b, frame_rate_hz](long k) {
      return static_cast<long>(std::lround(frame_rate_hz * BeatTime(music, phi + k * b)));
    };
    const long first_beat = NearestBeat(music, 0.0);
    j = (first_beat - phi) / b;
  } else {
    const double span_s = static_cast<double>(plan.output_frames) / frame_rate_hz;
    double origin_s = 0.0;
    if (beat_count > 0) origin_s = FitGridOrigin(music, b, span_s);
    if (settings.downbeat_beat >= 0) origin_s = music.beat_times_s[settings.downbeat_beat];
    if (settings.downbeat_s >= 0.0) origin_s = settings.downbeat_s;
    plan.downbeat_s = origin_s;
    const double origin_frames = origin_s * frame_rate_hz;
    boundary = [origin_frames, period](long k) {
      return static_cast<long>(std::lround(origin_frames + static_cast<double>(k) * period));
    };
    j = static_cast<long>(std::ceil(-origin_frames / period));
  }

  // Entry 0 ends at the first grid point after frame 0 (j); it is a lead-in unless frame 0 is
  // itself a grid point, and a lead-in shorter than half a period is merged into the next entry.
  while (boundary(j) > 0) --j;
  while (boundary(j) <= 0) ++j;
  const bool lead_in = boundary(j - 1) != 0;
  if (lead_in && boundary(j) < period / 2.0) ++j;
  if (lead_in) plan.lead_in_frames = static_cast<int>(boundary(j));
  long start = 0;
  while (start < plan.output_frames) {
    const long end = boundary(j);
    if (end <= start) {
      return MakeError("beats are closer than one frame at " + std::to_string(b) +
                       " beats per pattern");
    }
    plan.entry_start_frames.push_back(static_cast<int>(start));
    plan.entry_frames.push_back(static_cast<int>(end - start));
    start = end;
    ++j;
  }
  plan.seams.assign(plan.entry_start_frames.begin() + 1, plan.entry_start_frames.end());
  return plan;
}

}  // namespace choros
