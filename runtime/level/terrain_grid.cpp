#include "level/terrain_grid.h"

#include <algorithm>
#include <cmath>

namespace tarn {

void SampleRect::add(int i, int j) {
  if (empty()) {
    min_i = max_i = i;
    min_j = max_j = j;
    return;
  }
  min_i = std::min(min_i, i);
  min_j = std::min(min_j, j);
  max_i = std::max(max_i, i);
  max_j = std::max(max_j, j);
}

void SampleRect::add(const SampleRect& other) {
  if (other.empty()) return;
  add(other.min_i, other.min_j);
  add(other.max_i, other.max_j);
}

glm::dvec2 sample_spacing_m(const Terrain& terrain) {
  const Heightmap& map = terrain.heightmap;
  return {terrain.size_m.x / std::max(1, map.width - 1),
          terrain.size_m.y / std::max(1, map.height - 1)};
}

glm::dvec2 sample_position_m(const Terrain& terrain, int i, int j) {
  const glm::dvec2 spacing = sample_spacing_m(terrain);
  return {i * spacing.x, j * spacing.y};
}

bool on_terrain(const Terrain& terrain, glm::dvec2 point_m) {
  return point_m.x >= 0.0 && point_m.y >= 0.0 && point_m.x <= terrain.size_m.x &&
         point_m.y <= terrain.size_m.y;
}

glm::ivec2 nearest_sample(const Terrain& terrain, glm::dvec2 point_m) {
  const glm::dvec2 spacing = sample_spacing_m(terrain);
  const Heightmap& map = terrain.heightmap;
  auto index = [](double v, int n) {
    return std::isfinite(v) ? std::clamp(std::round(v), 0.0, double(n - 1)) : 0.0;  // NaN: 0
  };
  const double i = index(point_m.x / spacing.x, map.width);
  const double j = index(point_m.y / spacing.y, map.height);
  return {static_cast<int>(i), static_cast<int>(j)};
}

}  // namespace tarn
