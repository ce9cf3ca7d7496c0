#pragma once
// The terrain as a lit triangle mesh built from the level's heightmap.

#include <vector>

#include "core/camera.h"
#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "level/level.h"
#include "reflect/view_geometry.h"
#include "render/render_view.h"
#include "render/scene_lighting.h"

namespace tarn::render {

// A square patch of the mesh's quads, its triangles contiguous in the index list, so that a
// view draws only the patches its frustum meets.
struct TerrainChunk {
  uint32_t first_index = 0;
  uint32_t index_count = 0;
  reflect::Box bounds;  // of the chunk's vertices, metres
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

// One vertex per heightmap sample, or every n-th sample so that no side exceeds max_side.
TerrainMesh build_terrain_mesh(const Terrain& terrain, int max_side = 1025);

class TerrainRenderer {
 public:
  static Result<TerrainRenderer> create(const Terrain& terrain);
  // Draws the chunks whose bounds meet the view's frustum (the oblique near plane of a
  // reflection capture included, so what lies under the water is culled there too).
  void draw(const RenderView& view, const SceneLighting& lighting) const;

 private:
  TerrainRenderer(gl::ShaderProgram program, glm::vec2 height_range_m)
      : program_(std::move(program)), height_range_m_(height_range_m) {}
  gl::ShaderProgram program_;
  glm::vec2 height_range_m_;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  gl::Buffer indices_;
  std::vector<TerrainChunk> chunks_;
};

// Sets the uniforms of shaders/common/lighting.glsl on a program.
void set_lighting_uniforms(const gl::ShaderProgram& program, glm::vec3 eye_m,
                           const SceneLighting& lighting);

}  // namespace tarn::render
