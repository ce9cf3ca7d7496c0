#pragma once
// The simulation domain of one painted water surface: a HeightField over the surface's
// painted footprint at its cell size, with cells pinned wherever the water cannot move
// (not painted for this surface, or terrain at or above the water level).

#include "core/error.h"
#include "level/level.h"
#include "level/water_bounds.h"
#include "sim/height_field.h"

namespace tarn::sim {

SimParams sim_params_of(const WaterSurface& surface);

// Fails when the surface has nothing painted, or its parameters can never be stable.
// The grid covers the painted samples plus a margin of pinned cells all round.
Result<HeightField> make_surface_field(const Level& level, const WaterSurface& surface);
// The same from the surface's painted bounds (an entry of painted_bounds(level.water)): build
// every surface of a level from one painted_bounds() pass instead of one pass per surface.
Result<HeightField> make_surface_field(const Level& level, const WaterSurface& surface,
                                       const MaskBounds& bounds);

// Pins the cells whose centres lie under an obstacle's footprint (a rectangle turned by yaw
// about +Y): rocks, jetty posts, islands of props. Waves then reflect off it like a shore.
// Returns the number of cells pinned.
int pin_obstacle(HeightField& field, glm::vec2 centre_m, glm::vec2 half_size_m, float yaw_rad);

}  // namespace tarn::sim
