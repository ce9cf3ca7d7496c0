#include "render/water_renderer.h"

#include <algorithm>
#include <array>

#include "render/detail_normal_map.h"
#include "render/terrain_renderer.h"
#include "world/water_lod.h"
#include "sim/caustics.h"

namespace tarn::render {

namespace {
// How far simulated water may stand above or below its level, for culling a surface's grid
// against the view. Nothing bounds the heights (drops add up), so this is generous: the
// editor's largest ripple is 3 m and the sample levels' waves stay under 1 m. The box only
// grows upwards and downwards, which costs the cull little.
constexpr float kMaxWaveHeightM = 20.0f;

// How far props may stand above the terrain's highest possible point, for the box the march
// stops at (props are the only thing drawn above the terrain; a level's are a few metres).
constexpr float kPropHeadroomM = 30.0f;

// Texture units of the water pass.
enum Unit : GLuint {
  kMaskUnit = 0,
  kHeightsUnit,
  kSceneColorUnit,
  kSceneDepthUnit,
  kCutoffUnit,
  kDetailUnit,
  kReflectionAUnit,
  kReflectionBUnit,
  kReflectionDepthAUnit,
  kReflectionDepthBUnit,
  kFlowUnit,
  kFoamUnit,
  kCausticsUnit
};
// Row 3 of inverse(view_projection): dot it with (ndc, 1) and take the reciprocal for the clip
// w of the point behind that NDC position (the march's depths in metres).
glm::vec4 clip_w_row(const glm::mat4& view_projection) {
  const glm::mat4 inverse = glm::inverse(view_projection);
  return {inverse[0][3], inverse[1][3], inverse[2][3], inverse[3][3]};
}
}  // namespace

Result<WaterRenderer> WaterRenderer::create(const Level& level) {
  auto shade = gl::ShaderProgram::build("water.vert", "water.frag");
  if (!shade) return shade.error();
  auto cutoff = gl::ShaderProgram::build("water.vert", "water_cutoff.frag");
  if (!cutoff) return cutoff.error();
  auto surface_effects = WaterSurfaceEffects::create();
  if (!surface_effects) return surface_effects.error();
  WaterRenderer renderer(std::move(*shade), std::move(*cutoff), std::move(*surface_effects));
  renderer.terrain_size_m_ = glm::vec2(level.terrain.size_m);
  renderer.scene_min_m_ = glm::vec3(0.0f, static_cast<float>(level.terrain.height_m.x), 0.0f);
  renderer.scene_max_m_ = glm::vec3(renderer.terrain_size_m_.x,
                                    static_cast<float>(level.terrain.height_m.y) + kPropHeadroomM,
                                    renderer.terrain_size_m_.y);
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
  // The grids of sizes no surface has any more go; the others are kept for every stride.
  std::erase_if(grids_, [&](const auto& entry) {
    const auto& [width, height, stride] = entry.first;
    return std::none_of(frame.water->surfaces().begin(), frame.water->surfaces().end(),
                        [&](const auto& s) { return s.width == width && s.height == height; });
  });
  last_surfaces_ = frame.water->surfaces();
  strides_.clear();  // a new frame: full detail until plan_lod says otherwise
  sync_flow(frame);
  return heights_.sync(frame);
}

const WaterRenderer::Grid& WaterRenderer::grid(int width, int height, int stride) {
  auto [it, added] = grids_.try_emplace(GridKey{width, height, stride});
  if (added) {
    const std::vector<uint32_t> indices = world::water_grid_indices(width, height, stride);
    it->second.indices = gl::make_buffer();
    it->second.index_count = static_cast<GLsizei>(indices.size());
    glNamedBufferStorage(
        it->second.indices.get(),
        static_cast<GLsizeiptr>(std::max<size_t>(indices.size(), 1) * sizeof(uint32_t)),
        indices.empty() ? nullptr : indices.data(), 0);
  }
  return it->second;
}

void WaterRenderer::sync_flow(const world::FrameState& frame) {
  if (flow_version_ == frame.flow_version) return;
  flow_version_ = frame.flow_version;
  const FlowMap* flow = frame.flow;
  if (!flow || flow->empty()) {
    flow_ = {};
    flow_size_ = glm::ivec2(0);
    return;
  }
  if (flow_size_ != glm::ivec2(flow->width, flow->height)) {
    flow_ = gl::make_texture(GL_TEXTURE_2D);
    // Full floats: the map holds the exact m/s the level stores (16-bit steps are 0.3 mm/s).
    glTextureStorage2D(flow_.get(), 1, GL_RG32F, flow->width, flow->height);
    glTextureParameteri(flow_.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(flow_.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(flow_.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(flow_.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    flow_size_ = glm::ivec2(flow->width, flow->height);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(flow_.get(), 0, 0, 0, flow->width, flow->height, GL_RG, GL_FLOAT,
                      flow->velocity_m_s.data());
}

void WaterRenderer::bind_flow(const gl::ShaderProgram& program) const {
  program.set("u_flow", static_cast<int>(kFlowUnit));
  program.set("u_has_flow", flow_ ? 1 : 0);
  program.set("u_flow_terrain_size_m", terrain_size_m_);
  glBindTextureUnit(kFlowUnit, flow_.get());
}

void WaterRenderer::plan_lod(const CameraState& camera, int view_height_px) {
  strides_ = world::water_lod_strides(last_surfaces_, camera, view_height_px, lod_px_);
}

void WaterRenderer::update_surface_effects(const SceneLighting& lighting,
                                           const world::FrameState& frame) {
  const WaterEffects& effects = settings_.effects;
  world::WaterSimulation& water = *frame.water;
  surface_effects_.sync(water);
  if (!effects.foam) surface_effects_.clear_foam();
  if (!effects.foam && !effects.caustics) return;
  sim::FoamRule foam_rule;
  foam_rule.decay_per_s = static_cast<float>(settings_.foam_decay_per_s);
  const std::array<glm::vec4, 6> planes =
      reflect::frustum_planes(RenderView::of(frame.camera).view_projection);
  for (size_t k = 0; k < water.surfaces().size(); ++k) {
    const world::WaterSimulation::Surface& s = water.surfaces()[k];
    if (effects.foam && !water.asleep(k))
      surface_effects_.update_foam(s, heights_.texture(water, k), water.time_s(), foam_rule);
    // Caustics only for the surfaces in view (what lies under the others is not seen).
    const reflect::Box bounds{{s.outer_m.x, s.level_m - kMaxWaveHeightM, s.outer_m.y},
                              {s.outer_m.z, s.level_m + kMaxWaveHeightM, s.outer_m.w}};
    if (effects.caustics && reflect::box_intersects_frustum(planes, bounds)) {
      const Grid& grid = this->grid(s.width, s.height, 1);  // caustics at full detail
      surface_effects_.splat_caustics(s, heights_.texture(water, k), lighting.sun_direction,
                                      static_cast<float>(settings_.caustics_depth_m), vao_.get(),
                                      grid.indices.get(), grid.index_count);
    }
  }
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
                               std::span<const SurfaceReflection> reflections,
                               bool count_visible_px, bool count_triangles) {
  program.set("u_terrain_size_m", terrain_size_m_);
  program.set("u_mask", static_cast<int>(kMaskUnit));
  program.set("u_heights", static_cast<int>(kHeightsUnit));
  glBindTextureUnit(kMaskUnit, mask_.get());
  glBindVertexArray(vao_.get());
  const std::array<glm::vec4, 6> planes = reflect::frustum_planes(view.view_projection);
  const world::WaterSimulation& water = *frame.water;
  for (size_t k = 0; k < water.surfaces().size(); ++k) {
    const world::WaterSimulation::Surface& s = water.surfaces()[k];
    // Surfaces out of view are skipped (their heights upload when they come into view, their
    // grid at a stride is made when first drawn at it).
    const reflect::Box bounds{{s.outer_m.x, s.level_m - kMaxWaveHeightM, s.outer_m.y},
                              {s.outer_m.z, s.level_m + kMaxWaveHeightM, s.outer_m.w}};
    if (!reflect::box_intersects_frustum(planes, bounds)) continue;
    const Grid& drawn = grid(s.width, s.height, lod_stride(k));
    glBindTextureUnit(kHeightsUnit, heights_.texture(water, k));
    set_grid_uniforms(program, s);
    // A sleeping surface is drawn still (detail normals only) until it wakes with its state.
    program.set("u_displacement", settings_.effects.displacement && !water.asleep(k) ? 1 : 0);

    if (k < reflections.size()) {
      const SurfaceReflection& r = reflections[k];
      program.set("u_fog_color", s.fog_color);
      program.set("u_fog_density", s.fog_density);
      program.set("u_eye_under", settings_.effects.underwater && frame.eye_surface == s.id ? 1 : 0);
      program.set("u_has_a", r.texture_a != 0 ? 1 : 0);
      program.set("u_has_b", r.texture_b != 0 ? 1 : 0);
      program.set("u_reflection_vp_a", r.view_projection_a);
      program.set("u_reflection_vp_b", r.view_projection_b);
      program.set("u_reflection_w_row_a", clip_w_row(r.view_projection_a));
      program.set("u_reflection_w_row_b", clip_w_row(r.view_projection_b));
      program.set("u_blend_w", r.w);
      glBindTextureUnit(kReflectionAUnit, r.texture_a);
      glBindTextureUnit(kReflectionBUnit, r.texture_b);
      glBindTextureUnit(kReflectionDepthAUnit, r.depth_a);
      glBindTextureUnit(kReflectionDepthBUnit, r.depth_b);
      const GLuint foam = settings_.effects.foam ? surface_effects_.foam(s.id) : 0;
      const GLuint caustics = settings_.effects.caustics ? surface_effects_.caustics(s.id) : 0;
      program.set("u_foam", foam != 0 ? 1 : 0);
      program.set("u_caustics", caustics != 0 ? 1 : 0);
      glBindTextureUnit(kFoamUnit, foam);
      glBindTextureUnit(kCausticsUnit, caustics);
    }
    GLuint query = 0;
    if (count_visible_px) {
      gl::Query counter;
      if (spare_queries_.empty()) {
        counter = gl::make_query(GL_SAMPLES_PASSED);
      } else {
        counter = std::move(spare_queries_.back());
        spare_queries_.pop_back();
      }
      query = counter.get();
      pending_visible_px_[frame.view].back().queries.emplace_back(s.id, std::move(counter));
      glBeginQuery(GL_SAMPLES_PASSED, query);
    }
    glVertexArrayElementBuffer(vao_.get(), drawn.indices.get());
    glDrawElements(GL_TRIANGLES, drawn.index_count, GL_UNSIGNED_INT, nullptr);
    if (count_triangles) triangles_ += static_cast<size_t>(drawn.index_count) / 3;
    if (query != 0) glEndQuery(GL_SAMPLES_PASSED);
  }
}

void WaterRenderer::draw_cutoff(const RenderView& view, const world::FrameState& frame) {
  if (frame.water->surfaces().empty()) return;
  cutoff_.use();
  cutoff_.set("u_view_proj", view.view_projection);
  glDepthMask(GL_FALSE);
  draw_grids(cutoff_, view, frame, {}, false, false);
  glDepthMask(GL_TRUE);
}

void WaterRenderer::draw(const RenderView& view, const SceneLighting& lighting,
                         const world::FrameState& frame, const WaterPassInputs& inputs,
                         std::span<const SurfaceReflection> reflections) {
  last_counted_ = nullptr;
  timed_ = false;
  if (frame.water->surfaces().empty()) return;
  const gl::ShaderProgram& p = shade_;
  p.use();
  p.set("u_view_proj", view.view_projection);
  p.set("u_view", inputs.view);
  p.set("u_inverse_view", glm::inverse(inputs.view));
  p.set("u_foam_amount", static_cast<int>(kFoamUnit));
  p.set("u_caustics_light", static_cast<int>(kCausticsUnit));
  p.set("u_caustics_still_shift_per_m", sim::still_shift_per_m(lighting.sun_direction));
  p.set("u_caustics_depth_m", static_cast<float>(settings_.caustics_depth_m));
  p.set("u_inverse_projection", inputs.inverse_projection);
  p.set("u_viewport_size", inputs.viewport_size);
  p.set("u_time_s", static_cast<float>(inputs.time_s));
  p.set("u_scene_color", static_cast<int>(kSceneColorUnit));
  p.set("u_scene_depth", static_cast<int>(kSceneDepthUnit));
  p.set("u_cutoff", static_cast<int>(kCutoffUnit));
  p.set("u_detail_slopes", static_cast<int>(kDetailUnit));
  p.set("u_reflection_a", static_cast<int>(kReflectionAUnit));
  p.set("u_reflection_b", static_cast<int>(kReflectionBUnit));
  p.set("u_reflection_depth_a", static_cast<int>(kReflectionDepthAUnit));
  p.set("u_reflection_depth_b", static_cast<int>(kReflectionDepthBUnit));
  p.set("u_march", lookup_ == ReflectionLookup::kMarch ? 1 : 0);
  p.set("u_march_steps", march_.steps);
  p.set("u_march_refine_steps", march_.refine_steps);
  p.set("u_march_thickness_m", march_.thickness_m);
  p.set("u_scene_min_m", scene_min_m_);
  p.set("u_scene_max_m", scene_max_m_);
  const WaterEffects& e = settings_.effects;
  p.set("u_reflection", e.reflection ? 1 : 0);
  p.set("u_refraction", e.refraction ? 1 : 0);
  p.set("u_fresnel", e.fresnel ? 1 : 0);
  p.set("u_fog", e.fog ? 1 : 0);
  p.set("u_specular", e.specular ? 1 : 0);
  p.set("u_detail_normals", e.detail_normals ? 1 : 0);
  p.set("u_shoreline", e.shoreline ? 1 : 0);
  p.set("u_fresnel_exponent", static_cast<float>(settings_.fresnel_exponent));
  p.set("u_distortion", static_cast<float>(settings_.distortion));
  p.set("u_tone_balance", e.tone_balance ? 1 : 0);
  p.set("u_tone_balance_strength", static_cast<float>(settings_.tone_balance_strength));
  p.set("u_heights_view_m", heights_view_m_);
  set_lighting_uniforms(p, view.eye_m, lighting);
  glBindTextureUnit(kSceneColorUnit, inputs.scene_color);
  glBindTextureUnit(kSceneDepthUnit, inputs.scene_depth);
  glBindTextureUnit(kCutoffUnit, inputs.cutoff);
  glBindTextureUnit(kDetailUnit, detail_slopes_.get());
  bind_flow(p);
  timed_ = probes_.gpu_time;
  if (timed_) {
    if (!time_query_) time_query_ = gl::make_query(GL_TIME_ELAPSED);
    glBeginQuery(GL_TIME_ELAPSED, time_query_.get());
  }
  // Depth writes on: the scene's depth was copied already, and where surfaces overlap on
  // screen the nearer one must win.
  const bool count_visible_px = frame.measure_visible_px || probes_.visible_pixels;
  if (count_visible_px) {
    std::deque<VisiblePxQueries>& pending = pending_visible_px_[frame.view];
    while (pending.size() >= kMaxPendingFrames) {
      recycle(pending.front());
      pending.pop_front();
    }
    pending.push_back({frame.frame_index, {}});
  }
  draw_grids(p, view, frame, reflections, count_visible_px, true);
  if (count_visible_px) last_counted_ = &pending_visible_px_[frame.view].back();
  if (timed_) glEndQuery(GL_TIME_ELAPSED);
  for (GLuint unit = kSceneColorUnit; unit <= kCausticsUnit; ++unit)
    glBindTextureUnit(unit, 0);
}

size_t WaterRenderer::gpu_bytes(int surface_id) const {
  size_t bytes = heights_.gpu_bytes(surface_id);
  // Its share of the index buffers of its size (every stride drawn so far).
  const auto surface = std::find_if(last_surfaces_.begin(), last_surfaces_.end(),
                                    [&](const auto& s) { return s.id == surface_id; });
  if (surface == last_surfaces_.end()) return bytes;
  const auto same_size = [&](const auto& s) {
    return s.width == surface->width && s.height == surface->height;
  };
  const auto sharing =
      static_cast<size_t>(std::count_if(last_surfaces_.begin(), last_surfaces_.end(), same_size));
  size_t index_bytes = 0;
  for (const auto& [key, grid] : grids_) {
    if (std::get<0>(key) == surface->width && std::get<1>(key) == surface->height)
      index_bytes += static_cast<size_t>(grid.index_count) * sizeof(uint32_t);
  }
  return bytes + index_bytes / sharing;
}

WaterPassMeasurement WaterRenderer::read_probes() const {
  WaterPassMeasurement out;
  if (timed_) {
    GLuint64 elapsed_ns = 0;
    glGetQueryObjectui64v(time_query_.get(), GL_QUERY_RESULT, &elapsed_ns);
    out.gpu_ms = static_cast<double>(elapsed_ns) * 1e-6;
  }
  if (probes_.visible_pixels && last_counted_) {
    for (const auto& [id, query] : last_counted_->queries) {
      GLuint64 samples = 0;
      glGetQueryObjectui64v(query.get(), GL_QUERY_RESULT, &samples);
      out.visible_px[id] = samples;
    }
  }
  return out;
}

void WaterRenderer::recycle(VisiblePxQueries& frame) {
  if (last_counted_ == &frame) last_counted_ = nullptr;
  for (auto& [id, query] : frame.queries)
    spare_queries_.push_back(std::move(query));
  frame.queries.clear();
}

std::optional<world::MeasuredVisiblePx> WaterRenderer::take_visible_px(world::ViewId view,
                                                                       uint64_t frame_index,
                                                                       bool wait) {
  const auto found = pending_visible_px_.find(view);
  if (found == pending_visible_px_.end()) return std::nullopt;
  std::deque<VisiblePxQueries>& pending = found->second;
  while (!pending.empty() && pending.front().frame_index < frame_index) {
    recycle(pending.front());
    pending.pop_front();
  }
  if (pending.empty() || pending.front().frame_index != frame_index) return std::nullopt;
  VisiblePxQueries& counted = pending.front();
  if (!wait) {
    // Results arrive in submission order: the last query's being ready means all are.
    GLint ready = 1;
    if (!counted.queries.empty()) {
      glGetQueryObjectiv(counted.queries.back().second.get(), GL_QUERY_RESULT_AVAILABLE, &ready);
    }
    if (!ready) return std::nullopt;
  }
  world::MeasuredVisiblePx out;
  out.frame_index = frame_index;
  for (const auto& [id, query] : counted.queries) {
    GLuint64 samples = 0;
    glGetQueryObjectui64v(query.get(), GL_QUERY_RESULT, &samples);
    out.px_by_surface[id] = static_cast<double>(samples);
  }
  recycle(counted);
  pending.pop_front();
  return out;
}

}  // namespace tarn::render
