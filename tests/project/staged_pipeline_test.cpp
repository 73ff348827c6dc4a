// The staged pipeline as the editor drives it (segmentation stage, then synthesis from the
// previous results, with the segmentation and music caches, every take segmented) gives the dance
// RunProject gives for the same project, byte for byte once written, on the built-in sample and
// on a real take with real music. Also: the first stale stage reuses the earlier results, the
// caches answer the second run, and bad input is an error naming the take.
#include "core/project/staged_pipeline.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/base/file_util.h"
#include "core/io/clip_io.h"
#include "core/project/pipeline.h"
#include "core/project/segmentation_cache.h"
#include "core/sample/sample_dance.h"
#include "tests/support/temp_dir.h"
#include "tests/tempo/click_track.h"

namespace choros {
namespace {
namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  return choros::testing::MakeTempDir("staged_" + name);
}

// The bytes `dance` is written as (with the project's root motion), as choros-cli synth does.
std::string WrittenBytes(const Dance& dance, const SynthesisSettings& settings,
                         const std::string& path) {
  Result<WrittenDance> written = DanceAsWritten(dance, settings);
  EXPECT_TRUE(written.ok()) << written.error().Format();
  if (!written.ok()) return {};
  const Status saved = SaveClip(path, written->clip);
  EXPECT_TRUE(saved.ok()) << saved.error().Format();
  Result<std::string> bytes = ReadFileBytes(path);
  EXPECT_TRUE(bytes.ok());
  return bytes.ok() ? *bytes : std::string();
}

// The editor's input for `project`: its takes loaded as the document holds them, the manual
// boundaries as overrides, the pins, the settings, and both caches.
PipelineInput EditorInput(const Project& project,
                          const std::vector<std::shared_ptr<const Clip>>& takes,
                          std::shared_ptr<SegmentationCache> segmentation_cache,
                          std::shared_ptr<MusicAnalysisCache> music_cache) {
  PipelineInput input;
  input.takes = takes;
  for (const ProjectTake& take : project.takes) {
    input.boundary_overrides.push_back(take.edits.manual_boundaries.value_or(std::vector<int>{}));
    input.pinned_boundaries.push_back(take.edits.pinned_boundaries);
  }
  input.settings.segmentation = project.segmentation;
  input.settings.synthesis = project.synthesis;
  input.settings.music = project.music;
  input.segmentation_cache = std::move(segmentation_cache);
  input.music_cache = std::move(music_cache);
  return input;
}

std::vector<std::shared_ptr<const Clip>> LoadTakes(const Project& project) {
  std::vector<std::shared_ptr<const Clip>> takes;
  for (const ProjectTake& take : project.takes) {
    LoadOptions options;
    options.animation = take.animation;
    Result<Clip> clip = LoadClip(take.path, options);
    EXPECT_TRUE(clip.ok()) << clip.error().Format();
    if (!clip.ok()) return {};
    takes.push_back(std::make_shared<const Clip>(std::move(clip).value()));
  }
  return takes;
}

// Runs `project` the editor's way: the segmentation stage first (with another walk seed, as if
// the user then changed it), then synthesis alone from that result with the project's settings.
// Expects the written dance to be RunProject's bytes.
void ExpectEditorRunEqualsRunProject(const Project& project, const std::string& dir) {
  Result<ProjectRun> cli = RunProject(project);
  ASSERT_TRUE(cli.ok()) << cli.error().Format();
  const std::string cli_bytes = WrittenBytes(cli->dance, project.synthesis, dir + "/cli.bvh");
  ASSERT_GT(cli_bytes.size(), 1000u);

  const std::vector<std::shared_ptr<const Clip>> takes = LoadTakes(project);
  ASSERT_EQ(takes.size(), project.takes.size());
  auto segmentation_cache = std::make_shared<SegmentationCache>();
  auto music_cache = std::make_shared<MusicAnalysisCache>();
  PipelineInput first = EditorInput(project, takes, segmentation_cache, music_cache);
  first.settings.synthesis.walk.seed = project.synthesis.walk.seed + 11;
  Result<PipelineResult> segmented = RunPipeline(first);
  ASSERT_TRUE(segmented.ok()) << segmented.error().Format();
  ASSERT_TRUE(segmented->has_dance());
  // Every take is segmented in the editor, the manual ones too.
  for (size_t t = 0; t < takes.size(); ++t) {
    EXPECT_FALSE(segmented->segmentations[t].boundaries.empty()) << "take " << t;
  }

  PipelineInput second = EditorInput(project, takes, segmentation_cache, music_cache);
  second.first_stage = PipelineStage::kSynthesis;
  second.previous = std::make_shared<const PipelineResult>(std::move(segmented).value());
  Result<PipelineResult> editor = RunPipeline(second);
  ASSERT_TRUE(editor.ok()) << editor.error().Format();
  ASSERT_TRUE(editor->has_dance());
  EXPECT_EQ(editor->boundaries, cli->boundaries);
  EXPECT_EQ(editor->beat_plan.has_value(), cli->beat_plan.has_value());
  EXPECT_EQ(WrittenBytes(*editor->dance, project.synthesis, dir + "/editor.bvh"), cli_bytes);
}

struct SampleProject {
  std::string dir;
  Project project;
};

SampleProject MakeSampleProject(const std::string& name) {
  SampleProject s;
  s.dir = TempDir(name);
  Result<SampleDance> sample = GenerateSampleDance(SampleDanceSettings{});
  EXPECT_TRUE(sample.ok());
  const std::string take = s.dir + "/sample.bvh";
  EXPECT_TRUE(SaveClip(take, sample->clip).ok());
  ProjectTake t;
  t.path = take;
  s.project.takes.push_back(t);
  s.project.synthesis.output_frames = 400;
  s.project.synthesis.walk.seed = 3;
  return s;
}

TEST(StagedPipeline, EditorRunOfTheSampleEqualsRunProjectBytes) {
  SampleProject s = MakeSampleProject("sample");
  ExpectEditorRunEqualsRunProject(s.project, s.dir);
}

// A second take with manual boundaries (the CLI skips its search, the editor runs it) and pins on
// the first: the same dance.
TEST(StagedPipeline, EditorRunWithPinsAndManualBoundariesEqualsRunProjectBytes) {
  SampleProject s = MakeSampleProject("edits");
  Result<ProjectRun> plain = RunProject(s.project);
  ASSERT_TRUE(plain.ok()) << plain.error().Format();
  const std::vector<int>& b = plain->boundaries[0];
  ASSERT_GT(b.size(), 4u);
  s.project.takes[0].edits.pinned_boundaries = {b[2] + 4};
  ProjectTake manual = s.project.takes[0];
  manual.edits.pinned_boundaries.clear();
  manual.edits.manual_boundaries = std::vector<int>{b[0], b[2], b[4]};
  s.project.takes.push_back(manual);
  ExpectEditorRunEqualsRunProject(s.project, s.dir);
}

TEST(StagedPipeline, EditorRunWithBeatSyncToAClickTrackEqualsRunProjectBytes) {
  SampleProject s = MakeSampleProject("click");
  const tempo::testing::ClickTrack click;  // 120 BPM, 20 s
  const std::string music_path = s.dir + "/click.wav";
  ASSERT_TRUE(tempo::testing::WriteAudio(music_path, tempo::testing::RenderClickTrack(click),
                                         click.sample_rate_hz, "wav"));
  MusicSettings music;
  music.path = music_path;
  music.beats_per_pattern = 4;
  s.project.music = music;
  s.project.synthesis.output_frames = 0;  // as long as the music
  ExpectEditorRunEqualsRunProject(s.project, s.dir);
}

// A real salsa take (120 fps) synced to a real drum loop, from the shared data.
TEST(StagedPipeline, EditorRunOfARealTakeWithMusicEqualsRunProjectBytes) {
  const std::string data = std::string(CHOROS_SHARED_DIR) + "/data";
  const std::string take = data + "/cmu-salsa-outworldz/60_01_scaled.bvh";
  const std::string song = data + "/sonic-pi-samples/loop_tabla.flac";
  if (!fs::exists(take) || !fs::exists(song)) GTEST_SKIP() << "no shared data at " << data;
  Project project;
  ProjectTake t;
  t.path = take;
  project.takes.push_back(t);
  MusicSettings music;
  music.path = song;
  project.music = music;
  project.synthesis.output_frames = 0;
  project.synthesis.walk.seed = 5;
  ExpectEditorRunEqualsRunProject(project, TempDir("salsa"));
}

// The first stale stage: a synthesis-only run takes the segmentation from the previous result
// (here a hand-made one, so reuse is visible) and never segments.
TEST(StagedPipeline, SynthesisStageReusesThePreviousSegmentation) {
  Result<SampleDance> sample = GenerateSampleDance(SampleDanceSettings{});
  ASSERT_TRUE(sample.ok());
  auto take = std::make_shared<const Clip>(sample->clip);
  auto cache = std::make_shared<SegmentationCache>();
  PipelineInput input;
  input.takes = {take};
  input.segmentation_cache = cache;
  input.settings.synthesis.output_frames = 300;
  Result<PipelineResult> first = RunPipeline(input);
  ASSERT_TRUE(first.ok()) << first.error().Format();
  EXPECT_EQ(cache->counters().problem_builds, 1);
  PipelineResult previous = *first;
  std::vector<int> moved = previous.boundaries[0];
  ASSERT_GT(moved.size(), 3u);
  moved[1] += 3;  // a boundary the optimiser did not choose
  previous.segmentations[0].boundaries = moved;
  previous.boundaries[0] = moved;
  input.first_stage = PipelineStage::kSynthesis;
  input.previous = std::make_shared<const PipelineResult>(previous);
  input.settings.segmentation.tolerance = 0.25;  // would change the segmentation if it ran
  Result<PipelineResult> second = RunPipeline(input);
  ASSERT_TRUE(second.ok()) << second.error().Format();
  EXPECT_EQ(second->boundaries[0], moved);
  ASSERT_TRUE(second->has_dance());
  EXPECT_EQ(second->dance->patterns.size(), static_cast<int>(moved.size()) - 1);
  EXPECT_EQ(cache->counters().problem_builds, 1);
  // The same request from the first stage segments again (the changed tolerance: a rebuild).
  input.first_stage = PipelineStage::kSegmentation;
  ASSERT_TRUE(RunPipeline(input).ok());
  EXPECT_EQ(cache->counters().problem_builds, 2);
}

TEST(StagedPipeline, MusicCacheAnswersTheSecondRunWithTheSameAnalysis) {
  SampleProject s = MakeSampleProject("music_cache");
  const tempo::testing::ClickTrack click;
  const std::string music_path = s.dir + "/click.wav";
  ASSERT_TRUE(tempo::testing::WriteAudio(music_path, tempo::testing::RenderClickTrack(click),
                                         click.sample_rate_hz, "wav"));
  MusicSettings music;
  music.path = music_path;
  s.project.music = music;
  const std::vector<std::shared_ptr<const Clip>> takes = LoadTakes(s.project);
  auto music_cache = std::make_shared<MusicAnalysisCache>();
  const PipelineInput input = EditorInput(s.project, takes, nullptr, music_cache);
  Result<PipelineResult> first = RunPipeline(input);
  ASSERT_TRUE(first.ok()) << first.error().Format();
  ASSERT_NE(first->music_analysis, nullptr);
  EXPECT_EQ(music_cache->Find(music), first->music_analysis);
  Result<PipelineResult> second = RunPipeline(input);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->music_analysis, first->music_analysis);  // not analysed again
  // Without the cache, a synthesis-only run reuses the previous run's analysis of the same music.
  PipelineInput uncached = input;
  uncached.music_cache.reset();
  uncached.first_stage = PipelineStage::kSynthesis;
  uncached.previous = std::make_shared<const PipelineResult>(*second);
  Result<PipelineResult> third = RunPipeline(uncached);
  ASSERT_TRUE(third.ok());
  EXPECT_EQ(third->music_analysis, first->music_analysis);
}

TEST(StagedPipeline, BadInputIsAnErrorNamingTheTake) {
  PipelineInput empty;
  EXPECT_EQ(RunPipeline(empty).error().message, "nothing to compute: no take is loaded");
  Result<SampleDance> sample = GenerateSampleDance(SampleDanceSettings{});
  ASSERT_TRUE(sample.ok());
  auto take = std::make_shared<const Clip>(sample->clip);
  PipelineInput null_take;
  null_take.takes = {take, nullptr};
  EXPECT_EQ(RunPipeline(null_take).error().message, "a take of the pipeline is missing (null)");

  Clip other = sample->clip;
  other.skeleton.joints.pop_back();
  PipelineInput mismatch;
  mismatch.takes = {take, std::make_shared<const Clip>(other)};
  mismatch.take_labels = {"a.bvh"};
  Result<PipelineResult> run = RunPipeline(mismatch);
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(run.error().message.rfind("take 2 has another skeleton than a.bvh: ", 0), 0u)
      << run.error().message;

  PipelineInput past_end;
  past_end.takes = {take};
  past_end.boundary_overrides = {{0, take->frame_count() + 10}};
  run = RunPipeline(past_end);
  ASSERT_FALSE(run.ok());
  EXPECT_NE(run.error().message.find("is past the last frame"), std::string::npos)
      << run.error().message;

  PipelineInput vector_mismatch;
  vector_mismatch.takes = {take};
  vector_mismatch.take_vector = std::make_shared<const std::vector<Clip>>(1, sample->clip);
  EXPECT_EQ(RunPipeline(vector_mismatch).error().message,
            "the pipeline's take vector does not hold its takes");
}

TEST(StagedPipeline, CancelledRunReturnsCancelledError) {
  Result<SampleDance> sample = GenerateSampleDance(SampleDanceSettings{});
  ASSERT_TRUE(sample.ok());
  PipelineInput input;
  input.takes = {std::make_shared<const Clip>(sample->clip)};
  std::atomic<bool> cancel{true};
  Result<PipelineResult> run = RunPipeline(input, TaskContext(&cancel, nullptr));
  ASSERT_FALSE(run.ok());
  EXPECT_TRUE(IsCancelledError(run.error()));
}

}  // namespace
}  // namespace choros
