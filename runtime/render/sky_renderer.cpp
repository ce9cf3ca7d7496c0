#include "render/sky_renderer.h"

#include "render/terrain_renderer.h"

namespace tarn::render {

Result<SkyRenderer> SkyRenderer::create() {
  auto program = gl::ShaderProgram::build("sky.vert", "sky.frag");
  if (!program) return program.error();
  return SkyRenderer(std::move(*program));
}

void SkyRenderer::draw(const RenderView& view, const SceneLighting& lighting) const {
  program_.use();
  program_.set("u_inverse_view_proj", view.sky_inverse_view_projection);
  set_lighting_uniforms(program_, view.eye_m, lighting);
  glDepthMask(GL_FALSE);
  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
}

}  // namespace tarn::render
