// The dance's fidelity to the recording (core/synthesis/fidelity.h) as the views' plain data: the
// quality panel's figures and the timeline's seam marks and foot-contact strips.
#pragma once

#include "core/project/staged_pipeline.h"
#include "ui/data/view_data.h"

#include "core/synthesis/fidelity.h"

namespace choros::ui {

DanceQualityData MakeDanceQualityData(const FidelityReport& report);

// Adds the seam figures (when `report` is not null) and the dance's foot contacts to `data` for
// its synthesised track; no-op without one.
void AddSeamQuality(const Dance& dance, const FidelityReport* report, TimelineData& data);

}  // namespace choros::ui
