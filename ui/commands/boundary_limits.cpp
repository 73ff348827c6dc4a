#include "ui/commands/boundary_limits.h"

#include <QStringList>
#include <algorithm>
#include <cmath>

namespace choros::ui {
namespace {

struct FrameRange {
  long long lo = 0;
  long long hi = 0;
};

long long CeilDiv(long long a, long long b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }
long long FloorDiv(long long a, long long b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Ranges of b_0 and b_q (SegmentationProblem's end rule): [begin, end) is the span left after the
// lead-in and tail; with free start b_0 in [begin, begin + lmax), b_q in (end - lmax, end], else
// b_0 = begin and b_q = end.
FrameRange StartRange(long long lmax, bool free_start, long long begin, long long end) {
  return free_start ? FrameRange{begin, std::min(begin + lmax - 1, end)} : FrameRange{begin, begin};
}
FrameRange EndRange(long long lmax, bool free_start, long long begin, long long end) {
  return free_start ? FrameRange{std::max(begin, end - lmax + 1), end} : FrameRange{end, end};
}

// Segment counts k >= 0 that can join some a in `from` to some c in `to`: k L_min <= c - a <= k
// L_max. Empty (lo > hi) when none.
FrameRange SegmentCounts(const FrameRange& from, const FrameRange& to, long long lmin,
                         long long lmax) {
  const long long longest_gap = to.hi - from.lo;
  const long long shortest_gap = to.lo - from.hi;
  if (longest_gap < 0) return {1, 0};
  return {std::max(0LL, CeilDiv(shortest_gap, lmax)), FloorDiv(longest_gap, lmin)};
}

QString JoinFrames(const std::vector<int>& frames) {
  QStringList parts;
  for (int frame : frames) parts << QString::number(frame);
  return parts.join(QStringLiteral(", "));
}

}  // namespace

QString BoundaryLimits::CheckPins(const Segmentation& segmentation,
                                  const SegmentationSettings& settings, int clip_frames,
                                  const std::vector<int>& pins) {
  const int f = std::max(1, segmentation.decimation);
  const long long n =
      segmentation.spectrum.frame_count > 0 ? segmentation.spectrum.frame_count : clip_frames / f;
  const long long lmin = segmentation.min_length / f;
  const long long lmax = segmentation.max_length / f;
  if (lmin < 1 || lmax < lmin || n < 1) return tr("the take has no segmentation to pin against");
  std::vector<int> clip_pins = pins;
  std::sort(clip_pins.begin(), clip_pins.end());
  clip_pins.erase(std::unique(clip_pins.begin(), clip_pins.end()), clip_pins.end());
  std::vector<long long> analysis_pins;
  for (int pin : clip_pins) {
    if (pin < 0 || pin > clip_frames) {
      return tr("frame %1 is outside the take (0 to %2)").arg(pin).arg(clip_frames);
    }
    analysis_pins.push_back(std::min(n, std::llround(static_cast<double>(pin) / f)));
  }
  analysis_pins.erase(std::unique(analysis_pins.begin(), analysis_pins.end()), analysis_pins.end());

  // The lead-in and tail the segmentation trimmed (analysis frames): pins there are refused.
  const long long begin = segmentation.lead_in_frames / f;
  const long long stop =
      segmentation.tail_frames > 0 ? (clip_frames - segmentation.tail_frames) / f : n;
  for (int pin : clip_pins) {
    const long long analysis = std::min(n, std::llround(static_cast<double>(pin) / f));
    if (analysis < begin) {
      return tr("frame %1 lies in the lead-in that is trimmed (frames 0 to %2)")
          .arg(pin)
          .arg(segmentation.lead_in_frames);
    }
    if (analysis > stop) {
      return tr("frame %1 lies in the tail that is trimmed (frames %2 to %3)")
          .arg(pin)
          .arg(clip_frames - segmentation.tail_frames)
          .arg(clip_frames);
    }
  }
  // The period counts the optimiser tries (SegmentationProblem::Build's, feasible without pins).
  const FrameRange start = StartRange(lmax, settings.free_start, begin, stop);
  const FrameRange end = EndRange(lmax, settings.free_start, begin, stop);
  const std::vector<long long> candidates(segmentation.candidate_periods.begin(),
                                          segmentation.candidate_periods.end());

  // Fixed points in order: the start range, every pin, the end range; counts add up over the gaps.
  std::vector<FrameRange> points;
  points.push_back(start);
  if (!analysis_pins.empty()) points.back().hi = std::min(start.hi, analysis_pins.front());
  for (long long pin : analysis_pins) points.push_back({pin, pin});
  points.push_back(end);
  if (!analysis_pins.empty()) points.back().lo = std::max(end.lo, analysis_pins.back());
  // The clip end is kept exactly in clip frames, so with clip frames after the last whole analysis
  // frame a period ending there may be one analysis frame shorter than L_max at most (the
  // optimiser's rule, internal::LastSegmentMaxLength).
  const bool short_last = clip_frames > n * f;
  bool feasible = points.front().lo <= points.front().hi && points.back().lo <= points.back().hi;
  FrameRange total{0, 0};
  for (size_t i = 1; feasible && i < points.size(); ++i) {
    FrameRange counts = SegmentCounts(points[i - 1], points[i], lmin, lmax);
    const long long last_gap = points[i].lo - points[i - 1].hi;
    if (short_last && i + 1 == points.size() && points[i].lo == n && last_gap > 0) {
      counts.lo = std::max(counts.lo, CeilDiv(last_gap + 1, lmax));
    }
    feasible = counts.lo <= counts.hi;
    total.lo += counts.lo;
    total.hi += counts.hi;
  }
  if (feasible) {
    feasible = std::any_of(candidates.begin(), candidates.end(),
                           [&](long long q) { return q >= total.lo && q <= total.hi; });
  }
  if (feasible) return {};
  // Name the count the user sees (the current result's) when the optimiser may keep it.
  long long q = segmentation.periods;
  if (!candidates.empty() &&
      std::find(candidates.begin(), candidates.end(), q) == candidates.end()) {
    q = candidates[candidates.size() / 2];
  }
  return tr("no segmentation into %1 periods of %2 to %3 frames has a boundary at every pinned "
            "frame (%4)")
      .arg(q)
      .arg(segmentation.min_length)
      .arg(segmentation.max_length)
      .arg(JoinFrames(clip_pins));
}

QString BoundaryLimits::CheckManualMove(int min_length, int max_length, int previous, int frame,
                                        int next) {
  if (min_length <= 0 || max_length < min_length) return {};  // no bounds known: any length
  const int before = frame - previous;
  const int after = next - frame;
  if (before < min_length) {
    return tr("the pattern before it would be %1 frames, shorter than the shortest period (%2)")
        .arg(before)
        .arg(min_length);
  }
  if (after < min_length) {
    return tr("the pattern after it would be %1 frames, shorter than the shortest period (%2)")
        .arg(after)
        .arg(min_length);
  }
  if (before > max_length) {
    return tr("the pattern before it would be %1 frames, longer than the longest period (%2)")
        .arg(before)
        .arg(max_length);
  }
  if (after > max_length) {
    return tr("the pattern after it would be %1 frames, longer than the longest period (%2)")
        .arg(after)
        .arg(max_length);
  }
  return {};
}

}  // namespace choros::ui
