#include "render/water_renderer.h"

#include <algorithm>
#include <array>

#include "render/detail_normal_map.h"
#include "render/terrain_renderer.h"

namespace tarn::render {

namespace {
// How far simulated water may stand above or below its level, for culling a surface's grid
// against the view. Nothing bounds the heights (drops add up), so this is generous: the
// editor's largest ripple is 3 m and the sample levels' waves stay under 1 m. The box only
// grows upwards and downwards, which costs the cull little.
constexpr float kMaxWaveHeightM = 20.0f;

// Texture units of the water pass.
enum Unit : GLuint {
  kMaskUnit = 0,
  kHeightsUnit,
  kSceneColorUnit,
  kSceneDepthUnit,
  kCutoffUnit,
  kDetailUnit,
  kReflectionAUnit,
  kReflectionBUnit
};
}  // namespace

Result<WaterRenderer> WaterRenderer::create(const Level& level) {
  auto shade = gl::ShaderProgram::build("water.vert", "water.frag");
  if (!shade) return shade.error();
  auto cutoff = gl::ShaderProgram::build("water.vert", "water_cutoff.frag");
  if (!cutoff) return cutoff.error();
  WaterRenderer renderer(std::move(*shade), std::move(*cutoff));
  renderer.terrain_size_m_ = glm::vec2(level.terrain.size_m);
  renderer.detail_slopes_ = make_detail_slope_texture();
  renderer.vao_ = gl::make_vertex_array();
  return renderer;
}

Status WaterRenderer::sync(const world::FrameState& frame) {
  settings_ = frame.render;
  const WaterMask& mask = *frame.mask;
  if (mask_version_ != frame.mask_version) {
    if (mask_size_ != glm::ivec2(mask.width, mask.height)) {
      mask_ = gl::make_texture(GL_TEXTURE_2D);
      glTextureStorage2D(mask_.get(), 1, GL_R16UI, mask.width, mask.height);
      glTextureParameteri(mask_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTextureParameteri(mask_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      mask_size_ = glm::ivec2(mask.width, mask.height);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glTextureSubImage2D(mask_.get(), 0, 0, 0, mask.width, mask.height, GL_RED_INTEGER,
                        GL_UNSIGNED_SHORT, mask.ids.data());
    mask_version_ = frame.mask_version;
  }
  // A grid per surface, one vertex per simulation cell.
  std::map<int, Grid> kept;
  for (const world::WaterSimulation::Surface& s : frame.water->surfaces()) {
    auto old = grids_.find(s.id);
    if (old != grids_.end() && old->second.layout_version == s.layout_version) {
      kept.emplace(s.id, std::move(old->second));
      continue;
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
    Grid grid{s.layout_version, gl::make_buffer(), static_cast<GLsizei>(indices.size())};
    glNamedBufferStorage(grid.indices.get(),
                         static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)), indices.data(),
                         0);
    kept.emplace(s.id, std::move(grid));
  }
  grids_ = std::move(kept);
  return heights_.sync(frame);
}

void WaterRenderer::set_grid_uniforms(const gl::ShaderProgram& program,
                                      const world::WaterSimulation::Surface& s) const {
  glProgramUniform1ui(program.name(), glGetUniformLocation(program.name(), "u_surface_id"),
                      static_cast<GLuint>(s.id));
  program.set("u_level_m", s.level_m);
  program.set("u_grid_size", glm::ivec2(s.width, s.height));
  program.set("u_origin_m", s.origin_m);
  program.set("u_cell_m", s.cell_m);
  program.set("u_outer_m", s.outer_m);
}

void WaterRenderer::draw_grids(const gl::ShaderProgram& program, const RenderView& view,
                               const world::FrameState& frame,
                               std::span<const SurfaceReflection> reflections) {
  program.set("u_terrain_size_m", terrain_size_m_);
  program.set("u_mask", static_cast<int>(kMaskUnit));
  program.set("u_heights", static_cast<int>(kHeightsUnit));
  program.set("u_displacement", settings_.effects.displacement ? 1 : 0);
  glBindTextureUnit(kMaskUnit, mask_.get());
  glBindVertexArray(vao_.get());
  const std::array<glm::vec4, 6> planes = reflect::frustum_planes(view.view_projection);
  const world::WaterSimulation& water = *frame.water;
  for (size_t k = 0; k < water.surfaces().size(); ++k) {
    const world::WaterSimulation::Surface& s = water.surfaces()[k];
    const Grid& grid = grids_.at(s.id);
    // Surfaces out of view are skipped (their heights upload when they come into view).
    const reflect::Box bounds{{s.outer_m.x, s.level_m - kMaxWaveHeightM, s.outer_m.y},
                              {s.outer_m.z, s.level_m + kMaxWaveHeightM, s.outer_m.w}};
    if (!reflect::box_intersects_frustum(planes, bounds)) continue;
    glBindTextureUnit(kHeightsUnit, heights_.texture(water, k));
    set_grid_uniforms(program, s);
    if (k < reflections.size()) {
      const SurfaceReflection& r = reflections[k];
      program.set("u_fog_color", s.fog_color);
      program.set("u_fog_density", s.fog_density);
      program.set("u_has_a", r.texture_a != 0 ? 1 : 0);
      program.set("u_has_b", r.texture_b != 0 ? 1 : 0);
      program.set("u_reflection_vp_a", r.view_projection_a);
      program.set("u_reflection_vp_b", r.view_projection_b);
      program.set("u_blend_w", r.w);
      glBindTextureUnit(kReflectionAUnit, r.texture_a);
      glBindTextureUnit(kReflectionBUnit, r.texture_b);
    }
    glVertexArrayElementBuffer(vao_.get(), grid.indices.get());
    glDrawElements(GL_TRIANGLES, grid.index_count, GL_UNSIGNED_INT, nullptr);
  }
}

void WaterRenderer::draw_cutoff(const RenderView& view, const world::FrameState& frame) {
  if (grids_.empty()) return;
  cutoff_.use();
  cutoff_.set("u_view_proj", view.view_projection);
  glDepthMask(GL_FALSE);
  draw_grids(cutoff_, view, frame, {});
  glDepthMask(GL_TRUE);
}

void WaterRenderer::draw(const RenderView& view, const SceneLighting& lighting,
                         const world::FrameState& frame, const WaterPassInputs& inputs,
                         std::span<const SurfaceReflection> reflections) {
  if (grids_.empty()) return;
  const gl::ShaderProgram& p = shade_;
  p.use();
  p.set("u_view_proj", view.view_projection);
  p.set("u_view", inputs.view);
  p.set("u_inverse_projection", inputs.inverse_projection);
  p.set("u_viewport_size", inputs.viewport_size);
  p.set("u_time_s", static_cast<float>(inputs.time_s));
  p.set("u_scene_color", static_cast<int>(kSceneColorUnit));
  p.set("u_scene_depth", static_cast<int>(kSceneDepthUnit));
  p.set("u_cutoff", static_cast<int>(kCutoffUnit));
  p.set("u_detail_slopes", static_cast<int>(kDetailUnit));
  p.set("u_reflection_a", static_cast<int>(kReflectionAUnit));
  p.set("u_reflection_b", static_cast<int>(kReflectionBUnit));
  const WaterEffects& e = settings_.effects;
  p.set("u_reflection", e.reflection ? 1 : 0);
  p.set("u_refraction", e.refraction ? 1 : 0);
  p.set("u_fresnel", e.fresnel ? 1 : 0);
  p.set("u_fog", e.fog ? 1 : 0);
  p.set("u_specular", e.specular ? 1 : 0);
  p.set("u_detail_normals", e.detail_normals ? 1 : 0);
  p.set("u_fresnel_exponent", static_cast<float>(settings_.fresnel_exponent));
  p.set("u_distortion", static_cast<float>(settings_.distortion));
  p.set("u_heights_view_m", heights_view_m_);
  set_lighting_uniforms(p, view.eye_m, lighting);
  glBindTextureUnit(kSceneColorUnit, inputs.scene_color);
  glBindTextureUnit(kSceneDepthUnit, inputs.scene_depth);
  glBindTextureUnit(kCutoffUnit, inputs.cutoff);
  glBindTextureUnit(kDetailUnit, detail_slopes_.get());
  // Depth writes on: the scene's depth was copied already, and where surfaces overlap on
  // screen the nearer one must win.
  draw_grids(p, view, frame, reflections);
  for (GLuint unit = kSceneColorUnit; unit <= kReflectionBUnit; ++unit)
    glBindTextureUnit(unit, 0);
}

}  // namespace tarn::render
