#include "tests/tempo/click_track.h"

#include <sndfile.h>

#include <cmath>
#include <numbers>
#include <random>

namespace choros::tempo::testing {

std::vector<double> ClickBeatTimes(const ClickTrack &track) {
  std::vector<double> times;
  if (!(track.bpm > 0.0)) return times;
  for (double t = track.first_beat_s; t < track.duration_s - 0.05; t += 60.0 / track.bpm) {
    times.push_back(t);
  }
  return times;
}

std::vector<float> RenderClickTrack(const ClickTrack &track) {
  const auto n = static_cast<size_t>(std::llround(track.duration_s * track.sample_rate_hz));
  std::vector<float> samples(n, 0.0f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> noise(-1.0f, 1.0f);
  const std::vector<double> beats = ClickBeatTimes(track);
  const auto click_len = static_cast<size_t>(0.015 * track.sample_rate_hz);
  for (size_t b = 0; b < beats.size(); ++b) {
    const double gain = track.accent_downbeats && b % 4 == 0 ? 0.9 : 0.5;
    const auto start = static_cast<size_t>(std::llround(beats[b] * track.sample_rate_hz));
    for (size_t i = 0; i < click_len && start + i < n; ++i) {
      const double t = i / track.sample_rate_hz;
      const double env = std::exp(-t / 0.004);
      const double tone = std::sin(2.0 * std::numbers::pi * 1500.0 * t);
      samples[start + i] += static_cast<float>(gain * env * (0.6 * tone + 0.4 * noise(rng)));
    }
  }
  return samples;
}

bool WriteAudio(const std::string &path, const std::vector<float> &mono, double sample_rate_hz,
                const std::string &format, int channels) {
  SF_INFO info{};
  info.samplerate = static_cast<int>(sample_rate_hz);
  info.channels = channels;
  if (format == "wav")
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  else if (format == "flac")
    info.format = SF_FORMAT_FLAC | SF_FORMAT_PCM_16;
  else if (format == "ogg")
    info.format = SF_FORMAT_OGG | SF_FORMAT_VORBIS;
  else if (format == "mp3")
    info.format = SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III;
  else
    return false;
  if (!sf_format_check(&info)) return false;
  SNDFILE *file = sf_open(path.c_str(), SFM_WRITE, &info);
  if (file == nullptr) return false;
  std::vector<float> interleaved(mono.size() * channels);
  for (size_t i = 0; i < mono.size(); ++i) {
    for (int c = 0; c < channels; ++c) interleaved[i * channels + c] = mono[i];
  }
  const sf_count_t frames = static_cast<sf_count_t>(mono.size());
  const bool ok = sf_writef_float(file, interleaved.data(), frames) == frames;
  return sf_close(file) == 0 && ok;
}

bool WriteClickTrackWav(const std::string &path, const ClickTrack &track) {
  return WriteAudio(path, RenderClickTrack(track), track.sample_rate_hz, "wav", track.channels);
}

}  // namespace choros::tempo::testing
