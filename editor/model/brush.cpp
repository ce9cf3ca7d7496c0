#include "model/brush.h"

#include <algorithm>
#include <cmath>

namespace tarn::editor {

SampleRect dab_bounds(const Terrain& terrain, glm::dvec2 center_m, double radius_m) {
  const glm::dvec2 spacing = sample_spacing_m(terrain);
  const Heightmap& map = terrain.heightmap;
  if (!(radius_m >= 0.0) || !std::isfinite(center_m.x) || !std::isfinite(center_m.y)) return {};
  // Widen by one sample so rounding never drops a covered sample; dab_covers decides.
  const double min_i = std::floor((center_m.x - radius_m) / spacing.x) - 1.0;
  const double max_i = std::ceil((center_m.x + radius_m) / spacing.x) + 1.0;
  const double min_j = std::floor((center_m.y - radius_m) / spacing.y) - 1.0;
  const double max_j = std::ceil((center_m.y + radius_m) / spacing.y) + 1.0;
  if (max_i < 0.0 || max_j < 0.0 || min_i > map.width - 1 || min_j > map.height - 1) return {};
  // Clamped to the grid before the casts, so a far-off centre or a huge radius stays in range.
  SampleRect rect;
  rect.min_i = static_cast<int>(std::clamp(min_i, 0.0, double(map.width - 1)));
  rect.min_j = static_cast<int>(std::clamp(min_j, 0.0, double(map.height - 1)));
  rect.max_i = static_cast<int>(std::clamp(max_i, 0.0, double(map.width - 1)));
  rect.max_j = static_cast<int>(std::clamp(max_j, 0.0, double(map.height - 1)));
  return rect;
}

bool dab_covers(glm::dvec2 center_m, double radius_m, glm::dvec2 sample_m) {
  const glm::dvec2 d = sample_m - center_m;
  return d.x * d.x + d.y * d.y <= radius_m * radius_m;
}

std::vector<glm::dvec2> dab_points_between(glm::dvec2 from_m, glm::dvec2 to_m,
                                           double max_spacing_m) {
  const double length_m = glm::length(to_m - from_m);
  if (!(length_m > 0.0)) return {};
  if (!(max_spacing_m > 0.0)) return {to_m};
  // Cap the count so a wild value (a pointer jump of kilometres with a tiny brush) cannot
  // allocate without bound; 65536 dabs cover a 4096-sample terrain at 1/16 sample spacing.
  const double count = std::min(std::ceil(length_m / max_spacing_m), 65536.0);
  const int n = std::max(1, static_cast<int>(count));
  std::vector<glm::dvec2> points;
  points.reserve(n);
  for (int k = 1; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    points.push_back(k == n ? to_m : from_m + (to_m - from_m) * t);
  }
  return points;
}

}  // namespace tarn::editor
