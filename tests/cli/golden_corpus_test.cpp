// The golden corpus: what choros-cli says and writes for every take in ../shared/data (`info
// --json`, `segment --json`, and a `synth` dance as BVH and GLB with a fixed seed), recorded in
// tests/cli/golden_corpus.json. A refactoring must leave all of it unchanged; a change of output on
// purpose re-records the corpus in the same commit (CHOROS_UPDATE_GOLDEN=1, see README "Tests")
// and says why.
//
// Numbers are compared to a relative 1e-6 (the same build gives the same bits; the tolerance only
// absorbs another compiler's rounding). A dance is compared by its frame and channel counts, frame
// rate and eight fixed projections of all its values, which any change of a value moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/clip_io.h"
#include "tests/cli/cli_runner.h"

namespace choros {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::RunChorosCli;

const char* const kCorpusPath = CHOROS_SOURCE_DIR "/tests/cli/golden_corpus.json";

// Takes and animations in ../shared/data, relative to it, sorted.
std::vector<std::string> CorpusTakes() {
  std::vector<std::string> takes;
  const fs::path root = fs::path(CHOROS_SHARED_DIR) / "data";
  if (!fs::exists(root)) return takes;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".bvh" || ext == ".fbx" || ext == ".glb")) {
      takes.push_back(fs::relative(entry.path(), root).string());
    }
  }
  std::sort(takes.begin(), takes.end());
  return takes;
}

// Keys that name this machine's paths or time this run.
void DropVolatile(json& j) {
  if (j.is_object()) {
    for (const char* key : {"file", "seconds", "output", "report"}) j.erase(key);
    for (auto& [key, value] : j.items()) DropVolatile(value);
  } else if (j.is_array()) {
    for (json& value : j) DropVolatile(value);
  }
}

json Fingerprint(const Clip& clip) {
  json out;
  out["frames"] = clip.frame_count();
  out["channels"] = clip.channel_count();
  out["fps"] = clip.frame_rate_hz;
  std::vector<double> projections(8, 0.0);
  double magnitude = 0.0;
  for (Eigen::Index f = 0; f < clip.values.rows(); ++f) {
    for (Eigen::Index c = 0; c < clip.values.cols(); ++c) {
      const double v = clip.values(f, c);
      magnitude += std::abs(v);
      for (size_t k = 0; k < projections.size(); ++k) {
        projections[k] +=
            v * std::sin(0.37 * static_cast<double>(f) + 1.71 * static_cast<double>(c) +
                         2.13 * static_cast<double>(k));
      }
    }
  }
  out["projections"] = projections;
  out["magnitude"] = magnitude;
  return out;
}

// A refusal: its exit code and message, with this machine's paths taken out.
json Refusal(const testing::CliRun& run, const std::string& path, const std::string& scratch) {
  std::string message = run.err;
  for (const std::string& p : {path, scratch}) {
    for (size_t at = message.find(p); at != std::string::npos; at = message.find(p, at)) {
      message.replace(at, p.size(), "<path>");
    }
  }
  return json{{"exit_code", run.exit_code}, {"message", message}};
}

// One take's entry: the CLI's answers, and refusals as their exit code and message.
json Record(const std::string& relative, const std::string& scratch) {
  const std::string path = testing::SharedDataPath(relative);
  json entry;
  const auto answer = [&](const std::vector<std::string>& args) {
    const testing::CliRun run = RunChorosCli(args);
    if (run.exit_code != 0) return Refusal(run, path, scratch);
    json result = json::parse(run.out, nullptr, false);
    DropVolatile(result);
    return result;
  };
  entry["info"] = answer({"info", path, "--json"});
  entry["segment"] = answer({"segment", path, "--json"});
  for (const char* ext : {".bvh", ".glb"}) {
    const std::string out = scratch + "/dance" + ext;
    const testing::CliRun run =
        RunChorosCli({"synth", path, "-o", out, "--seconds", "20", "--seed", "1"});
    json dance;
    if (run.exit_code != 0) {
      dance = Refusal(run, path, scratch);
    } else {
      Result<Clip> clip = LoadClip(out);
      if (clip.ok()) {
        dance = Fingerprint(*clip);
      } else {
        dance["unreadable"] = clip.error().message;
      }
    }
    entry[std::string("synth") + ext] = dance;
  }
  return entry;
}

// Differences between `expected` and `actual`, one line each, under `where`.
void Compare(const json& expected, const json& actual, const std::string& where,
             std::vector<std::string>& differences) {
  if (expected.is_number() && actual.is_number()) {
    const double a = expected.get<double>(), b = actual.get<double>();
    if (std::abs(a - b) > 1e-6 * std::max({1.0, std::abs(a), std::abs(b)})) {
      differences.push_back(where + ": " + expected.dump() + " -> " + actual.dump());
    }
    return;
  }
  if (expected.type() != actual.type()) {
    differences.push_back(where + ": " + expected.dump().substr(0, 80) + " -> " +
                          actual.dump().substr(0, 80));
    return;
  }
  if (expected.is_object()) {
    for (const auto& [key, value] : expected.items()) {
      if (!actual.contains(key)) {
        differences.push_back(where + "/" + key + ": missing");
      } else {
        Compare(value, actual[key], where + "/" + key, differences);
      }
    }
    for (const auto& [key, value] : actual.items()) {
      if (!expected.contains(key)) differences.push_back(where + "/" + key + ": new");
    }
  } else if (expected.is_array()) {
    if (expected.size() != actual.size()) {
      differences.push_back(where + ": " + std::to_string(expected.size()) + " -> " +
                            std::to_string(actual.size()) + " elements");
      return;
    }
    for (size_t i = 0; i < expected.size(); ++i) {
      Compare(expected[i], actual[i], where + "[" + std::to_string(i) + "]", differences);
    }
  } else if (expected != actual) {
    differences.push_back(where + ": " + expected.dump().substr(0, 80) + " -> " +
                          actual.dump().substr(0, 80));
  }
}

TEST(GoldenCorpus, EveryTakeGivesTheRecordedAnswers) {
  const std::vector<std::string> takes = CorpusTakes();
  if (takes.empty()) GTEST_SKIP() << "shared data not available";
  const std::string scratch = testing::MakeTempDir("golden");
  json corpus;
  for (const std::string& take : takes) corpus[take] = Record(take, scratch);
  const char* update = std::getenv("CHOROS_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    const std::string temp = std::string(kCorpusPath) + ".tmp";
    {
      std::ofstream file(temp);
      file << corpus.dump(1) << "\n";
      ASSERT_TRUE(file.good()) << "cannot write " << temp;
    }
    fs::rename(temp, kCorpusPath);
    GTEST_SKIP() << "recorded " << takes.size() << " takes in " << kCorpusPath;
  }
  std::ifstream file(kCorpusPath);
  ASSERT_TRUE(file.good()) << kCorpusPath << " is missing: record it with CHOROS_UPDATE_GOLDEN=1";
  std::ostringstream text;
  text << file.rdbuf();
  const json expected = json::parse(text.str(), nullptr, false);
  ASSERT_FALSE(expected.is_discarded()) << kCorpusPath << " is not JSON";
  std::vector<std::string> differences;
  Compare(expected, corpus, "", differences);
  std::string listing;
  for (size_t i = 0; i < std::min<size_t>(differences.size(), 40); ++i) {
    listing += "  " + differences[i] + "\n";
  }
  EXPECT_TRUE(differences.empty())
      << differences.size() << " differences from the golden corpus (the first 40):\n"
      << listing
      << "If the change of output is intended, re-record with CHOROS_UPDATE_GOLDEN=1 and say why "
         "in the commit.";
}

}  // namespace
}  // namespace choros
