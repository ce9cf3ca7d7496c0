#include "reflect/level_surfaces.h"

#include "level/water_bounds.h"

namespace tarn::reflect {

std::vector<ReflectiveSurface> reflective_surfaces(const Level& level) {
  const Terrain& terrain = level.terrain;
  const WaterMask& mask = level.water.mask;
  const double dx = terrain.size_m.x / (mask.width - 1);
  const double dz = terrain.size_m.y / (mask.height - 1);
  const std::vector<MaskBounds> bounds = painted_bounds(level.water);
  std::vector<ReflectiveSurface> out;
  for (size_t k = 0; k < bounds.size(); ++k) {
    const MaskBounds& b = bounds[k];
    if (b.empty()) continue;
    const WaterSurface& s = level.water.surfaces[k];
    const auto level_m = static_cast<float>(s.level_m);
    ReflectiveSurface r;
    r.id = s.id;
    r.plane = {0.0f, 1.0f, 0.0f, -level_m};
    // Half a sample beyond the outermost painted samples, where the shoreline lies.
    r.bounds_min_m = {static_cast<float>((b.min_i - 0.5) * dx), level_m,
                      static_cast<float>((b.min_j - 0.5) * dz)};
    r.bounds_max_m = {static_cast<float>((b.max_i + 0.5) * dx), level_m,
                      static_cast<float>((b.max_j + 0.5) * dz)};
    r.importance = static_cast<float>(s.reflection.importance);
    out.push_back(r);
  }
  return out;
}

}  // namespace tarn::reflect
