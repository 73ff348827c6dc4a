#include "core/tempo/audio_file.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

namespace choros::tempo {
namespace {

struct SndfileCloser {
  void operator()(SNDFILE *file) const { sf_close(file); }
};

std::string FormatSeconds(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f s", seconds);
  return buffer;
}

}  // namespace

Status AudioReadOptions::Validate() const {
  if (!std::isfinite(start_s) || start_s < 0.0) {
    return MakeError("audio start must be a finite number of seconds >= 0");
  }
  if (!std::isfinite(max_duration_s) || max_duration_s < 0.0) {
    return MakeError(
        "audio excerpt length must be a finite number of seconds "
        ">= 0 (0 = all)");
  }
  return Status::Ok();
}

Result<AudioSignal> ReadAudioMono(const std::string &path, const AudioReadOptions &options) {
  if (Status valid = options.Validate(); !valid) return valid.error();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return MakeFileError(path, 0, 0, "cannot open audio file: no such file");
  }
  SF_INFO info{};
  std::unique_ptr<SNDFILE, SndfileCloser> file(sf_open(path.c_str(), SFM_READ, &info));
  if (!file) {
    return MakeFileError(
        path, 0, 0,
        std::string("cannot decode audio file (supported: wav, flac, ogg, mp3): ") +
            sf_strerror(nullptr));
  }
  if (info.channels <= 0 || info.samplerate <= 0) {
    return MakeFileError(path, 0, 0, "cannot decode audio file: no channels or no sample rate");
  }
  AudioSignal signal;
  signal.sample_rate_hz = info.samplerate;
  signal.file_duration_s = static_cast<double>(info.frames) / info.samplerate;
  const auto start_frame = static_cast<sf_count_t>(std::llround(options.start_s * info.samplerate));
  if (start_frame > 0) {
    if (start_frame >= info.frames) {
      return MakeFileError(path, 0, 0,
                           "audio excerpt starts at " + FormatSeconds(options.start_s) +
                               ", after the end of the file (" +
                               FormatSeconds(signal.file_duration_s) + ")");
    }
    if (sf_seek(file.get(), start_frame, SEEK_SET) < 0) {
      return MakeFileError(path, 0, 0,
                           "cannot seek in audio file: " + std::string(sf_strerror(file.get())));
    }
    signal.start_s = static_cast<double>(start_frame) / info.samplerate;
  }
  sf_count_t frames_wanted = info.frames - start_frame;
  if (options.max_duration_s > 0.0) {
    frames_wanted = std::min<sf_count_t>(
        frames_wanted,
        static_cast<sf_count_t>(std::llround(options.max_duration_s * info.samplerate)));
  }
  // Some decoders (mp3) only estimate `frames`; read until the decoder stops
  // either way.
  const sf_count_t chunk_frames = 8192;
  std::vector<float> interleaved(static_cast<size_t>(chunk_frames * info.channels));
  signal.samples.reserve(static_cast<size_t>(std::max<sf_count_t>(frames_wanted, 0)));
  const float channel_weight = 1.0f / static_cast<float>(info.channels);
  sf_count_t frames_read_total = 0;
  while (options.max_duration_s <= 0.0 || frames_read_total < frames_wanted) {
    sf_count_t want = chunk_frames;
    if (options.max_duration_s > 0.0) want = std::min(want, frames_wanted - frames_read_total);
    const sf_count_t got = sf_readf_float(file.get(), interleaved.data(), want);
    if (got <= 0) break;
    for (sf_count_t f = 0; f < got; ++f) {
      float sum = 0.0f;
      for (int c = 0; c < info.channels; ++c) sum += interleaved[f * info.channels + c];
      signal.samples.push_back(sum * channel_weight);
    }
    frames_read_total += got;
  }
  if (sf_error(file.get()) != SF_ERR_NO_ERROR) {
    return MakeFileError(path, 0, 0,
                         "cannot decode audio file: " + std::string(sf_strerror(file.get())));
  }
  if (signal.samples.empty()) {
    return MakeFileError(path, 0, 0, "audio file has no samples");
  }
  return signal;
}

}  // namespace choros::tempo
