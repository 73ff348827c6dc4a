// Our tempo estimate next to an established external one: aubio's beat tracker (aubio_tempo) on
// the same decoded samples, both scored against the charted tempo of the shared songs
// (SOURCES.md). Choros does not use aubio at run time; it is the reference here.
#include <aubio/aubio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/tempo/audio_file.h"
#include "core/tempo/tempo.h"
#include "tests/tempo/click_track.h"

namespace choros::tempo {
namespace {

// aubio's tempo (BPM) of a mono signal, hop 512 / window 1024 (aubio's defaults).
double AubioTempo(const AudioSignal& audio) {
  const uint_t hop = 512;
  const uint_t window = 1024;
  aubio_tempo_t* tempo = new_aubio_tempo("default", window, hop,
                                         static_cast<uint_t>(std::lround(audio.sample_rate_hz)));
  fvec_t* in = new_fvec(hop);
  fvec_t* out = new_fvec(1);
  for (size_t start = 0; start + hop <= audio.samples.size(); start += hop) {
    for (uint_t i = 0; i < hop; ++i) in->data[i] = audio.samples[start + i];
    aubio_tempo_do(tempo, in, out);
  }
  const double bpm = aubio_tempo_get_bpm(tempo);
  del_fvec(out);
  del_fvec(in);
  del_aubio_tempo(tempo);
  return bpm;
}

// Relative error to the nearest of truth/2, truth, 2 truth (the usual octave ambiguity).
double OctaveError(double bpm, double truth) {
  double best = 1e9;
  for (double f : {0.5, 1.0, 2.0}) best = std::min(best, std::abs(bpm / (truth * f) - 1.0));
  return best;
}

struct Song {
  const char* path;  // relative to CHOROS_SHARED_DIR/data
  double true_bpm;
  double start_s;
  double duration_s;  // 0 = to the end
};

const Song kSongs[] = {
    {"fretsonfire-songs-sectoid/war_of_freedom/song.ogg", 140.0, 20.0, 60.0},
    {"fretsonfire-songs-sectoid/metal_madness/song.ogg", 150.0, 20.0, 60.0},
    {"fretsonfire-songs-muldjord/chaos_god/song.ogg", 170.0, 20.0, 60.0},
    {"sonic-pi-samples/loop_amen_full.flac", 140.0, 0.0, 0.0},
    {"sonic-pi-samples/loop_compus.flac", 148.0, 0.0, 0.0},
    {"sonic-pi-samples/loop_mika.flac", 120.0, 0.0, 0.0},
    {"sonic-pi-samples/loop_tabla.flac", 179.9, 0.0, 0.0},
};

TEST(AubioCrossCheck, AgreesWithAubioOnAClickTrack) {
  const std::string path = ::testing::TempDir() + "/aubio_click_123.wav";
  testing::ClickTrack track;
  track.bpm = 123.0;
  track.duration_s = 30.0;
  ASSERT_TRUE(
      testing::WriteAudio(path, testing::RenderClickTrack(track), track.sample_rate_hz, "wav"));
  Result<AudioSignal> audio = ReadAudioMono(path);
  ASSERT_TRUE(audio.ok()) << audio.error().Format();
  Result<TempoAnalysis> ours = AnalyzeTempoFile(path, {});
  ASSERT_TRUE(ours.ok()) << ours.error().Format();
  const double theirs = AubioTempo(*audio);
  EXPECT_LT(OctaveError(ours->bpm, 123.0), 0.01) << ours->bpm;
  EXPECT_LT(OctaveError(theirs, 123.0), 0.02) << "aubio: " << theirs;
}

TEST(AubioCrossCheck, NeverFurtherFromTheChartedTempoThanAubio) {
  const std::string data = std::string(CHOROS_SHARED_DIR) + "/data";
  if (!std::filesystem::exists(data)) GTEST_SKIP() << "no shared data at " << data;
  std::printf("| audio | true BPM | Choros BPM | error | aubio BPM | aubio error |\n");
  std::printf("| --- | --- | --- | --- | --- | --- |\n");
  for (const Song& song : kSongs) {
    const std::string path = data + "/" + song.path;
    if (!std::filesystem::exists(path)) {
      ADD_FAILURE() << "missing " << path;
      continue;
    }
    AudioReadOptions read;
    read.start_s = song.start_s;
    read.max_duration_s = song.duration_s;
    Result<AudioSignal> audio = ReadAudioMono(path, read);
    ASSERT_TRUE(audio.ok()) << audio.error().Format();
    TempoSettings settings;
    settings.excerpt.start_s = song.start_s;
    settings.excerpt.max_duration_s = song.duration_s;
    Result<TempoAnalysis> ours = AnalyzeTempoFile(path, settings);
    ASSERT_TRUE(ours.ok()) << ours.error().Format();
    const double theirs = AubioTempo(*audio);
    const double our_error = OctaveError(ours->bpm, song.true_bpm);
    const double their_error = OctaveError(theirs, song.true_bpm);
    std::printf("| %s | %.1f | %.2f | %.2f %% | %.2f | %.2f %% |\n", song.path, song.true_bpm,
                ours->bpm, 100.0 * our_error, theirs, 100.0 * their_error);
    // Both are allowed the 2% our own tempo test allows; beyond that we must not be worse.
    EXPECT_LE(our_error, std::max(their_error, 0.02))
        << song.path << ": Choros " << ours->bpm << " BPM, aubio " << theirs << " BPM";
  }
}

}  // namespace
}  // namespace choros::tempo
