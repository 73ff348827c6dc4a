// How faithful a synthesised dance is to the recording it was made from, judged by forward
// kinematics against the source frame each output frame was copied from (ALGORITHM.md section 7,
// "How to judge a stitch"). The figures are ratios to the recording wherever a ratio makes sense,
// so they mean the same on any skeleton, unit and frame rate.
#pragma once

#include <vector>

#include "core/motion/clip.h"
#include "core/synthesis/assembly.h"

namespace choros {

struct FidelitySettings {
  int up_axis = 1;
  double near_seam_s = 0.125;    // frames this close to a seam are "seam" frames
  double far_from_seam_s = 0.3;  // frames farther than this from every seam should be the recording
  double floor_band_fraction = 0.02;  // a foot is on the floor within this share of body height
};

struct SeamQuality {
  int frame = 0;  // first output frame after the seam
  // False where the walk plays a pattern's recorded successor: the dance is the recording across
  // that join, nothing is cut or stitched, and it counts in none of the seam figures.
  bool cut = true;
  // Largest root-relative joint move between the seam's two frames, over the recording's 99.5th
  // percentile of the same move between consecutive frames.
  double pose_jump_ratio = 0.0;
  // Largest root-relative joint acceleration within near_seam_s of the seam, over the
  // recording's 99.5th percentile.
  double peak_acceleration_ratio = 0.0;
  // Mean horizontal speed of feet on the floor within near_seam_s, over the mean of the source
  // frames the whole dance was copied from (0 when no foot is on the floor there).
  double foot_sliding_ratio = 0.0;
  // Rougher than the recording: a jump or an acceleration above 1.1x its 99.5th percentile.
  [[nodiscard]] bool rough() const {
    return cut && (pose_jump_ratio > 1.1 || peak_acceleration_ratio > 1.1);
  }
};

struct FidelityReport {
  // Largest joint deviation (root-relative, heading-aligned) from the source frame, % of body
  // height: the median frame, and the 95th percentile of the frames far from seams.
  double joints_moved_pct = 0.0;
  double joints_moved_far_pct = 0.0;
  // |body lean - source frame's lean| (root -> head against up), degrees: median, 95th percentile.
  double lean_change_deg = 0.0;
  double lean_change_p95_deg = 0.0;
  // Mean horizontal speed of a foot on the floor, dance over the source frames it was copied
  // from (each counted as often as the dance copies it).
  double foot_sliding_ratio = 0.0;
  // Share of (frame, foot) pairs with the foot on the floor, dance over the same source frames.
  double planted_ratio = 0.0;
  // 99.5th percentile near seams (cuts only, SeamQuality::cut) over the recording's 99.5th
  // percentile (all frames) of the largest root-relative joint speed and acceleration per frame,
  // and of the knee's angular speed.
  double seam_speed_ratio = 0.0;
  double seam_acceleration_ratio = 0.0;
  double knee_speed_ratio = 0.0;
  std::vector<SeamQuality> seams;
  [[nodiscard]] int WorstSeam() const;  // index into seams of the roughest, -1 when none
};

// `entries` as AssembledDance::entries of the dance; `takes` the sources they index.
FidelityReport MeasureFidelity(const std::vector<Clip>& takes,
                               const std::vector<SourceSpan>& entries, const Clip& dance,
                               const std::vector<int>& seams, const FidelitySettings& settings);

}  // namespace choros
