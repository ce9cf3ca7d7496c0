#pragma once
// Where water poured at one point of the terrain comes to rest: the basin that holds the point,
// filled up to its spill level, the height of the lowest pass out of it. What a level designer
// means by "fill this hollow to its brim" (GRASS r.lake, Terrain3D's fill requests).
//
// The rule, on the heightmap's sample grid (4-connected, heights from Terrain::sample_height_m):
// - The lake is the one that would stand over the seed sample: the smallest basin whose spill
//   level is above the seed's height. A priority-flood from the seed takes samples lowest first
//   from the frontier of the region grown so far, and the water level L is the highest height
//   taken so far. While L is not above the seed, lower ground is the seed's own way down (the
//   slope it lies on, smaller hollows below it that overflow before the water reaches it): the
//   flood goes on through it. Once L is above the seed, taking a sample below L means the flood
//   has crossed a pass and runs down into another basin: the spill level is L, the pass the
//   sample that raised L last. So a click on the floor of a hollow fills that hollow, and the
//   tiny pits of a noisy terrain below the cursor are never what is filled.
// - Pits are not lakes: a lake at most `pit_depth_tolerance_m` deep (its level above its lowest
//   sample) is the noise of a heightmap: a seed in such a pit lies in the lake the water reaches
//   over its rim, so the water must stand above that rim. And what lies below L beyond a pass,
//   if it is closed all round above L and at most that deep, is a pit in the lake's own flank:
//   it fills and the lake goes on rising. Deeper ground, or ground that reaches the
//   terrain's edge below L, is another basin: the water spills there. (With no tolerance a lake
//   on a rough floor would stop at the rim of the first pit on its flank.)
// - Taking a sample on the terrain's edge ends the flood: water above an edge sample runs off
//   the map, so a fill never ends as a cliff at the terrain's edge. If L is above the seed by
//   then, the lake spills over that edge sample; if not, the seed drains off the map and lies in
//   no hollow (an empty basin).
// - Walls: samples that hold another water surface's id are never entered (when
//   `other_surfaces_are_walls`), so a fill never runs into another lake; they act as ground
//   higher than any level. Samples of `own_id` (0 for a new surface) and dry samples are open.
//   A region closed all round by walls fills to its highest ground.
// - The basin's samples are those strictly below the spill level, 4-connected to the seed
//   through open samples strictly below it. Samples at the spill level stay dry (the brim).
// Cost: each sample below the spill level and of its rim is taken once from a priority queue
// (SpillFrontier), plus one flood of the result and one byte per map sample. A seed
// high on a slope that drains into a big closed valley visits that whole valley: that valley,
// filled to above the seed, is the lake that would stand there.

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
  double spill_level_m = 0.0;     // world height the basin fills to
  glm::ivec2 spill_sample{0, 0};  // where it would spill: the pass, or the edge sample
  bool spills_off_edge = false;   // the lowest outlet is the terrain's edge
  std::vector<uint32_t> samples;  // row-major indices (j * width + i) of the filled samples
  SampleRect bounds;              // the filled samples' rectangle; empty when none
  bool empty() const { return samples.empty(); }
};

// Which priority queue the flood takes samples from. Both give the same basin, bit for bit
// (lowest height first, ties to the smaller index; tests/unit/spill_basin_test.cpp). The
// binary heap stays the default: on the bench's cone hollows the frontier is one ring of a
// few thousand samples, a heap that stays in cache, and the bucketed queue (65536 buckets
// over the height range, a small heap each) measured slower, not faster
// (docs/benchmarks.md, "Fill to spill"); it is kept, tested, for terrains and for work on it.
enum class SpillFrontier { kBuckets, kBinaryHeap };

struct SpillOptions {
  // The surface being grown (its samples are open water), or 0 for a new one.
  uint16_t own_id = 0;
  // Samples of any other surface are walls (see above); false lets the fill run into them.
  bool other_surfaces_are_walls = true;
  // Closed pits beyond a pass at most this deep (metres below the level) are filled along; see
  // above. Half a metre: a pond a designer makes is deeper, a heightmap's noise is not.
  double pit_depth_tolerance_m = 0.5;
  SpillFrontier frontier = SpillFrontier::kBinaryHeap;
};

// The basin holding the sample nearest `point_m`. nullopt when the point lies off the terrain
// or on a wall sample. `mask` must share the heightmap's grid.
std::optional<SpillBasin> find_spill_basin(const Terrain& terrain, const WaterMask& mask,
                                           glm::dvec2 point_m, const SpillOptions& options = {});

}  // namespace tarn
