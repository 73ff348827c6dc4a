// The default constant-tempo beat grid on the real songs of the shared data (see
// /work/shared/data/SOURCES.md): every planned pattern seam must sit on a tracked beat, whatever
// the song's intro does before the beat settles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/project/pipeline.h"

namespace choros {
namespace {

const char* const kSongs[] = {
    "fretsonfire-songs-sectoid/war_of_freedom/song.ogg",
    "fretsonfire-songs-sectoid/metal_madness/song.ogg",
    "fretsonfire-songs-muldjord/chaos_god/song.ogg",
    "sonic-pi-samples/loop_amen_full.flac",
    "sonic-pi-samples/loop_compus.flac",
    "sonic-pi-samples/loop_mika.flac",
    "sonic-pi-samples/loop_tabla.flac",
};

constexpr double kFrameRateHz = 120.0;
constexpr double kToleranceS = 0.030;

double DistanceToNearestBeat(const std::vector<double>& beats_s, double time_s) {
  const auto it = std::lower_bound(beats_s.begin(), beats_s.end(), time_s);
  double best = 1e300;
  if (it != beats_s.end()) best = *it - time_s;
  if (it != beats_s.begin()) best = std::min(best, time_s - *std::prev(it));
  return best;
}

// One take of `patterns` patterns of `pattern_frames` frames (only their lengths matter here).
std::vector<std::vector<int>> Boundaries(int patterns, int pattern_frames) {
  std::vector<int> b;
  for (int k = 0; k <= patterns; ++k) b.push_back(k * pattern_frames);
  return {b};
}

// Seams of a constant grid (first seam at `origin_s`, one every `pattern_s`) within [from_s, to_s]
// that lie within kToleranceS of a tracked beat, and how many were counted.
std::pair<int, int> SeamsOnBeats(const std::vector<double>& beats, double origin_s,
                                 double pattern_s, double from_s, double to_s) {
  int on = 0, counted = 0;
  for (double t = origin_s + std::ceil((from_s - origin_s) / pattern_s) * pattern_s; t <= to_s;
       t += pattern_s) {
    ++counted;
    if (DistanceToNearestBeat(beats, t) <= kToleranceS) ++on;
  }
  return {on, counted};
}

// The default grid puts as many seams on tracked beats as the best constant grid of the same
// tempo can (brute force over its phase in 2 ms steps), over the whole song and over a 30 s
// dance, for patterns of 1, 2, 4 and 8 beats. Not every seam can be on a tracked beat: the
// tracker follows the off-beats through some sections of war_of_freedom and metal_madness (half a
// beat from the chart's grid), and an intro's beats are irregular; no constant grid fits those.
TEST(BeatGridOnRealMusic, DefaultSeamsFallOnTrackedBeatsAsOftenAsTheBestPhase) {
  const std::string data = std::string(CHOROS_SHARED_DIR) + "/data";
  if (!std::filesystem::exists(data)) GTEST_SKIP() << "no shared data at " << data;
  for (const char* song : kSongs) {
    const std::string path = data + "/" + song;
    if (!std::filesystem::exists(path)) {
      ADD_FAILURE() << "missing " << path;
      continue;
    }
    MusicSettings music;
    music.path = path;
    Result<tempo::TempoAnalysis> analysis = AnalyzeMusic(music, std::nullopt, {});
    ASSERT_TRUE(analysis.ok()) << song << ": " << analysis.error().Format();
    const std::vector<double>& beats = analysis->beat_times_s;
    ASSERT_GE(beats.size(), 8u) << song;
    const double beat_s = 60.0 / analysis->bpm;
    const double beat_frames = beat_s * kFrameRateHz;
    for (std::optional<double> length_s : {std::optional<double>(), std::optional<double>(30.0)}) {
      for (int beats_per_pattern : {1, 2, 4, 8}) {
        music.beats_per_pattern = beats_per_pattern;
        const int pattern_frames = static_cast<int>(std::lround(beats_per_pattern * beat_frames));
        Result<BeatSyncPlan> plan =
            PlanBeatGrid(music, *analysis, Boundaries(6, pattern_frames), kFrameRateHz, length_s);
        ASSERT_TRUE(plan.ok()) << song << ": " << plan.error().Format();
        // Seams where beats are tracked (the grid is extrapolated beyond them).
        const double end_s = std::min(plan->output_frames / kFrameRateHz, beats.back());
        const double from_s = std::max(0.0, beats.front()) - kToleranceS;
        const double to_s = end_s + kToleranceS;
        int on = 0, counted = 0;
        for (int seam : plan->seams) {
          const double time_s = seam / kFrameRateHz;
          if (time_s < from_s || time_s > to_s) continue;
          ++counted;
          if (DistanceToNearestBeat(beats, time_s) <= kToleranceS) ++on;
        }
        ASSERT_GT(counted, 0) << song;
        const double pattern_s = beats_per_pattern * beat_s;
        int best_on = 0, best_counted = 1;
        for (double phase_s = 0.0; phase_s < pattern_s; phase_s += 0.002) {
          const auto [phase_on, phase_counted] =
              SeamsOnBeats(beats, phase_s, pattern_s, from_s, to_s);
          if (phase_counted > 0 && phase_on * best_counted > best_on * phase_counted) {
            best_on = phase_on;
            best_counted = phase_counted;
          }
        }
        const double fraction = static_cast<double>(on) / counted;
        const double best = static_cast<double>(best_on) / best_counted;
        // Slack of 10 % or 2 seams: the grid is fitted with a window of a tenth of a beat, not by
        // this 30 ms count.
        EXPECT_GE(on, best * counted - std::max(2.0, 0.1 * counted))
            << song << ", " << beats_per_pattern << " beats per pattern, "
            << (length_s ? *length_s : analysis->duration_s) << " s: " << on << " of " << counted
            << " seams within 30 ms of a tracked beat, the best phase has " << best_on << " of "
            << best_counted;
        EXPECT_GE(fraction, 0.45) << song << ", " << beats_per_pattern << " beats per pattern";
      }
    }
  }
}

}  // namespace
}  // namespace choros
