#include "level/spill_basin.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace tarn {

namespace {

// One frontier entry: a sample's height and its row-major index; the heap takes the lowest,
// ties to the smaller index so the result never depends on the heap's internals.
using FrontierEntry = std::pair<double, uint32_t>;

}  // namespace

std::optional<SpillBasin> find_spill_basin(const Terrain& terrain, const WaterMask& mask,
                                           glm::dvec2 point_m, const SpillOptions& options) {
  const int width = terrain.heightmap.width;
  const int height = terrain.heightmap.height;
  if (width < 2 || height < 2 || mask.width != width || mask.height != height) return std::nullopt;
  if (!on_terrain(terrain, point_m)) return std::nullopt;
  const size_t count = static_cast<size_t>(width) * height;
  auto is_wall = [&](size_t index) {
    const uint16_t id = mask.ids[index];
    return options.other_surfaces_are_walls && id != 0 && id != options.own_id;
  };
  auto height_at = [&](size_t index) {
    return terrain.sample_height_m(static_cast<int>(index % width),
                                   static_cast<int>(index / width));
  };
  auto on_edge = [&](size_t index) {
    const size_t i = index % width;
    const size_t j = index / width;
    return i == 0 || j == 0 || i == static_cast<size_t>(width) - 1 ||
           j == static_cast<size_t>(height) - 1;
  };
  // Calls visit(neighbour index) for each of the 4 neighbours inside the grid.
  auto for_each_neighbour = [&](size_t index, auto&& visit) {
    const size_t i = index % width;
    const size_t j = index / width;
    if (i > 0) visit(index - 1);
    if (i + 1 < static_cast<size_t>(width)) visit(index + 1);
    if (j > 0) visit(index - width);
    if (j + 1 < static_cast<size_t>(height)) visit(index + width);
  };

  SpillBasin basin;
  basin.seed = nearest_sample(terrain, point_m);
  const size_t seed = static_cast<size_t>(basin.seed.y) * width + basin.seed.x;
  if (is_wall(seed)) return std::nullopt;

  // Priority-flood from the seed up to the first pass above it (see the header).
  std::vector<uint8_t> entered(count, 0);
  std::priority_queue<FrontierEntry, std::vector<FrontierEntry>, std::greater<>> frontier;
  const double seed_height_m = height_at(seed);
  double level_m = seed_height_m;
  // The height the water must stand above: the seed's, or the rim of the shallow pit it lies in.
  double reference_m = seed_height_m;
  double lowest_m = seed_height_m;  // the lowest sample taken
  size_t pass = seed;
  frontier.push({seed_height_m, static_cast<uint32_t>(seed)});
  entered[seed] = 1;
  // The samples below `level_m` reached from `first` (already entered): true, with them entered
  // and their rim pushed, when they are closed all round above the level and no deeper than
  // options.pit_depth_tolerance_m; false as soon as they reach the edge or go deeper.
  std::vector<size_t> pit;
  auto absorb_shallow_pit = [&](size_t first, double level) {
    pit.assign(1, first);
    std::vector<FrontierEntry> rim;
    for (size_t k = 0; k < pit.size(); ++k) {
      const size_t index = pit[k];
      if (on_edge(index) || level - height_at(index) > options.pit_depth_tolerance_m) return false;
      for_each_neighbour(index, [&](size_t next) {
        if (entered[next] || is_wall(next)) return;
        entered[next] = 1;
        const double next_height_m = height_at(next);
        if (next_height_m < level) {
          pit.push_back(next);
        } else {
          rim.push_back({next_height_m, static_cast<uint32_t>(next)});
        }
      });
    }
    for (const FrontierEntry& entry : rim)
      frontier.push(entry);
    return true;
  };
  while (!frontier.empty()) {
    const auto [sample_height_m, index] = frontier.top();
    frontier.pop();
    // Lower ground once the water stands over the reference: over the pass at `pass`. Into
    // another basin, unless the lake so far or what lies below the level beyond is a pit too
    // shallow to count.
    if (sample_height_m < level_m && level_m > reference_m) {
      if (level_m - lowest_m <= options.pit_depth_tolerance_m) {
        // The seed lies in such a pit: the lake must stand above its rim; run on downhill.
        reference_m = level_m;
      } else if (absorb_shallow_pit(index, level_m)) {
        continue;  // it fills, the lake goes on rising; its rim joins the frontier
      } else {
        break;
      }
    }
    lowest_m = std::min(lowest_m, sample_height_m);
    if (sample_height_m > level_m) {
      level_m = sample_height_m;
      pass = index;
    }
    if (on_edge(index)) {
      // Off the map: over its edge sample if the water stands over the seed by then, else the
      // seed drains to the edge and lies in no hollow.
      if (level_m <= reference_m) level_m = seed_height_m;
      pass = index;
      basin.spills_off_edge = true;
      break;
    }
    for_each_neighbour(index, [&](size_t next) {
      if (entered[next] || is_wall(next)) return;
      entered[next] = 1;
      frontier.push({height_at(next), static_cast<uint32_t>(next)});
    });
  }
  // An exhausted frontier means walls closed the region all round: it fills to its highest
  // ground, the level reached.
  basin.spill_level_m = level_m;
  basin.spill_sample = {static_cast<int>(pass % width), static_cast<int>(pass / width)};

  // The filled samples: below the spill level and connected to the seed through such samples.
  if (!(seed_height_m < level_m)) return basin;
  std::fill(entered.begin(), entered.end(), uint8_t{0});
  std::vector<size_t> stack{seed};
  entered[seed] = 1;
  while (!stack.empty()) {
    const size_t index = stack.back();
    stack.pop_back();
    basin.samples.push_back(static_cast<uint32_t>(index));
    basin.bounds.add(static_cast<int>(index % width), static_cast<int>(index / width));
    for_each_neighbour(index, [&](size_t next) {
      if (entered[next] || is_wall(next) || !(height_at(next) < level_m)) return;
      entered[next] = 1;
      stack.push_back(next);
    });
  }
  return basin;
}

}  // namespace tarn
