#pragma once
// The terrain as a triangle mesh built from the level's heightmap (CPU side; the renderer
// uploads it and the editor's mask overlay draws it), in chunks a view can cull.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "level/level.h"

namespace tarn {

// A square patch of the mesh's quads, its triangles contiguous in the index list, so that a
// view draws only the patches its frustum meets.
struct TerrainChunk {
  uint32_t first_index = 0;
  uint32_t index_count = 0;
  glm::vec3 min_m{0.0f};  // bounds of the chunk's vertices, metres
  glm::vec3 max_m{0.0f};
};

// Vertex data on the CPU: positions (metres) and normals interleaved, plus triangle indices
// ordered chunk by chunk (row-major chunks of kTerrainChunkQuads × kTerrainChunkQuads quads).
struct TerrainMesh {
  int columns = 0;              // vertices along x
  int rows = 0;                 // vertices along z
  std::vector<float> vertices;  // x, y, z, nx, ny, nz per vertex
  std::vector<uint32_t> indices;
  std::vector<TerrainChunk> chunks;
};

// llvmpipe sets up and bins every triangle of a draw on one thread, visible or not, and a
// reflection capture sees little of the terrain (its near plane is the water): culling
// patches of 16² quads took a capture on terraces from about 2.8 to 1.5 ms and the
// every-frame policy's frame from 72 to 56 ms (tarn-bench reflections).
inline constexpr int kTerrainChunkQuads = 16;

// The unit normal at sample (i, j), from central differences of the full-resolution heights
// (one-sided at the edges). The mesh's vertices and the LOD renderer's normal texture use it.
glm::vec3 terrain_normal(const Terrain& terrain, int i, int j);

// One vertex per heightmap sample, or every n-th sample so that no side exceeds max_side.
TerrainMesh build_terrain_mesh(const Terrain& terrain, int max_side = 1025);

}  // namespace tarn
