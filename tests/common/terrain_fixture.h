#pragma once
// A test landscape for the terrain LOD, shared by the unit and the GL tests (header-only).

#include <cmath>
#include <cstddef>

#include "level/level.h"

namespace tarn::testing {

// One landscape (hills, a valley and ridged detail down to a few metres) sampled
// `samples` × `samples` over 2 km and 0..200 m, as the same level resampled at another
// resolution.
inline Terrain lod_landscape(int samples) {
  Terrain terrain;
  terrain.size_m = {2048.0, 2048.0};
  terrain.height_m = {0.0, 200.0};
  terrain.heightmap.width = terrain.heightmap.height = samples;
  terrain.heightmap.values.resize(static_cast<size_t>(samples) * samples);
  for (int j = 0; j < samples; ++j) {
    for (int i = 0; i < samples; ++i) {
      const double x = 2048.0 * i / (samples - 1), z = 2048.0 * j / (samples - 1);
      const double hills = 0.5 + 0.25 * std::sin(x / 310.0) * std::cos(z / 270.0);
      const double valley = -0.2 * std::exp(-std::pow((x - 1024.0 - 0.2 * z) / 180.0, 2.0));
      const double detail = 0.02 * std::sin(x / 23.0 + z / 31.0) + 0.004 * std::sin(x / 3.1);
      terrain.heightmap.values[static_cast<size_t>(j) * samples + i] =
          static_cast<float>(hills + valley + detail);
    }
  }
  return terrain;
}

}  // namespace tarn::testing
