// Quality measures of a synthesised dance, computed by the library so the CLI, the editor and the
// tests agree on their definitions.
#pragma once

#include <vector>

#include "core/graph/pattern.h"
#include "core/motion/clip.h"

namespace choros {

struct DanceMetrics {
  double coverage = 0.0;  // share of the patterns (not excluded) that appear in the walk, [0, 1]
  double novelty = 0.0;   // share of walk transitions that are not the recording's own successor
  // Largest root-relative joint displacement between the two frames of a seam, divided by the 99th
  // percentile of the same frame-to-frame displacement over the source takes (<= 1: as smooth as
  // the source).
  double seam_smoothness = 0.0;
  double filter_rms_deg =
      0.0;  // RMS change the filter made to non-seam frames (rotations, degrees)
};

// Frame-to-frame displacement of the stacked root-relative joint positions, per frame transition
// (size frame_count - 1), skeleton units.
std::vector<double> PoseSpeeds(const Clip& clip);
// q-quantile (0..1, nearest rank) of the values; 0 for an empty list.
double Quantile(std::vector<double> values, double q);

DanceMetrics ComputeMetrics(const PatternSet& patterns, const std::vector<bool>& excluded,
                            const std::vector<int>& walk, const Clip& output,
                            const std::vector<int>& seams, double filter_rms_deg);

}  // namespace choros
