#include "level/water_outline.h"

#include <algorithm>
#include <map>

namespace tarn {

std::vector<SampleRect> wet_rectangles(const WaterMask& mask, int id) {
  std::vector<SampleRect> done;
  // Rectangles still growing downwards, by their run [min_i, max_i] in the row above.
  std::map<std::pair<int, int>, SampleRect> open;
  for (int j = 0; j < mask.height; ++j) {
    std::map<std::pair<int, int>, SampleRect> next;
    for (int i = 0; i < mask.width;) {
      if (mask.at(i, j) != id) {
        ++i;
        continue;
      }
      int end = i;
      while (end + 1 < mask.width && mask.at(end + 1, j) == id)
        ++end;
      const std::pair<int, int> run{i, end};
      auto above = open.find(run);
      if (above != open.end()) {
        SampleRect grown = above->second;
        grown.max_j = j;
        next.emplace(run, grown);
        open.erase(above);
      } else {
        next.emplace(run, SampleRect{i, j, end, j});
      }
      i = end + 1;
    }
    for (auto& [run, rect] : open)
      done.push_back(rect);
    open = std::move(next);
  }
  for (auto& [run, rect] : open)
    done.push_back(rect);
  return done;
}

std::pair<glm::dvec2, glm::dvec2> sample_cell_m(const Terrain& terrain, int i, int j) {
  const glm::dvec2 spacing = sample_spacing_m(terrain);
  const glm::dvec2 centre = sample_position_m(terrain, i, j);
  const glm::dvec2 lo = glm::max(centre - spacing * 0.5, glm::dvec2(0.0));
  const glm::dvec2 hi = glm::min(centre + spacing * 0.5, terrain.size_m);
  return {lo, hi};
}

WaterOutlineMesh water_outline_mesh(const Terrain& terrain, const WaterMask& mask, int id) {
  WaterOutlineMesh mesh;
  for (uint16_t value : mask.ids)
    mesh.cells += value == id ? 1 : 0;
  for (const SampleRect& rect : wet_rectangles(mask, id)) {
    const glm::dvec2 lo = sample_cell_m(terrain, rect.min_i, rect.min_j).first;
    const glm::dvec2 hi = sample_cell_m(terrain, rect.max_i, rect.max_j).second;
    const auto base = static_cast<uint32_t>(mesh.corners_m.size());
    mesh.corners_m.insert(mesh.corners_m.end(), {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}});
    // Seen from +Y with x to the right, +z points towards the viewer: (lo, (lo.x, hi.z), hi) is
    // counter-clockwise.
    mesh.indices.insert(mesh.indices.end(), {base, base + 3, base + 2, base, base + 2, base + 1});
  }
  return mesh;
}

}  // namespace tarn
