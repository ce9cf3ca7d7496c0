#include "render/terrain_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace tarn::render {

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
      const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, map.width - 1);
      const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, map.height - 1);
      // Central differences in metres give the surface slope along x and z.
      const double slope_x =
          (terrain.sample_height_m(i1, j) - terrain.sample_height_m(i0, j)) / ((i1 - i0) * dx);
      const double slope_z =
          (terrain.sample_height_m(i, j1) - terrain.sample_height_m(i, j0)) / ((j1 - j0) * dz);
      const glm::vec3 normal = glm::normalize(
          glm::vec3(static_cast<float>(-slope_x), 1.0f, static_cast<float>(-slope_z)));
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
      chunk.bounds = {glm::vec3(INFINITY), glm::vec3(-INFINITY)};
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
          chunk.bounds.min_m = glm::min(chunk.bounds.min_m, glm::vec3(p[0], p[1], p[2]));
          chunk.bounds.max_m = glm::max(chunk.bounds.max_m, glm::vec3(p[0], p[1], p[2]));
        }
      }
      chunk.index_count = static_cast<uint32_t>(mesh.indices.size()) - chunk.first_index;
      mesh.chunks.push_back(chunk);
    }
  }
  return mesh;
}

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
    if (!reflect::box_intersects_frustum(planes, chunk.bounds)) continue;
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
