#pragma once
// Where water poured at one point of the terrain comes to rest: the basin that holds the point,
// filled up to its spill level, the height of the lowest pass out of it. What a level designer
// means by "fill this hollow to its brim" (GRASS r.lake, Terrain3D's fill requests).
//
// The rule, on the heightmap's sample grid (4-connected, heights from Terrain::sample_height_m):
// - Water poured at the seed sample first runs downhill to the basin's pit; from there a
//   priority-flood takes samples lowest first from the frontier of the region grown so far, and
//   the water level L is the highest height taken so far. Taking a sample below L means the
//   flood has crossed a pass and runs down into another basin: the spill level is L, and the
//   pass is the sample that raised L last. (The run downhill is the same flood: while L has not
//   risen above the height it started from, a lower sample restarts it there.) Taking a sample on
//   the terrain's edge ends the flood too, at max(L, its height): water above an edge sample runs
//   off the map, so no fill ever ends as a cliff at the terrain's edge.
// - Walls: samples that hold another water surface's id are never entered (when
//   `other_surfaces_are_walls`), so a fill never runs into another lake; they act as ground
//   higher than any level. Samples of `own_id` (0 for a new surface) and dry samples are open.
// - The basin's samples are those strictly below the spill level, 4-connected to the pit
//   through open samples strictly below it (the seed is among them unless it lies above the
//   brim, on the slope that drains into the basin). Samples at the spill level stay dry (the brim).
// - A seed that drains to the terrain's edge without meeting a hollow (a slope down to the edge,
//   a flat plain) gets an empty basin.
// Cost: each sample of the basin and its rim is taken once (a binary heap; O(n log n) in the
// samples visited), plus one flood of the result; nothing proportional to the whole map except
// one byte per sample of bookkeeping.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "level/level.h"
#include "level/terrain_grid.h"

namespace tarn {

struct SpillBasin {
  glm::ivec2 seed{0, 0};          // the sample the water was poured at
  glm::ivec2 pit{0, 0};           // where it ran down to: the basin's lowest sample
  double spill_level_m = 0.0;     // world height the basin fills to
  glm::ivec2 spill_sample{0, 0};  // where it would spill: the pass, or the edge sample
  bool spills_off_edge = false;   // the lowest outlet is the terrain's edge
  std::vector<uint32_t> samples;  // row-major indices (j * width + i) of the filled samples
  SampleRect bounds;              // the filled samples' rectangle; empty when none
  bool empty() const { return samples.empty(); }
};

struct SpillOptions {
  // The surface being grown (its samples are open water), or 0 for a new one.
  uint16_t own_id = 0;
  // Samples of any other surface are walls (see above); false lets the fill run into them.
  bool other_surfaces_are_walls = true;
};

// The basin holding the sample nearest `point_m`. nullopt when the point lies off the terrain
// or on a wall sample. `mask` must share the heightmap's grid.
std::optional<SpillBasin> find_spill_basin(const Terrain& terrain, const WaterMask& mask,
                                           glm::dvec2 point_m, const SpillOptions& options = {});

}  // namespace tarn
