// Decoding audio files to one mono channel of float samples (libsndfile: wav,
// flac, ogg/vorbis, opus, mp3 and the other formats the installed libsndfile
// supports; any sample rate).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace choros::tempo {

// Mono samples in [-1, 1] (the mean of all channels) at `sample_rate_hz`.
struct AudioSignal {
  std::vector<float> samples;
  double sample_rate_hz = 0.0;
  // Where `samples[0]` sits in the file, seconds (non-zero when an excerpt was
  // read).
  double start_s = 0.0;
  // Length of the whole file, seconds (not only of the excerpt in `samples`); 0 when unknown (an
  // excerpt that stopped before the end of a file whose header states no usable length).
  double file_duration_s = 0.0;

  [[nodiscard]] double duration_s() const {
    return sample_rate_hz > 0.0 ? static_cast<double>(samples.size()) / sample_rate_hz : 0.0;
  }
};

struct AudioReadOptions {
  double start_s = 0.0;         // skip this much of the file first
  double max_duration_s = 0.0;  // read at most this much; 0 = to the end
  // Memory bound: a file (or excerpt) decoding to more mono samples is refused (default 2^28
  // samples, 1 GiB: 100 minutes at 44.1 kHz).
  size_t max_samples = size_t{1} << 28;
  [[nodiscard]] Status Validate() const;
};

// Errors (all located at `path`): missing file, not a regular file (FIFO,
// device, directory), a file libsndfile cannot decode or that breaks off
// mid-stream, more than `max_samples` samples, a file with no samples, or an
// excerpt that starts after the end. The header's length is not trusted: the
// decoder is read until it stops.
Result<AudioSignal> ReadAudioMono(const std::string &path, const AudioReadOptions &options = {});

}  // namespace choros::tempo
