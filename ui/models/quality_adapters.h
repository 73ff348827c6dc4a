// The dance's fidelity to the recording (core/synthesis/fidelity.h) as the views' plain data: the
// quality panel's figures and the timeline's seam marks and foot-contact strips.
#pragma once

#include "ui/models/view_data.h"
#include "ui/workers/pipeline.h"

#if CHOROS_HAVE_SYNTHESIS
#include "core/synthesis/fidelity.h"
#endif

namespace choros::ui {

#if CHOROS_HAVE_SYNTHESIS
DanceQualityData MakeDanceQualityData(const FidelityReport& report);

// Adds the seam figures (when `report` is not null) and the dance's foot contacts to `data` for
// its synthesised track; no-op without one.
void AddSeamQuality(const Dance& dance, const FidelityReport* report, TimelineData& data);
#endif

}  // namespace choros::ui
