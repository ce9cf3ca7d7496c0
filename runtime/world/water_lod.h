#pragma once
// The level of detail a water surface's grid is drawn at, with no GL: every `stride`-th
// simulation cell is a vertex (and always the last row and column, so the outer ring and
// the grid's extent stay exactly where they are), chosen per view from how large one cell
// looks at the surface's nearest point. The index lists depend only on the grid's size and
// the stride, so surfaces of one size share them.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "world/water_simulation.h"

namespace tarn::world {

// The default bound: a drawn (coarsened) cell may cover up to this many pixels of the view's
// height. Waves shorter than two drawn cells are lost there; at 4 px they are a few pixels
// wide, under the detail normals' ripples.
inline constexpr double kDefaultWaterLodPx = 4.0;
inline constexpr int kMaxWaterLodStride = 64;
// The largest bound the tools take (--water-lod-px): past it the coarsest stride is reached
// from a few metres away.
inline constexpr double kMaxWaterLodPx = 64.0;

// The largest power-of-two stride (1 .. kMaxWaterLodStride, and at most what leaves two
// vertices along the grid's shorter side) whose drawn cell, `stride * cell_m` wide, covers
// at most `max_cell_px` pixels seen from `distance_m` away with a vertical field of view
// `fov_y_deg` over `view_height_px` pixels. 1 (full detail) when max_cell_px <= 0, for a
// distance of 0 and for a degenerate view.
int water_lod_stride(float cell_m, int grid_width, int grid_height, double distance_m,
                     float fov_y_deg, int view_height_px, double max_cell_px);

// Per surface, the stride its grid is drawn at in a view from `camera` over view_height_px
// pixels: water_lod_stride at the distance from the eye to the nearest point of the surface's
// drawn extent at its still level (0 over it). All 1 when max_cell_px <= 0.
std::vector<int> water_lod_strides(std::span<const WaterSimulation::Surface> surfaces,
                                   const CameraState& camera, int view_height_px,
                                   double max_cell_px);

// The cells along one side of a grid drawn at `stride`: 0, stride, 2 stride, ... and the last
// (size - 1), in order, none twice.
std::vector<int> water_lod_lines(int size, int stride);

// Triangles (counter-clockwise seen from +Y, as the terrain) over the grid's vertices
// j * width + i, at `stride`.
std::vector<uint32_t> water_grid_indices(int width, int height, int stride);

}  // namespace tarn::world
