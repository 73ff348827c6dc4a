// Whether a boundary drag can be dropped where the mouse is, decided before the edit is pushed so
// that an infeasible position never reaches the pipeline (no error dialog in the middle of a drag,
// no pin the optimiser has to reject after the fact).
//
// - Pinned move (plain drag): the solver's own rule (CheckPinFeasibility, core/analysis/
//   pin_feasibility.h) on the take's last segmentation; this class only turns its coded verdict
//   into a translated sentence.
// - Manual move (Alt-drag): the two patterns next to the boundary keep a length in
//   [L_min, L_max] clip frames; the others do not move.
//
// Each check returns an empty string when the move is possible, else one sentence saying why.
#pragma once

#include <QCoreApplication>
#include <QString>
#include <vector>

#include "core/analysis/pin_feasibility.h"
#include "core/analysis/segmentation.h"

namespace choros::ui {

class BoundaryLimits {
  Q_DECLARE_TR_FUNCTIONS(BoundaryLimits)

 public:
  // `segmentation` is the take's last result (its bounds, decimation, spectrum), `settings` the
  // segmentation settings it was computed with, `clip_frames` the take's length, `pins` the clip
  // frames that would be pinned.
  static QString CheckPins(const Segmentation& segmentation, const SegmentationSettings& settings,
                           int clip_frames, const std::vector<int>& pins);
  // The sentence for a verdict (empty when feasible); `current_periods` is named instead of the
  // verdict's count when the solver tries it.
  static QString Explain(const PinVerdict& verdict, const std::vector<int>& tried_periods,
                         int current_periods);
  // Lengths [previous, frame) and [frame, next) against [min_length, max_length] clip frames.
  static QString CheckManualMove(int min_length, int max_length, int previous, int frame, int next);
};

}  // namespace choros::ui
