#include "world/picking.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "level/terrain_grid.h"

namespace tarn::world {

Ray ray_through_pixel(const CameraState& camera, glm::dvec2 pixel, glm::dvec2 viewport_px) {
  return ray_through_ndc(
      camera, {2.0 * pixel.x / viewport_px.x - 1.0, 1.0 - 2.0 * pixel.y / viewport_px.y});
}

Ray ray_through_ndc(const CameraState& camera, glm::dvec2 ndc) {
  const glm::dmat4 inverse = glm::inverse(glm::dmat4(camera.view_projection()));
  auto unproject = [&](double ndc_z) {
    const glm::dvec4 p = inverse * glm::dvec4(ndc.x, ndc.y, ndc_z, 1.0);
    return glm::dvec3(p) / p.w;
  };
  const glm::dvec3 near_point = unproject(-1.0);
  const glm::dvec3 far_point = unproject(1.0);
  Ray ray;
  ray.origin_m = near_point;
  ray.direction = glm::normalize(far_point - near_point);
  return ray;
}

namespace {

// The lowest and highest world height of the terrain. Integer formats store 0..1, so the
// terrain's height range bounds them without a scan; float formats may hold anything.
glm::dvec2 height_bounds_m(const Terrain& terrain) {
  const Heightmap& map = terrain.heightmap;
  if (map.format == SampleFormat::kUint8 || map.format == SampleFormat::kUint16)
    return {std::min(terrain.height_m.x, terrain.height_m.y),
            std::max(terrain.height_m.x, terrain.height_m.y)};
  const auto [lo, hi] = std::minmax_element(map.values.begin(), map.values.end());
  const double a = terrain.height_m.x + (terrain.height_m.y - terrain.height_m.x) * *lo;
  const double b = terrain.height_m.x + (terrain.height_m.y - terrain.height_m.x) * *hi;
  return {std::min(a, b), std::max(a, b)};
}

// Clips the ray to the slab [lo, hi] on one axis; false when it misses.
bool clip_slab(double origin, double direction, double lo, double hi, double& t0, double& t1) {
  if (direction == 0.0) return origin >= lo && origin <= hi;
  double a = (lo - origin) / direction;
  double b = (hi - origin) / direction;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}

}  // namespace

std::optional<TerrainHit> pick_terrain(const Terrain& terrain, const Ray& ray) {
  const Heightmap& map = terrain.heightmap;
  if (map.width < 2 || map.height < 2 || map.values.empty()) return std::nullopt;
  const glm::dvec3 o = ray.origin_m;
  const glm::dvec3 d = ray.direction;
  if (!std::isfinite(o.x + o.y + o.z + d.x + d.y + d.z)) return std::nullopt;
  const glm::dvec2 heights = height_bounds_m(terrain);
  double t0 = 0.0;
  double t1 = std::numeric_limits<double>::max();
  if (!clip_slab(o.x, d.x, 0.0, terrain.size_m.x, t0, t1) ||
      !clip_slab(o.y, d.y, heights.x, heights.y, t0, t1) ||
      !clip_slab(o.z, d.z, 0.0, terrain.size_m.y, t0, t1)) {
    return std::nullopt;
  }
  // Height of the ray above the terrain at t; the hit is its first sign change.
  auto above_m = [&](double t) {
    const glm::dvec3 p = o + d * t;
    return p.y - terrain.height_at_m(p.x, p.z);
  };
  const glm::dvec2 spacing = sample_spacing_m(terrain);
  const double step = 0.25 * std::min(spacing.x, spacing.y);
  const double length = t1 - t0;
  // A cap keeps a degenerate terrain (huge extent, tiny spacing) from marching for ever.
  const double steps = std::min(std::ceil(length / step), 4.0e6);
  const int n = std::max(1, static_cast<int>(steps));
  double previous_t = t0;
  if (above_m(t0) <= 0.0) return TerrainHit{o + d * t0, t0};
  for (int k = 1; k <= n; ++k) {
    const double t = k == n ? t1 : t0 + length * k / n;
    if (above_m(t) > 0.0) {
      previous_t = t;
      continue;
    }
    double lo = previous_t;  // above the terrain
    double hi = t;           // on or below it
    for (int iteration = 0; iteration < 60 && hi - lo > 1e-4 * step; ++iteration) {
      const double mid = 0.5 * (lo + hi);
      (above_m(mid) > 0.0 ? lo : hi) = mid;
    }
    return TerrainHit{o + d * hi, hi};
  }
  return std::nullopt;
}

std::optional<WaterHit> pick_water(const Level& level, const Ray& ray) {
  const Terrain& terrain = level.terrain;
  const WaterMask& mask = level.water.mask;
  if (mask.ids.empty() || ray.direction.y >= 0.0) return std::nullopt;
  const std::optional<TerrainHit> ground = pick_terrain(terrain, ray);
  std::optional<WaterHit> best;
  for (const WaterSurface& surface : level.water.surfaces) {
    if (ray.origin_m.y < surface.level_m) continue;  // only from above
    const double t = (surface.level_m - ray.origin_m.y) / ray.direction.y;
    if (!(t >= 0.0) || (best && t >= best->distance_m)) continue;
    const glm::dvec3 p = ray.origin_m + ray.direction * t;
    if (!on_terrain(terrain, {p.x, p.z})) continue;
    const glm::ivec2 s = nearest_sample(terrain, {p.x, p.z});
    if (mask.at(s.x, s.y) != surface.id) continue;
    // Terrain in front of the water (a shore above the level) hides it.
    if (ground && ground->distance_m < t - 1e-9 * std::max(1.0, t)) continue;
    best = WaterHit{surface.id, p, t};
  }
  return best;
}

std::optional<PlacementHit> pick_placement(const Level& level, const Ray& ray) {
  // pick_water already refuses water behind terrain, so a water hit is the nearer one.
  if (const std::optional<WaterHit> water = pick_water(level, ray)) {
    return PlacementHit{water->point_m, true};
  }
  if (const std::optional<TerrainHit> ground = pick_terrain(level.terrain, ray)) {
    return PlacementHit{ground->point_m, false};
  }
  return std::nullopt;
}

}  // namespace tarn::world
