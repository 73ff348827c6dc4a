// Tempo of real music in the shared data (see /work/shared/data/SOURCES.md for
// the ground truth: Frets-on-Fire MIDI tempo maps and the Sonic Pi loops'
// whole-beat lengths).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/tempo/tempo.h"

namespace choros::tempo {
namespace {

struct Song {
  const char *path;  // relative to CHOROS_SHARED_DIR/data
  double true_bpm;
  double start_s;      // analysed excerpt
  double duration_s;   // 0 = to the end
  bool phase_on_grid;  // beat k of the chart is at k * 60 / bpm in the audio
                       // (SOURCES.md)
};

const Song kSongs[] = {
    {"fretsonfire-songs-sectoid/war_of_freedom/song.ogg", 140.0, 20.0, 60.0, true},
    {"fretsonfire-songs-sectoid/metal_madness/song.ogg", 150.0, 20.0, 60.0, false},
    {"fretsonfire-songs-muldjord/chaos_god/song.ogg", 170.0, 20.0, 60.0, true},
    {"sonic-pi-samples/loop_amen_full.flac", 140.0, 0.0, 0.0, false},
    {"sonic-pi-samples/loop_compus.flac", 148.0, 0.0, 0.0, false},
    {"sonic-pi-samples/loop_mika.flac", 120.0, 0.0, 0.0, false},
    {"sonic-pi-samples/loop_tabla.flac", 179.9, 0.0, 0.0, false},
};

// Relative error to the nearest of true/2, true, 2 true (the usual octave
// ambiguity).
double OctaveError(double bpm, double truth, double *factor) {
  double best = 1e9;
  for (double f : {0.5, 1.0, 2.0}) {
    const double e = std::abs(bpm / (truth * f) - 1.0);
    if (e < best) {
      best = e;
      *factor = f;
    }
  }
  return best;
}

TEST(RealMusicTempo, MatchesTheChartedTempoWithinTwoPercentUpToAnOctave) {
  const std::string data = std::string(CHOROS_SHARED_DIR) + "/data";
  if (!std::filesystem::exists(data)) GTEST_SKIP() << "no shared data at " << data;
  std::printf(
      "| audio | true BPM | estimated BPM | octave | error | "
      "confidence | beats |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- |\n");
  for (const Song &song : kSongs) {
    const std::string path = data + "/" + song.path;
    if (!std::filesystem::exists(path)) {
      ADD_FAILURE() << "missing " << path;
      continue;
    }
    TempoSettings settings;
    settings.excerpt.start_s = song.start_s;
    settings.excerpt.max_duration_s = song.duration_s;
    Result<TempoAnalysis> analysis = AnalyzeTempoFile(path, settings);
    ASSERT_TRUE(analysis.ok()) << analysis.error().Format();
    double factor = 1.0;
    const double error = OctaveError(analysis->bpm, song.true_bpm, &factor);
    std::printf("| %s | %.1f | %.2f | x%.1f | %.2f %% | %.2f | %zu |\n", song.path, song.true_bpm,
                analysis->bpm, factor, 100.0 * error, analysis->confidence,
                analysis->beat_times_s.size());
    EXPECT_LT(error, 0.02) << song.path << ": " << analysis->bpm << " BPM";
    if (song.phase_on_grid) {
      // Median distance of the tracked beats to the charted grid (at the
      // tracked octave).
      const double period_s = 60.0 / (song.true_bpm * factor);
      std::vector<double> offsets;
      for (double t : analysis->beat_times_s) {
        const double phase = std::fmod(t, period_s);
        offsets.push_back(std::min(phase, period_s - phase));
      }
      std::nth_element(offsets.begin(), offsets.begin() + offsets.size() / 2, offsets.end());
      const double median = offsets[offsets.size() / 2];
      std::printf("|   phase vs chart grid: median %.1f ms |\n", 1000.0 * median);
      EXPECT_LT(median, 0.050) << song.path;
    }
  }
}

}  // namespace
}  // namespace choros::tempo
