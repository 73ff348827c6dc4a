#include "core/tempo/audio_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tests/tempo/click_track.h"

namespace choros::tempo {
namespace {

std::string TempDir(const std::string &name) {
  const auto dir = std::filesystem::temp_directory_path() / ("choros_tempo_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::vector<float> Ramp(size_t n) {
  std::vector<float> s(n);
  for (size_t i = 0; i < n; ++i) s[i] = 0.5f * std::sin(0.01f * static_cast<float>(i));
  return s;
}

TEST(AudioReadOptions, RejectsNegativeOrNonFiniteTimes) {
  AudioReadOptions options;
  options.start_s = -1.0;
  EXPECT_EQ(options.Validate().error().message,
            "audio start must be a finite number of seconds >= 0");
  options.start_s = 0.0;
  options.max_duration_s = std::nan("");
  EXPECT_EQ(options.Validate().error().message,
            "audio excerpt length must be a finite number of seconds >= 0 (0 = all)");
}

TEST(ReadAudioMono, NamesAMissingFile) {
  Result<AudioSignal> signal = ReadAudioMono("/nonexistent/song.ogg");
  ASSERT_FALSE(signal.ok());
  EXPECT_EQ(signal.error().Format(), "/nonexistent/song.ogg: cannot open audio file: no such file");
}

TEST(ReadAudioMono, NamesAFileThatIsNotAudio) {
  const std::string path = TempDir("not_audio") + "/notes.wav";
  std::ofstream(path) << "this is not a RIFF file at all, just some text\n";
  Result<AudioSignal> signal = ReadAudioMono(path);
  ASSERT_FALSE(signal.ok());
  EXPECT_EQ(signal.error().Format(), path +
                                         ": cannot decode audio file (supported: wav, flac, ogg, "
                                         "mp3): Format not recognised.");
}

TEST(ReadAudioMono, RejectsAnExcerptAfterTheEnd) {
  const std::string path = TempDir("excerpt_end") + "/a.wav";
  ASSERT_TRUE(testing::WriteAudio(path, Ramp(44100), 44100.0, "wav"));
  AudioReadOptions options;
  options.start_s = 2.0;
  Result<AudioSignal> signal = ReadAudioMono(path, options);
  ASSERT_FALSE(signal.ok());
  EXPECT_EQ(signal.error().Format(), path +
                                         ": audio excerpt starts at 2.00 s, after the end of the "
                                         "file (1.00 s)");
}

TEST(ReadAudioMono, MixesStereoToMonoAndKeepsTheSampleRate) {
  const std::string path = TempDir("stereo") + "/a.wav";
  const std::vector<float> mono = Ramp(22050);
  ASSERT_TRUE(testing::WriteAudio(path, mono, 22050.0, "wav", 2));
  Result<AudioSignal> signal = ReadAudioMono(path);
  ASSERT_TRUE(signal.ok()) << signal.error().Format();
  EXPECT_EQ(signal->sample_rate_hz, 22050.0);
  ASSERT_EQ(signal->samples.size(), mono.size());
  EXPECT_NEAR(signal->samples[1000], mono[1000], 1e-4);
  EXPECT_NEAR(signal->file_duration_s, 1.0, 1e-9);
}

TEST(ReadAudioMono, ReadsAnExcerpt) {
  const std::string path = TempDir("excerpt") + "/a.flac";
  ASSERT_TRUE(testing::WriteAudio(path, Ramp(48000 * 3), 48000.0, "flac"));
  AudioReadOptions options;
  options.start_s = 1.0;
  options.max_duration_s = 0.5;
  Result<AudioSignal> signal = ReadAudioMono(path, options);
  ASSERT_TRUE(signal.ok()) << signal.error().Format();
  EXPECT_EQ(signal->samples.size(), 24000u);
  EXPECT_DOUBLE_EQ(signal->start_s, 1.0);
  EXPECT_NEAR(signal->file_duration_s, 3.0, 1e-9);
  EXPECT_NEAR(signal->samples[0], 0.5f * std::sin(0.01f * 48000.0f), 1e-3);
}

class DecodesFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(DecodesFormat, RoundTripsLengthAndContent) {
  const std::string format = GetParam();
  const std::string path = TempDir("format_" + format) + "/a." + format;
  const std::vector<float> mono = Ramp(44100 * 2);
  if (!testing::WriteAudio(path, mono, 44100.0, format)) {
    GTEST_SKIP() << "this libsndfile cannot write " << format;
  }
  Result<AudioSignal> signal = ReadAudioMono(path);
  ASSERT_TRUE(signal.ok()) << signal.error().Format();
  EXPECT_EQ(signal->sample_rate_hz, 44100.0);
  // Lossy codecs add encoder delay/padding: allow a few thousand samples of
  // slack.
  EXPECT_NEAR(static_cast<double>(signal->samples.size()), 88200.0,
              format == "wav" || format == "flac" ? 0.0 : 3000.0);
  double energy = 0.0;
  for (float s : signal->samples) energy += s * s;
  EXPECT_NEAR(energy / signal->samples.size(), 0.125, 0.02);  // 0.5^2 / 2
}

INSTANTIATE_TEST_SUITE_P(AllFormats, DecodesFormat, ::testing::Values("wav", "flac", "ogg", "mp3"));

}  // namespace
}  // namespace choros::tempo
