#include "level/water_bounds.h"

#include <algorithm>
#include <map>

namespace tarn {

std::vector<MaskBounds> painted_bounds(const Water& water) {
  std::map<int, MaskBounds> by_id;
  for (const WaterSurface& s : water.surfaces)
    by_id[s.id] = MaskBounds{s.id, 0, 0, -1, -1};
  const WaterMask& mask = water.mask;
  for (int j = 0; j < mask.height; ++j) {
    for (int i = 0; i < mask.width; ++i) {
      const int id = mask.at(i, j);
      if (id == 0) continue;
      auto it = by_id.find(id);
      if (it == by_id.end()) continue;
      MaskBounds& b = it->second;
      if (b.empty()) {
        b.min_i = b.max_i = i;
        b.min_j = b.max_j = j;
      } else {
        b.min_i = std::min(b.min_i, i);
        b.max_i = std::max(b.max_i, i);
        b.min_j = std::min(b.min_j, j);
        b.max_j = std::max(b.max_j, j);
      }
    }
  }
  std::vector<MaskBounds> out;
  for (const WaterSurface& s : water.surfaces)
    out.push_back(by_id[s.id]);
  return out;
}

}  // namespace tarn
