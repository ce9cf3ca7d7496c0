#pragma once
// Where each surface is painted: the bounds of its samples in the water mask, for the
// simulation's grids, the renderer's meshes and the reflection scheduler's bounds.

#include <vector>

#include "level/level.h"

namespace tarn {

// Bounds of one surface's painted samples, in sample indices (inclusive).
struct MaskBounds {
  int id = 0;
  int min_i = 0, min_j = 0, max_i = -1, max_j = -1;
  bool empty() const { return max_i < min_i; }
};

// One entry per surface in `water.surfaces` order; empty for surfaces with nothing painted.
// One pass over the mask for all surfaces.
std::vector<MaskBounds> painted_bounds(const Water& water);
// The bounds of the samples holding `id` alone: also a pass over the whole mask, but a tight
// one (a row without the id costs a vectorised compare). Prefer painted_bounds() for many.
MaskBounds painted_bounds_of(const WaterMask& mask, int id);

}  // namespace tarn
