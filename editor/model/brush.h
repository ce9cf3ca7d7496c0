#pragma once
// The round brush's geometry on the heightmap/mask grid, shared by the editor model, the UI
// (to draw the brush outline) and the tests. Pure functions of plain values.
//
// Sample (i, j) of a W x H grid over a terrain of size (size_x, size_z) metres lies at world
// x = i * size_x / (W - 1), z = j * size_z / (H - 1). A dab of radius r centred at c covers
// sample s exactly when (s.x - c.x)^2 + (s.z - c.y)^2 <= r^2 (the glm::dvec2's .y is world z).

#include <vector>

#include <glm/glm.hpp>

#include "level/level.h"
#include "level/terrain_grid.h"

namespace tarn::editor {

// The samples a dab may cover (the brush's bounding box clipped to the grid); empty when the
// dab lies wholly off the terrain.
SampleRect dab_bounds(const Terrain& terrain, glm::dvec2 center_m, double radius_m);
bool dab_covers(glm::dvec2 center_m, double radius_m, glm::dvec2 sample_m);

// Dab centres along the segment from `from_m` (already dabbed, not included) to `to_m`
// (included): ceil(length / max_spacing_m) evenly spaced points, so neighbouring dabs are at most
// max_spacing_m apart (at most 65536 points: a pointer jump of kilometres with a tiny brush then
// gets wider gaps rather than unbounded work). A zero-length segment gives none (the brush has
// not moved).
std::vector<glm::dvec2> dab_points_between(glm::dvec2 from_m, glm::dvec2 to_m,
                                           double max_spacing_m);

// The spacing strokes use: radius / 2 (half the radius keeps a drag's edge smooth: the
// scallops between dabs are under 7% of the radius deep).
inline double stroke_dab_spacing_m(double radius_m) {
  return radius_m * 0.5;
}

}  // namespace tarn::editor
