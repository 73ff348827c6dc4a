#include "core/synthesis/beat_sync.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace choros {
namespace {

MusicTiming SteadyMusic(double bpm, double first_beat_s, double duration_s) {
  MusicTiming music;
  music.bpm = bpm;
  music.duration_s = duration_s;
  for (double t = first_beat_s; t < duration_s; t += 60.0 / bpm) music.beat_times_s.push_back(t);
  return music;
}

// Entries tile [0, end) without gaps: starts are the running sum of lengths.
void ExpectContiguous(const BeatSyncPlan& plan) {
  ASSERT_EQ(plan.entry_frames.size(), plan.entry_start_frames.size());
  ASSERT_FALSE(plan.entry_frames.empty());
  EXPECT_EQ(plan.entry_start_frames.front(), 0);
  for (size_t k = 1; k < plan.entry_frames.size(); ++k) {
    EXPECT_EQ(plan.entry_start_frames[k],
              plan.entry_start_frames[k - 1] + plan.entry_frames[k - 1]);
  }
  const int end = plan.entry_start_frames.back() + plan.entry_frames.back();
  EXPECT_GE(end, plan.output_frames);
  EXPECT_LT(plan.entry_start_frames.back(), plan.output_frames);
  ASSERT_EQ(plan.seams.size(), plan.entry_start_frames.size() - 1);
  for (size_t k = 0; k < plan.seams.size(); ++k) {
    EXPECT_EQ(plan.seams[k], plan.entry_start_frames[k + 1]);
  }
}

TEST(BeatSyncSettings, RejectsInvalidFields) {
  BeatSyncSettings settings;
  settings.beats_per_pattern = -1;
  EXPECT_EQ(settings.Validate().error().message,
            "beats per pattern must be 0 (automatic) or 1..64");
  settings = {};
  settings.downbeat_s = 1.0;
  settings.downbeat_beat = 2;
  EXPECT_EQ(settings.Validate().error().message,
            "give the downbeat either in seconds or as a beat index, not both");
  settings = {};
  settings.length_s = -3.0;
  EXPECT_EQ(settings.Validate().error().message,
            "output length must be a finite number of seconds >= 0 (0 = music length)");
  settings = {};
  settings.downbeat_s = std::nan("");
  EXPECT_EQ(settings.Validate().error().message, "downbeat must be a finite time in seconds");
  EXPECT_TRUE(BeatSyncSettings{}.Validate().ok());
}

TEST(PlanBeatSync, RejectsInvalidMusicAndRates) {
  const MusicTiming good = SteadyMusic(120.0, 0.0, 10.0);
  MusicTiming music = good;
  music.bpm = 0.0;
  EXPECT_EQ(PlanBeatSync(music, 60.0, 30.0, {}).error().message, "beat sync needs a tempo > 0 BPM");
  music = good;
  music.beat_times_s = {1.0, 0.5};
  EXPECT_EQ(PlanBeatSync(music, 60.0, 30.0, {}).error().message,
            "beat times must be finite and strictly increasing");
  EXPECT_EQ(PlanBeatSync(good, 60.0, 0.0, {}).error().message,
            "beat sync needs a frame rate > 0 Hz");
  EXPECT_EQ(PlanBeatSync(good, std::nan(""), 30.0, {}).error().message,
            "beat sync needs a mean pattern length > 0 frames");
  BeatSyncSettings locked;
  locked.beat_locked = true;
  music = good;
  music.beat_times_s = {0.5};
  EXPECT_EQ(PlanBeatSync(music, 60.0, 30.0, locked).error().message,
            "beat-locked sync needs at least 2 tracked beats");
  BeatSyncSettings index;
  index.downbeat_beat = 20;
  EXPECT_EQ(PlanBeatSync(good, 60.0, 30.0, index).error().message,
            "downbeat beat index 20 is out of range (20 beats tracked)");
  music = good;
  music.duration_s = 0.0;
  EXPECT_EQ(PlanBeatSync(music, 60.0, 30.0, {}).error().message,
            "beat sync output is shorter than one frame");
  BeatSyncSettings one_beat;
  one_beat.beats_per_pattern = 1;
  music = good;
  music.bpm = 1000.0;
  EXPECT_EQ(PlanBeatSync(music, 60.0, 30.0, one_beat).error().message,
            "pattern period is shorter than 2 frames: use fewer beats per pattern");
}

// A far downbeat (a typo such as 1e308, or infinity) is refused with a message; the latest one
// accepted plans at once (the first grid point is computed, not walked to).
TEST(PlanBeatSync, RefusesAFarOrInfiniteDownbeatAndPlansTheLatestAtOnce) {
  const MusicTiming music = SteadyMusic(120.0, 0.0, 10.0);
  BeatSyncSettings settings;
  settings.downbeat_s = 1e308;
  EXPECT_EQ(PlanBeatSync(music, 60.0, 30.0, settings).error().message,
            "downbeat must be at most 36000 s (10 hours)");
  settings.downbeat_s = std::numeric_limits<double>::infinity();
  EXPECT_EQ(PlanBeatSync(music, 60.0, 30.0, settings).error().message,
            "downbeat must be a finite time in seconds");
  for (bool locked : {false, true}) {
    settings.beat_locked = locked;
    settings.downbeat_s = kMaxDownbeatSeconds;
    settings.beats_per_pattern = 1;
    Result<BeatSyncPlan> plan = PlanBeatSync(music, 15.0, 1000.0, settings);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    ExpectContiguous(*plan);
    // 120 BPM: the downbeat at 36000 s is on a beat, so is every seam.
    for (int seam : plan->seams) EXPECT_EQ(seam % 500, 0) << seam;
  }
}

TEST(ChooseBeatsPerPattern, PicksTheLeastStretch) {
  // 120 BPM at 30 fps: 15 frames per beat.
  EXPECT_EQ(ChooseBeatsPerPattern(60.0, 30.0, 120.0), 4);
  EXPECT_EQ(ChooseBeatsPerPattern(35.0, 30.0, 120.0), 2);  // 30 (x0.86) beats 45 (x1.29)
  EXPECT_EQ(ChooseBeatsPerPattern(40.0, 30.0, 120.0), 3);  // 45 (x1.13) beats 30 (x0.75)
  EXPECT_EQ(ChooseBeatsPerPattern(5.0, 30.0, 120.0), 1);
  EXPECT_EQ(ChooseBeatsPerPattern(1000.0, 30.0, 120.0), 16);
  EXPECT_EQ(ChooseBeatsPerPattern(130.0, 30.0, 120.0), 8);   // 120 (x0.92) beats 180 (x1.38)
  EXPECT_EQ(ChooseBeatsPerPattern(150.0, 30.0, 120.0), 12);  // 180 (x1.2) beats 120 (x0.8)
}

TEST(PlanBeatSync, ConstantTempoHasNoDriftOverAThousandPatterns) {
  // 123.4 BPM at 30 fps, 4 beats per pattern: T = 58.3468... frames, never a whole number.
  const double bpm = 123.4, fps = 30.0;
  const double period = 4 * 60.0 * fps / bpm;
  MusicTiming music;
  music.bpm = bpm;
  music.duration_s = 1000.0 * period / fps;
  BeatSyncSettings settings;
  settings.beats_per_pattern = 4;
  Result<BeatSyncPlan> plan = PlanBeatSync(music, 58.0, fps, settings);
  ASSERT_TRUE(plan.ok()) << plan->seams.size();
  ExpectContiguous(*plan);
  ASSERT_EQ(plan->entry_frames.size(), 1000u);
  EXPECT_EQ(plan->lead_in_frames, 0);
  EXPECT_NEAR(plan->stretch, period / 58.0, 1e-12);
  for (size_t j = 0; j < plan->entry_start_frames.size(); ++j) {
    // Within half a frame of the exact beat, pattern 999 included.
    EXPECT_LE(std::abs(plan->entry_start_frames[j] - j * period), 0.5) << j;
    EXPECT_GE(plan->entry_frames[j], 58);
    EXPECT_LE(plan->entry_frames[j], 59);
  }
}

TEST(PlanBeatSync, ConstantTempoStartsOnTheFirstTrackedBeatWithALeadIn) {
  // Beats from 1.3 s at 100 BPM (0.6 s), 30 fps, 2 beats per pattern (36 frames).
  const MusicTiming music = SteadyMusic(100.0, 1.3, 30.0);
  BeatSyncSettings settings;
  settings.beats_per_pattern = 2;
  Result<BeatSyncPlan> plan = PlanBeatSync(music, 36.0, 30.0, settings);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  ExpectContiguous(*plan);
  EXPECT_EQ(plan->output_frames, 900);
  // Grid at 39 + 36 j: the first grid point after 0 is 3 (< 18, merged), so the lead-in is 39.
  EXPECT_EQ(plan->lead_in_frames, 39);
  EXPECT_EQ(plan->entry_frames[0], 39);
  EXPECT_EQ(plan->entry_start_frames[1], 39);
  EXPECT_EQ(plan->entry_start_frames[2], 75);
}

TEST(PlanBeatSync, DownbeatInSecondsOrAsABeatIndexShiftsTheGrid) {
  const MusicTiming music = SteadyMusic(120.0, 0.0, 20.0);  // a beat every 15 frames at 30 fps
  BeatSyncSettings seconds;
  seconds.beats_per_pattern = 4;  // 60 frames
  seconds.downbeat_s = 1.5;       // frame 45: lead-in of 45 frames (>= 30, kept)
  Result<BeatSyncPlan> by_time = PlanBeatSync(music, 60.0, 30.0, seconds);
  ASSERT_TRUE(by_time.ok()) << by_time.error().message;
  EXPECT_EQ(by_time->lead_in_frames, 45);
  EXPECT_EQ(by_time->entry_start_frames[1], 45);
  EXPECT_EQ(by_time->entry_start_frames[2], 105);
  BeatSyncSettings index;
  index.beats_per_pattern = 4;
  index.downbeat_beat = 3;  // beat 3 at 1.5 s: same grid
  Result<BeatSyncPlan> by_index = PlanBeatSync(music, 60.0, 30.0, index);
  ASSERT_TRUE(by_index.ok()) << by_index.error().message;
  EXPECT_EQ(by_index->entry_start_frames, by_time->entry_start_frames);
  index.beat_locked = true;
  Result<BeatSyncPlan> locked = PlanBeatSync(music, 60.0, 30.0, index);
  ASSERT_TRUE(locked.ok()) << locked.error().message;
  EXPECT_EQ(locked->entry_start_frames, by_time->entry_start_frames);
}

TEST(PlanBeatSync, BeatLockedFollowsJitteredDriftingBeatsOverAThousandPatterns) {
  // 4,000 beats whose tempo drifts from 118 to 126 BPM with +-15 ms jitter.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.015, 0.015);
  MusicTiming music;
  music.bpm = 122.0;
  double t = 0.4;
  for (int i = 0; i < 4000; ++i) {
    const double bpm = 118.0 + 8.0 * i / 4000.0;
    music.beat_times_s.push_back(t + jitter(rng));
    t += 60.0 / bpm;
  }
  music.duration_s = music.beat_times_s.back() + 0.2;
  BeatSyncSettings settings;
  settings.beat_locked = true;  // automatic b
  const double fps = 60.0;
  Result<BeatSyncPlan> plan = PlanBeatSync(music, 118.0, fps, settings);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_EQ(plan->beats_per_pattern, 4);  // 4 beats = 118 frames at 122 BPM
  ExpectContiguous(*plan);
  // Lead-in to the first beat at ~24 frames (< 59): merged, so entry 1 starts at beat 4.
  ASSERT_GE(plan->entry_start_frames.size(), 1000u);
  for (size_t k = 1; k < plan->entry_start_frames.size(); ++k) {
    const size_t beat = 4 * k;
    if (beat >= music.beat_times_s.size()) break;
    EXPECT_LE(std::abs(plan->entry_start_frames[k] - fps * music.beat_times_s[beat]), 0.5) << k;
  }
  const size_t last_beat = 4 * (plan->entry_start_frames.size() - 1);
  EXPECT_GE(last_beat, 3996u);
}

TEST(PlanBeatSync, GivenLengthOverridesTheMusicLength) {
  const MusicTiming music = SteadyMusic(120.0, 0.0, 100.0);
  BeatSyncSettings settings;
  settings.length_s = 10.0;
  Result<BeatSyncPlan> plan = PlanBeatSync(music, 30.0, 30.0, settings);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_EQ(plan->output_frames, 300);
  EXPECT_EQ(plan->beats_per_pattern, 2);
  ExpectContiguous(*plan);
  EXPECT_EQ(plan->entry_frames.size(), 10u);
}

}  // namespace
}  // namespace choros
