// Synthetic test audio: click tracks with known beats, written with libsndfile.
#pragma once

#include <string>
#include <vector>

namespace choros::tempo::testing {

struct ClickTrack {
  double bpm = 120.0;
  double first_beat_s = 0.5;
  double duration_s = 20.0;
  double sample_rate_hz = 44100.0;
  int channels = 1;
  bool accent_downbeats = false;  // every 4th click louder
};

// Mono samples: a 15 ms decaying 1.5 kHz + noise burst at each beat (none when bpm <= 0).
std::vector<float> RenderClickTrack(const ClickTrack &track);
std::vector<double> ClickBeatTimes(const ClickTrack &track);

// RenderClickTrack(track) written as a 16-bit WAV; silence when track.bpm is 0 (no beats).
// Returns false when libsndfile cannot write the file.
bool WriteClickTrackWav(const std::string &path, const ClickTrack &track);

// Format: "wav", "flac", "ogg" or "mp3". Channels > 1 duplicate the mono
// signal. Returns false when libsndfile cannot write that format.
bool WriteAudio(const std::string &path, const std::vector<float> &mono, double sample_rate_hz,
                const std::string &format, int channels = 1);

}  // namespace choros::tempo::testing
