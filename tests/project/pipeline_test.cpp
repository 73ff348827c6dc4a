#include "core/project/pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/io/clip_io.h"
#include "core/sample/sample_dance.h"
#include "tests/tempo/click_track.h"

namespace choros {
namespace {
namespace fs = std::filesystem;

struct Fixture {
  std::string dir;
  SampleDance sample;
  Project project;
};

Fixture MakeFixture(const std::string& name, int periods = 8) {
  Fixture f;
  f.dir = (fs::temp_directory_path() / ("choros_pipeline_" + name)).string();
  fs::remove_all(f.dir);
  fs::create_directories(f.dir);
  SampleDanceSettings settings;
  settings.periods = periods;
  f.sample = GenerateSampleDance(settings).value();
  const std::string take = f.dir + "/take.bvh";
  EXPECT_TRUE(SaveClip(take, f.sample.clip).ok());
  ProjectTake t;
  t.path = take;
  f.project.takes.push_back(t);
  f.project.synthesis.output_frames = 600;
  return f;
}

// A click on every beat from t = 0 (the shared test click track, tests/tempo/click_track.h).
void WriteClickTrack(const std::string& path, double bpm, double seconds) {
  tempo::testing::ClickTrack track;
  track.bpm = bpm;
  track.first_beat_s = 0.0;
  track.duration_s = seconds;
  track.sample_rate_hz = 22050.0;
  ASSERT_TRUE(tempo::testing::WriteAudio(path, tempo::testing::RenderClickTrack(track),
                                         track.sample_rate_hz, "wav"));
}

}  // namespace

TEST(ProjectPipeline, SegmentsEveryTakeAndSynthesisesTheRequestedLength) {
  Fixture f = MakeFixture("basic");
  Result<ProjectRun> run = RunProject(f.project);
  ASSERT_TRUE(run.ok()) << run.error().Format();
  ASSERT_EQ(run->boundaries.size(), 1u);
  EXPECT_EQ(static_cast<int>(run->boundaries[0].size()) - 1, 8);
  ASSERT_TRUE(run->segmentations[0].has_value());
  EXPECT_EQ(run->dance.clip.frame_count(), 600);
  // The same project twice gives the same dance (the pipeline is a pure function).
  Result<ProjectRun> again = RunProject(f.project);
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again->dance.clip.values == run->dance.clip.values);
}

TEST(ProjectPipeline, HonoursManualBoundariesAndPins) {
  Fixture f = MakeFixture("edits");
  const std::vector<int> manual = {0, 40, 100, 170};
  f.project.takes[0].edits.manual_boundaries = manual;
  Result<ProjectRun> run = RunProject(f.project);
  ASSERT_TRUE(run.ok()) << run.error().Format();
  EXPECT_EQ(run->boundaries[0], manual);
  EXPECT_FALSE(run->segmentations[0].has_value());

  Fixture g = MakeFixture("pins");
  const int pin = g.sample.period_starts[3] + 4;
  g.project.takes[0].edits.pinned_boundaries = {pin};
  Result<ProjectRun> pinned = RunProject(g.project);
  ASSERT_TRUE(pinned.ok()) << pinned.error().Format();
  const std::vector<int>& b = pinned->boundaries[0];
  EXPECT_NE(std::find(b.begin(), b.end(), pin), b.end());
}

TEST(ProjectPipeline, ReportsTheTakeThatFails) {
  Fixture f = MakeFixture("missing");
  f.project.takes[0].path = f.dir + "/nope.bvh";
  Result<ProjectRun> run = RunProject(f.project);
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(run.error().file, f.dir + "/nope.bvh");
  f.project.takes.clear();
  EXPECT_EQ(RunProject(f.project).error().message, "the project has no takes");
}

TEST(ProjectPipeline, MusicPutsSeamsOnTheBeatGrid) {
  Fixture f = MakeFixture("music", 10);
  const std::string song = f.dir + "/clicks.wav";
  WriteClickTrack(song, 120.0, 20.0);
  MusicSettings music;
  music.path = song;
  f.project.music = music;
  f.project.synthesis.output_frames = 0;  // as long as the music
  Result<ProjectRun> run = RunProject(f.project);
  ASSERT_TRUE(run.ok()) << run.error().Format();
  ASSERT_TRUE(run->tempo && run->beat_plan);
  EXPECT_NEAR(run->tempo->bpm, 120.0, 1.2);
  EXPECT_NEAR(run->dance.clip.frame_count(), 20.0 * f.sample.clip.frame_rate_hz, 1.0);
  const double beat_frames = 60.0 / 120.0 * f.sample.clip.frame_rate_hz;
  const double first_beat = run->tempo->beat_times_s.front() * f.sample.clip.frame_rate_hz;
  ASSERT_FALSE(run->dance.seams.empty());
  for (int seam : run->dance.seams) {
    const double beats = (seam - first_beat) / beat_frames;
    EXPECT_NEAR(beats, std::round(beats), 1.0 / beat_frames + 1e-9) << "seam " << seam;
  }
}

}  // namespace choros

namespace choros {

TEST(ProjectPipeline, BeatSyncedSeamsAreAsSmoothAsUnsyncedOnes) {
  Fixture f = MakeFixture("smooth", 12);
  f.project.synthesis.output_frames = 1500;
  Result<ProjectRun> free_run = RunProject(f.project);
  ASSERT_TRUE(free_run.ok()) << free_run.error().Format();
  MusicSettings music;
  music.bpm = 100.0;  // a constant tempo: patterns stretched to 3 beats (1.8 s) or 2 (1.2 s)
  f.project.music = music;
  Result<ProjectRun> synced = RunProject(f.project);
  ASSERT_TRUE(synced.ok()) << synced.error().Format();
  ASSERT_TRUE(synced->beat_plan.has_value());
  EXPECT_EQ(synced->dance.clip.frame_count(), 1500);
  const double free_smoothness = free_run->dance.metrics.seam_smoothness;
  const double synced_smoothness = synced->dance.metrics.seam_smoothness;
  std::printf("seam smoothness: unsynced %.3f, beat-synced %.3f\n", free_smoothness,
              synced_smoothness);
  EXPECT_LE(synced_smoothness, std::max(1.0, free_smoothness * 1.25));
}

}  // namespace choros
