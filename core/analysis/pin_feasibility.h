// Whether a set of pinned frames can all be boundaries of a segmentation: the one rule that
// SegmentationProblem::Solve and PinEditSolver::Solve use to refuse pins, and that the editor asks
// before it lets a boundary drag drop (so the two verdicts cannot differ).
//
// Segments of L_min..L_max analysis frames run from b_0 in the start range to b_p in the end range
// (segmentation.h; a segment ending at the clip end is at most internal::LastSegmentMaxLength
// frames), every pin must be some b_k, and p must be one of the counts the solver tries. Between
// two consecutive fixed points (the start range, each pin, the end range) the feasible segment
// counts form at most two intervals, so the test is a sum of intervals: O(pins), exact.
#pragma once

#include <string>
#include <vector>

#include "core/analysis/segmentation.h"

namespace choros {

// The numbers the rule needs (analysis frames unless named clip frames).
struct PinRule {
  int frame_count = 0;  // n
  int clip_frame_count = 0;
  int decimation = 1;
  int min_length = 0;
  int max_length = 0;
  bool free_start = false;
  int lead_in = 0;           // frames before b_0's range (SegmentationProblem::lead_in)
  int tail = 0;              // frames after b_p's range
  std::vector<int> periods;  // the counts the solver tries

  friend bool operator==(const PinRule&, const PinRule&) = default;
};

// The rule of the problem `segmentation` came from (its bounds, decimation, lead-in and tail,
// candidate counts), for a take of `clip_frames` frames segmented with `free_start`.
PinRule PinRuleOf(const Segmentation& segmentation, bool free_start, int clip_frames);

struct PinVerdict {
  enum class Code {
    kFeasible,
    kNoSegmentation,    // the rule holds no usable bounds (the take is not segmented)
    kOutsideTake,       // `pin` is outside [0, clip frames]
    kInLeadIn,          // `pin` lies in the trimmed lead-in [range_begin, range_end)
    kInTail,            // `pin` lies in the trimmed tail [range_begin, range_end]
    kNoBoundarySet,     // no boundary set of any tried count holds every pin
    kBoundsInfeasible,  // without pins: no tried count tiles the span
  };
  Code code = Code::kFeasible;
  int pin = 0;                         // clip frames (kOutsideTake, kInLeadIn, kInTail)
  int range_begin = 0, range_end = 0;  // clip frames: the take, or the trimmed part
  int periods = 0;                     // the count named: the middle one tried
  int min_length = 0, max_length = 0;  // clip frames (analysis lengths x decimation)
  std::vector<int> pins;               // the pins, clip frames, sorted and unique

  [[nodiscard]] bool feasible() const { return code == Code::kFeasible; }
};

// The verdict for `pins` (clip frames, any order, duplicates allowed).
PinVerdict CheckPinFeasibility(const PinRule& rule, const std::vector<int>& pins);

// Whether `periods` segments can hold every pin (pins in analysis frames, sorted and unique, all
// inside the start..end span). The per-count form of CheckPinFeasibility, for the searches.
bool PinsFeasible(const PinRule& rule, const std::vector<int>& analysis_pins, int periods);

// The solver's sentence for an infeasible verdict of `rule` (what Solve returns; the editor
// translates the code instead). Empty for kFeasible.
std::string PinVerdictMessage(const PinRule& rule, const PinVerdict& verdict);

}  // namespace choros
