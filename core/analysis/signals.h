// Segmentation signal: the joint-angle channels of a clip made continuous and comparable over time
// (ALGORITHM.md section 1).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"

namespace choros {

struct SignalSettings {
  // Optional weight per clip column (size 0 = every channel weight 1). Each signal channel is
  // multiplied by sqrt(weight), so squared distances are weighted by `weight`. Weights of
  // non-rotation columns are ignored (those channels are not part of the signal). Finite, >= 0.
  std::vector<double> channel_weights;
  // Subtract the least-squares line from every root rotation channel (the dancer turns).
  bool detrend_root_orientation = true;

  [[nodiscard]] Status Validate(int clip_channel_count) const;
};

// Clip columns that form the segmentation signal, in order: every rotation channel of every joint.
// Root translation and scale channels are dropped (the dancer travels).
std::vector<int> SegmentationColumns(const Skeleton& skeleton);

// Repairs Euler flips of one joint's three rotation series (degrees, in channel order, axes
// distinct): wherever a frame jumps by more than 90 degrees from the previous repaired frame and the
// equivalent triple (a + 180, 180 - b, c + 180) is closer, that triple is used. Angles are also
// unwrapped (multiples of 360 chosen closest to the previous frame). Returns the number of flips.
int RepairEulerFlips(Eigen::Ref<Eigen::VectorXd> a, Eigen::Ref<Eigen::VectorXd> b,
                     Eigen::Ref<Eigen::VectorXd> c);

// frames x SegmentationColumns(clip.skeleton).size() matrix in DEGREES: unwrapped, Euler flips
// repaired (joints with three rotation channels), root orientation linearly detrended, weighted.
// Errors: invalid clip, invalid settings, clip without rotation channels.
Result<Eigen::MatrixXd> PrepareSegmentationSignal(const Clip& clip,
                                                  const SignalSettings& settings = {});

}  // namespace choros
