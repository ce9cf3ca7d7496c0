#include "render/underwater_pass.h"

#include "render/terrain_renderer.h"

namespace tarn::render {

Result<UnderwaterPass> UnderwaterPass::create() {
  auto program = gl::ShaderProgram::build("sky.vert", "underwater_fog.frag");
  if (!program) return program.error();
  return UnderwaterPass(std::move(*program));
}

void UnderwaterPass::draw(const gl::RenderTarget& scene, const gl::RenderTarget& output,
                          const glm::mat4& inverse_projection, glm::vec3 eye_m,
                          const SceneLighting& lighting, glm::vec3 fog_color,
                          float fog_density_per_m) const {
  output.bind();
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  program_.use();
  program_.set("u_color", 0);
  program_.set("u_depth", 1);
  program_.set("u_inverse_projection", inverse_projection);
  program_.set("u_fog_color", fog_color);
  program_.set("u_fog_density", fog_density_per_m);
  set_lighting_uniforms(program_, eye_m, lighting);
  glBindTextureUnit(0, scene.color_texture());
  glBindTextureUnit(1, scene.depth_texture());
  glBindVertexArray(vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindTextureUnit(0, 0);
  glBindTextureUnit(1, 0);
  glDepthMask(GL_TRUE);
}

}  // namespace tarn::render
