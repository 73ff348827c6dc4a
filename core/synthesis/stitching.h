// Seamless stitching (ALGORITHM.md section 7): how the seams of an assembled dance are made
// invisible, and the paper's whole-signal FFT low-pass, now an opt-in denoiser.
//
// The low-pass, per series: unwrap (rotations); subtract the ramp joining the first and last
// samples (the FFT is circular); zero-pad to a length with prime factors 2, 3, 5 only; r2c; zero
// the bins above the cutoff; c2r; divide by the padded length; add the ramp back. Constants and
// ramps pass unchanged.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"

namespace choros {

enum class SeamTransition : std::uint8_t {
  // Default: seam-local transitions on rotations (transitions.h), then foot locking.
  kInertialize,
  // The assembly's raised-cosine blend of every channel (AssemblySettings::seam_blend_s) alone.
  kRaisedCosine,
  // The raised-cosine blend, then the paper's low-pass run per Euler channel over the whole dance
  // (what Choros did before; it tilts turning dancers and slides feet: kept for comparison).
  kEulerLowPass,
};

struct StitchSettings {
  SeamTransition transition = SeamTransition::kInertialize;
  double transition_s = 0.3;  // half width of a seam's transition, seconds (>= 0)
  // With kInertialize: AssemblySettings::seam_search_s, how far a cut may move to a better match.
  double cut_search_s = 0.2;
  // The paper's whole-signal FFT low-pass as a denoiser for noisy input, done on rotations
  // (DenoiseClip), before foot locking. Off by default: clean mocap needs no filter.
  bool denoise = false;
  double root_orientation_cutoff_hz = 3.0;  // root rotation (paper: 10% of bins at 30 fps)
  double root_translation_cutoff_hz = 3.0;  // root position channels
  double joint_cutoff_hz = 6.0;             // every other joint (paper: 20% at 30 fps)
  bool foot_lock = true;                    // restore the source's foot contacts (foot_lock.h)
  [[nodiscard]] Status Validate() const;    // cutoffs finite and > 0, transition_s >= 0
  friend bool operator==(const StitchSettings&, const StitchSettings&) = default;
};

// Name of a transition as projects and the CLI spell it ("inertialize", "raised-cosine",
// "euler-lowpass"), and its parse (nullopt for anything else).
const char* SeamTransitionName(SeamTransition transition);
std::optional<SeamTransition> ParseSeamTransition(std::string_view name);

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

// The denoiser: low-passes every joint's rotation as a unit quaternion (hemisphere made continuous,
// the four components filtered, renormalised; the root's heading about `up_axis` filtered apart
// from its tilt) and every position channel, with the settings' cutoffs; rotations are written
// back as the joint's Euler channels closest to the previous frame. Joints whose rotation is not
// three distinct Euler axes are filtered per channel.
Result<StitchReport> DenoiseClip(Clip& clip, const StitchSettings& settings, int up_axis,
                                 const TaskContext& task);

// The paper's filter per Euler channel (SeamTransition::kEulerLowPass): every channel of `clip`
// in place with its joint group's cutoff. `seams` are output frames
// where patterns meet; frames within seam_margin_frames of a seam are left out of the RMS.
Result<StitchReport> StitchClip(Clip& clip, const std::vector<int>& seams,
                                const StitchSettings& settings, const TaskContext& task,
                                int seam_margin_frames = 0);

}  // namespace choros
