#include "render/water_placeholder_renderer.h"

#include <algorithm>
#include <map>

#include "render/terrain_renderer.h"

namespace tarn::render {

std::vector<MaskBounds> painted_bounds(const Water& water) {
  std::map<int, MaskBounds> by_id;
  for (const WaterSurface& s : water.surfaces)
    by_id[s.id] = MaskBounds{s.id, 0, 0, -1, -1};
  const WaterMask& mask = water.mask;
  for (int j = 0; j < mask.height; ++j) {
    for (int i = 0; i < mask.width; ++i) {
      const int id = mask.at(i, j);
      if (id == 0) continue;
      auto it = by_id.find(id);
      if (it == by_id.end()) continue;
      MaskBounds& b = it->second;
      if (b.empty()) {
        b.min_i = b.max_i = i;
        b.min_j = b.max_j = j;
      } else {
        b.min_i = std::min(b.min_i, i);
        b.max_i = std::max(b.max_i, i);
        b.min_j = std::min(b.min_j, j);
        b.max_j = std::max(b.max_j, j);
      }
    }
  }
  std::vector<MaskBounds> out;
  for (const WaterSurface& s : water.surfaces)
    out.push_back(by_id[s.id]);
  return out;
}

Result<WaterPlaceholderRenderer> WaterPlaceholderRenderer::create(const Level& level) {
  auto program = gl::ShaderProgram::build("water_placeholder.vert", "water_placeholder.frag");
  if (!program) return program.error();
  WaterPlaceholderRenderer renderer(std::move(*program));
  const Water& water = level.water;
  const Terrain& terrain = level.terrain;
  renderer.terrain_size_m_ = glm::vec2(terrain.size_m);

  renderer.mask_ = gl::make_texture(GL_TEXTURE_2D);
  glTextureStorage2D(renderer.mask_.get(), 1, GL_R16UI, water.mask.width, water.mask.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glTextureSubImage2D(renderer.mask_.get(), 0, 0, 0, water.mask.width, water.mask.height,
                      GL_RED_INTEGER, GL_UNSIGNED_SHORT, water.mask.ids.data());
  glTextureParameteri(renderer.mask_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(renderer.mask_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  // A quad per surface over its painted bounds, one sample wider on each side.
  const double dx = terrain.size_m.x / (water.mask.width - 1);
  const double dz = terrain.size_m.y / (water.mask.height - 1);
  std::vector<float> xz;
  const std::vector<MaskBounds> bounds = painted_bounds(water);
  for (size_t k = 0; k < bounds.size(); ++k) {
    const MaskBounds& b = bounds[k];
    if (b.empty()) continue;
    const auto x0 = static_cast<float>((b.min_i - 1) * dx),
               x1 = static_cast<float>((b.max_i + 1) * dx);
    const auto z0 = static_cast<float>((b.min_j - 1) * dz),
               z1 = static_cast<float>((b.max_j + 1) * dz);
    const WaterSurface& s = water.surfaces[k];
    renderer.planes_.push_back(Plane{s.id, static_cast<float>(s.level_m), glm::vec3(s.fog.color),
                                     static_cast<GLint>(xz.size() / 2)});
    // Counter-clockwise seen from above.
    xz.insert(xz.end(), {x0, z0, x0, z1, x1, z0, x1, z0, x0, z1, x1, z1});
  }
  renderer.vao_ = gl::make_vertex_array();
  if (!xz.empty()) {
    renderer.vertices_ = gl::make_buffer();
    glNamedBufferStorage(renderer.vertices_.get(),
                         static_cast<GLsizeiptr>(xz.size() * sizeof(float)), xz.data(), 0);
    glVertexArrayVertexBuffer(renderer.vao_.get(), 0, renderer.vertices_.get(), 0,
                              2 * sizeof(float));
    glEnableVertexArrayAttrib(renderer.vao_.get(), 0);
    glVertexArrayAttribFormat(renderer.vao_.get(), 0, 2, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(renderer.vao_.get(), 0, 0);
  }
  return renderer;
}

void WaterPlaceholderRenderer::draw(const CameraState& camera,
                                    const SceneLighting& lighting) const {
  if (planes_.empty()) return;
  program_.use();
  program_.set("u_view_proj", camera.view_projection());
  program_.set("u_terrain_size_m", terrain_size_m_);
  program_.set("u_mask", 0);
  set_lighting_uniforms(program_, camera, lighting);
  glBindTextureUnit(0, mask_.get());
  glBindVertexArray(vao_.get());
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  for (const Plane& plane : planes_) {
    glProgramUniform1ui(program_.name(), glGetUniformLocation(program_.name(), "u_surface_id"),
                        static_cast<GLuint>(plane.surface_id));
    program_.set("u_level_m", plane.level_m);
    program_.set("u_fog_color", plane.fog_color);
    glDrawArrays(GL_TRIANGLES, plane.first_vertex, 6);
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace tarn::render
