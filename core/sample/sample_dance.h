// The built-in sample dance: a deterministic, seeded motion capture of a periodic folk dance in the
// spirit of the Cretan Syrtos. It is what the editor opens by default and the ground truth many
// tests use, so it knows its own period boundaries.
//
// The dancer travels counter-clockwise (seen from above, +Y up) along a circle, facing the line of
// dance, holding hands at shoulder height with bent elbows ("W" hold), stepping slow-quick-quick
// with planted feet. Every period is one figure of 8 beats:
//   S (R) Q (L) Q (R) S (L) S (R free: lift, kick or touch; no weight)
// so every figure starts and ends in the same pose (weight on L, feet side by side) and any figure
// may follow any other. Variants (the first `variant_count` of these are used):
//   0 basic travel, 1 cross in front and rock back, 2 kick, 3 side-behind-side (grapevine) facing
//   the centre, 4 deep dip on the slow step (the leader's squat), 5 spin to the right (a full
//   clockwise turn: each spin period moves the unwrapped root yaw by -360 degrees on top of the
//   circle's turn, which defeats a plain linear detrend of the root orientation).
// Period k covers frames [period_starts[k], period_starts[k+1]) (the last one ends at
// dance_end_frame); its figure is played time-warped to that length.
#pragma once

#include <cstdint>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"

namespace choros {

struct SampleDanceSettings {
  std::uint64_t seed = 1;
  int periods = 16;             // figure repetitions, 1..1000
  double frame_rate_hz = 30.0;  // 1..1000
  int variant_count = 3;        // distinct figure variants, 1..6
  double period_s = 1.6;        // mean period length in seconds, 0.5..10
  double period_jitter = 0.03;  // max relative deviation of each period's length, 0..0.1
  double noise_deg = 0.3;       // capture noise on every rotation channel (std-dev), 0..10
  double lead_in_s = 0.0;       // standing still before the first period, 0..60
  // Joints use a mix of Euler orders (ZXY, XYZ, YZX...), like converted files; the root keeps ZXY.
  bool mixed_rotation_orders = false;
  // Heading change per period, -90..90 (positive = counter-clockwise seen from above); over a take
  // the root yaw wraps past +-180.
  double turn_deg_per_period = 12;
  // Every value in range and finite; a period must last at least 8 frames.
  Status Validate() const;
};

struct SampleDance {
  // cm, Y up, BVH layout: root 6 channels, 3 rotations elsewhere, End Sites; the root yaw
  // (Yrotation) is wrapped to (-180, 180] as files store it.
  Clip clip;
  std::vector<int> period_starts;     // first frame of every period (size == periods)
  int dance_end_frame = 0;            // one past the last frame of the last period (== frame count)
  std::vector<int> figure_of_period;  // variant index of every period
};

// Deterministic for given settings (same seed, same bytes).
Result<SampleDance> GenerateSampleDance(const SampleDanceSettings& settings = {});

// "basic", "cross", "kick", "grapevine", "dip", "spin"; "" outside 0..5.
const char* SampleFigureName(int variant);

}  // namespace choros
