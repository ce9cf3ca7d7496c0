#pragma once
// The terrain as one mesh with fewer triangles, for export: a right-triangulated irregular
// network (RTIN, the longest-edge bisection of Evans, Kirkpatrick and Townsend 2001, laid out as
// in Mapbox's Martini) over the heightmap's samples, split wherever a triangle's plane misses a
// sample inside it by more than the error bound. A triangle splits only together with the
// neighbour across its long edge, so the mesh has no cracks (no T-junctions).
//
// The bound is exact: every heightmap sample lies within `max_error_m` (vertically) of the mesh.
// RTIN needs a square grid of 2^k + 1 samples; other grids are extended to the next such size by
// repeating their last row and column, and the mesh is then clipped back to the terrain.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "level/level.h"

namespace tarn {

struct SimplifiedTerrain {
  // (i, j, height): grid coordinates (sample (i, j) lies at i, j; a clipped corner between
  // samples at fractional ones) and the world height in metres.
  std::vector<glm::dvec3> grid_points;
  std::vector<uint32_t> indices;  // 3 per triangle, counter-clockwise seen from above (+Y)
  size_t triangle_count() const { return indices.size() / 3; }
};

// `max_error_m` >= 0; 0 keeps every sample that is not on a plane with its neighbours.
SimplifiedTerrain simplify_terrain(const Terrain& terrain, double max_error_m);

// World position (x, height, z) in metres of a grid point of simplify_terrain.
glm::dvec3 grid_point_position_m(const Terrain& terrain, const glm::dvec3& grid_point);

}  // namespace tarn
