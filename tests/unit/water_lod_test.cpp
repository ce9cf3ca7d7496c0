// The water grids' level of detail (world/water_lod.h): the stride follows the pixels a cell
// covers, full detail near and with the bound off, and the coarse grids keep their outer ring
// and cover the same extent with fewer triangles. No GL.

#include <gtest/gtest.h>

#include <set>

#include "world/water_lod.h"
#include "world/water_simulation.h"

namespace tarn::world {
namespace {

// 1 m cells on a 720 px tall view with a 60 degree field of view: a cell covers about
// 623 / d pixels at d metres.
int stride_at(double distance_m, double max_cell_px = kDefaultWaterLodPx, int side = 513) {
  return water_lod_stride(1.0f, side, side, distance_m, 60.0f, 720, max_cell_px);
}

TEST(WaterLod, StrideFollowsTheCellsPixels) {
  EXPECT_EQ(stride_at(10.0), 1) << "62 px per cell: full detail";
  EXPECT_EQ(stride_at(200.0), 1) << "3.1 px per cell; two cells are 6.2 px";
  EXPECT_EQ(stride_at(400.0), 2) << "1.6 px per cell, 3.1 per two";
  EXPECT_EQ(stride_at(1300.0), 8) << "0.48 px per cell, 3.8 per eight";
  EXPECT_EQ(stride_at(1.0e6), kMaxWaterLodStride);
  EXPECT_EQ(stride_at(1.0e6, kDefaultWaterLodPx, 9), 4) << "at least two vertices a side";
  EXPECT_EQ(stride_at(1300.0, 0.0), 1) << "0 turns the LOD off";
  EXPECT_EQ(stride_at(0.0), 1) << "the camera over the surface";
}

// The stride per surface is taken at the nearest point of its drawn extent.
TEST(WaterLod, EachSurfaceByItsNearestPoint) {
  std::vector<WaterSimulation::Surface> surfaces(3);
  for (WaterSimulation::Surface& s : surfaces) {
    s.width = s.height = 257;
    s.cell_m = 1.0f;
    s.level_m = 0.0f;
  }
  surfaces[0].outer_m = {-10.0f, -10.0f, 10.0f, 10.0f};     // under the camera
  surfaces[1].outer_m = {390.0f, -10.0f, 1000.0f, 10.0f};   // nearest point 390 m away
  surfaces[2].outer_m = {1290.0f, -10.0f, 2000.0f, 10.0f};  // 1290 m
  CameraState camera;
  camera.position_m = {0.0f, 10.0f, 0.0f};
  camera.fov_y_deg = 60.0f;
  const std::vector<int> strides = water_lod_strides(surfaces, camera, 720, kDefaultWaterLodPx);
  EXPECT_EQ(strides, (std::vector<int>{1, 2, 8}));
  EXPECT_EQ(water_lod_strides(surfaces, camera, 720, 0.0), (std::vector<int>{1, 1, 1}));
}

TEST(WaterLod, LinesKeepBothEnds) {
  EXPECT_EQ(water_lod_lines(10, 1), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(water_lod_lines(10, 4), (std::vector<int>{0, 4, 8, 9}));
  EXPECT_EQ(water_lod_lines(9, 4), (std::vector<int>{0, 4, 8}));
  EXPECT_EQ(water_lod_lines(3, 64), (std::vector<int>{0, 2}));
}

TEST(WaterLod, CoarseGridsCoverTheSameVerticesOfTheRing) {
  const int width = 37, height = 21;
  const std::vector<uint32_t> full = water_grid_indices(width, height, 1);
  EXPECT_EQ(full.size(), static_cast<size_t>(width - 1) * (height - 1) * 6);
  for (const int stride : {2, 4, 8}) {
    const std::vector<uint32_t> coarse = water_grid_indices(width, height, stride);
    EXPECT_LT(coarse.size() * stride * stride, full.size() * 2) << stride;
    const std::set<uint32_t> used(coarse.begin(), coarse.end());
    // The four corners, where the outer ring is pulled out to the mask's extent.
    for (const uint32_t corner :
         {0u, static_cast<uint32_t>(width - 1), static_cast<uint32_t>((height - 1) * width),
          static_cast<uint32_t>(height * width - 1)})
      EXPECT_TRUE(used.count(corner)) << stride << " corner " << corner;
    for (const uint32_t v : used)
      EXPECT_LT(v, static_cast<uint32_t>(width * height));
    // Every triangle wound as at full detail (counter-clockwise from above), none flat.
    const auto cross = [&](const std::vector<uint32_t>& indices, size_t t) {
      const auto xz = [&](uint32_t v) { return glm::ivec2(v % width, v / width); };
      const glm::ivec2 a = xz(indices[t]), b = xz(indices[t + 1]), c = xz(indices[t + 2]);
      return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    };
    ASSERT_LT(cross(full, 0), 0);
    for (size_t t = 0; t < coarse.size(); t += 3)
      EXPECT_LT(cross(coarse, t), 0) << stride << " triangle " << t / 3;
  }
}

}  // namespace
}  // namespace tarn::world
