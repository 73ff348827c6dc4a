// A stable colour per pattern id, shared by the timeline, the graph view and the plots so that a
// pattern looks the same everywhere. Hues follow the golden angle, so neighbouring ids differ
// clearly and a pattern keeps its colour when others are added.
#pragma once

#include <QColor>

namespace choros::ui {

QColor PatternColor(int pattern_id);
// Colour of a transition cost in [min_cost, max_cost]: teal (cheap) to amber (expensive).
QColor CostColor(double cost, double min_cost, double max_cost);

}  // namespace choros::ui
