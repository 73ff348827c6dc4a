// The synthesised dance against the recording on every real BVH take in ../shared/data, with
// default settings: forward-kinematics fidelity figures (core/synthesis/fidelity.h) for each seam
// transition, printed as the README's comparison table and asserted for the default.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "core/analysis/segmentation.h"
#include "core/io/clip_io.h"
#include "core/synthesis/fidelity.h"
#include "core/synthesis/synthesize.h"

namespace choros {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> RealTakes() {
  std::vector<std::string> paths;
  const fs::path root = fs::path(CHOROS_SHARED_DIR) / "data";
  if (!fs::exists(root)) return paths;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file() && entry.path().extension() == ".bvh") {
      paths.push_back(entry.path().string());
    }
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

struct Variant {
  const char* name;
  SeamTransition transition;
  bool foot_lock;
  bool denoise = false;
};

constexpr Variant kVariants[] = {
    {"euler low-pass (before)", SeamTransition::kEulerLowPass, false},
    {"raised-cosine blend", SeamTransition::kRaisedCosine, false},
    {"inertialization", SeamTransition::kInertialize, false},
    {"default (inertialization + foot lock)", SeamTransition::kInertialize, true},
    {"denoise (opt-in) + default", SeamTransition::kInertialize, true, true},
};

struct Row {
  FidelityReport figures;
  double cpu_s_per_10k = 0.0;
};

Row Synthesize(const Clip& take, const std::vector<int>& boundaries, const Variant& variant) {
  SynthesisSettings settings;
  settings.output_frames = static_cast<int>(std::lround(40.0 * take.frame_rate_hz));
  settings.walk.seed = 1;
  settings.stitch.transition = variant.transition;
  settings.stitch.foot_lock = variant.foot_lock;
  settings.stitch.denoise = variant.denoise;
  const std::clock_t start = std::clock();
  Result<Dance> dance = SynthesizeDance({take}, {boundaries}, settings, {});
  const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  EXPECT_TRUE(dance.ok()) << (dance.ok() ? "" : dance.error().message);
  Row row;
  if (!dance.ok()) return row;
  row.cpu_s_per_10k = cpu * 10000.0 / settings.output_frames;
  row.figures =
      MeasureFidelity(dance->patterns.takes, dance->entries, dance->clip, dance->seams, {});
  return row;
}

TEST(FidelityRealTakes, DefaultDanceIsAsFaithfulAsTheRecording) {
  const std::vector<std::string> takes = RealTakes();
  if (takes.empty()) GTEST_SKIP() << "shared data not available";
  std::printf(
      "| take | stitch | joints moved %% (median / far p95) | lean change deg (median / p95) "
      "| foot sliding | planted share | seam speed | seam accel | knee speed | CPU s / 10k frames "
      "|\n");
  int measured = 0, met = 0;
  for (const std::string& path : takes) {
    Result<Clip> clip = LoadClip(path);
    ASSERT_TRUE(clip.ok()) << clip.error().message;
    Result<Segmentation> segmentation = SegmentClip(*clip, SegmentationSettings{}, {});
    const std::string name = fs::path(path).stem().string();
    if (!segmentation.ok()) {
      std::printf("| %s | not segmented: %s |\n", name.c_str(),
                  segmentation.error().message.c_str());
      continue;
    }
    ++measured;
    for (const Variant& variant : kVariants) {
      const Row row = Synthesize(*clip, segmentation->boundaries, variant);
      const FidelityReport& f = row.figures;
      std::printf(
          "| %s | %s | %.2f / %.2f | %.2f / %.2f | %.2fx | %.2fx | %.2fx | %.2fx | %.2fx | %.3f "
          "|\n",
          name.c_str(), variant.name, f.joints_moved_pct, f.joints_moved_far_pct, f.lean_change_deg,
          f.lean_change_p95_deg, f.foot_sliding_ratio, f.planted_ratio, f.seam_speed_ratio,
          f.seam_acceleration_ratio, f.knee_speed_ratio, row.cpu_s_per_10k);
      if (variant.denoise) {
        // The whole-dance low-pass on rotations no longer tilts the dancer as the Euler one did
        // (61_01: 4.5 / 19 degrees); what remains is the real motion above the cutoff it removes.
        // Guards at the figures reached; the target is 1 / 1 degree (README).
        SCOPED_TRACE(name + " denoised");
        EXPECT_LE(f.lean_change_deg, 2.0);
        EXPECT_LE(f.lean_change_p95_deg, 10.0);
      }
      if (&variant != &kVariants[3]) continue;
      SCOPED_TRACE(name);
      // Met on every take: away from seams the dance is the recording, its lean is kept, and
      // its feet are on the floor as often as in the frames it copies.
      EXPECT_LE(f.joints_moved_pct, 1.0);
      EXPECT_LE(f.joints_moved_far_pct, 1.0);
      EXPECT_LE(f.lean_change_deg, 1.0);
      EXPECT_GE(f.planted_ratio, 0.95);
      // Not yet met on every take (README, "Fidelity to the recording"): guards at the figures
      // reached, so a regression fails; the targets are lean p95 <= 1 deg, sliding <= 1.1x,
      // seam speed, acceleration and knee speed <= 1.1x.
      EXPECT_LE(f.lean_change_p95_deg, 1.6);
      EXPECT_LE(f.foot_sliding_ratio, 1.55);
      EXPECT_LE(f.seam_speed_ratio, 1.9);
      EXPECT_LE(f.seam_acceleration_ratio, 1.75);
      EXPECT_LE(f.knee_speed_ratio, 1.55);
      met += f.lean_change_p95_deg <= 1.0 && f.foot_sliding_ratio <= 1.1 &&
             f.planted_ratio >= 0.95 && f.seam_speed_ratio <= 1.1 &&
             f.seam_acceleration_ratio <= 1.1 && f.knee_speed_ratio <= 1.1;
    }
  }
  std::printf("every target met on %d of %d takes\n", met, measured);
  EXPECT_GT(measured, 10);
}

}  // namespace
}  // namespace choros
