#include "core/tempo/audio_file.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "core/base/file_util.h"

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
  if (max_samples == 0) return MakeError("the audio sample limit must be > 0");
  return Status::Ok();
}

Result<AudioSignal> ReadAudioMono(const std::string &path, const AudioReadOptions &options) {
  if (Status valid = options.Validate(); !valid) return valid.error();
  // Before libsndfile opens it: a FIFO would block the open, /dev/zero would never end.
  if (Status regular = CheckRegularFile(path, "audio file"); !regular) return regular.error();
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
  // The header's frame count is only a hint: a truncated OGG gives SF_COUNT_MAX, FLAC's "unknown"
  // total of 0 gives SF_COUNT_MAX and a damaged one any value. It sizes nothing; the decoder is
  // read until it stops, and the length is what it delivered.
  const bool header_length_known = info.frames >= 0 && info.frames < SF_COUNT_MAX;
  AudioSignal signal;
  signal.sample_rate_hz = info.samplerate;
  const auto start_frame = static_cast<sf_count_t>(std::llround(options.start_s * info.samplerate));
  if (start_frame > 0) {
    if (header_length_known && start_frame >= info.frames) {
      return MakeFileError(path, 0, 0,
                           "audio excerpt starts at " + FormatSeconds(options.start_s) +
                               ", after the end of the file (" +
                               FormatSeconds(static_cast<double>(info.frames) / info.samplerate) +
                               ")");
    }
    if (sf_seek(file.get(), start_frame, SEEK_SET) < 0) {
      return MakeFileError(path, 0, 0,
                           "cannot seek to " + FormatSeconds(options.start_s) +
                               " in audio file: " + std::string(sf_strerror(file.get())));
    }
    signal.start_s = static_cast<double>(start_frame) / info.samplerate;
  }
  // Excerpt length in frames; -1 = to the end of the file.
  sf_count_t frames_wanted = -1;
  if (options.max_duration_s > 0.0) {
    frames_wanted = std::max<sf_count_t>(
        1, static_cast<sf_count_t>(std::llround(options.max_duration_s * info.samplerate)));
  }
  const sf_count_t chunk_frames = 8192;
  std::vector<float> interleaved(static_cast<size_t>(chunk_frames * info.channels));
  if (header_length_known) {
    const sf_count_t expected = frames_wanted >= 0
                                    ? std::min(frames_wanted, info.frames - start_frame)
                                    : info.frames - start_frame;
    signal.samples.reserve(static_cast<size_t>(
        std::clamp<sf_count_t>(expected, 0, static_cast<sf_count_t>(options.max_samples))));
  }
  const float channel_weight = 1.0f / static_cast<float>(info.channels);
  sf_count_t frames_read_total = 0;
  bool reached_end = false;
  while (frames_wanted < 0 || frames_read_total < frames_wanted) {
    sf_count_t want = chunk_frames;
    if (frames_wanted >= 0) want = std::min(want, frames_wanted - frames_read_total);
    const sf_count_t got = sf_readf_float(file.get(), interleaved.data(), want);
    if (got <= 0) {
      reached_end = true;
      break;
    }
    if (signal.samples.size() + static_cast<size_t>(got) > options.max_samples) {
      return MakeFileError(
          path, 0, 0,
          "audio file is too long: more than " +
              FormatSeconds(static_cast<double>(options.max_samples) / info.samplerate) + " at " +
              std::to_string(info.samplerate) + " Hz (at most " +
              std::to_string(options.max_samples) + " samples are decoded)");
    }
    for (sf_count_t f = 0; f < got; ++f) {
      float sum = 0.0f;
      for (int c = 0; c < info.channels; ++c) sum += interleaved[f * info.channels + c];
      signal.samples.push_back(sum * channel_weight);
    }
    frames_read_total += got;
  }
  if (sf_error(file.get()) != SF_ERR_NO_ERROR) {
    return MakeFileError(
        path, 0, 0,
        "cannot decode audio file after " +
            FormatSeconds(static_cast<double>(start_frame + frames_read_total) / info.samplerate) +
            " (damaged or truncated?): " + std::string(sf_strerror(file.get())));
  }
  if (signal.samples.empty()) {
    if (start_frame > 0) {
      return MakeFileError(path, 0, 0,
                           "audio excerpt starts at " + FormatSeconds(options.start_s) +
                               ", after the end of the file");
    }
    return MakeFileError(path, 0, 0, "audio file has no samples");
  }
  if (reached_end) {
    signal.file_duration_s = static_cast<double>(start_frame + frames_read_total) / info.samplerate;
  } else if (header_length_known && info.frames >= start_frame + frames_read_total) {
    signal.file_duration_s = static_cast<double>(info.frames) / info.samplerate;
  }
  return signal;
}

}  // namespace choros::tempo
