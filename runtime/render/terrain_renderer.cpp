#include "render/terrain_renderer.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace tarn::render {

void set_lighting_uniforms(const gl::ShaderProgram& program, glm::vec3 eye_m,
                           const SceneLighting& lighting) {
  program.set("u_sun_dir", lighting.sun_direction);
  program.set("u_camera_pos", eye_m);
  program.set("u_haze_per_m", lighting.haze_per_m);
}

Result<TerrainRenderer> TerrainRenderer::create(const Terrain& terrain) {
  auto program = gl::ShaderProgram::build("terrain.vert", "terrain.frag");
  if (!program) return program.error();
  TerrainRenderer renderer(std::move(*program), glm::vec2(terrain.height_m));
  const TerrainMesh mesh = build_terrain_mesh(terrain);
  renderer.vertices_ = gl::make_buffer();
  glNamedBufferStorage(renderer.vertices_.get(),
                       static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)),
                       mesh.vertices.data(), 0);
  renderer.indices_ = gl::make_buffer();
  glNamedBufferStorage(renderer.indices_.get(),
                       static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(uint32_t)),
                       mesh.indices.data(), 0);
  renderer.chunks_ = mesh.chunks;

  renderer.vao_ = gl::make_vertex_array();
  const GLuint vao = renderer.vao_.get();
  glVertexArrayVertexBuffer(vao, 0, renderer.vertices_.get(), 0, 6 * sizeof(float));
  glVertexArrayElementBuffer(vao, renderer.indices_.get());
  glEnableVertexArrayAttrib(vao, 0);
  glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vao, 0, 0);
  glEnableVertexArrayAttrib(vao, 1);
  glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float));
  glVertexArrayAttribBinding(vao, 1, 0);
  return renderer;
}

void TerrainRenderer::draw(const RenderView& view, const SceneLighting& lighting) const {
  program_.use();
  program_.set("u_view_proj", view.view_projection);
  program_.set("u_height_range_m", height_range_m_);
  set_lighting_uniforms(program_, view.eye_m, lighting);
  glBindVertexArray(vao_.get());
  const std::array<glm::vec4, 6> planes = reflect::frustum_planes(view.view_projection);
  // Runs of visible chunks that follow each other in the index buffer go as one draw.
  std::vector<GLsizei> counts;
  std::vector<const void*> offsets;
  uint32_t run_end = UINT32_MAX;
  for (const TerrainChunk& chunk : chunks_) {
    if (!reflect::box_intersects_frustum(planes, {chunk.min_m, chunk.max_m})) continue;
    if (chunk.first_index == run_end) {
      counts.back() += static_cast<GLsizei>(chunk.index_count);
    } else {
      counts.push_back(static_cast<GLsizei>(chunk.index_count));
      offsets.push_back(reinterpret_cast<const void*>(static_cast<uintptr_t>(chunk.first_index) *
                                                      sizeof(uint32_t)));
    }
    run_end = chunk.first_index + chunk.index_count;
  }
  if (counts.empty()) return;
  glMultiDrawElements(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                      static_cast<GLsizei>(counts.size()));
}

}  // namespace tarn::render
