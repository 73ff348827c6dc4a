// Beat synchronisation planning (ALGORITHM.md section 8): where every pattern of the synthesised
// dance starts and how many frames it lasts so that pattern seams sit on the music's beat grid.
//
// Free of the tempo module on purpose: the music is given as plain numbers (a BPM, beat times),
// so any tempo source (choros::tempo, a manual BPM, a MIDI tempo map) can drive it.
//
// Beats per pattern b: set, or chosen automatically from {1, 2, 3, 4, 6, 8, 12, 16} as the value
// whose pattern period stretches the motion least (|log(period / mean pattern length)| minimal).
//
// Grid. Boundary j (j = 0 is the downbeat) at output frame
//   constant tempo: round(origin * fps + j * T), T = b * 60 * fps / BPM (computed from j, no
//                   drift);
//   beat-locked:    round(fps * beat(phi + j * b)), beat(i) = the i-th tracked beat, extrapolated
//                   at the BPM before the first and after the last tracked beat.
// Default downbeat (none given): in constant-tempo mode the phase of the beat grid that fits the
// tracked beats over the dance's span best (the most beats within a tenth of a beat of a grid
// line), on the grid line nearest the first tracked beat of the span; so an intro whose first
// beats are off the tempo, a pickup or an early drift does not put every seam off the beat. In
// beat-locked mode the first tracked beat.
// Walk entry k covers [start_k, start_{k+1}). The first entry starts at frame 0: when the downbeat
// is later than frame 0 the first entry is a lead-in ending at the first boundary after frame 0, or
// at the one after that when the lead-in would be shorter than half a pattern period (so no entry
// is squeezed below half its length). The last entry keeps its full grid length; assembly cuts it
// at `output_frames`.
#pragma once

#include <vector>

#include "core/base/result.h"

namespace choros {

// The tempo and beats the dance follows (seconds on the music's clock; output frame 0 = time 0).
struct MusicTiming {
  double bpm = 0.0;
  std::vector<double> beat_times_s;  // strictly increasing; may be empty in constant-tempo mode
  double duration_s = 0.0;           // music length, the default output length
};

// The latest downbeat accepted (10 hours), so a typo such as 1e308 is refused with a message.
inline constexpr double kMaxDownbeatSeconds = 36000.0;

struct BeatSyncSettings {
  int beats_per_pattern = 0;  // 0 = automatic; else 1..64
  bool beat_locked = false;   // follow the tracked beats instead of a constant-tempo grid
  // Where a pattern starts (the downbeat): at most one of these two. Default: see the grid above
  // (time 0 when no beats are given).
  double downbeat_s = -1.0;  // seconds, <= kMaxDownbeatSeconds; < 0 = unset
  int downbeat_beat = -1;    // index into beat_times_s; < 0 = unset
  double length_s = 0.0;     // output length in seconds; 0 = the music's duration
  [[nodiscard]] Status Validate() const;
};

struct BeatSyncPlan {
  int beats_per_pattern = 0;
  double pattern_period_frames = 0.0;  // T at the BPM (the mean period in beat-locked mode)
  double stretch = 0.0;                // pattern_period_frames / mean source pattern length
  int output_frames = 0;
  std::vector<int> entry_frames;        // target length of each walk entry (SynthesisSettings)
  std::vector<int> entry_start_frames;  // first output frame of each entry (entry 0 at 0)
  std::vector<int> seams;               // entry_start_frames without the leading 0
  int lead_in_frames = 0;               // > 0 when entry 0 is a lead-in before the downbeat grid
  double downbeat_s = 0.0;  // the downbeat used (grid point j = 0), seconds on the music clock
};

// The b in {1, 2, 3, 4, 6, 8, 12, 16} whose period b * 60 * fps / bpm is closest (in log ratio) to
// `mean_pattern_frames`. Requires positive, finite arguments (asserted: validate first).
int ChooseBeatsPerPattern(double mean_pattern_frames, double frame_rate_hz, double bpm);

// Errors: invalid settings or timing (BPM <= 0, unsorted or non-finite beats, an out-of-range beat
// index), frame rate or mean pattern length <= 0, beat-locked mode with fewer than 2 beats, an
// output shorter than one frame, a pattern period under 2 frames, or beats closer than one frame
// at b beats per pattern.
Result<BeatSyncPlan> PlanBeatSync(const MusicTiming& music, double mean_pattern_frames,
                                  double frame_rate_hz, const BeatSyncSettings& settings);

}  // namespace choros
