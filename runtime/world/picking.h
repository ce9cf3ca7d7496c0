#pragma once
// Picking for clicks in a view (the editor's viewport, the viewer's window): a ray through a
// pixel of a CameraState, its first hit on the heightmap, and its hit on a water surface's
// plane. One Ray and one WaterHit for every tool. Pure math, no GL.

#include <optional>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "level/level.h"

namespace tarn::world {

struct Ray {
  glm::dvec3 origin_m{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};  // unit length
};

// The ray from the camera through pixel `pixel` of a `viewport_px` (width, height) viewport.
// Pixels count from the top-left corner, y down (as mouse coordinates do); (0.5, 0.5) is the
// centre of the top-left pixel. The ray starts on the near plane.
Ray ray_through_pixel(const CameraState& camera, glm::dvec2 pixel, glm::dvec2 viewport_px);
// The same ray through a point given in normalised device coordinates (x, y in [-1, 1], +y up).
Ray ray_through_ndc(const CameraState& camera, glm::dvec2 ndc);

struct TerrainHit {
  glm::dvec3 point_m{0.0};  // on the terrain surface; (point.x, point.z) is the brush centre
  double distance_m = 0.0;  // along the ray from its origin
};

// The first point where the ray meets the terrain (the bilinear surface over the samples that
// Terrain::height_at_m describes), or none when it misses the terrain extent or passes above it.
// Marches the ray in steps of a quarter sample spacing through the terrain's bounding box and
// refines the crossing by bisection, so the point is within 1e-4 of a sample spacing.
std::optional<TerrainHit> pick_terrain(const Terrain& terrain, const Ray& ray);

struct WaterHit {
  int surface_id = 0;
  glm::dvec3 point_m{0.0};  // on the plane y = level_m of that surface
  double distance_m = 0.0;
};

// The nearest water surface the ray hits from above: for each surface, the ray meets its plane
// y = level_m at a point whose nearest mask sample holds that surface's id, and no terrain lies
// in front of it. None when the ray hits only terrain or nothing.
std::optional<WaterHit> pick_water(const Level& level, const Ray& ray);

// Where something put down along the ray lands (a prop placed or dragged): on the water the ray
// meets first, else on the terrain; none when it meets neither.
struct PlacementHit {
  glm::dvec3 point_m{0.0};
  bool on_water = false;
};
std::optional<PlacementHit> pick_placement(const Level& level, const Ray& ray);

}  // namespace tarn::world
