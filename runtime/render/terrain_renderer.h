#pragma once
// The terrain as a lit triangle mesh built from the level's heightmap.

#include <vector>

#include "core/camera.h"
#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "level/level.h"
#include "render/render_view.h"
#include "render/scene_lighting.h"

namespace tarn::render {

// Vertex data on the CPU: positions (metres) and normals interleaved, plus triangle indices.
struct TerrainMesh {
  int columns = 0;              // vertices along x
  int rows = 0;                 // vertices along z
  std::vector<float> vertices;  // x, y, z, nx, ny, nz per vertex
  std::vector<uint32_t> indices;
};

// One vertex per heightmap sample, or every n-th sample so that no side exceeds max_side.
TerrainMesh build_terrain_mesh(const Terrain& terrain, int max_side = 1025);

class TerrainRenderer {
 public:
  static Result<TerrainRenderer> create(const Terrain& terrain);
  void draw(const RenderView& view, const SceneLighting& lighting) const;

 private:
  TerrainRenderer(gl::ShaderProgram program, glm::vec2 height_range_m)
      : program_(std::move(program)), height_range_m_(height_range_m) {}
  gl::ShaderProgram program_;
  glm::vec2 height_range_m_;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  gl::Buffer indices_;
  GLsizei index_count_ = 0;
};

// Sets the uniforms of shaders/common/lighting.glsl on a program.
void set_lighting_uniforms(const gl::ShaderProgram& program, glm::vec3 eye_m,
                           const SceneLighting& lighting);

}  // namespace tarn::render
