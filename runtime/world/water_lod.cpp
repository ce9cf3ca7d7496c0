#include "world/water_lod.h"

#include <algorithm>
#include <cmath>

#include "reflect/view_geometry.h"

namespace tarn::world {

int water_lod_stride(float cell_m, int grid_width, int grid_height, double distance_m,
                     float fov_y_deg, int view_height_px, double max_cell_px) {
  if (!(max_cell_px > 0.0) || !(distance_m > 0.0) || view_height_px <= 0 || !(fov_y_deg > 0.0f))
    return 1;
  // Pixels per metre at that distance, facing the camera (the most a cell can cover there).
  const double px_per_m =
      view_height_px / (2.0 * std::tan(glm::radians(fov_y_deg) * 0.5) * distance_m);
  const int side = std::min(grid_width, grid_height);
  int stride = 1;
  while (stride * 2 <= kMaxWaterLodStride && stride * 2 < side - 1 &&
         2.0 * stride * static_cast<double>(cell_m) * px_per_m <= max_cell_px)
    stride *= 2;
  return stride;
}

std::vector<int> water_lod_strides(std::span<const WaterSimulation::Surface> surfaces,
                                   const CameraState& camera, int view_height_px,
                                   double max_cell_px) {
  std::vector<int> strides;
  strides.reserve(surfaces.size());
  for (const WaterSimulation::Surface& s : surfaces) {
    const reflect::Box extent{{s.outer_m.x, s.level_m, s.outer_m.y},
                              {s.outer_m.z, s.level_m, s.outer_m.w}};
    const double distance_m = reflect::distance_to_box_m(camera.position_m, extent);
    strides.push_back(water_lod_stride(s.cell_m, s.width, s.height, distance_m, camera.fov_y_deg,
                                       view_height_px, max_cell_px));
  }
  return strides;
}

std::vector<int> water_lod_lines(int size, int stride) {
  std::vector<int> lines;
  for (int i = 0; i < size - 1; i += stride)
    lines.push_back(i);
  if (size > 0) lines.push_back(size - 1);
  return lines;
}

std::vector<uint32_t> water_grid_indices(int width, int height, int stride) {
  const std::vector<int> columns = water_lod_lines(width, stride);
  const std::vector<int> rows = water_lod_lines(height, stride);
  std::vector<uint32_t> indices;
  if (columns.size() < 2 || rows.size() < 2) return indices;
  indices.reserve((columns.size() - 1) * (rows.size() - 1) * 6);
  for (size_t r = 0; r + 1 < rows.size(); ++r) {
    for (size_t c = 0; c + 1 < columns.size(); ++c) {
      const auto v = static_cast<uint32_t>(rows[r] * width + columns[c]);
      const auto right = static_cast<uint32_t>(rows[r] * width + columns[c + 1]);
      const auto below = static_cast<uint32_t>(rows[r + 1] * width + columns[c]);
      const auto below_right = static_cast<uint32_t>(rows[r + 1] * width + columns[c + 1]);
      indices.insert(indices.end(), {v, below, right, right, below, below_right});
    }
  }
  return indices;
}

}  // namespace tarn::world
