#include "core/tempo/tempo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "tests/tempo/click_track.h"

namespace choros::tempo {
namespace {

AudioSignal Signal(const std::vector<float> &samples, double sample_rate_hz) {
  AudioSignal signal;
  signal.samples = samples;
  signal.sample_rate_hz = sample_rate_hz;
  signal.file_duration_s = signal.duration_s();
  return signal;
}

// Largest distance from each true beat to the nearest tracked beat, over the
// tracked span.
double WorstBeatError(const std::vector<double> &tracked, const std::vector<double> &truth) {
  double worst = 0.0;
  for (double t : truth) {
    if (t < tracked.front() - 0.01 || t > tracked.back() + 0.01) continue;
    double best = 1e9;
    for (double b : tracked) best = std::min(best, std::abs(b - t));
    worst = std::max(worst, best);
  }
  return worst;
}

TEST(TempoSettings, RejectsEveryInvalidField) {
  TempoSettings settings;
  settings.manual_bpm = -5.0;
  EXPECT_EQ(settings.Validate().error().message,
            "manual tempo must be in (0, 1000] BPM (0 = estimate it)");
  settings = {};
  settings.tempo_factor = 3.0;
  EXPECT_EQ(settings.Validate().error().message, "tempo correction factor must be 0.5, 1 or 2");
  settings = {};
  settings.estimator.bpm_min = 200.0;
  settings.estimator.bpm_max = 100.0;
  EXPECT_EQ(settings.Validate().error().message,
            "tempo range must satisfy 10 <= bpm-min < bpm-max <= 1000 BPM");
  settings = {};
  settings.onset.hop_s = 0.0;
  EXPECT_EQ(settings.Validate().error().message, "onset hop must be in (0, 0.1] seconds");
  settings = {};
  settings.beats.tightness = 0.0;
  EXPECT_EQ(settings.Validate().error().message, "beat tracker tightness must be > 0");
  settings = {};
  settings.min_duration_s = std::nan("");
  EXPECT_EQ(settings.Validate().error().message, "minimum audio duration must be >= 0 seconds");
  EXPECT_TRUE(TempoSettings{}.Validate().ok());
}

TEST(AnalyzeTempo, ReportsSilence) {
  Result<TempoAnalysis> analysis =
      AnalyzeTempo(Signal(std::vector<float>(44100 * 10, 0.0f), 44100.0), "quiet.wav", {});
  ASSERT_FALSE(analysis.ok());
  EXPECT_EQ(analysis.error().Format(), "quiet.wav: no beats found: the audio is silent");
}

TEST(AnalyzeTempo, ReportsAudioTooShort) {
  testing::ClickTrack track;
  track.duration_s = 1.5;
  Result<TempoAnalysis> analysis =
      AnalyzeTempo(Signal(testing::RenderClickTrack(track), 44100.0), "short.wav", {});
  ASSERT_FALSE(analysis.ok());
  EXPECT_EQ(analysis.error().Format(),
            "short.wav: audio is too short for tempo tracking: 1.50 s (at "
            "least 4.00 s needed)");
}

TEST(AnalyzeTempo, NoiseHasLowConfidence) {
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.1f);
  std::vector<float> samples(44100 * 10);
  for (float &s : samples) s = noise(rng);
  Result<TempoAnalysis> analysis = AnalyzeTempo(Signal(samples, 44100.0), "noise", {});
  if (analysis.ok()) {
    EXPECT_LT(analysis->confidence, 0.2);
  } else {
    EXPECT_EQ(analysis.error().Format().rfind("noise: no beats found", 0), 0u);
  }
}

struct ClickCase {
  double bpm;
  double sample_rate_hz;
};

class ClickTrackTempo : public ::testing::TestWithParam<ClickCase> {};

TEST_P(ClickTrackTempo, FindsBpmWithinOnePercentAndBeatsWithin20Ms) {
  testing::ClickTrack track;
  track.bpm = GetParam().bpm;
  track.sample_rate_hz = GetParam().sample_rate_hz;
  track.first_beat_s = 0.37;
  track.duration_s = 20.0;
  Result<TempoAnalysis> analysis =
      AnalyzeTempo(Signal(testing::RenderClickTrack(track), track.sample_rate_hz), "click", {});
  ASSERT_TRUE(analysis.ok()) << analysis.error().Format();
  EXPECT_NEAR(analysis->bpm, track.bpm, 0.01 * track.bpm);
  EXPECT_GT(analysis->confidence, 0.5);
  const std::vector<double> truth = testing::ClickBeatTimes(track);
  ASSERT_GE(analysis->beat_times_s.size(), truth.size() - 2);
  EXPECT_LT(WorstBeatError(analysis->beat_times_s, truth), 0.020);
  EXPECT_LT(std::abs(analysis->beat_times_s.front() - truth.front()), 0.020);
}

INSTANTIATE_TEST_SUITE_P(SixtyTo180Bpm, ClickTrackTempo,
                         ::testing::Values(ClickCase{60.0, 44100.0}, ClickCase{75.0, 22050.0},
                                           ClickCase{90.0, 48000.0}, ClickCase{120.0, 44100.0},
                                           ClickCase{133.0, 16000.0}, ClickCase{150.0, 44100.0},
                                           ClickCase{170.0, 48000.0}, ClickCase{180.0, 44100.0}));

TEST(AnalyzeTempo, ManualBpmOverridesTheEstimateAndStillTracksPhase) {
  testing::ClickTrack track;
  track.bpm = 100.0;
  track.first_beat_s = 0.8;
  TempoSettings settings;
  settings.manual_bpm = 100.0;
  Result<TempoAnalysis> analysis =
      AnalyzeTempo(Signal(testing::RenderClickTrack(track), 44100.0), "click", settings);
  ASSERT_TRUE(analysis.ok()) << analysis.error().Format();
  EXPECT_EQ(analysis->bpm, 100.0);
  EXPECT_EQ(analysis->confidence, 1.0);
  EXPECT_LT(WorstBeatError(analysis->beat_times_s, testing::ClickBeatTimes(track)), 0.020);
}

TEST(AnalyzeTempo, DoubleAndHalfCorrectionsChangeTheTrackedTempo) {
  testing::ClickTrack track;
  track.bpm = 110.0;
  const AudioSignal signal = Signal(testing::RenderClickTrack(track), 44100.0);
  TempoSettings settings;
  settings.tempo_factor = 2.0;
  Result<TempoAnalysis> doubled = AnalyzeTempo(signal, "click", settings);
  ASSERT_TRUE(doubled.ok()) << doubled.error().Format();
  EXPECT_NEAR(doubled->bpm, 220.0, 2.2);
  EXPECT_NEAR(doubled->estimated_bpm, 110.0, 1.1);
  settings.tempo_factor = 0.5;
  Result<TempoAnalysis> halved = AnalyzeTempo(signal, "click", settings);
  ASSERT_TRUE(halved.ok()) << halved.error().Format();
  EXPECT_NEAR(halved->bpm, 55.0, 0.55);
  // Half tempo keeps every other click: the tracked beats still sit on clicks.
  EXPECT_LT(WorstBeatError(halved->beat_times_s, testing::ClickBeatTimes(track)), 0.6);
  for (size_t i = 1; i < halved->beat_times_s.size(); ++i) {
    EXPECT_NEAR(halved->beat_times_s[i] - halved->beat_times_s[i - 1], 60.0 / 55.0, 0.03);
  }
}

TEST(RefineBpmFromBeats, FitsTheGridThroughSkippedBeats) {
  std::vector<double> beats;
  for (int k = 0; k < 40; ++k) {
    if (k == 7 || k == 21) continue;  // skipped beats must not bias the slope
    beats.push_back(1.0 + k * 0.5);
  }
  EXPECT_NEAR(RefineBpmFromBeats(beats, 119.0), 120.0, 1e-9);
  EXPECT_EQ(RefineBpmFromBeats({1.0, 2.0}, 90.0), 90.0);
}

class FileTempo : public ::testing::TestWithParam<std::string> {};

TEST_P(FileTempo, DecodesAndTracksAClickTrackFile) {
  const std::string format = GetParam();
  const auto dir = std::filesystem::temp_directory_path() / ("choros_tempo_file_" + format);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / ("click." + format)).string();
  testing::ClickTrack track;
  track.bpm = 128.0;
  track.duration_s = 12.0;
  if (!testing::WriteAudio(path, testing::RenderClickTrack(track), 44100.0, format, 2)) {
    GTEST_SKIP() << "this libsndfile cannot write " << format;
  }
  Result<TempoAnalysis> analysis = AnalyzeTempoFile(path, {});
  ASSERT_TRUE(analysis.ok()) << analysis.error().Format();
  EXPECT_NEAR(analysis->bpm, 128.0, 1.28);
  EXPECT_NEAR(analysis->duration_s, 12.0, 0.1);
  // Lossy encoders may shift the signal by their delay; wav/flac must be exact
  // to 20 ms.
  const double tolerance_s = (format == "wav" || format == "flac") ? 0.020 : 0.035;
  EXPECT_LT(WorstBeatError(analysis->beat_times_s, testing::ClickBeatTimes(track)), tolerance_s);
}

INSTANTIATE_TEST_SUITE_P(AllFormats, FileTempo, ::testing::Values("wav", "flac", "ogg", "mp3"));

}  // namespace
}  // namespace choros::tempo
