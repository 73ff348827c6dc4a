// Whether a boundary drag can be dropped where the mouse is, decided before the edit is pushed so
// that an infeasible position never reaches the pipeline (no error dialog in the middle of a drag,
// no pin the optimiser has to reject after the fact).
//
// - Pinned move (plain drag): the optimiser's own rule, computed exactly from the take's last
//   segmentation. Segments of L_min..L_max analysis frames tile the take (or, with free start, the
//   take minus a lead-in and a tail shorter than L_max); every pin must be a boundary; the number
//   of periods must be one the optimiser tries (p-1, p, p+1 of the spectrum peak, or the override).
//   Between two consecutive fixed points the feasible segment counts form an interval, so the whole
//   test is a sum of intervals: O(pins), exact, and the same verdict as SegmentationProblem::Solve.
// - Manual move (Alt-drag): the two patterns next to the boundary keep a length in
//   [L_min, L_max] clip frames; the others do not move.
//
// Each check returns an empty string when the move is possible, else one sentence saying why.
#pragma once

#include <QCoreApplication>
#include <QString>
#include <vector>

#include "ui/workers/pipeline.h"

namespace choros::ui {

class BoundaryLimits {
  Q_DECLARE_TR_FUNCTIONS(BoundaryLimits)

 public:
  // `segmentation` is the take's last result (its bounds, decimation, spectrum), `settings` the
  // segmentation settings it was computed with, `clip_frames` the take's length, `pins` the clip
  // frames that would be pinned.
  static QString CheckPins(const Segmentation& segmentation, const SegmentationSettings& settings,
                           int clip_frames, const std::vector<int>& pins);
  // Lengths [previous, frame) and [frame, next) against [min_length, max_length] clip frames.
  static QString CheckManualMove(int min_length, int max_length, int previous, int frame, int next);
};

}  // namespace choros::ui
