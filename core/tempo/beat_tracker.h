// Beat phase by dynamic programming (Ellis 2007, "Beat tracking by dynamic
// programming"), given the tempo: the beat sequence maximising
//   sum_i onset(t_i) - tightness * sum_i log((t_i - t_{i-1}) / period)^2
// over the onset envelope (normalised by its standard deviation, smoothed by a
// Gaussian of period / 32). Weak beats before the music starts and after it
// ends are trimmed.
#pragma once

#include <vector>

#include "core/base/result.h"
#include "core/tempo/onset_envelope.h"

namespace choros::tempo {

struct BeatTrackerSettings {
  double tightness = 100.0;  // how strongly inter-beat intervals are held to the period
  // Leading/trailing beats whose smoothed onset is below this fraction of the
  // RMS at all beats are dropped.
  double trim_fraction = 0.5;
  [[nodiscard]] Status Validate() const;
};

// Beat times in seconds from the envelope start, strictly increasing. Errors:
// invalid settings or tempo, or an envelope with no onsets at all ("no beats
// found").
Result<std::vector<double>> TrackBeats(const OnsetEnvelope &envelope, double bpm,
                                       const BeatTrackerSettings &settings);

}  // namespace choros::tempo
