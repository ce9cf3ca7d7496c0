// The terrain mesh's chunks, which the renderer culls against each view: together they hold
// every quad once, each chunk's bounds hold its vertices, and a view culls the chunks it
// cannot see.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/camera.h"
#include "reflect/view_geometry.h"
#include "level/terrain_mesh.h"

namespace tarn {
namespace {

// 70 × 45 samples (not a multiple of the chunk size), 138 × 88 m, a gentle sine relief.
Terrain bumpy_terrain() {
  Terrain terrain;
  terrain.size_m = {138.0, 88.0};
  terrain.height_m = {0.0, 20.0};
  terrain.heightmap.width = 70;
  terrain.heightmap.height = 45;
  terrain.heightmap.format = SampleFormat::kUint16;
  for (int j = 0; j < 45; ++j)
    for (int i = 0; i < 70; ++i)
      terrain.heightmap.values.push_back(
          static_cast<float>(0.5 + 0.4 * std::sin(i * 0.3) * std::cos(j * 0.2)));
  return terrain;
}

TEST(TerrainMesh, ChunksHoldEveryQuadOnceAndBoundTheirVertices) {
  const TerrainMesh mesh = build_terrain_mesh(bumpy_terrain());
  ASSERT_EQ(mesh.columns, 70);
  ASSERT_EQ(mesh.rows, 45);
  const int chunks_x = (69 + kTerrainChunkQuads - 1) / kTerrainChunkQuads;
  const int chunks_z = (44 + kTerrainChunkQuads - 1) / kTerrainChunkQuads;
  EXPECT_EQ(mesh.chunks.size(), static_cast<size_t>(chunks_x * chunks_z));
  EXPECT_EQ(mesh.indices.size(), static_cast<size_t>(69 * 44 * 6));

  // Consecutive, disjoint ranges that cover the index list.
  uint32_t next = 0;
  std::vector<int> quad_seen(static_cast<size_t>(69 * 44), 0);
  for (const TerrainChunk& chunk : mesh.chunks) {
    EXPECT_EQ(chunk.first_index, next);
    next = chunk.first_index + chunk.index_count;
    for (uint32_t k = chunk.first_index; k < next; ++k) {
      const float* p = &mesh.vertices[static_cast<size_t>(mesh.indices[k]) * 6];
      for (int axis = 0; axis < 3; ++axis) {
        EXPECT_GE(p[axis], chunk.min_m[axis]);
        EXPECT_LE(p[axis], chunk.max_m[axis]);
      }
    }
    // Each quad is two triangles whose first vertex is the quad's corner v.
    for (uint32_t k = chunk.first_index; k < next; k += 6) {
      const uint32_t v = mesh.indices[k];
      const int r = static_cast<int>(v) / mesh.columns, c = static_cast<int>(v) % mesh.columns;
      ++quad_seen[static_cast<size_t>(r * 69 + c)];
    }
  }
  EXPECT_EQ(next, mesh.indices.size());
  for (const int seen : quad_seen)
    EXPECT_EQ(seen, 1);
}

TEST(TerrainMesh, AViewCullsTheChunksOutsideItsFrustum) {
  const TerrainMesh mesh = build_terrain_mesh(bumpy_terrain());
  auto visible = [&](const CameraState& camera) {
    const auto planes = reflect::frustum_planes(camera.view_projection());
    size_t n = 0;
    for (const TerrainChunk& chunk : mesh.chunks)
      n += reflect::box_intersects_frustum(planes, {chunk.min_m, chunk.max_m}) ? 1 : 0;
    return n;
  };
  // From high above the middle, looking down with a wide lens: all of it.
  EXPECT_EQ(visible(look_at({69.0f, 400.0f, 44.0f}, {69.0f, 0.0f, 44.1f}, 60.0f, 1.5f)),
            mesh.chunks.size());
  // Beside the terrain looking away from it: none.
  EXPECT_EQ(visible(look_at({-10.0f, 15.0f, 44.0f}, {-100.0f, 15.0f, 44.0f}, 60.0f, 1.5f)), 0u);
  // From a corner looking along one edge with a narrow lens: some, not all.
  const size_t corner = visible(look_at({1.0f, 25.0f, 1.0f}, {137.0f, 10.0f, 3.0f}, 20.0f, 1.5f));
  EXPECT_GT(corner, 0u);
  EXPECT_LT(corner, mesh.chunks.size());
}

}  // namespace
}  // namespace tarn
