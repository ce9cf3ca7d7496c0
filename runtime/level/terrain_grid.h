#pragma once
// The heightmap/mask sample grid in world units: where sample (i, j) lies, which sample is
// nearest a point, and rectangles of samples. Sample (i, j) of a W x H grid over a terrain of
// size (size_x, size_z) metres lies at world x = i * size_x / (W - 1), z = j * size_z / (H - 1)
// (a glm::dvec2 point's .y is world z).

#include <glm/glm.hpp>

#include "level/level.h"

namespace tarn {

// A rectangle of mask samples, inclusive bounds; empty when max < min.
struct SampleRect {
  int min_i = 0, min_j = 0, max_i = -1, max_j = -1;
  bool empty() const { return max_i < min_i || max_j < min_j; }
  void add(int i, int j);
  void add(const SampleRect& other);
  bool operator==(const SampleRect&) const = default;
};

// Distance between neighbouring samples along x and z, metres.
glm::dvec2 sample_spacing_m(const Terrain& terrain);
// World (x, z) of sample (i, j), metres.
glm::dvec2 sample_position_m(const Terrain& terrain, int i, int j);
// Whether (x, z) lies on the terrain extent [0, size_x] x [0, size_z].
bool on_terrain(const Terrain& terrain, glm::dvec2 point_m);
// The sample nearest to (x, z), clamped to the grid (a non-finite coordinate gives 0).
glm::ivec2 nearest_sample(const Terrain& terrain, glm::dvec2 point_m);

}  // namespace tarn
