#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>

#include "reflect/level_surfaces.h"

namespace tarn::render {

Result<SceneRenderer> SceneRenderer::create(const Level& level, const SceneOptions& options) {
  auto sky = SkyRenderer::create();
  if (!sky) return sky.error();
  auto terrain = TerrainRenderer::create(level.terrain);
  if (!terrain) return terrain.error();
  auto markers = MarkerRenderer::create();
  if (!markers) return markers.error();
  auto water_sim = WaterSimulation::create(level, options.water);
  if (!water_sim) return water_sim.error();
  auto water = WaterRenderer::create(level, *water_sim);
  if (!water) return water.error();
  auto tone_mapper = ToneMapper::create();
  if (!tone_mapper) return tone_mapper.error();
  SceneRenderer renderer(std::move(*sky), std::move(*terrain), std::move(*markers),
                         std::move(*water_sim), std::move(*water), std::move(*tone_mapper));
  auto props = PropRenderer::create(level, options.level_folder);
  if (!props) return props.error();
  renderer.water_sim_.set_props(sim::PropMotion(level, props->shapes()));
  renderer.props_.emplace(std::move(*props));
  renderer.schedule_ = reflect::options_from(level.schedule);
  renderer.reflective_surfaces_ = reflect::reflective_surfaces(level);
  for (const reflect::ReflectiveSurface& s : renderer.reflective_surfaces_) {
    const WaterSurface* surface = level.water.find(s.id);
    renderer.reflection_scale_.push_back(surface ? surface->reflection.scale : 0.5);
  }
  return renderer;
}

void SceneRenderer::draw_opaque(const RenderView& view) const {
  sky_.draw(view, lighting_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  // A mirrored view turns counter-clockwise triangles clockwise on screen.
  glFrontFace(view.mirrored ? GL_CW : GL_CCW);
  terrain_.draw(view, lighting_);
  // Props right after the terrain, in every pass that draws it (the main view and the
  // reflection captures). A capture may pass its water plane (n, d) as the clip plane so
  // that nothing under the water shows in the mirror; the oblique near plane does it now.
  if (props_) props_->draw(view.view_projection, view.eye_m, lighting_, kNoClipPlane);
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

void SceneRenderer::capture_reflections(const FrameInput& frame, glm::ivec2 size_px) {
  double gpu_ms = 0.0;
  for (const auto& [group, ms] : captures_.take_finished_timings()) {
    scheduler_.report_capture_ms(group, ms);
    gpu_ms += ms;
  }
  if (gpu_ms > 0.0) last_capture_gpu_ms_ = gpu_ms;
  if (!water_.settings().effects.reflection) return;
  for (const int group : plan_.captured_groups) {
    const auto g = std::find_if(plan_.groups.begin(), plan_.groups.end(),
                                [&](const reflect::GroupPlan& p) { return p.id == group; });
    if (g == plan_.groups.end()) continue;
    // The group captures at the finest scale any of its surfaces asks for.
    double scale = 0.0;
    for (size_t k = 0; k < reflective_surfaces_.size(); ++k) {
      if (std::find(g->surface_ids.begin(), g->surface_ids.end(), reflective_surfaces_[k].id) !=
          g->surface_ids.end()) {
        scale = std::max(scale, reflection_scale_[k]);
      }
    }
    const glm::ivec2 capture_px(static_cast<int>(std::lround(size_px.x * scale)),
                                static_cast<int>(std::lround(size_px.y * scale)));
    captures_.capture(
        group, g->plane, frame.camera, capture_px, frame.time_s,
        [this](const RenderView& view) { draw_opaque(view); }, mirror_);
  }
}

std::vector<SurfaceReflection> SceneRenderer::surface_reflections() const {
  std::vector<SurfaceReflection> out;
  for (const WaterSimulation::Surface& s : water_sim_.surfaces()) {
    SurfaceReflection r;
    const auto plan = std::find_if(plan_.surfaces.begin(), plan_.surfaces.end(),
                                   [&](const reflect::SurfacePlan& p) { return p.id == s.id; });
    if (plan != plan_.surfaces.end() && plan->blend.b) {
      const auto b = captures_.find(plan->group, plan->blend.b->time_s);
      const auto a = plan->blend.a ? captures_.find(plan->group, plan->blend.a->time_s)
                                   : std::optional<ReflectionCaptures::Capture>();
      if (b) {
        r.texture_b = b->texture;
        r.view_projection_b = b->view_projection;
        r.w = static_cast<float>(plan->blend.w);
        if (a) {
          r.texture_a = a->texture;
          r.view_projection_a = a->view_projection;
        }
      }
    }
    out.push_back(r);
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

void SceneRenderer::render(const FrameInput& frame, const gl::RenderTarget& target) {
  resize(target.width(), target.height());
  const glm::ivec2 size_px(target.width(), target.height());

  plan_ = scheduler_.plan(frame.camera, reflective_surfaces_, schedule_, frame.time_s);
  capture_reflections(frame, size_px);
  std::vector<int> planned_groups;
  for (const reflect::GroupPlan& g : plan_.groups)
    planned_groups.push_back(g.id);
  captures_.retain(planned_groups);

  const RenderView main_view = RenderView::of(frame.camera);
  hdr_->bind();
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_opaque(main_view);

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
  water_.draw_cutoff(main_view, water_sim_);

  hdr_->bind();
  WaterPassInputs inputs;
  inputs.scene_color = opaque_copy_->color_texture();
  inputs.scene_depth = opaque_copy_->depth_texture();
  inputs.cutoff = cutoff_.get();
  inputs.view = frame.camera.view();
  inputs.inverse_projection = glm::inverse(frame.camera.projection());
  inputs.viewport_size = glm::vec2(size_px);
  inputs.time_s = frame.time_s;
  const std::vector<SurfaceReflection> reflections = surface_reflections();
  water_.draw(main_view, lighting_, water_sim_, inputs, reflections);
  glDisable(GL_DEPTH_TEST);
  tone_mapper_.draw(*hdr_, target, lighting_.exposure);
}

}  // namespace tarn::render
