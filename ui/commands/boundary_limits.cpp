#include "ui/commands/boundary_limits.h"

#include <QStringList>
#include <algorithm>

namespace choros::ui {
namespace {

QString JoinFrames(const std::vector<int>& frames) {
  QStringList parts;
  for (int frame : frames) parts << QString::number(frame);
  return parts.join(QStringLiteral(", "));
}

}  // namespace

QString BoundaryLimits::CheckPins(const Segmentation& segmentation,
                                  const SegmentationSettings& settings, int clip_frames,
                                  const std::vector<int>& pins) {
  const PinRule rule = PinRuleOf(segmentation, settings.free_start, clip_frames);
  return Explain(CheckPinFeasibility(rule, pins), rule.periods, segmentation.periods);
}

QString BoundaryLimits::Explain(const PinVerdict& verdict, const std::vector<int>& tried_periods,
                                int current_periods) {
  using Code = PinVerdict::Code;
  switch (verdict.code) {
    case Code::kFeasible:
      return {};
    case Code::kNoSegmentation:
      return tr("the take has no segmentation to pin against");
    case Code::kOutsideTake:
      return tr("frame %1 is outside the take (0 to %2)").arg(verdict.pin).arg(verdict.range_end);
    case Code::kInLeadIn:
      return tr("frame %1 lies in the lead-in that is trimmed (frames 0 to %2)")
          .arg(verdict.pin)
          .arg(verdict.range_end);
    case Code::kInTail:
      return tr("frame %1 lies in the tail that is trimmed (frames %2 to %3)")
          .arg(verdict.pin)
          .arg(verdict.range_begin)
          .arg(verdict.range_end);
    case Code::kNoBoundarySet:
    case Code::kBoundsInfeasible:
      break;
  }
  // Name the count the user sees (the current result's) when the optimiser may keep it.
  const bool tried =
      std::find(tried_periods.begin(), tried_periods.end(), current_periods) != tried_periods.end();
  return tr("no segmentation into %1 periods of %2 to %3 frames has a boundary at every pinned "
            "frame (%4)")
      .arg(tried ? current_periods : verdict.periods)
      .arg(verdict.min_length)
      .arg(verdict.max_length)
      .arg(JoinFrames(verdict.pins));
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
