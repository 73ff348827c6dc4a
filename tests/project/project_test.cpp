#include "core/project/project.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/base/file_util.h"

namespace choros {
namespace {
namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("choros_project_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "takes");
  return dir.string();
}

Project FullProject(const std::string& dir) {
  Project p;
  ProjectTake a;
  a.path = dir + "/takes/a.bvh";
  a.edits.pinned_boundaries = {40, 95};
  ProjectTake b;
  b.path = dir + "/takes/b.fbx";
  b.animation = "Take 001";
  b.edits.manual_boundaries = std::vector<int>{0, 30, 61, 90};
  p.takes = {a, b};
  p.segmentation.periods = 7;
  p.segmentation.tolerance = 0.15;
  p.segmentation.distance = SegmentDistance::kLag;
  p.segmentation.free_start = true;
  p.segmentation.step_weight = 0.4;
  p.segmentation.lead_in_speed = 0.45;
  p.segmentation.period.min_period_s = 0.6;
  p.synthesis.output_frames = 900;
  p.synthesis.graph.max_degree = 4;
  p.synthesis.graph.min_out_degree = 2;
  p.synthesis.graph.heading_invariant = true;
  p.synthesis.edits.added_edges = {{1, 3}};
  p.synthesis.edits.removed_edges = {{2, 2}};
  p.synthesis.edits.excluded_patterns = {5};
  p.synthesis.walk.start_pattern = 3;
  p.synthesis.walk.end_pattern = 1;
  p.synthesis.walk.seed = 123456789012345ull;
  p.synthesis.walk.tie_break = TieBreak::kSeededRandom;
  p.synthesis.walk.pins = {{4, 2}, {9, 0}};
  p.synthesis.assembly.in_place = true;
  p.synthesis.stitch.joint_cutoff_hz = 5.5;
  MusicSettings m;
  m.path = dir + "/song.ogg";
  m.bpm = 128.5;
  m.tempo_factor = 2.0;
  m.beats_per_pattern = 4;
  m.beat_locked = true;
  m.downbeat_s = 0.25;
  p.music = m;
  return p;
}

}  // namespace

TEST(Project, SaveLoadRoundTripKeepsEverySetting) {
  const std::string dir = TempDir("roundtrip");
  const Project p = FullProject(dir);
  ASSERT_TRUE(SaveProject(dir + "/dance.choros", p).ok());
  Result<Project> back = LoadProject(dir + "/dance.choros");
  ASSERT_TRUE(back.ok()) << back.error().Format();
  ASSERT_EQ(back->takes.size(), 2u);
  EXPECT_EQ(back->takes[0].path, p.takes[0].path);
  EXPECT_EQ(back->takes[0].edits, p.takes[0].edits);
  EXPECT_EQ(back->takes[1].edits, p.takes[1].edits);
  EXPECT_EQ(back->takes[1].animation, "Take 001");
  EXPECT_EQ(back->segmentation.periods, 7);
  EXPECT_DOUBLE_EQ(back->segmentation.tolerance, 0.15);
  EXPECT_EQ(back->segmentation.distance, SegmentDistance::kLag);
  EXPECT_TRUE(back->segmentation.free_start);
  EXPECT_DOUBLE_EQ(back->segmentation.step_weight, 0.4);
  EXPECT_DOUBLE_EQ(back->segmentation.lead_in_speed, 0.45);
  EXPECT_DOUBLE_EQ(back->segmentation.period.min_period_s, 0.6);
  EXPECT_EQ(back->synthesis.output_frames, 900);
  EXPECT_EQ(back->synthesis.graph.max_degree, 4);
  EXPECT_EQ(back->synthesis.graph.min_out_degree, 2);
  EXPECT_TRUE(back->synthesis.graph.heading_invariant);
  EXPECT_EQ(back->synthesis.edits.added_edges, p.synthesis.edits.added_edges);
  EXPECT_EQ(back->synthesis.edits.removed_edges, p.synthesis.edits.removed_edges);
  EXPECT_EQ(back->synthesis.edits.excluded_patterns, p.synthesis.edits.excluded_patterns);
  EXPECT_EQ(back->synthesis.walk.start_pattern, 3);
  EXPECT_EQ(back->synthesis.walk.end_pattern, 1);
  EXPECT_EQ(back->synthesis.walk.seed, 123456789012345ull);
  EXPECT_EQ(back->synthesis.walk.tie_break, TieBreak::kSeededRandom);
  ASSERT_EQ(back->synthesis.walk.pins.size(), 2u);
  EXPECT_EQ(back->synthesis.walk.pins[1].position, 9);
  EXPECT_TRUE(back->synthesis.assembly.in_place);
  EXPECT_DOUBLE_EQ(back->synthesis.stitch.joint_cutoff_hz, 5.5);
  ASSERT_TRUE(back->music.has_value());
  EXPECT_EQ(back->music->path, p.music->path);
  EXPECT_EQ(back->music->bpm, 128.5);
  EXPECT_EQ(back->music->beats_per_pattern, 4);
  EXPECT_TRUE(back->music->beat_locked);
  // Serialising the loaded project again gives the same bytes.
  EXPECT_EQ(SerializeProject(*back, dir), SerializeProject(p, dir));
}

TEST(Project, StoresPathsRelativeToTheProjectFolder) {
  const std::string dir = TempDir("relative");
  const Project p = FullProject(dir);
  const std::string text = SerializeProject(p, dir);
  EXPECT_NE(text.find("\"takes/a.bvh\""), std::string::npos) << text;
  EXPECT_EQ(text.find(dir), std::string::npos);
  // Moving the folder keeps the project working.
  const std::string moved = dir + "_moved";
  fs::remove_all(moved);
  ASSERT_TRUE(SaveProject(dir + "/p.choros", p).ok());
  fs::rename(dir, moved);
  Result<Project> back = LoadProject(moved + "/p.choros");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->takes[0].path, moved + "/takes/a.bvh");
  fs::remove_all(moved);
}

TEST(Project, MusicBeatSyncFlagRoundTripsAndIsOnInOlderFiles) {
  const std::string dir = TempDir("beat_sync");
  Project p = FullProject(dir);
  MusicSettings music;
  music.path = dir + "/song.wav";
  music.beat_sync = false;  // carried for the editor's playback only
  p.music = music;
  const std::string text = SerializeProject(p, dir);
  const std::string key = "\"beat_sync\": false,\n";
  ASSERT_NE(text.find(key), std::string::npos) << text;
  Result<Project> back = ParseProject(text, "p.choros", dir);
  ASSERT_TRUE(back.ok()) << back.error().Format();
  ASSERT_TRUE(back->music.has_value());
  EXPECT_FALSE(back->music->beat_sync);
  // A file written before the flag existed synchronises, as it did then.
  std::string older = text;
  older.erase(older.find(key), key.size());  // still valid JSON (only the indentation grows)
  Result<Project> old_back = ParseProject(older, "old.choros", dir);
  ASSERT_TRUE(old_back.ok()) << old_back.error().Format() << older;
  EXPECT_TRUE(old_back->music->beat_sync);
}

TEST(Project, RefusesANewerSchema) {
  Result<Project> r = ParseProject(R"({"format": "choros-project", "schema_version": 7})", "new.choros", "/");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().Format(),
            "new.choros: was written by a newer Choros (project schema 7; this version reads up to 1)");
}

TEST(Project, ReportsLineAndColumnOfCorruptJson) {
  const std::string text = "{\n  \"format\": \"choros-project\",\n  \"schema_version\": 1,\n  \"takes\": [,]\n}\n";
  Result<Project> r = ParseProject(text, "bad.choros", "/");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().line, 4);
  EXPECT_EQ(r.error().column, 13);
  EXPECT_EQ(r.error().Format().rfind("bad.choros:4:13: not a valid project file: ", 0), 0u) << r.error().Format();
}

TEST(Project, NamesTheKeyOfAWrongValue) {
  const auto parse = [](const std::string& body) {
    return ParseProject(R"({"format": "choros-project", "schema_version": 1, )" + body + "}", "p.choros", "/");
  };
  EXPECT_EQ(parse(R"("segmentation": {"tolerance": "wide"})").error().Format(),
            "p.choros: 'segmentation.tolerance' must be a finite number");
  EXPECT_EQ(parse(R"("synthesis": {"walk": {"tie_break": "coin"}})").error().Format(),
            "p.choros: 'synthesis.walk.tie_break' must be \"cheapest\" or \"seeded_random\"");
  EXPECT_EQ(parse(R"("takes": [{"path": ""}])").error().Format(), "p.choros: 'takes[0].path' must name the take's file");
  EXPECT_EQ(parse(R"("takes": [{"path": "a.bvh", "manual_boundaries": [0, 5, 5]}])").error().Format(),
            "p.choros: take 1: manual boundaries must be increasing frame numbers >= 0");
  EXPECT_EQ(parse(R"("synthesis": {"graph": {"added_edges": [[1]]}})").error().Format(),
            "p.choros: 'synthesis.graph.added_edges' must be a list of [from, to] pairs");
  EXPECT_FALSE(ParseProject("[1, 2]", "p.choros", "/").ok());
  EXPECT_EQ(ParseProject("{}", "p.choros", "/").error().Format(),
            "p.choros: not a Choros project file (missing \"format\": \"choros-project\")");
}

TEST(Project, ListsMissingTakes) {
  const std::string dir = TempDir("missing");
  Project p = FullProject(dir);
  std::ofstream(p.takes[0].path) << "x";
  EXPECT_EQ(MissingTakes(p), std::vector<int>{1});
  EXPECT_TRUE(IsProjectPath("/a/b/Dance.CHOROS"));
  EXPECT_FALSE(IsProjectPath("/a/b/dance.bvh"));
  EXPECT_EQ(AutosavePath("/a/b/dance.choros", "/r"), "/a/b/.dance.choros.autosave");
  EXPECT_EQ(AutosavePath("", "/r"), "/r/untitled.choros.autosave");
}

TEST(Project, AProcessKilledWhileSavingLeavesTheLastGoodProject) {
  const std::string dir = TempDir("killed");
  const std::string path = dir + "/p.choros";
  Project p = FullProject(dir);
  ASSERT_TRUE(SaveProject(path, p).ok());
  // Big projects make each save take long enough to be interrupted mid-write.
  for (int i = 0; i < 20000; ++i) p.takes[0].edits.pinned_boundaries.push_back(100 + i);
  for (int round = 0; round < 12; ++round) {
    const pid_t child = ::fork();
    if (child == 0) {
      for (int k = 0;; ++k) {
        p.synthesis.walk.seed = static_cast<std::uint64_t>(k);
        (void)SaveProject(path, p);
      }
    }
    ::usleep(static_cast<useconds_t>(3000 + 1700 * round));
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    Result<Project> back = LoadProject(path);
    ASSERT_TRUE(back.ok()) << "round " << round << ": " << back.error().Format();
  }
}

TEST(Project, SaveRefusesAnInvalidProjectAndKeepsTheFile) {
  const std::string dir = TempDir("invalid");
  const std::string path = dir + "/p.choros";
  Project p = FullProject(dir);
  ASSERT_TRUE(SaveProject(path, p).ok());
  const std::string before = *ReadFileBytes(path);
  p.segmentation.tolerance = -1;
  EXPECT_FALSE(SaveProject(path, p).ok());
  EXPECT_EQ(*ReadFileBytes(path), before);
}

}  // namespace choros
