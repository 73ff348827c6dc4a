#include "core/tempo/audio_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/temp_dir.h"
#include "tests/tempo/click_track.h"

namespace choros::tempo {
namespace {

std::string TempDir(const std::string &name) {
  return choros::testing::MakeTempDir("tempo_" + name);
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
  EXPECT_EQ(signal.error().Format(),
            "/nonexistent/song.ogg: cannot open audio file: No such file or directory");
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

std::string ReadBytes(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void WriteBytes(const std::string &path, const std::string &bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A FLAC file whose STREAMINFO states `total_samples` (36 bits) instead of the real count.
std::string FlacWithTotalSamples(const std::string &dir, const std::string &name,
                                 std::uint64_t total_samples, size_t real_samples) {
  const std::string path = dir + "/" + name;
  EXPECT_TRUE(testing::WriteAudio(path, Ramp(real_samples), 44100.0, "flac"));
  std::string bytes = ReadBytes(path);
  // "fLaC", a 4-byte block header, then STREAMINFO: total_samples is the low nibble of byte 21 and
  // bytes 22-25.
  EXPECT_EQ(bytes.substr(0, 4), "fLaC");
  bytes[21] = static_cast<char>((bytes[21] & 0xF0) | ((total_samples >> 32) & 0x0F));
  for (int i = 0; i < 4; ++i) {
    bytes[static_cast<size_t>(22 + i)] = static_cast<char>((total_samples >> (24 - 8 * i)) & 0xFF);
  }
  WriteBytes(path, bytes);
  return path;
}

// libsndfile reports the length of a truncated OGG as SF_COUNT_MAX; the samples before the cut
// are decoded, nothing is sized by the header.
TEST(ReadAudioMono, DecodesATruncatedOgg) {
  const std::string dir = TempDir("truncated_ogg");
  const std::string whole = dir + "/whole.ogg";
  if (!testing::WriteAudio(whole, Ramp(44100 * 10), 44100.0, "ogg")) {
    GTEST_SKIP() << "this libsndfile cannot write ogg";
  }
  const std::string bytes = ReadBytes(whole);
  const std::string cut = dir + "/cut.ogg";
  WriteBytes(cut, bytes.substr(0, bytes.size() / 2));
  Result<AudioSignal> signal = ReadAudioMono(cut);
  ASSERT_TRUE(signal.ok()) << signal.error().Format();
  EXPECT_GT(signal->samples.size(), 44100u * 2);
  EXPECT_LT(signal->samples.size(), 44100u * 9);
  EXPECT_DOUBLE_EQ(signal->file_duration_s, signal->duration_s());
}

// STREAMINFO total_samples 0 means "unknown" (the FLAC spec); 2^36 - 1 is a damaged header. Both
// decode to the real length.
TEST(ReadAudioMono, IgnoresAnUnknownOrWrongFlacLength) {
  const std::string dir = TempDir("flac_length");
  for (const std::uint64_t stated : {std::uint64_t{0}, (std::uint64_t{1} << 36) - 1}) {
    const std::string path =
        FlacWithTotalSamples(dir, "stated_" + std::to_string(stated) + ".flac", stated, 44100);
    Result<AudioSignal> signal = ReadAudioMono(path);
    ASSERT_TRUE(signal.ok()) << signal.error().Format();
    EXPECT_EQ(signal->samples.size(), 44100u);
    EXPECT_NEAR(signal->file_duration_s, 1.0, 1e-9);
    EXPECT_NEAR(signal->samples[1000], 0.5f * std::sin(10.0f), 1e-3);
  }
  // An excerpt that stops before the end of a file of unknown length: the length stays unknown.
  const std::string unknown = FlacWithTotalSamples(dir, "unknown.flac", 0, 44100 * 2);
  AudioReadOptions options;
  options.start_s = 0.5;
  options.max_duration_s = 0.5;
  Result<AudioSignal> excerpt = ReadAudioMono(unknown, options);
  ASSERT_TRUE(excerpt.ok()) << excerpt.error().Format();
  EXPECT_EQ(excerpt->samples.size(), 22050u);
  EXPECT_EQ(excerpt->file_duration_s, 0.0);
}

TEST(ReadAudioMono, BoundsTheDecodedSamples) {
  const std::string path = TempDir("sample_limit") + "/a.wav";
  ASSERT_TRUE(testing::WriteAudio(path, Ramp(44100), 44100.0, "wav"));
  AudioReadOptions options;
  options.max_samples = 10000;
  Result<AudioSignal> signal = ReadAudioMono(path, options);
  ASSERT_FALSE(signal.ok());
  EXPECT_EQ(signal.error().Format(),
            path +
                ": audio file is too long: more than 0.23 s at 44100 Hz (at most 10000 samples "
                "are decoded)");
}

TEST(ReadAudioMono, RefusesAFifoOrADevice) {
  const std::string fifo = TempDir("fifo") + "/song.ogg";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  Result<AudioSignal> signal = ReadAudioMono(fifo);
  ASSERT_FALSE(signal.ok());
  EXPECT_EQ(signal.error().Format(),
            fifo + ": cannot open audio file: it is a FIFO (named pipe), not a regular file");
  signal = ReadAudioMono("/dev/zero");
  ASSERT_FALSE(signal.ok());
  EXPECT_EQ(signal.error().Format(),
            "/dev/zero: cannot open audio file: it is a device, not a regular file");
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
