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
  return SceneRenderer(std::move(*sky), std::move(*terrain), std::move(*water_sim),
                       std::move(*water));
}

void SceneRenderer::render(const FrameInput& frame, const gl::RenderTarget& target) {
  target.bind();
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
  glDisable(GL_CULL_FACE);  // water is seen from above and below
  water_.draw(frame.camera, lighting_, water_sim_);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace tarn::render
