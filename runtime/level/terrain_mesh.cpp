#include "level/terrain_mesh.h"

#include <algorithm>
#include <cmath>

namespace tarn {

glm::vec3 terrain_normal(const Terrain& terrain, int i, int j) {
  const Heightmap& map = terrain.heightmap;
  const double dx = terrain.size_m.x / (map.width - 1);
  const double dz = terrain.size_m.y / (map.height - 1);
  const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, map.width - 1);
  const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, map.height - 1);
  // Central differences in metres give the surface slope along x and z.
  const double slope_x =
      (terrain.sample_height_m(i1, j) - terrain.sample_height_m(i0, j)) / ((i1 - i0) * dx);
  const double slope_z =
      (terrain.sample_height_m(i, j1) - terrain.sample_height_m(i, j0)) / ((j1 - j0) * dz);
  return glm::normalize(
      glm::vec3(static_cast<float>(-slope_x), 1.0f, static_cast<float>(-slope_z)));
}

TerrainMesh build_terrain_mesh(const Terrain& terrain, int max_side) {
  const Heightmap& map = terrain.heightmap;
  const int stride = std::max(1, (std::max(map.width, map.height) - 2) / (max_side - 1) + 1);
  TerrainMesh mesh;
  mesh.columns = (map.width - 1) / stride + 1;
  mesh.rows = (map.height - 1) / stride + 1;
  const double dx = terrain.size_m.x / (map.width - 1);
  const double dz = terrain.size_m.y / (map.height - 1);
  mesh.vertices.reserve(static_cast<size_t>(mesh.columns) * mesh.rows * 6);
  for (int r = 0; r < mesh.rows; ++r) {
    const int j = r * stride;
    for (int c = 0; c < mesh.columns; ++c) {
      const int i = c * stride;
      const glm::vec3 normal = terrain_normal(terrain, i, j);
      mesh.vertices.insert(
          mesh.vertices.end(),
          {static_cast<float>(i * dx), static_cast<float>(terrain.sample_height_m(i, j)),
           static_cast<float>(j * dz), normal.x, normal.y, normal.z});
    }
  }
  mesh.indices.reserve(static_cast<size_t>(mesh.columns - 1) * (mesh.rows - 1) * 6);
  for (int r0 = 0; r0 + 1 < mesh.rows; r0 += kTerrainChunkQuads) {
    for (int c0 = 0; c0 + 1 < mesh.columns; c0 += kTerrainChunkQuads) {
      TerrainChunk chunk;
      chunk.first_index = static_cast<uint32_t>(mesh.indices.size());
      chunk.min_m = glm::vec3(INFINITY);
      chunk.max_m = glm::vec3(-INFINITY);
      const int r1 = std::min(r0 + kTerrainChunkQuads, mesh.rows - 1);
      const int c1 = std::min(c0 + kTerrainChunkQuads, mesh.columns - 1);
      for (int r = r0; r < r1; ++r) {
        for (int c = c0; c < c1; ++c) {
          const auto v = static_cast<uint32_t>(r * mesh.columns + c);
          const auto below = v + static_cast<uint32_t>(mesh.columns);
          // Counter-clockwise seen from above (+Y).
          mesh.indices.insert(mesh.indices.end(), {v, below, v + 1, v + 1, below, below + 1});
        }
      }
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          const float* p = &mesh.vertices[static_cast<size_t>(r * mesh.columns + c) * 6];
          chunk.min_m = glm::min(chunk.min_m, glm::vec3(p[0], p[1], p[2]));
          chunk.max_m = glm::max(chunk.max_m, glm::vec3(p[0], p[1], p[2]));
        }
      }
      chunk.index_count = static_cast<uint32_t>(mesh.indices.size()) - chunk.first_index;
      mesh.chunks.push_back(chunk);
    }
  }
  return mesh;
}

}  // namespace tarn
