// Internal: the prepared problem's data and the pieces of SegmentationProblem::Solve that the pin
// edit solver (pin_edits.h) shares, so both give the same results, errors and period-count rule.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/analysis/distance_table.h"
#include "core/analysis/pin_feasibility.h"
#include "core/analysis/segmentation.h"

namespace choros {

struct SegmentationProblem::Data {
  int frame_count = 0;  // analysis frames
  int clip_frame_count = 0;
  int decimation = 1;
  double frame_rate_hz = 0.0;
  double nominal_period_frames = 0.0;
  int min_length = 0;
  int max_length = 0;
  int resample_length = 0;
  bool free_start = false;
  int lead_in = 0;  // free start: frames before b_0's window (SegmentationSettings::lead_in_speed)
  int tail = 0;     // free start: frames after b_p's window
  bool periods_overridden = false;
  double q_rule_tolerance = 0.05;
  double q_rule_extra_pair_factor = 1.5;
  int thread_count = 1;
  Spectrum spectrum;
  std::vector<int> candidates;
  internal::DistanceTable table;
};

namespace internal {

// Range of b_0 and b_p allowed before pins.
struct Ends {
  int start_lo, start_hi, end_lo, end_hi;
};

// Without free start {0, 0, n, n}; with it b_0 in [lead_in, lead_in + lmax) and b_p in
// (n - tail - lmax, n - tail].
Ends EndRanges(int n, int lmax, bool free_start, int lead_in = 0, int tail = 0);
Ends EndRanges(const SegmentationProblem::Data& d);

// Longest analysis length of a segment ending at the clip end (analysis frame n). The clip end is
// kept exactly in clip frames, so such a segment also holds the clip frames after the last whole
// analysis frame (fewer than the decimation factor); one analysis frame shorter keeps it within
// L_max clip frames.
int LastSegmentMaxLength(const SegmentationProblem::Data& d);

// Whether q segments of [lmin, lmax] frames fit the end ranges (pins ignored).
bool Feasible(int q, int lmin, int lmax, const Ends& ends);

// What Build, Solve and the search return when an allocation fails.
Error OutOfMemoryError(int clip_frames);

struct SearchResult {
  bool feasible = false;
  bool certified_by_penalty =
      false;                    // found by the penalised search (for the tests and benchmarks)
  std::vector<int> boundaries;  // analysis frames
  double energy = 0.0;
};

// Memory the layered search may use for back pointers and checkpoints (segmentation_search.cpp).
inline constexpr std::size_t kDefaultSearchBudgetBytes = std::size_t{64} << 20;

struct SearchOptions {
  // Try the penalised search's certificate before the layered search (same optimum either way).
  bool penalised = true;
  // Budget of the layered search (0 = the larger of kDefaultSearchBudgetBytes and 16 layers of V,
  // linear in the clip): back pointers are kept for as many layers as fit, the rest recomputed
  // from checkpoints. A budget at least the whole table (p x window x R bytes) keeps every back
  // pointer, as a single pass.
  std::size_t memory_budget_bytes = 0;
};

// The exact search of SegmentationProblem::Solve for one period count and sorted, unique pins
// (analysis frames). Error "cancelled" or, when memory runs out, one that says so.
Result<SearchResult> FullSearch(const SegmentationProblem::Data& d, int q,
                                const std::vector<int>& pins, const TaskContext& ctx,
                                const SearchOptions& options = {});

// Pins in clip frames -> sorted, unique analysis frames; `clip_pins` receives the sorted, unique
// clip frames. Error when a pin is outside the clip.
Result<std::vector<int>> AnalysisPins(const SegmentationProblem::Data& d,
                                      const std::vector<int>& pinned_frames,
                                      std::vector<int>& clip_pins);

// The period counts a solve tries: `periods` (checked against the bounds) or the problem's
// candidates.
Result<std::vector<int>> SolveCandidates(const SegmentationProblem::Data& d,
                                         std::optional<int> periods);

// The pin rule (pin_feasibility.h) of the problem for the counts `candidates`.
PinRule RuleOf(const SegmentationProblem::Data& d, const std::vector<int>& candidates);

// Ok when some count of `candidates` can hold every pin (clip frames, sorted and unique); else the
// rule's refusal, the error every solve returns for these pins.
Status CheckPins(const SegmentationProblem::Data& d, const std::vector<int>& candidates,
                 const std::vector<int>& clip_pins);

// Builds the Segmentation from one search result per candidate (parallel to `candidates`;
// infeasible ones are skipped): applies the p-1/p/p+1 rule, the pair energies and the clip-frame
// conversion. Energies are recomputed as the in-order sum of the pair terms, so every search gives
// the same numbers for the same boundaries. Error when no candidate is feasible.
Result<Segmentation> FinishSolve(const SegmentationProblem::Data& d,
                                 const std::vector<int>& candidates,
                                 std::vector<SearchResult> results, const std::vector<int>& pins,
                                 const std::vector<int>& clip_pins);

}  // namespace internal
}  // namespace choros
