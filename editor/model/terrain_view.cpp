#include "model/terrain_view.h"

#include <algorithm>
#include <cmath>

#include "model/controls.h"

namespace tarn::editor {

double default_contour_interval_m(glm::dvec2 height_range_m) {
  constexpr double kMostLines = 25.0;
  const double span_m = height_range_m.y - height_range_m.x;
  if (!std::isfinite(span_m) || span_m <= 0.0) return 1.0;
  const double wanted_m = span_m / kMostLines;
  double power = std::pow(10.0, std::floor(std::log10(wanted_m)));
  double interval_m = power;
  for (const double step : {1.0, 2.0, 5.0, 10.0}) {
    interval_m = step * power;
    if (interval_m >= wanted_m) break;
  }
  return std::clamp(interval_m, kContourIntervalRangeM.min, kContourIntervalRangeM.max);
}

}  // namespace tarn::editor
