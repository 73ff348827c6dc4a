#include "core/project/project.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/base/file_util.h"
#include "tests/support/temp_dir.h"

namespace choros {
namespace {
namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const std::string dir = choros::testing::MakeTempDir("project_" + name);
  fs::create_directories(dir + "/takes");
  return dir;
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
  p.synthesis.stitch.transition = SeamTransition::kRaisedCosine;
  p.synthesis.stitch.transition_s = 0.45;
  p.synthesis.stitch.denoise = true;
  p.synthesis.stitch.foot_lock = false;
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
  EXPECT_EQ(back->synthesis.stitch, p.synthesis.stitch);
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

// Before seam transitions, "stitching" held the low-pass that was the stitch: {"enabled", cutoffs}.
// Such a file opens with today's transitions, foot locking and no denoising; its cutoffs are kept
// (they are the denoiser's now).
TEST(Project, OldFilterSettingsOpenWithTodaysTransitions) {
  const std::string dir = TempDir("old_stitching");
  const std::string text = R"({"format": "choros-project", "schema_version": 1,
    "takes": [{"path": "a.bvh"}],
    "synthesis": {"stitching": {"root_orientation_cutoff_hz": 2.5, "root_translation_cutoff_hz": 2.0,
                                "joint_cutoff_hz": 5.0, "enabled": false}}})";
  Result<Project> old = ParseProject(text, "old.choros", dir);
  ASSERT_TRUE(old.ok()) << old.error().Format();
  const StitchSettings& stitch = old->synthesis.stitch;
  EXPECT_EQ(stitch.transition, SeamTransition::kInertialize);
  EXPECT_FALSE(stitch.denoise);
  EXPECT_TRUE(stitch.foot_lock);
  EXPECT_DOUBLE_EQ(stitch.root_orientation_cutoff_hz, 2.5);
  EXPECT_DOUBLE_EQ(stitch.root_translation_cutoff_hz, 2.0);
  EXPECT_DOUBLE_EQ(stitch.joint_cutoff_hz, 5.0);
  std::string unknown = text;
  unknown.replace(unknown.find("\"enabled\": false"), 16, "\"transition\": \"blur\"");
  Result<Project> bad = ParseProject(unknown, "bad.choros", dir);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("'synthesis.stitching.transition' must be \"inertialize\""),
            std::string::npos)
      << bad.error().message;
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
  Result<Project> r =
      ParseProject(R"({"format": "choros-project", "schema_version": 7})", "new.choros", "/");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(
      r.error().Format(),
      "new.choros: was written by a newer Choros (project schema 7; this version reads up to 1)");
}

TEST(Project, ReportsLineAndColumnOfCorruptJson) {
  const std::string text =
      "{\n  \"format\": \"choros-project\",\n  \"schema_version\": 1,\n  \"takes\": [,]\n}\n";
  Result<Project> r = ParseProject(text, "bad.choros", "/");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().line, 4);
  EXPECT_EQ(r.error().column, 13);
  EXPECT_EQ(r.error().Format().rfind("bad.choros:4:13: not a valid project file: ", 0), 0u)
      << r.error().Format();
}

TEST(Project, NamesTheKeyOfAWrongValue) {
  const auto parse = [](const std::string& body) {
    return ParseProject(R"({"format": "choros-project", "schema_version": 1, )" + body + "}",
                        "p.choros", "/");
  };
  EXPECT_EQ(parse(R"("segmentation": {"tolerance": "wide"})").error().Format(),
            "p.choros: 'segmentation.tolerance' must be a finite number");
  EXPECT_EQ(parse(R"("synthesis": {"walk": {"tie_break": "coin"}})").error().Format(),
            "p.choros: 'synthesis.walk.tie_break' must be \"cheapest\" or \"seeded_random\"");
  EXPECT_EQ(parse(R"("takes": [{"path": ""}])").error().Format(),
            "p.choros: 'takes[0].path' must name the take's file");
  EXPECT_EQ(
      parse(R"("takes": [{"path": "a.bvh", "manual_boundaries": [0, 5, 5]}])").error().Format(),
      "p.choros: take 1: manual boundaries must be increasing frame numbers >= 0");
  EXPECT_EQ(parse(R"("synthesis": {"graph": {"added_edges": [[1]]}})").error().Format(),
            "p.choros: 'synthesis.graph.added_edges' must be a list of [from, to] pairs");
  EXPECT_FALSE(ParseProject("[1, 2]", "p.choros", "/").ok());
  EXPECT_EQ(ParseProject("{}", "p.choros", "/").error().Format(),
            "p.choros: not a Choros project file (missing \"format\": \"choros-project\")");
}

// Wrong types, numbers beyond double's range and integers beyond int's: each a located error that
// names the file and the key, never an exception and never a value truncated modulo 2^32.
TEST(Project, RefusesWrongTypesAndOutOfRangeNumbersNamingTheKey) {
  const auto parse = [](const std::string& body) {
    return ParseProject(R"({"format": "choros-project", "schema_version": 1, )" + body + "}",
                        "p.choros", "/");
  };
  const std::string not_a_project =
      "p.choros: not a Choros project file (missing \"format\": \"choros-project\")";
  for (const char* format : {"5", "null", "[]", "{}"}) {
    Result<Project> r = ParseProject(
        std::string(R"({"format": )") + format + R"(, "schema_version": 1})", "p.choros", "/");
    ASSERT_FALSE(r.ok()) << format;
    EXPECT_EQ(r.error().Format(), not_a_project);
  }
  Result<Project> r = ParseProject("{\"format\": \"choros-project\",\n \"schema_version\": 1e400}",
                                   "p.choros", "/");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(
      r.error().Format(),
      "p.choros:2:20: 'schema_version' is out of range: 1e400 (numbers must lie within +-1.8e308)");
  EXPECT_EQ(
      parse(R"("segmentation": {"tolerance": -1e400})").error().Format(),
      "p.choros:1:81: 'segmentation.tolerance' is out of range: -1e400 (numbers must lie within "
      "+-1.8e308)");
  EXPECT_EQ(
      parse(R"("takes": [{"path": "a.bvh", "pinned_boundaries": [3, 1e999]}])").error().message,
      "'takes[0].pinned_boundaries[1]' is out of range: 1e999 (numbers must lie within +-1.8e308)");

  r = ParseProject(R"({"format": "choros-project", "schema_version": 4294967297})", "p.choros",
                   "/");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().Format(),
            "p.choros: was written by a newer Choros (project schema 4294967297; this version "
            "reads up to 1)");
  r = ParseProject(R"({"format": "choros-project", "schema_version": -4294967295})", "p.choros",
                   "/");
  EXPECT_EQ(r.error().Format(), "p.choros: 'schema_version' must be at least 1");
  const std::string int_range = "must be an integer from -2147483648 to 2147483647";
  EXPECT_EQ(
      parse(R"("takes": [{"path": "a.bvh", "pinned_boundaries": [4294967396]}])").error().Format(),
      "p.choros: 'takes[0].pinned_boundaries[0]' " + int_range);
  EXPECT_EQ(
      parse(R"("takes": [{"path": "a.bvh", "pinned_boundaries": [2147483648]}])").error().Format(),
      "p.choros: 'takes[0].pinned_boundaries[0]' " + int_range);
  EXPECT_EQ(parse(R"("takes": [{"path": "a.bvh", "manual_boundaries": [0, -2147483649]}])")
                .error()
                .Format(),
            "p.choros: 'takes[0].manual_boundaries[1]' " + int_range);
  EXPECT_EQ(parse(R"("synthesis": {"output_frames": 18446744073709551615})").error().Format(),
            "p.choros: 'synthesis.output_frames' " + int_range);
  EXPECT_EQ(parse(R"("synthesis": {"walk": {"pins": [{"position": 4294967396, "pattern": 1}]}})")
                .error()
                .Format(),
            "p.choros: 'synthesis.walk.pins[0].position' " + int_range);
  EXPECT_EQ(parse(R"("synthesis": {"walk": {"start_pattern": 4294967297}})").error().Format(),
            "p.choros: 'synthesis.walk.start_pattern' " + int_range);
  EXPECT_EQ(parse(R"("synthesis": {"graph": {"added_edges": [[1, 4294967298]]}})").error().Format(),
            "p.choros: 'synthesis.graph.added_edges' must be a list of [from, to] pairs");
  EXPECT_EQ(
      parse(R"("music": {"path": "a.ogg", "beats_per_pattern": -2147483652})").error().Format(),
      "p.choros: 'music.beats_per_pattern' " + int_range);
  EXPECT_EQ(parse(R"("synthesis": {"walk": {"seed": -1}})").error().Format(),
            "p.choros: 'synthesis.walk.seed' must be a non-negative integer");
  EXPECT_EQ(parse(R"("segmentation": null)").error().Format(),
            "p.choros: 'segmentation' must be an object");
  EXPECT_EQ(parse(R"("takes": [{"path": []}])").error().Format(),
            "p.choros: 'takes[0].path' must be a string");
}

// 200,000 pins: the duplicate check is O(n log n) (a pairwise one took 30 s), and a pin past the
// output is refused before anything is sized by its position.
TEST(Project, ChecksManyWalkPinsQuicklyAndBoundsTheirPositions) {
  std::string pins;
  for (int i = 0; i < 200000; ++i) {
    pins += (i ? ", " : "") + std::string(R"({"position": )") + std::to_string(i) +
            R"(, "pattern": 0})";
  }
  const auto parse = [](const std::string& synthesis) {
    return ParseProject(
        R"({"format": "choros-project", "schema_version": 1, "synthesis": )" + synthesis + "}",
        "p.choros", "/");
  };
  Result<Project> r = parse(R"({"walk": {"pins": [)" + pins + "]}}");
  ASSERT_TRUE(r.ok()) << r.error().Format();
  EXPECT_EQ(r->synthesis.walk.pins.size(), 200000u);
  r = parse(R"({"walk": {"pins": [)" + pins + R"(, {"position": 199999, "pattern": 1}]}})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().Format(), "p.choros: two pins at walk position 199999");
  r = parse(R"({"output_frames": 900, "walk": {"pins": [{"position": 100000000, "pattern": 1}]}})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().Format(),
            "p.choros: walk pin at position 100000000 lies beyond the output: 900 frames hold at "
            "most 900 "
            "patterns");
}

// Names are bytes on Linux; a project is JSON text. Saving refuses a name that is not UTF-8 (the
// project would point at a file that does not exist), naming it; serialising never throws.
TEST(Project, SaveRefusesANonUtf8FileNameNamingIt) {
  const std::string dir = TempDir("latin1");
  Project p = FullProject(dir);
  p.takes[0].path = dir + "/takes/caf\xE9.bvh";
  const Status saved = SaveProject(dir + "/p.choros", p);
  ASSERT_FALSE(saved.ok());
  EXPECT_EQ(saved.error().Format(), dir + "/p.choros: take 1: the file name '" + dir +
                                        "/takes/caf\xEF\xBF\xBD.bvh' is not valid UTF-8; a project "
                                        "stores names as UTF-8 (rename it)");
  EXPECT_FALSE(fs::exists(dir + "/p.choros"));
  EXPECT_NE(SerializeProject(p, dir).find("caf\xEF\xBF\xBD.bvh"), std::string::npos);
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
