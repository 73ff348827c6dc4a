// Seamless stitching (ALGORITHM.md section 7): an FFT low-pass over every channel of the assembled
// dance, which removes the seam discontinuities (and capture noise).
//
// Per channel: unwrap (rotations); subtract the ramp joining the first and last samples (the FFT is
// circular); zero-pad to a length with prime factors 2, 3, 5 only; r2c; zero the bins above the
// cutoff; c2r; divide by the padded length; add the ramp back. Constants and ramps pass unchanged.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"

namespace choros {

struct StitchSettings {
  double root_orientation_cutoff_hz = 3.0;  // root rotation channels (paper: 10% of bins at 30 fps)
  double root_translation_cutoff_hz = 3.0;  // root position channels
  double joint_cutoff_hz = 6.0;             // every other channel (paper: 20% at 30 fps)
  bool enabled = true;                      // false: assembly only (for comparisons)
  [[nodiscard]] Status Validate() const;    // cutoffs finite and > 0
};

struct StitchReport {
  // RMS change over frames that are not within `seam_margin_frames` of a seam, over rotation
  // channels, degrees.
  double filter_rms_deg = 0.0;
};

// Smallest n' >= n whose prime factors are only 2, 3 and 5.
int SmoothFftSize(int n);

// Low-passes one series in place. Bins k with k * frame_rate_hz / n' > cutoff_hz are zeroed.
// `unwrap_degrees` first removes 360-degree jumps (rotation channels).
void LowPassSeries(Eigen::Ref<Eigen::VectorXd> series, double frame_rate_hz, double cutoff_hz,
                   bool unwrap_degrees);

// Filters every channel of `clip` in place with its joint group's cutoff. `seams` are output frames
// where patterns meet; frames within seam_margin_frames of a seam are left out of the RMS.
Result<StitchReport> StitchClip(Clip& clip, const std::vector<int>& seams,
                                const StitchSettings& settings, const TaskContext& task,
                                int seam_margin_frames = 0);

}  // namespace choros
