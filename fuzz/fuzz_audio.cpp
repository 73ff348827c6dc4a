// Audio decoder front end (ReadAudioMono over libsndfile): any file gives samples or an error
// naming the file, never a crash, an uncaught exception or an allocation past the sample limit.
// The excerpt options are taken from the input's first byte so the skip and length paths run too.
#include <cmath>
#include <cstdint>

#include "core/tempo/audio_file.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace choros;
  static const fuzz::ScratchFile file("audio");
  if (!file.Write(fuzz::AsText(data, size))) return 0;
  tempo::AudioReadOptions options;
  options.max_samples = size_t{1} << 22;  // keeps one input under a second of decoding
  if (size > 0 && (data[0] & 1) != 0) {
    options.start_s = 0.25 * (data[0] >> 4);
    options.max_duration_s = 0.5 * ((data[0] >> 1) & 7);
  }
  Result<tempo::AudioSignal> audio = tempo::ReadAudioMono(file.path(), options);
  if (!audio) {
    if (audio.error().message.empty()) fuzz::Fail("an error without a message");
    return 0;
  }
  if (audio->samples.empty()) fuzz::Fail("success without samples");
  if (audio->samples.size() > options.max_samples) fuzz::Fail("more samples than the limit");
  if (!(audio->sample_rate_hz > 0.0) || !std::isfinite(audio->sample_rate_hz)) {
    fuzz::Fail("success with a sample rate that is not positive");
  }
  return 0;
}
