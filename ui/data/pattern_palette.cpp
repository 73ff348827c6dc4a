#include "ui/data/pattern_palette.h"

#include <algorithm>
#include <cmath>

namespace choros::ui {

QColor PatternColor(int pattern_id) {
  constexpr double kGoldenRatioConjugate = 0.6180339887498949;
  const double hue = std::fmod(0.58 + std::max(pattern_id, 0) * kGoldenRatioConjugate, 1.0);
  // Muted saturation and value read well on a dark background and keep white text legible.
  return QColor::fromHsvF(static_cast<float>(hue), 0.52f, 0.72f);
}

QColor CostColor(double cost, double min_cost, double max_cost) {
  const double span = max_cost - min_cost;
  double t = span > 0.0 ? (cost - min_cost) / span : 0.0;
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const QColor cheap(64, 196, 180);
  const QColor expensive(236, 150, 48);
  return QColor::fromRgbF(
      static_cast<float>(cheap.redF() + t * (expensive.redF() - cheap.redF())),
      static_cast<float>(cheap.greenF() + t * (expensive.greenF() - cheap.greenF())),
      static_cast<float>(cheap.blueF() + t * (expensive.blueF() - cheap.blueF())));
}

}  // namespace choros::ui
