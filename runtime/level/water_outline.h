#pragma once
// A water surface as flat geometry over exactly its cells, for export: each mask sample is the
// cell around it (half a sample spacing each way, cut at the terrain's edges), and a surface's
// cells are merged into rectangles (runs along x joined with equal runs in the rows below), so
// the outline of the union is the water mask's outline and a lake takes a few hundred
// rectangles instead of one per sample.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "level/level.h"
#include "level/terrain_grid.h"

namespace tarn {

// The rectangles (inclusive sample bounds) that cover every sample holding `id` exactly once
// and no other sample.
std::vector<SampleRect> wet_rectangles(const WaterMask& mask, int id);

struct WaterOutlineMesh {
  std::vector<glm::dvec2> corners_m;  // (x, z) in metres
  std::vector<uint32_t> indices;      // 3 per triangle, counter-clockwise seen from above (+Y)
  size_t cells = 0;                   // the surface's mask samples
  size_t triangle_count() const { return indices.size() / 3; }
};

// Two triangles per rectangle of wet_rectangles, over the cells' extents in metres.
WaterOutlineMesh water_outline_mesh(const Terrain& terrain, const WaterMask& mask, int id);

// The cell of sample (i, j) in metres: (min x, min z) and (max x, max z).
std::pair<glm::dvec2, glm::dvec2> sample_cell_m(const Terrain& terrain, int i, int j);

}  // namespace tarn
