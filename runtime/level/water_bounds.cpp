#include "level/water_bounds.h"

#include <algorithm>

namespace tarn {

std::vector<MaskBounds> painted_bounds(const Water& water) {
  // One pass over the mask for every surface at once, indexed by id (65536 entries): a level
  // of many surfaces costs no more than one of a few.
  std::vector<MaskBounds> by_id(65536);
  const WaterMask& mask = water.mask;
  for (int j = 0; j < mask.height; ++j) {
    const uint16_t* row = mask.ids.data() + static_cast<size_t>(j) * mask.width;
    for (int i = 0; i < mask.width; ++i) {
      const uint16_t id = row[i];
      if (id == 0) continue;
      MaskBounds& b = by_id[id];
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
  out.reserve(water.surfaces.size());
  for (const WaterSurface& s : water.surfaces) {
    MaskBounds b = s.id >= 1 && s.id <= 65535 ? by_id[static_cast<size_t>(s.id)] : MaskBounds{};
    b.id = s.id;
    out.push_back(b);
  }
  return out;
}

MaskBounds painted_bounds_of(const WaterMask& mask, int id) {
  MaskBounds b{id};
  if (id < 1 || id > 65535) return b;
  const auto wanted = static_cast<uint16_t>(id);
  const int width = mask.width;
  for (int j = 0; j < mask.height; ++j) {
    const uint16_t* row = mask.ids.data() + static_cast<size_t>(j) * width;
    // Branch-free over the row in blocks of a fixed length, which GCC vectorises at -O2 (its
    // cheap cost model refuses loops that need a remainder); most rows hold no such sample.
    constexpr int kBlock = 64;
    unsigned hits = 0;
    int i = 0;
    for (; i + kBlock <= width; i += kBlock) {
      unsigned block_hits = 0;
      for (int k = 0; k < kBlock; ++k)
        block_hits += row[i + k] == wanted;
      hits += block_hits;
    }
    for (; i < width; ++i)
      hits += row[i] == wanted;
    if (hits == 0) continue;
    int first = 0, last = width - 1;
    while (row[first] != wanted)
      ++first;
    while (row[last] != wanted)
      --last;
    if (b.empty()) {
      b.min_i = first;
      b.max_i = last;
      b.min_j = b.max_j = j;
    } else {
      b.min_i = std::min(b.min_i, first);
      b.max_i = std::max(b.max_i, last);
      b.max_j = j;
    }
  }
  return b;
}

}  // namespace tarn
