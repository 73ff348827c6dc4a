// choros-cli accepts a .choros project wherever it accepts a take; the command-line options given
// explicitly override the project's settings. Also beat sync from a constant --bpm.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/project/project.h"
#include "tests/cli/cli_runner.h"

namespace choros {
namespace {

using testing::RunChorosCli;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Folder {
  std::string dir;
  std::string take;
};

Folder SampleFolder(const std::string& name) {
  Folder f;
  f.dir = testing::MakeTempDir("project_" + name);
  f.take = f.dir + "/sample.bvh";
  const testing::CliRun run = RunChorosCli({"sample", f.take, "--periods", "8", "--seed", "3"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return f;
}

}  // namespace

TEST(CliProject, SynthFromAProjectEqualsSynthFromItsTakes) {
  const Folder f = SampleFolder("synth");
  Project project;
  ProjectTake take;
  take.path = f.take;
  project.takes.push_back(take);
  project.synthesis.output_frames = 700;
  project.synthesis.walk.seed = 9;
  project.synthesis.graph.max_degree = 4;
  ASSERT_TRUE(SaveProject(f.dir + "/dance.choros", project).ok());

  const testing::CliRun from_project =
      RunChorosCli({"synth", f.dir + "/dance.choros", "-o", f.dir + "/a.bvh"});
  ASSERT_EQ(from_project.exit_code, 0) << from_project.err;
  const testing::CliRun from_take = RunChorosCli(
      {"synth", f.take, "-o", f.dir + "/b.bvh", "--frames", "700", "--seed", "9", "--degree", "4"});
  ASSERT_EQ(from_take.exit_code, 0) << from_take.err;
  EXPECT_EQ(Slurp(f.dir + "/a.bvh"), Slurp(f.dir + "/b.bvh"));

  // An explicit option overrides the project; the rest of the project still applies.
  const testing::CliRun overridden =
      RunChorosCli({"synth", f.dir + "/dance.choros", "-o", f.dir + "/c.bvh", "--frames", "300"});
  ASSERT_EQ(overridden.exit_code, 0) << overridden.err;
  EXPECT_NE(overridden.out.find("(300 frames"), std::string::npos) << overridden.out;
}

TEST(CliProject, SegmentAcceptsAProject) {
  const Folder f = SampleFolder("segment");
  Project project;
  ProjectTake take;
  take.path = f.take;
  project.takes.push_back(take);
  project.segmentation.periods = 8;
  ASSERT_TRUE(SaveProject(f.dir + "/seg.choros", project).ok());
  const testing::CliRun run = RunChorosCli({"segment", f.dir + "/seg.choros", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["periods"], 8);
}

TEST(CliProject, ReportsABrokenProjectWithItsLocation) {
  const std::string dir = testing::MakeTempDir("project_broken");
  std::ofstream(dir + "/bad.choros") << "{\n  \"format\": \"choros-project\",\n  oops\n}\n";
  const testing::CliRun run = RunChorosCli({"synth", dir + "/bad.choros", "-o", dir + "/x.bvh"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind(dir + "/bad.choros:3:3: error: not a valid project file: ", 0), 0u)
      << run.err;
}

TEST(CliProject, ConstantTempoPutsSeamsOnTheBeatGrid) {
  const Folder f = SampleFolder("bpm");
  const testing::CliRun run = RunChorosCli({"synth", f.take, "-o", f.dir + "/d.bvh", "--frames",
                                            "900", "--bpm", "96", "--report", f.dir + "/r.json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(Slurp(f.dir + "/r.json"));
  ASSERT_TRUE(report["beat_sync"].is_object());
  EXPECT_EQ(report["frames"], 900);
  const int beats = report["beat_sync"]["beats_per_pattern"];
  const double pattern_frames = beats * 60.0 * 30.0 / 96.0;
  const std::vector<int> seams = report["seams"];
  ASSERT_GT(seams.size(), 3u);
  for (size_t j = 0; j < seams.size(); ++j) {
    EXPECT_EQ(seams[j], static_cast<int>(std::lround((j + 1) * pattern_frames))) << "seam " << j;
  }
}

}  // namespace choros
