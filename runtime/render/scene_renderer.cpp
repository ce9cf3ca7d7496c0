#include "render/scene_renderer.h"

namespace tarn::render {

Result<SceneRenderer> SceneRenderer::create(const Level& level, const SceneOptions& options) {
  auto sky = SkyRenderer::create();
  if (!sky) return sky.error();
  auto terrain = TerrainRenderer::create(level.terrain);
  if (!terrain) return terrain.error();
  auto water_sim = WaterSimulation::create(level, options.water);
  if (!water_sim) return water_sim.error();
  auto water = WaterPlaceholderRenderer::create(level, *water_sim);
  if (!water) return water.error();
  auto tone_mapper = ToneMapper::create();
  if (!tone_mapper) return tone_mapper.error();
  SceneRenderer renderer(std::move(*sky), std::move(*terrain), std::move(*water_sim),
                         std::move(*water), std::move(*tone_mapper));
  auto props = PropRenderer::create(level, options.level_folder);
  if (!props) return props.error();
  renderer.water_sim_.set_props(sim::PropMotion(level, props->shapes()));
  renderer.props_.emplace(std::move(*props));
  return renderer;
}

void SceneRenderer::render(const FrameInput& frame, const gl::RenderTarget& target) {
  if (!hdr_ || hdr_->width() != target.width() || hdr_->height() != target.height()) {
    hdr_ = std::make_unique<gl::RenderTarget>(target.width(), target.height(), GL_RGBA16F);
  }
  hdr_->bind();
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  sky_.draw(frame.camera, lighting_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  terrain_.draw(frame.camera, lighting_);
  // Props right after the terrain, in every pass that draws it (a reflection capture passes
  // its water plane (n, d) as the clip plane so nothing under the water shows in the mirror).
  if (props_) props_->draw(frame.camera.view_projection(), frame.camera.position_m, lighting_);
  glDisable(GL_CULL_FACE);  // water is seen from above and below
  water_.draw(frame.camera, lighting_, water_sim_);
  glDisable(GL_DEPTH_TEST);
  tone_mapper_.draw(*hdr_, target, lighting_.exposure);
}

}  // namespace tarn::render
