// Optimal temporal segmentation of a periodic dance into p motion patterns (ALGORITHM.md section
// 3).
//
// Energy E = sum_{k=1}^{p-1} d(S[b_{k-1}, b_k), S[b_k, b_{k+1})), minimised exactly by dynamic
// programming under the length bounds L_min = floor((1-delta) P^) <= b_k - b_{k-1} <= L_max =
// ceil((1+delta) P^). Without free start the segments tile the clip (b_0 = 0, b_p = n); with free
// start b_0 is in [0, L_max) and b_p in (n - L_max, n], trimming a lead-in and a tail.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "core/analysis/period.h"
#include "core/analysis/signals.h"
#include "core/base/result.h"
#include "core/base/task.h"
#include "core/motion/clip.h"

namespace choros {

enum class SegmentDistance {
  kResample,  // both segments resampled linearly to K = round(P^) samples; (1/K) sum ||x_j -
              // y_j||^2
  kLag,       // L = min(len1, len2); (1/L) sum_{j<L} ||S[a+j] - S[b+j]||^2 (fast preview)
};

struct SegmentationSettings {
  std::optional<int> periods;      // override p (>= 2); P^ = analysed frames / p
  std::optional<double> period_s;  // override P^ in seconds (> 0); p from the clip length
  double tolerance = 0.2;          // delta in (0, 1): allowed relative deviation from P^
  SegmentDistance distance = SegmentDistance::kResample;
  bool free_start = false;  // b_0 in [s, s + L_max), b_p in (e - L_max, e]; else b_0 = s, b_p = e
  // Lead-in and tail: [s, e) is FindMotionSpan(signal, rate, lead_in_speed) (signals.h): before the
  // first and after the last second in which the dancer moves at lead_in_speed x the clip's median
  // speed or more, the clip is lead-in and tail (standing, warming up, a converter's T-pose frame),
  // never a period, however long; p then counts the periods of [s, e). s = 0 and e = n when the
  // span would not hold the periods or when lead_in_speed = 0. In [0, 1).
  double lead_in_speed = 0.3;
  std::vector<int> pinned_frames;  // hard constraints: each must be some b_k (any order)
  // p-1/p/p+1 rule [ours]: candidates q whose mean pair energy E_q / (q - 1) is within this
  // tolerance of the smallest are eligible; starting from the smallest eligible q, a larger
  // eligible q is kept only when the energy it adds, E_q' - E_q, is at most (q' - q) times the
  // median pair energy of the current choice times q_rule_extra_pair_factor: an extra period must
  // cost about what a typical pair costs (a lead-in cut off as a period of its own costs ~2x;
  // figure variants and jitter ~1.2x on the synthetic dances). Both finite and >= 0.
  double q_rule_tolerance = 0.05;
  double q_rule_extra_pair_factor = 1.5;
  // Step-state term [ours]: d(S[a, b), S[b, c)) gains
  //   step_weight * (m / 8) * (|phi(a) - phi(b)|^2 + |phi(b) - phi(c)|^2) / 2,
  // phi(t) = both feet's heights and vertical velocities, each z-scored over the clip, m the median
  // segment distance of the clip (8 = the mean |phi(x) - phi(y)|^2 of two random frames), so that
  // consecutive periods start at the same point of the step cycle (the same foot lifting or
  // planted) rather than wherever whole-body poses matched. The pose comparison alone lets the
  // boundaries of loosely periodic dances (free figures over a basic step) drift through the step
  // cycle. Applies when FindFootJoints finds both feet (the signal's up_axis is up); 0 = off.
  // Finite, >= 0. Off by default; why (its effect on the real takes' seams and on the generated
  // dances) is measured in README "Segmentation of real takes".
  double step_weight = 0.0;
  int thread_count = 2;  // distance table workers (>= 1)
  // Frames averaged into one analysis frame (>= 0; 0 = auto: floor(fps / 30), so 120 fps takes are
  // analysed at 30 fps). Boundaries are reported in the clip's frames (multiples of the factor,
  // except pinned frames and the clip end, which are kept exactly).
  int decimation = 0;
  PeriodSettings period;
  SignalSettings signal;

  [[nodiscard]] Status Validate() const;
  friend bool operator==(const SegmentationSettings&, const SegmentationSettings&) = default;
};

struct Segmentation {
  std::vector<int> boundaries;        // p + 1 frames; segment k is [boundaries[k-1], boundaries[k])
  int periods = 0;                    // p
  double energy = 0.0;                // E (signal units: degrees^2)
  std::vector<double> pair_energies;  // p - 1 terms d(segment k, segment k+1)
  double nominal_period_frames = 0.0;  // P^ (clip frames)
  int min_length = 0;                  // L_min (clip frames: analysis L_min * decimation)
  int max_length = 0;                  // L_max (clip frames)
  int resample_length = 0;             // K samples (0 for the lag distance)
  int decimation = 1;                  // clip frames per analysis frame
  // Free start: clip frames before s and from e on (see lead_in_speed), 0 when nothing is trimmed
  // beyond the L_max windows.
  int lead_in_frames = 0;
  int tail_frames = 0;
  Spectrum spectrum;  // A(k) of the clip (always computed, even with overrides)
  // q values the problem allows (p-1/p/p+1 or the override, within the bounds and free start's end
  // ranges), whatever the pins; the editor checks pin edits against them.
  std::vector<int> candidate_periods;
  std::vector<int> candidate_periods_tried;     // q values searched (p-1/p/p+1 rule)
  std::vector<double> candidate_mean_energies;  // E_q / (q - 1), parallel to the above
};

// Prepared signal + spectrum + cached distance table for one (clip, P^, delta, distance, free
// start): re-solving with other pins or another p re-runs only the search. For interactive pin
// edits (add, move, drag, remove) PinEditSolver (pin_edits.h) gives the same results in
// milliseconds.
class SegmentationProblem {
 public:
  // Errors: invalid settings or clip, too short, motionless, override that does not fit,
  // "cancelled", out of memory. Pins in `settings` are ignored here (give them to Solve).
  static Result<SegmentationProblem> Build(const Clip& clip, const SegmentationSettings& settings,
                                           const TaskContext& ctx = {});

  // Exact global minimum for the given pins. `periods` = nullopt applies the override given at
  // Build or else the p-1/p/p+1 rule. Errors: pin outside the clip, infeasible bounds or pins,
  // "cancelled", out of memory. Memory: the table plus O(frames x R) for the search.
  [[nodiscard]] Result<Segmentation> Solve(const std::vector<int>& pinned_frames,
                                           std::optional<int> periods = std::nullopt,
                                           const TaskContext& ctx = {}) const;

  // Everything below is in analysis frames (clip frames / decimation()).
  [[nodiscard]] int decimation() const;
  // d(S[a, b), S[b, c)) exactly as used by the search (float table value, as double); +infinity
  // when a length is outside [L_min, L_max] or a segment leaves the clip.
  [[nodiscard]] double Distance(int a, int b, int c) const;

  [[nodiscard]] int frame_count() const;
  [[nodiscard]] int min_length() const;
  [[nodiscard]] int max_length() const;
  [[nodiscard]] int resample_length() const;
  [[nodiscard]] double nominal_period_frames() const;
  [[nodiscard]] bool free_start() const;
  // Lead-in and tail trimmed by free start (lead_in_speed), 0 without: b_0 in
  // [lead_in, lead_in + L_max), b_p in (n - tail - L_max, n - tail].
  [[nodiscard]] int lead_in() const;
  [[nodiscard]] int tail() const;
  [[nodiscard]] const Spectrum& spectrum() const;
  // p candidates Solve tries without an explicit count (one value when overridden).
  [[nodiscard]] const std::vector<int>& candidate_periods() const;
  [[nodiscard]] std::size_t table_bytes() const;  // memory held by the distance table

  struct Data;  // implementation detail (segmentation_internal.h)
  // For the pin edit solver and the tests of the search (segmentation_internal.h).
  [[nodiscard]] const Data& data() const { return *data_; }

 private:
  friend class PinEditSolver;
  [[nodiscard]] Result<Segmentation> SolveUnchecked(const std::vector<int>& pinned_frames,
                                                    std::optional<int> periods,
                                                    const TaskContext& ctx) const;
  std::shared_ptr<const Data> data_;  // immutable once built: copies share it, Solve is const
};

// Build + Solve(settings.pinned_frames). Progress: table 0..0.9, search 0.9..1.
Result<Segmentation> SegmentClip(const Clip& clip, const SegmentationSettings& settings,
                                 const TaskContext& ctx = {});

// Several takes, each segmented on its own; the first error is returned, prefixed by the take name.
Result<std::vector<Segmentation>> SegmentClips(const std::vector<Clip>& clips,
                                               const SegmentationSettings& settings,
                                               const TaskContext& ctx = {});

}  // namespace choros
