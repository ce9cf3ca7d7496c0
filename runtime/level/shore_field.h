#pragma once
// Where the nearest water is, for every terrain sample: the horizontal distance in metres to
// the nearest wet sample and the level of the surface that sample belongs to. The terrain's
// material (shaders/common/terrain_material.glsl) puts sand or mud along shores and a wet
// band just above the water from it. Computed on the CPU whenever the mask or a level changes,
// uploaded as a texture by the renderer.
//
// A sample is wet when the mask paints it with a surface of the level and the ground there is
// below that surface's level: painted ground that rises through the plane is shore, as the
// renderer draws it. Distances are exact Euclidean ones on the sample grid (the two-pass
// lower-envelope transform of Felzenszwalb and Huttenlocher, "Distance Transforms of Sampled
// Functions", 2012), with the terrain's sample spacing along x and z, so a terrain whose
// samples are not square still measures metres; ties go to the sample met first.

#include <vector>

#include "level/level.h"

namespace tarn {

struct ShoreField {
  int width = 0;  // the heightmap's samples
  int height = 0;
  // Per sample, row-major like the heightmap: metres to the nearest wet sample (0 on wet
  // samples), and that sample's surface level in metres. Without any wet sample every distance
  // is kNoShoreM and every level kNoShoreM below the lowest terrain allowed.
  std::vector<float> distance_m;
  std::vector<float> level_m;

  float distance_at(int i, int j) const { return distance_m[static_cast<size_t>(j) * width + i]; }
  float level_at(int i, int j) const { return level_m[static_cast<size_t>(j) * width + i]; }
};

// Farther than any terrain (the largest allowed is 100 km a side), and exact in float.
inline constexpr float kNoShoreM = 1.0e9f;

// The field of a level's terrain and water (mask on the heightmap's grid, as level_io loads
// it; a mask of another size counts as dry).
ShoreField compute_shore_field(const Terrain& terrain, const Water& water);

}  // namespace tarn
