#include "reflect/level_surfaces.h"

#include <cmath>

#include "level/underwater.h"
#include "level/water_bounds.h"

namespace tarn::reflect {

glm::ivec2 capture_size_px(glm::ivec2 view_px, double scale) {
  if (view_px.x <= 0 || view_px.y <= 0) return {0, 0};
  return glm::max(glm::ivec2(static_cast<int>(std::lround(view_px.x * scale)),
                             static_cast<int>(std::lround(view_px.y * scale))),
                  glm::ivec2(1));
}

double capture_px(glm::ivec2 view_px, double scale) {
  const glm::ivec2 size = capture_size_px(view_px, scale);
  return static_cast<double>(size.x) * size.y;
}

void mark_surface_holding_eye(std::vector<ReflectiveSurface>& surfaces, const Level& level,
                              glm::dvec3 eye_m) {
  const std::optional<int> holding = surface_holding_eye(level, eye_m);
  for (ReflectiveSurface& s : surfaces)
    s.holds_eye = holding == s.id;
}

std::vector<ReflectiveSurface> reflective_surfaces(const Level& level, glm::ivec2 view_px) {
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
    r.capture_px = capture_px(view_px, s.reflection.scale);
    out.push_back(r);
  }
  return out;
}

}  // namespace tarn::reflect
