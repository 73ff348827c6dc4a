// The default constant-tempo beat grid on the real songs of the shared data (see
// /work/shared/data/SOURCES.md): every planned pattern seam must sit on a tracked beat, whatever
// the song's intro does before the beat settles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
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

TEST(BeatGridOnRealMusic, DefaultSeamsFallOnTrackedBeats) {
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
    const double beat_frames = 60.0 * kFrameRateHz / analysis->bpm;
    // Whole song and a 30 s dance; patterns of 1, 2, 4 and 8 beats.
    for (std::optional<double> length_s : {std::optional<double>(), std::optional<double>(30.0)}) {
      for (int beats_per_pattern : {1, 2, 4, 8}) {
        music.beats_per_pattern = beats_per_pattern;
        const int pattern_frames = static_cast<int>(std::lround(beats_per_pattern * beat_frames));
        Result<BeatSyncPlan> plan =
            PlanBeatGrid(music, *analysis, Boundaries(6, pattern_frames), kFrameRateHz, length_s);
        ASSERT_TRUE(plan.ok()) << song << ": " << plan.error().Format();
        int off_beat = 0;
        double worst_s = 0.0, worst_at_s = 0.0;
        for (int seam : plan->seams) {
          const double time_s = seam / kFrameRateHz;
          if (time_s >= plan->output_frames / kFrameRateHz) break;
          const double distance_s = DistanceToNearestBeat(beats, time_s);
          if (distance_s > kToleranceS) ++off_beat;
          if (distance_s > worst_s) {
            worst_s = distance_s;
            worst_at_s = time_s;
          }
        }
        EXPECT_EQ(off_beat, 0) << song << ", " << beats_per_pattern << " beats per pattern, "
                               << (length_s ? *length_s : analysis->duration_s) << " s: "
                               << off_beat << " of " << plan->seams.size()
                               << " seams are more than 30 ms from a tracked beat (worst "
                               << worst_s << " s at " << worst_at_s << " s)";
      }
    }
  }
}

}  // namespace
}  // namespace choros
