#pragma once
// "pool": a small test level for the water shader's tests. 64 × 64 m of flat ground at 6 m
// with a round basin (radius 20 m, 0.5 m deep at its shelf on the near side, 5 m deep in the
// far half) holding one surface at 5 m, and a hill behind it to be reflected. Its camera
// "fixed" looks across the water from the near shore, "under" up at the surface from below.
// Quantised to the 16-bit samples a save writes, so the level in memory equals the one loaded back.

#include "level/level.h"

namespace tarn::testing {

inline constexpr double kPoolWaterLevelM = 5.0;
inline constexpr double kPoolSizeM = 64.0;

Level make_pool_level();

}  // namespace tarn::testing
