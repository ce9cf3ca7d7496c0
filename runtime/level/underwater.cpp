#include "level/underwater.h"

#include <algorithm>
#include <cmath>

#include "level/terrain_grid.h"

namespace tarn {

std::optional<int> surface_holding_eye(const Level& level, glm::dvec3 eye_m) {
  const Terrain& terrain = level.terrain;
  const WaterMask& mask = level.water.mask;
  if (mask.width < 2 || mask.height < 2) return std::nullopt;
  const glm::dvec2 xz(eye_m.x, eye_m.z);
  if (!std::isfinite(eye_m.y) || !on_terrain(terrain, xz)) return std::nullopt;
  if (eye_m.y <= terrain.height_at_m(xz.x, xz.y)) return std::nullopt;
  // The four samples around the point, as the shader's painted_here takes them.
  const glm::dvec2 spacing = sample_spacing_m(terrain);
  const int base_i = static_cast<int>(std::floor(xz.x / spacing.x));
  const int base_j = static_cast<int>(std::floor(xz.y / spacing.y));
  for (int dj = 0; dj <= 1; ++dj) {
    for (int di = 0; di <= 1; ++di) {
      const int i = std::clamp(base_i + di, 0, mask.width - 1);
      const int j = std::clamp(base_j + dj, 0, mask.height - 1);
      const int id = mask.at(i, j);
      if (id == 0) continue;
      const WaterSurface* surface = level.water.find(id);
      if (surface && eye_m.y < surface->level_m) return id;
    }
  }
  return std::nullopt;
}

double underwater_transmittance(double density_per_m, double distance_m) {
  return std::exp(-density_per_m * distance_m);
}

double critical_angle_rad() {
  return std::asin(1.0 / kWaterRefractiveIndex);
}

bool inside_snell_window(glm::dvec3 direction, glm::dvec3 normal) {
  const double length = glm::length(direction);
  if (!(length > 0.0)) return false;
  const double cos_angle = glm::dot(direction, normal) / length;
  return cos_angle > std::cos(critical_angle_rad());
}

}  // namespace tarn
