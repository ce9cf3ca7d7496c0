#include "pool_level.h"

#include <algorithm>
#include <cmath>

namespace tarn::testing {

Level make_pool_level() {
  constexpr int kSamples = 129;  // 0.5 m spacing
  constexpr double kGroundM = 6.0, kMaxHeightM = 16.0;
  Level level;
  level.name = "Pool";
  level.terrain.size_m = {kPoolSizeM, kPoolSizeM};
  level.terrain.height_m = {0.0, kMaxHeightM};
  Heightmap& map = level.terrain.heightmap;
  map.width = map.height = kSamples;
  map.format = SampleFormat::kUint16;
  map.values.resize(static_cast<size_t>(kSamples) * kSamples);
  WaterMask& mask = level.water.mask;
  mask.width = mask.height = kSamples;
  mask.ids.assign(map.values.size(), 0);
  for (int j = 0; j < kSamples; ++j) {
    for (int i = 0; i < kSamples; ++i) {
      const double x = i * kPoolSizeM / (kSamples - 1), z = j * kPoolSizeM / (kSamples - 1);
      const double r = std::hypot(x - 32.0, z - 30.0);
      double h = kGroundM;
      if (r < 20.0) {
        // Deep (1 m bed) in the far half, a shallow shelf (4.5 m bed) towards the camera.
        const double bed = z < 36.0 ? 1.0 : 1.0 + 3.5 * std::clamp((z - 36.0) / 6.0, 0.0, 1.0);
        const double edge = std::clamp((20.0 - r) / 3.0, 0.0, 1.0);
        h = kGroundM + (bed - kGroundM) * edge;
      }
      // The hill behind the pool, the thing its reflection shows.
      const double hill = std::hypot((x - 32.0) / 14.0, (z - 4.0) / 5.0);
      if (hill < 1.0) h = std::max(h, kGroundM + 9.0 * (1.0 - hill * hill));
      const double value = std::round(h / kMaxHeightM * 65535.0) / 65535.0;
      const size_t k = static_cast<size_t>(j) * kSamples + static_cast<size_t>(i);
      map.values[k] = static_cast<float>(value);
      if (r < 20.0 && value * kMaxHeightM < kPoolWaterLevelM) mask.ids[k] = 1;
    }
  }
  WaterSurface pool;
  pool.id = 1;
  pool.name = "Pool";
  pool.level_m = kPoolWaterLevelM;
  pool.fog.color = {0.04, 0.20, 0.22};
  pool.fog.density = 0.35;
  pool.sim.cell_m = 0.5;
  pool.reflection.scale = 1.0;
  level.water.surfaces.push_back(pool);
  level.schedule.policy = SchedulePolicy::kEveryFrame;

  CameraPath fixed;
  fixed.fov_deg = 50.0;
  fixed.keys.push_back({0.0, {32.0, 11.0, 62.0}, {32.0, 5.0, 26.0}});
  level.cameras["fixed"] = fixed;
  // 2.5 m under the surface over the deep half, looking along the pool and up through the
  // surface: the bed in the fog, and Snell's window over the far half (the underwater goldens).
  CameraPath under;
  under.fov_deg = 60.0;
  under.keys.push_back({0.0, {32.0, 2.5, 33.0}, {32.0, 8.0, 20.0}});
  level.cameras["under"] = under;
  return level;
}

}  // namespace tarn::testing
