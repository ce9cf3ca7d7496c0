#include "render/water_placeholder_renderer.h"

#include <algorithm>
#include <map>

#include "render/terrain_renderer.h"

namespace tarn::render {

Result<WaterPlaceholderRenderer> WaterPlaceholderRenderer::create(const Level& level,
                                                                  const WaterSimulation& water) {
  auto program = gl::ShaderProgram::build("water_placeholder.vert", "water_placeholder.frag");
  if (!program) return program.error();
  WaterPlaceholderRenderer renderer(std::move(*program));
  const WaterMask& mask = level.water.mask;
  const Terrain& terrain = level.terrain;
  renderer.terrain_size_m_ = glm::vec2(terrain.size_m);

  renderer.mask_ = gl::make_texture(GL_TEXTURE_2D);
  glTextureStorage2D(renderer.mask_.get(), 1, GL_R16UI, mask.width, mask.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glTextureSubImage2D(renderer.mask_.get(), 0, 0, 0, mask.width, mask.height, GL_RED_INTEGER,
                      GL_UNSIGNED_SHORT, mask.ids.data());
  glTextureParameteri(renderer.mask_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(renderer.mask_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  // A grid per surface, one vertex per simulation cell. Its outer ring (pinned, so always at
  // the still level) is pulled out to at least one mask sample past the painted bounds, so
  // the mask test in the fragment shader, not the grid's extent, decides where water ends.
  const double dx = terrain.size_m.x / (mask.width - 1);
  const double dz = terrain.size_m.y / (mask.height - 1);
  const std::vector<MaskBounds> bounds = painted_bounds(level.water);
  for (const WaterSimulation::Surface& s : water.surfaces()) {
    glm::vec4 outer(s.origin_m, s.origin_m + glm::vec2(s.width - 1, s.height - 1) * s.cell_m);
    for (const MaskBounds& b : bounds) {
      if (b.id != s.id || b.empty()) continue;
      outer = glm::vec4(std::min(outer.x, static_cast<float>((b.min_i - 1) * dx)),
                        std::min(outer.y, static_cast<float>((b.min_j - 1) * dz)),
                        std::max(outer.z, static_cast<float>((b.max_i + 1) * dx)),
                        std::max(outer.w, static_cast<float>((b.max_j + 1) * dz)));
    }
    std::vector<uint32_t> indices;
    indices.reserve(static_cast<size_t>(s.width - 1) * (s.height - 1) * 6);
    for (int j = 0; j + 1 < s.height; ++j) {
      for (int i = 0; i + 1 < s.width; ++i) {
        const auto v = static_cast<uint32_t>(j * s.width + i);
        const auto below = v + static_cast<uint32_t>(s.width);
        // Counter-clockwise seen from above (+Y), as the terrain.
        indices.insert(indices.end(), {v, below, v + 1, v + 1, below, below + 1});
      }
    }
    Grid grid{outer, gl::make_buffer(), static_cast<GLsizei>(indices.size())};
    glNamedBufferStorage(grid.indices.get(),
                         static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)), indices.data(),
                         0);
    renderer.grids_.push_back(std::move(grid));
  }
  renderer.vao_ = gl::make_vertex_array();
  return renderer;
}

void WaterPlaceholderRenderer::draw(const CameraState& camera, const SceneLighting& lighting,
                                    WaterSimulation& water) const {
  if (grids_.empty()) return;
  program_.use();
  program_.set("u_view_proj", camera.view_projection());
  program_.set("u_terrain_size_m", terrain_size_m_);
  program_.set("u_mask", 0);
  program_.set("u_heights", 1);
  set_lighting_uniforms(program_, camera, lighting);
  glBindTextureUnit(0, mask_.get());
  glBindVertexArray(vao_.get());
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  const GLint surface_id = glGetUniformLocation(program_.name(), "u_surface_id");
  for (size_t k = 0; k < grids_.size(); ++k) {
    const WaterSimulation::Surface& s = water.surfaces()[k];
    const Grid& grid = grids_[k];
    glBindTextureUnit(1, water.height_texture(k));
    glProgramUniform1ui(program_.name(), surface_id, static_cast<GLuint>(s.id));
    program_.set("u_level_m", s.level_m);
    program_.set("u_fog_color", s.fog_color);
    program_.set("u_grid_size", glm::ivec2(s.width, s.height));
    program_.set("u_origin_m", s.origin_m);
    program_.set("u_cell_m", s.cell_m);
    program_.set("u_outer_m", grid.outer_m);
    glVertexArrayElementBuffer(vao_.get(), grid.indices.get());
    glDrawElements(GL_TRIANGLES, grid.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace tarn::render
