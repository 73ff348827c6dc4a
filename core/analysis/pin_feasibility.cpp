#include "core/analysis/pin_feasibility.h"

#include <algorithm>
#include <cmath>

namespace choros {
namespace {

struct Span {
  long long lo = 0;
  long long hi = -1;  // empty when lo > hi
  [[nodiscard]] bool empty() const { return lo > hi; }
};

long long CeilDiv(long long a, long long b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }
long long FloorDiv(long long a, long long b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Segment counts k >= 0 joining some a in `from` to some c in `to` with every length in
// [lmin, lmax] except a last one of at most `last_max` when it ends at n. At most two intervals.
std::vector<Span> GapCounts(const Span& from, const Span& to, long long lmin, long long lmax,
                            long long last_max, long long n) {
  std::vector<Span> out;
  // Ends before n (or every end when the last segment is not shorter).
  const long long plain_hi = last_max < lmax ? std::min(to.hi, n - 1) : to.hi;
  if (to.lo <= plain_hi && plain_hi - from.lo >= 0) {
    out.push_back(
        {std::max(0LL, CeilDiv(to.lo - from.hi, lmax)), FloorDiv(plain_hi - from.lo, lmin)});
  }
  if (last_max < lmax && to.lo <= n && n <= to.hi) {
    // Ends at n: zero segments when n is in `from`, else k >= 1 with (k - 1) L_max + last_max.
    if (from.lo <= n && n <= from.hi) out.push_back({0, 0});
    const long long gap_lo = n - std::min(from.hi, n - 1), gap_hi = n - from.lo;
    // k L_min <= (k - 1) L_max + last_max needs k (L_max - L_min) >= L_max - last_max.
    if (from.lo <= n - 1 && gap_hi >= lmin && lmax > lmin) {
      const long long k_lo = std::max(
          {1LL, CeilDiv(gap_lo - last_max, lmax) + 1, CeilDiv(lmax - last_max, lmax - lmin)});
      out.push_back({k_lo, FloorDiv(gap_hi, lmin)});
    }
  }
  std::erase_if(out, [](const Span& s) { return s.empty(); });
  return out;
}

// {a + b : a in x, b in y}, merged.
std::vector<Span> Sum(const std::vector<Span>& x, const std::vector<Span>& y) {
  std::vector<Span> out;
  for (const Span& a : x) {
    for (const Span& b : y) out.push_back({a.lo + b.lo, a.hi + b.hi});
  }
  std::sort(out.begin(), out.end(), [](const Span& a, const Span& b) { return a.lo < b.lo; });
  std::vector<Span> merged;
  for (const Span& s : out) {
    if (!merged.empty() && s.lo <= merged.back().hi + 1) {
      merged.back().hi = std::max(merged.back().hi, s.hi);
    } else {
      merged.push_back(s);
    }
  }
  return merged;
}

bool Usable(const PinRule& rule) {
  return rule.min_length >= 1 && rule.max_length >= rule.min_length && rule.frame_count >= 1 &&
         rule.decimation >= 1;
}

// The segment counts every pin allows (analysis pins sorted, unique, within the span).
std::vector<Span> FeasibleCounts(const PinRule& rule, const std::vector<int>& pins) {
  const long long n = rule.frame_count, lmin = rule.min_length, lmax = rule.max_length;
  const long long begin = std::clamp<long long>(rule.lead_in, 0, n);
  const long long end = std::clamp<long long>(n - rule.tail, begin, n);
  const bool remainder = rule.clip_frame_count > rule.frame_count * rule.decimation;
  const long long last_max = remainder ? lmax - 1 : lmax;
  std::vector<Span> points;
  points.push_back(rule.free_start ? Span{begin, std::min(begin + lmax - 1, end)}
                                   : Span{begin, begin});
  for (int pin : pins) points.push_back({pin, pin});
  points.push_back(rule.free_start ? Span{std::max(begin, end - lmax + 1), end} : Span{end, end});
  if (!pins.empty()) {
    points.front().hi = std::min<long long>(points.front().hi, pins.front());
    points.back().lo = std::max<long long>(points.back().lo, pins.back());
  }
  if (points.front().empty() || points.back().empty()) return {};
  std::vector<Span> total{{0, 0}};
  for (size_t i = 1; i < points.size() && !total.empty(); ++i) {
    total = Sum(total, GapCounts(points[i - 1], points[i], lmin, lmax, last_max, n));
  }
  return total;
}

bool Contains(const std::vector<Span>& counts, long long q) {
  return q >= 2 && std::any_of(counts.begin(), counts.end(),
                               [&](const Span& s) { return q >= s.lo && q <= s.hi; });
}

int AnalysisFrame(const PinRule& rule, int clip_frame) {
  return std::min(rule.frame_count,
                  static_cast<int>(std::lround(static_cast<double>(clip_frame) / rule.decimation)));
}

std::string JoinFrames(const std::vector<int>& frames) {
  std::string text;
  for (size_t i = 0; i < frames.size(); ++i) text += (i ? ", " : "") + std::to_string(frames[i]);
  return text;
}

}  // namespace

PinRule PinRuleOf(const Segmentation& segmentation, bool free_start, int clip_frames) {
  PinRule rule;
  const int f = std::max(1, segmentation.decimation);
  rule.decimation = f;
  rule.clip_frame_count = clip_frames;
  rule.frame_count =
      segmentation.spectrum.frame_count > 0 ? segmentation.spectrum.frame_count : clip_frames / f;
  rule.min_length = segmentation.min_length / f;
  rule.max_length = segmentation.max_length / f;
  rule.free_start = free_start;
  rule.lead_in = segmentation.lead_in_frames / f;
  // FinishSolve: tail_frames = clip frames - (n - tail) x decimation.
  rule.tail = segmentation.tail_frames > 0
                  ? rule.frame_count - (clip_frames - segmentation.tail_frames) / f
                  : 0;
  rule.periods = segmentation.candidate_periods;
  return rule;
}

bool PinsFeasible(const PinRule& rule, const std::vector<int>& analysis_pins, int periods) {
  return Usable(rule) && Contains(FeasibleCounts(rule, analysis_pins), periods);
}

PinVerdict CheckPinFeasibility(const PinRule& rule, const std::vector<int>& pins) {
  PinVerdict verdict;
  verdict.pins = pins;
  std::sort(verdict.pins.begin(), verdict.pins.end());
  verdict.pins.erase(std::unique(verdict.pins.begin(), verdict.pins.end()), verdict.pins.end());
  const int f = std::max(1, rule.decimation);
  verdict.min_length = rule.min_length * f;
  verdict.max_length = rule.max_length * f;
  if (!rule.periods.empty()) verdict.periods = rule.periods[rule.periods.size() / 2];
  if (!Usable(rule)) {
    verdict.code = PinVerdict::Code::kNoSegmentation;
    return verdict;
  }
  const int n = rule.frame_count;
  const int begin = std::clamp(rule.lead_in, 0, n), end = std::clamp(n - rule.tail, begin, n);
  for (int pin : verdict.pins) {
    if (pin < 0 || pin > rule.clip_frame_count) {
      verdict.code = PinVerdict::Code::kOutsideTake;
      verdict.pin = pin;
      verdict.range_begin = 0;
      verdict.range_end = rule.clip_frame_count;
      return verdict;
    }
  }
  std::vector<int> analysis;
  for (int pin : verdict.pins) {
    const int a = AnalysisFrame(rule, pin);
    if (a < begin || a > end) {
      const bool lead = a < begin;
      verdict.code = lead ? PinVerdict::Code::kInLeadIn : PinVerdict::Code::kInTail;
      verdict.pin = pin;
      verdict.range_begin = lead ? 0 : end * f;
      verdict.range_end = lead ? begin * f : rule.clip_frame_count;
      return verdict;
    }
    if (analysis.empty() || analysis.back() != a) analysis.push_back(a);
  }
  const std::vector<Span> counts = FeasibleCounts(rule, analysis);
  if (std::none_of(rule.periods.begin(), rule.periods.end(),
                   [&](int q) { return Contains(counts, q); })) {
    verdict.code = verdict.pins.empty() ? PinVerdict::Code::kBoundsInfeasible
                                        : PinVerdict::Code::kNoBoundarySet;
  }
  return verdict;
}

std::string PinVerdictMessage(const PinRule& rule, const PinVerdict& v) {
  switch (v.code) {
    case PinVerdict::Code::kFeasible:
      return {};
    case PinVerdict::Code::kNoSegmentation:
      return "the take has no segmentation to pin against";
    case PinVerdict::Code::kOutsideTake:
      return "pinned frame " + std::to_string(v.pin) + " is outside the clip (0 to " +
             std::to_string(v.range_end) + ")";
    case PinVerdict::Code::kInLeadIn:
    case PinVerdict::Code::kInTail:
      return "infeasible pins: pinned frame " + std::to_string(v.pin) + " lies in the " +
             (v.code == PinVerdict::Code::kInLeadIn ? "lead-in" : "tail") +
             " that is trimmed (frames " + std::to_string(v.range_begin) + " to " +
             std::to_string(v.range_end) +
             ", where the dancer barely moves); pin a frame of the dance or lower the lead-in "
             "speed (0 keeps the whole take)";
    case PinVerdict::Code::kNoBoundarySet:
      return "infeasible pins: no segmentation into " + std::to_string(v.periods) + " periods of " +
             std::to_string(v.min_length) + " to " + std::to_string(v.max_length) +
             " frames has a boundary at every pinned frame (" + JoinFrames(v.pins) + ")";
    case PinVerdict::Code::kBoundsInfeasible:
      return "infeasible bounds: " + std::to_string(v.periods) + " periods of " +
             std::to_string(rule.min_length) + " to " + std::to_string(rule.max_length) +
             " frames cannot cover " + std::to_string(rule.frame_count) + " frames";
  }
  return {};
}

}  // namespace choros
