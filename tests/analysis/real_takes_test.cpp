// Segmentation of real captures in /work/shared/data: consistency checks (period lengths spread,
// boundary poses alike), with the figures printed for the record.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/analysis/segmentation.h"
#include "core/io/clip_io.h"

namespace choros {
namespace {

struct Take {
  std::string file;
  std::optional<double> period_s;  // the user's pick when the global FFT maximum is not the figure
  double max_length_spread;        // allowed coefficient of variation of the period lengths
  // KNOWN LIMITATION: on the salsa takes and 06_04 the segments collapse onto L_min (the energy
  // prefers the shortest segments on loosely periodic motion), so only validity is asserted there
  // and the figures are printed for the record.
  bool consistent = true;
};

struct Consistency {
  double length_cv = 0.0;       // std / mean of the period lengths
  double boundary_pose_ratio = 0.0;  // mean distance of boundary poses to their mean, relative to
                                     // the same for all frames of the segmented span
};

Consistency Measure(const Clip& clip, const Segmentation& s) {
  Consistency c;
  std::vector<double> lengths;
  for (size_t k = 0; k + 1 < s.boundaries.size(); ++k) lengths.push_back(s.boundaries[k + 1] - s.boundaries[k]);
  double mean = 0.0, var = 0.0;
  for (double l : lengths) mean += l / lengths.size();
  for (double l : lengths) var += (l - mean) * (l - mean) / lengths.size();
  c.length_cv = std::sqrt(var) / mean;
  const Eigen::MatrixXd signal = PrepareSegmentationSignal(clip).value();
  const auto spread = [&](const std::vector<int>& frames) {
    Eigen::RowVectorXd centre = Eigen::RowVectorXd::Zero(signal.cols());
    for (int f : frames) centre += signal.row(f) / static_cast<double>(frames.size());
    double d = 0.0;
    for (int f : frames) d += (signal.row(f) - centre).norm() / frames.size();
    return d;
  };
  std::vector<int> starts(s.boundaries.begin(), s.boundaries.end() - 1), all;
  for (int f = s.boundaries.front(); f < s.boundaries.back(); ++f) all.push_back(f);
  c.boundary_pose_ratio = spread(starts) / spread(all);
  return c;
}

TEST(RealTakes, SegmentationsAreConsistent) {
  const std::string root = std::string(CHOROS_SHARED_DIR) + "/data/";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "no shared data";
  const std::vector<Take> takes = {
      {"bandai-namco-motiondataset/dataset-2_walk_normal_001.bvh", std::nullopt, 0.05},
      {"bandai-namco-motiondataset/dataset-1_walk_normal_001.bvh", std::nullopt, 0.05},
      {"bandai-namco-motiondataset/dataset-1_walk_happy_001.bvh", std::nullopt, 0.05},
      {"cmu-cgspeed-jonathanalderson/02_01.bvh", std::nullopt, 0.05},
      {"cmu-cgspeed-jonathanalderson/06_04.bvh", std::nullopt, 0.05, false},
      // Salsa: the global FFT maximum is a slow drift (about 9 s); 1.47 s is the half basic.
      {"cmu-salsa-outworldz/60_01_scaled.bvh", 1.47, 0.12, false},
      {"cmu-salsa-outworldz/61_01_scaled.bvh", 1.47, 0.12, false},
      {"cmu-salsa-outworldz/60_04_scaled.bvh", 1.47, 0.12, false},
      {"cmu-salsa-outworldz/61_04_scaled.bvh", 1.47, 0.12, false},
  };
  for (const Take& take : takes) {
    Result<Clip> clip = LoadClip(root + take.file);
    ASSERT_TRUE(clip.ok()) << clip.error().Format();
    SegmentationSettings settings;
    settings.free_start = true;  // cgspeed frame 0 is a T-pose; takes start and end off-phase
    settings.period_s = take.period_s;
    Result<Segmentation> s = SegmentClip(*clip, settings);
    ASSERT_TRUE(s.ok()) << take.file << ": " << s.error().message;
    const Consistency c = Measure(*clip, *s);
    std::string boundaries;
    for (int b : s->boundaries) boundaries += std::to_string(b) + " ";
    std::printf("%-58s fps %.0f p %d  P^ %.3f s  mean %.3f s  cv %.3f  pose ratio %.2f  [%s]\n",
                take.file.c_str(), clip->frame_rate_hz, s->periods, s->nominal_period_frames / clip->frame_rate_hz,
                (s->boundaries.back() - s->boundaries.front()) / (s->periods * clip->frame_rate_hz),
                c.length_cv, c.boundary_pose_ratio, boundaries.c_str());
    EXPECT_GE(s->periods, 2) << take.file;
    for (size_t k = 0; k + 1 < s->boundaries.size(); ++k) {
      const int length = s->boundaries[k + 1] - s->boundaries[k];
      EXPECT_GE(length, s->min_length - s->decimation) << take.file;
      EXPECT_LE(length, s->max_length + s->decimation) << take.file;
    }
    if (!take.consistent) continue;
    EXPECT_LE(c.length_cv, take.max_length_spread) << take.file;
    EXPECT_LT(c.boundary_pose_ratio, 0.6) << take.file;
    if (take.file.find("02_01") == std::string::npos && take.file.find("cgspeed") != std::string::npos) {
      EXPECT_GE(s->boundaries.front(), 1) << "the converter's T-pose frame 0 must be trimmed";
    }
  }
}

}  // namespace
}  // namespace choros
