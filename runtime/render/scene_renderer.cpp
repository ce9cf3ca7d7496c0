#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>

#include "reflect/level_surfaces.h"
#include "world/water_lod.h"

namespace tarn::render {

Result<SceneRenderer> SceneRenderer::create(const Level& level, const world::PropAssets& assets,
                                            const std::filesystem::path& level_folder) {
  auto sky = SkyRenderer::create();
  if (!sky) return sky.error();
  auto terrain = TerrainRenderer::create(level.terrain);
  if (!terrain) return terrain.error();
  auto props = PropRenderer::create();
  if (!props) return props.error();
  props->sync(level, assets, level_folder);
  auto markers = MarkerRenderer::create();
  if (!markers) return markers.error();
  auto water = WaterRenderer::create(level);
  if (!water) return water.error();
  auto tone_mapper = ToneMapper::create();
  if (!tone_mapper) return tone_mapper.error();
  // Far water coarse by default, as the terrain's LOD is on by default.
  water->set_lod_px(world::kDefaultWaterLodPx);
  auto underwater = UnderwaterPass::create();
  if (!underwater) return underwater.error();
  return SceneRenderer(std::move(*sky), std::move(*terrain), std::move(*props), std::move(*markers),
                       std::move(*water), std::move(*tone_mapper), std::move(*underwater));
}

void SceneRenderer::draw_opaque(const RenderView& view, const TerrainDetail& terrain_detail) const {
  sky_.draw(view, lighting_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  // A mirrored view turns counter-clockwise triangles clockwise on screen.
  glFrontFace(view.mirrored ? GL_CW : GL_CCW);
  terrain_.draw(view, lighting_, terrain_detail);
  // Props right after the terrain, in every pass that draws it (the main view and the
  // reflection captures, whose oblique near plane cuts away what lies under their water).
  props_.draw(view.view_projection, view.eye_m, lighting_);
  marker_renderer_.draw(view, markers_);
  glFrontFace(GL_CCW);
  glDisable(GL_CULL_FACE);
}

void SceneRenderer::resize(int width, int height) {
  if (hdr_ && hdr_->width() == width && hdr_->height() == height) return;
  hdr_ = std::make_unique<gl::RenderTarget>(width, height, GL_RGBA16F);
  opaque_copy_ = std::make_unique<gl::RenderTarget>(width, height, GL_RGBA16F);
  cutoff_ = gl::make_texture(GL_TEXTURE_2D);
  glTextureStorage2D(cutoff_.get(), 1, GL_R8, width, height);
  glTextureParameteri(cutoff_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(cutoff_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(cutoff_.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(cutoff_.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  cutoff_framebuffer_ = gl::make_framebuffer();
  glNamedFramebufferTexture(cutoff_framebuffer_.get(), GL_COLOR_ATTACHMENT0, cutoff_.get(), 0);
  glNamedFramebufferTexture(cutoff_framebuffer_.get(), GL_DEPTH_ATTACHMENT, hdr_->depth_texture(),
                            0);
}

void SceneRenderer::capture_reflections(const world::FrameState& frame,
                                        ReflectionCaptures& captures, glm::ivec2 size_px) {
  for (const world::CaptureRequest& request : frame.captures) {
    const glm::ivec2 capture_px = reflect::capture_size_px(size_px, request.scale);
    const TerrainDetail detail =
        TerrainDetail::of(frame.camera, capture_px.y, terrain_error_px_ * kCaptureTerrainErrorBias);
    captures.capture(
        request.group, request.plane, frame.camera, capture_px, request.sequence,
        [this, &detail](const RenderView& view) { draw_opaque(view, detail); }, mirror_);
  }
}

std::vector<SurfaceReflection> SceneRenderer::surface_reflections(
    const world::FrameState& frame, const ReflectionCaptures& captures) const {
  std::vector<SurfaceReflection> out;
  const reflect::CapturePlan& plan = frame.plan;
  for (const world::WaterSimulation::Surface& s : frame.water->surfaces()) {
    SurfaceReflection r;
    const auto surface = std::find_if(plan.surfaces.begin(), plan.surfaces.end(),
                                      [&](const reflect::SurfacePlan& p) { return p.id == s.id; });
    if (surface != plan.surfaces.end() && surface->blend.b) {
      // The source group's captures (its own, or a near-level host's), each with the
      // view-projection it was taken with.
      const auto b = captures.find(surface->source, surface->blend.b->sequence);
      const auto a = surface->blend.a ? captures.find(surface->source, surface->blend.a->sequence)
                                      : std::optional<ReflectionCaptures::Capture>();
      if (b) {
        r.texture_b = b->texture;
        r.depth_b = b->depth_texture;
        r.view_projection_b = b->view_projection;
        r.w = static_cast<float>(surface->blend.w);
        if (a) {
          r.texture_a = a->texture;
          r.depth_a = a->depth_texture;
          r.view_projection_a = a->view_projection;
        }
      }
    }
    out.push_back(r);
  }
  return out;
}

std::vector<WetBandSurface> SceneRenderer::wet_band_surfaces(const world::FrameState& frame) {
  // The surfaces nearest the eye (by their grids' boxes), so the band the camera sees close up
  // moves with the water.
  if (!frame.water) return {};
  const world::WaterSimulation& water = *frame.water;
  const glm::vec3 eye = frame.camera.position_m;
  std::vector<std::pair<float, size_t>> by_distance;
  for (size_t k = 0; k < water.surfaces().size(); ++k) {
    const glm::vec4 box = water.surfaces()[k].outer_m;
    const glm::vec2 nearest =
        glm::clamp(glm::vec2(eye.x, eye.z), glm::vec2(box.x, box.y), glm::vec2(box.z, box.w));
    by_distance.emplace_back(glm::distance(nearest, glm::vec2(eye.x, eye.z)), k);
  }
  std::sort(by_distance.begin(), by_distance.end());
  std::vector<WetBandSurface> out;
  for (const auto& [distance_m, k] : by_distance) {
    if (out.size() == kMaxWetBandSurfaces) break;
    const world::WaterSimulation::Surface& s = water.surfaces()[k];
    out.push_back({water_.heights_texture(water, k), s.origin_m, s.cell_m,
                   glm::ivec2(s.width, s.height), s.level_m});
  }
  return out;
}

std::vector<uint8_t> SceneRenderer::read_water_mask() const {
  if (!hdr_) return {};
  const int w = hdr_->width(), h = hdr_->height();
  std::vector<uint8_t> bottom_up(static_cast<size_t>(w) * h);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(cutoff_.get(), 0, GL_RED, GL_UNSIGNED_BYTE,
                    static_cast<GLsizei>(bottom_up.size()), bottom_up.data());
  std::vector<uint8_t> mask(bottom_up.size());
  for (int y = 0; y < h; ++y) {
    std::copy_n(&bottom_up[static_cast<size_t>(h - 1 - y) * w], w,
                &mask[static_cast<size_t>(y) * w]);
  }
  return mask;
}

std::vector<float> SceneRenderer::read_linear_rgba() const {
  if (!hdr_) return {};
  std::vector<float> rgba(static_cast<size_t>(hdr_->width()) * hdr_->height() * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTextureImage(hdr_->color_texture(), 0, GL_RGBA, GL_FLOAT,
                    static_cast<GLsizei>(rgba.size() * sizeof(float)), rgba.data());
  return rgba;
}

Result<world::FrameReport> SceneRenderer::render(const world::FrameState& frame,
                                                 const gl::RenderTarget& target) {
  resize(target.width(), target.height());
  const glm::ivec2 size_px(target.width(), target.height());
  if (Status synced = water_.sync(frame); !synced) return synced.error();
  water_.update_surface_effects(lighting_, frame);
  props_.set_poses(frame.prop_poses);
  terrain_.sync(frame);
  terrain_.set_wet_band_surfaces(wet_band_surfaces(frame));

  ReflectionCaptures& captures = captures_[frame.view];
  world::FrameReport report;
  report.capture_gpu_ms = captures.take_finished_timings();
  double gpu_ms = 0.0;
  for (const auto& timing : report.capture_gpu_ms)
    gpu_ms += timing.second;
  if (gpu_ms > 0.0) last_capture_gpu_ms_ = gpu_ms;
  terrain_.take_triangles();
  capture_reflections(frame, captures, size_px);
  last_capture_terrain_triangles_ = terrain_.take_triangles();
  std::vector<int> planned_groups;
  for (const reflect::GroupPlan& g : frame.plan.groups)
    planned_groups.push_back(g.id);
  captures.retain(planned_groups);

  const RenderView main_view = RenderView::of(frame.camera);
  hdr_->bind();
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_opaque(main_view, TerrainDetail::of(frame.camera, size_px.y, terrain_error_px_));
  last_main_terrain_triangles_ = terrain_.take_triangles();

  // Refraction reads the opaque scene as it was before any water was drawn.
  glBlitNamedFramebuffer(hdr_->framebuffer(), opaque_copy_->framebuffer(), 0, 0, size_px.x,
                         size_px.y, 0, 0, size_px.x, size_px.y,
                         GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);

  glBindFramebuffer(GL_FRAMEBUFFER, cutoff_framebuffer_.get());
  glViewport(0, 0, size_px.x, size_px.y);
  const float no_water[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  glClearNamedFramebufferfv(cutoff_framebuffer_.get(), GL_COLOR, 0, no_water);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  water_.plan_lod(frame.camera, size_px.y);
  water_.draw_cutoff(main_view, frame);

  hdr_->bind();
  WaterPassInputs inputs;
  inputs.scene_color = opaque_copy_->color_texture();
  inputs.scene_depth = opaque_copy_->depth_texture();
  inputs.cutoff = cutoff_.get();
  inputs.view = frame.camera.view();
  inputs.inverse_projection = glm::inverse(frame.camera.projection());
  inputs.viewport_size = glm::vec2(size_px);
  inputs.time_s = frame.time_s;
  const std::vector<SurfaceReflection> reflections = surface_reflections(frame, captures);
  water_.take_triangles();
  water_.draw(main_view, lighting_, frame, inputs, reflections);
  last_water_triangles_ = water_.take_triangles();
  if (frame.measure_visible_px && frame.frame_index > 0) {
    report.visible_px =
        water_.take_visible_px(frame.view, frame.frame_index - 1, occlusion_readback_waits_);
  }
  if (frame.render.effects.underwater && frame.eye_surface) {
    const auto& surfaces = frame.water->surfaces();
    const auto holding = std::find_if(
        surfaces.begin(), surfaces.end(),
        [&](const world::WaterSimulation::Surface& s) { return s.id == *frame.eye_surface; });
    if (holding != surfaces.end()) {
      // The pass reads the scene with its water (colour and the water's depth) from the copy.
      glBlitNamedFramebuffer(hdr_->framebuffer(), opaque_copy_->framebuffer(), 0, 0, size_px.x,
                             size_px.y, 0, 0, size_px.x, size_px.y,
                             GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
      underwater_.draw(*opaque_copy_, *hdr_, inputs.inverse_projection, main_view.eye_m, lighting_,
                       holding->fog_color, holding->fog_density);
    }
  }
  glDisable(GL_DEPTH_TEST);
  tone_mapper_.draw(*hdr_, target, lighting_.exposure);
  return report;
}

Status render_view(world::World& world, world::ViewId view, const CameraState& camera,
                   double time_s, SceneRenderer& renderer, const gl::RenderTarget& target) {
  const world::FrameState frame =
      world.frame(view, camera, time_s, glm::ivec2(target.width(), target.height()));
  auto report = renderer.render(frame, target);
  if (!report) return report.error();
  world.report(view, *report);
  return Ok{};
}

}  // namespace tarn::render
