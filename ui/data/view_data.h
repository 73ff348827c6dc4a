// Plain data the analysis views display. The views never read core results directly: the document
// (or a test) fills these structs, core_adapters.h converts from the core result types. Frames are
// 0-based, ranges half-open [begin, end), pattern ids global across takes (= graph node ids).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace choros::ui {

// ---- Timeline ----------------------------------------------------------------------------------

struct TimelineClip {
  int pattern_id = 0;
  int begin_frame = 0;  // on its track's time axis
  int end_frame = 0;    // exclusive
  [[nodiscard]] int length_frames() const { return end_frame - begin_frame; }
};

// How one seam of the dance compares with the recording (core/synthesis/fidelity.h SeamQuality):
// ratios to the takes' own 99.5th percentile (jump, acceleration) or mean (foot sliding).
struct SeamQualityInfo {
  int frame = 0;  // first output frame after the seam
  double pose_jump_ratio = 0.0;
  double peak_acceleration_ratio = 0.0;
  double foot_sliding_ratio = 0.0;
  bool rough = false;  // rougher than the recording
};

struct TimelineTrack {
  std::string name;                 // take name, or "Dance" for the synthesised track
  std::vector<TimelineClip> clips;  // sorted by begin_frame, non-overlapping
  int frame_count = 0;              // length of the take (clips may not cover all of it)
  bool synthesised = false;         // the dance: clips in walk order, seams between them
  std::vector<int> seam_frames;     // frames where a new pattern starts (synthesised only)
};

// Frames of a take track that no pattern covers: [0, first clip) is the lead-in, [last clip,
// frame_count) the tail that free start trimmed (empty ranges when the patterns cover them, and
// for the synthesised track).
struct TrimmedRanges {
  int lead_in_end = 0;  // lead-in = [0, lead_in_end)
  int tail_begin = 0;   // tail = [tail_begin, frame_count)
  int frame_count = 0;
  [[nodiscard]] bool has_lead_in() const { return lead_in_end > 0; }
  [[nodiscard]] bool has_tail() const { return tail_begin < frame_count; }
};
inline TrimmedRanges TrimmedRangesOf(const TimelineTrack& track) {
  TrimmedRanges r;
  r.frame_count = track.frame_count;
  r.tail_begin = track.frame_count;
  if (track.synthesised || track.clips.empty()) return r;
  r.lead_in_end = std::max(0, track.clips.front().begin_frame);
  r.tail_begin = std::min(track.frame_count, track.clips.back().end_frame);
  return r;
}

struct TimelineData {
  std::vector<TimelineTrack> tracks;  // takes in project order, then the dance (if any)
  double frame_rate_hz = 30.0;        // shared by every track (the ruler's seconds)
  // Of the synthesised track: one entry per seam, by frame (empty until the dance is measured) ...
  std::vector<SeamQualityInfo> seam_quality;
  // ... and per foot (0 left, 1 right) and frame, 1 where the foot is planted (both empty when the
  // rig has no legs).
  std::array<std::vector<std::uint8_t>, 2> foot_contacts;
  [[nodiscard]] bool has_contacts() const {
    return !foot_contacts[0].empty() || !foot_contacts[1].empty();
  }
};

// ---- Dance quality -----------------------------------------------------------------------------

// The dance's fidelity figures (core/synthesis/fidelity.h FidelityReport) for the quality panel.
struct DanceQualityData {
  bool measured = false;              // false: no dance, or its measurement has not arrived yet
  double joints_moved_pct = 0.0;      // % of body height, median frame
  double joints_moved_far_pct = 0.0;  // % of body height, 95th percentile away from seams
  double lean_change_deg = 0.0;       // median
  double lean_change_p95_deg = 0.0;   // 95th percentile
  double foot_sliding_ratio = 0.0;    // dance over recording
  double planted_ratio = 0.0;         // dance over recording
  double seam_speed_ratio = 0.0;      // 99.5th percentiles, near seams over the recording
  double seam_acceleration_ratio = 0.0;
  double knee_speed_ratio = 0.0;
  std::vector<SeamQualityInfo> seams;
  int worst_seam = -1;  // index into seams, -1 when none
  [[nodiscard]] int rough_seam_count() const {
    return static_cast<int>(std::count_if(seams.begin(), seams.end(),
                                          [](const SeamQualityInfo& s) { return s.rough; }));
  }
};

// ---- Motion graph ------------------------------------------------------------------------------

struct GraphNodeInfo {
  int pattern_id = 0;
  int take_index = 0;  // nodes of one take sit next to each other in the layout
  int length_frames = 0;
  bool excluded = false;  // left out of the walk by the user
};

enum class GraphEdgeOrigin : unsigned char {
  kAutomatic,  // cheapest-first insertion
  kRelaxed,    // second pass that ignored the degree cap to reach strong connectivity
  kUser,       // added by hand
};

struct GraphEdgeInfo {
  int from_pattern = 0;
  int to_pattern = 0;
  double cost = 0.0;  // W(u, v)
  GraphEdgeOrigin origin = GraphEdgeOrigin::kAutomatic;
};

struct GraphViewData {
  std::vector<GraphNodeInfo> nodes;  // in take order
  std::vector<GraphEdgeInfo> edges;  // directed; from == to is a self-loop
  int max_degree = 10;               // D, informative (shown in tooltips)
};

// M(q) = times q was traversed, F(q) = times q was left towards an already-visited node, counted
// over walk[0 .. up_to_index] exactly as ALGORITHM.md section 5 (the start node counts M = 1).
struct WalkCounts {
  int traversals = 0;  // M
  int revisits = 0;    // F
};
// One entry per pattern id in [0, pattern_count); ids outside are ignored.
std::vector<WalkCounts> CountWalk(const std::vector<int>& walk, int pattern_count, int up_to_index);

// ---- Plots -------------------------------------------------------------------------------------

struct SpectrumData {
  std::vector<double> amplitude;  // A(k), index k = cycles in the take
  int frame_count = 0;            // n, so that period_s(k) = n / (fps k)
  double frame_rate_hz = 30.0;
  int search_begin_cycles = 1;  // [begin, end) bins searched for the peak
  int search_end_cycles = 0;
  int chosen_periods = 0;  // p of the segmentation
  // P^ of the segmentation (seconds; 0 = unknown): the nominal length its periods were cut to,
  // which differs from PeriodSeconds(chosen_periods) when free start trimmed a lead-in or tail.
  double nominal_period_s = 0.0;
  std::vector<int> alternative_periods;  // other peaks the user may pick
  // Why p is not simply the tallest peak of the band, said on the plot.
  enum class Choice : std::uint8_t {
    kTallestPeak,   // p is the tallest peak (or next to it: nothing to explain)
    kOverride,      // the user set p or the period length (inspector, or a clicked peak)
    kRepeats,       // autocorrelation: a shorter period repeats as well as the tallest peak's
    kSegmentation,  // the p-1/p/p+1 rule or a trimmed lead-in moved p off the FFT's choice
  };
  Choice choice = Choice::kTallestPeak;
  int tallest_periods = 0;  // the bin of the highest A(k) in the search band
  int fft_periods = 0;      // the FFT's choice (tallest peak, or the autocorrelation's)
  [[nodiscard]] double PeriodSeconds(double cycles) const {
    return cycles > 0.0 ? frame_count / (frame_rate_hz * cycles) : 0.0;
  }
  [[nodiscard]] double ChosenPeriodSeconds() const {
    return nominal_period_s > 0.0 ? nominal_period_s : PeriodSeconds(chosen_periods);
  }
};

struct PairEnergyData {
  std::vector<double> energies;  // d(pattern k, pattern k+1), k = 0 .. p-2
  int first_pattern_id = 0;      // global id of pattern 0 of this take
};

}  // namespace choros::ui
