#include "level/spill_basin.h"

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

  // Priority-flood up to the first pass (see the header). `stamp` marks the samples entered by
  // the current flood, so a restart from lower ground needs no clearing.
  std::vector<uint32_t> entered(count, 0);
  uint32_t stamp = 0;
  std::priority_queue<FrontierEntry, std::vector<FrontierEntry>, std::greater<>> frontier;
  size_t pit = seed;
  double level_m = 0.0;
  size_t pass = seed;
  auto start_flood = [&](size_t from) {
    frontier = {};
    ++stamp;
    pit = from;
    pass = from;
    level_m = height_at(from);
    frontier.push({level_m, static_cast<uint32_t>(from)});
    entered[from] = stamp;
  };
  start_flood(seed);
  while (!frontier.empty()) {
    const auto [sample_height_m, index] = frontier.top();
    frontier.pop();
    if (sample_height_m < level_m) {
      // Lower ground. While the flood has not risen above where it started it is still
      // running downhill (the pour point on a slope, a shelf): start again from there.
      if (level_m == height_at(pit)) {
        start_flood(index);
        continue;
      }
      break;  // over the pass at `pass`, running down into another basin
    }
    if (sample_height_m > level_m) {
      level_m = sample_height_m;
      pass = index;
    }
    if (on_edge(index)) {
      pass = index;
      basin.spills_off_edge = true;
      break;
    }
    for_each_neighbour(index, [&](size_t next) {
      if (entered[next] == stamp || is_wall(next)) return;
      entered[next] = stamp;
      frontier.push({height_at(next), static_cast<uint32_t>(next)});
    });
  }
  // An exhausted frontier means walls closed the region all round: it fills to its highest
  // ground, the level reached.
  basin.pit = {static_cast<int>(pit % width), static_cast<int>(pit / width)};
  basin.spill_level_m = level_m;
  basin.spill_sample = {static_cast<int>(pass % width), static_cast<int>(pass / width)};

  // The filled samples: below the spill level and connected to the seed through such samples.
  if (!(height_at(pit) < level_m)) return basin;
  ++stamp;
  std::vector<size_t> stack{pit};
  entered[pit] = stamp;
  while (!stack.empty()) {
    const size_t index = stack.back();
    stack.pop_back();
    basin.samples.push_back(static_cast<uint32_t>(index));
    basin.bounds.add(static_cast<int>(index % width), static_cast<int>(index / width));
    for_each_neighbour(index, [&](size_t next) {
      if (entered[next] == stamp || is_wall(next) || !(height_at(next) < level_m)) return;
      entered[next] = stamp;
      stack.push_back(next);
    });
  }
  return basin;
}

}  // namespace tarn
