// Segmentation signal: the joint-angle channels of a clip made continuous and comparable over time
// (ALGORITHM.md section 1).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"
#include "core/motion/legs.h"

namespace choros {

enum class SignalRepresentation {
  // Default. Per joint with rotation channels, three columns: the rotation log map (axis times
  // angle, degrees) of R_mean^-1 R(t), R_mean the joint's mean rotation over the clip. Euler-free,
  // so a joint's distances do not depend on its channel order or on gimbal. The body root (see
  // BodyRootJoints) uses its world rotation with the heading about the up axis removed (when
  // detrend_root_orientation is set): spins and turns do not enter the signal.
  kRotationLog,
  // The raw Euler channels, one column per rotation channel: unwrapped, Euler flips repaired, the
  // root joint's channels linearly detrended. The earlier signal, kept for comparison.
  kEulerAngles,
};

struct SignalSettings {
  SignalRepresentation representation = SignalRepresentation::kRotationLog;
  // Optional weight per clip column (size 0 = every channel weight 1). Each signal column is
  // multiplied by sqrt(weight), so squared distances are weighted by `weight`. Rotation log: the
  // column for axis a of a joint takes the weight of that joint's rotation channel about a (the
  // mean of its rotation channel weights when it has none about a). Weights of non-rotation columns
  // are ignored (those channels are not part of the signal). Finite, >= 0.
  std::vector<double> channel_weights;
  // The dancer turns. Rotation log: remove the heading (twist about up_axis) of the body roots.
  // Euler angles: subtract the least-squares line from every root rotation channel.
  bool detrend_root_orientation = true;
  int up_axis = 1;  // vertical axis of the skeleton: 0 X, 1 Y (BVH default), 2 Z
  // Periodicity weights [ours]: every joint's columns are multiplied by 0.5 + 0.5 s_j,
  // s_j in [0, 1] the joint's periodicity score: the highest autocorrelation peak of the joint's
  // columns (taken together, as a band-passed velocity with drift slower than
  // periodic_max_period_s removed) at lags in [periodic_min_period_s, periodic_max_period_s]. A
  // joint that repeats (the legs of a salsa basic) keeps its weight, one that does not (arms
  // leading free figures) counts half as much. Half, not zero: with s_j alone the boundaries moved
  // to where the whole-body pose matched less well (a synthesised salsa seam 4% above the
  // source's 99.5th speed percentile, tests/synthesis/synthesis_e2e.cpp).
  bool periodicity_weights = true;
  double periodic_min_period_s = 0.4;  // > 0
  double periodic_max_period_s = 4.0;  // > periodic_min_period_s

  [[nodiscard]] Status Validate(int clip_channel_count) const;
  friend bool operator==(const SignalSettings&, const SignalSettings&) = default;
};

// Clip columns that carry the rotations the segmentation signal is made of, in order: every
// rotation channel of every joint. Root translation and scale channels are dropped (the dancer
// travels). kEulerAngles: signal column i is clip column i of this list. kRotationLog: one block of
// three columns per joint with at least one rotation channel, in joint order (SignalColumnCount).
std::vector<int> SegmentationColumns(const Skeleton& skeleton);
int SignalColumnCount(const Skeleton& skeleton, SignalRepresentation representation);

// Joints whose rotation carries the dancer's heading: joints with a rotation channel that varies
// over the clip and whose ancestors' rotations are all constant (usually just the root; the Hips
// of rigs with a static root such as the Bandai Namco captures).
std::vector<int> BodyRootJoints(const Clip& clip);

// FootJoints and FindFootJoints: core/motion/legs.h.

// World height (along up_axis, skeleton units) of the left and right foot joints per analysis
// frame: frames x 2, frame r the mean of clip frames [r f, r f + f) for decimation f >= 1 (rows =
// frame_count / f, as the segmentation analyses the clip). `feet` must be found().
Eigen::MatrixXd FootHeights(const Clip& clip, FootJoints feet, int up_axis, int decimation);

// Where the dancer dances [ours]: the half-open span of frames from the first to the last
// stretch of at least `min_run_s` in which the signal's speed (|x(t+1) - x(t)| per second, a
// centred 0.5 s mean) stays at or above `speed_fraction` times its median over the clip. What lies
// before and after is lead-in and tail: standing, or stepping in and out at a fraction of the
// dance's speed (the CMU salsa takes stand for ~1 s, then warm up for another ~1-2 s). A short
// burst in the lead-in (a capture glitch, the jump from a T-pose frame) does not count as dancing.
// {0, rows} when no stretch qualifies, when `speed_fraction` <= 0 or for fewer than 2 frames.
struct MotionSpan {
  int begin = 0;
  int end = 0;
};
MotionSpan FindMotionSpan(const Eigen::Ref<const Eigen::MatrixXd>& signal, double rate_hz,
                          double speed_fraction, double min_run_s = 1.0);

// The clip without a jump at either end: a frame-to-frame move above 10x the median within 0.25 s
// of the first or last frame (a converter's T-pose frame, a capture glitch) is left outside the
// span. Run on the full-rate signal, where such a jump is one frame. {0, rows} when there is none.
MotionSpan WithoutEndJumps(const Eigen::Ref<const Eigen::MatrixXd>& signal, double rate_hz);

// Log map of a unit quaternion (axis times angle, radians, angle in [0, pi]).
Eigen::Vector3d QuaternionLog(const Eigen::Quaterniond& q);

// Repairs Euler flips of one joint's three rotation series (degrees, in channel order, axes
// distinct): wherever a frame jumps by more than 90 degrees from the previous repaired frame and
// the equivalent triple (a + 180, 180 - b, c + 180) is closer, that triple is used. Angles are also
// unwrapped (multiples of 360 chosen closest to the previous frame). Returns the number of flips.
int RepairEulerFlips(Eigen::Ref<Eigen::VectorXd> a, Eigen::Ref<Eigen::VectorXd> b,
                     Eigen::Ref<Eigen::VectorXd> c);

// Periodicity score of each joint (0 for joints without rotation channels) as used by
// SignalSettings::periodicity_weights, computed on `signal` (PrepareSegmentationSignal without
// periodicity weights) at about 30 fps.
std::vector<double> JointPeriodicity(const Clip& clip, const Eigen::MatrixXd& signal,
                                     const SignalSettings& settings);

// frames x SignalColumnCount(clip.skeleton, settings.representation) matrix in DEGREES, weighted
// (see SignalRepresentation and SignalSettings). Every column is continuous: log maps take the
// branch closest to the previous frame, Euler channels are unwrapped and flip-repaired. Errors:
// invalid clip, invalid settings, clip without rotation channels.
Result<Eigen::MatrixXd> PrepareSegmentationSignal(const Clip& clip,
                                                  const SignalSettings& settings = {});

}  // namespace choros
