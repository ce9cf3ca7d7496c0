#include "render/tone_mapper.h"

namespace tarn::render {

Result<ToneMapper> ToneMapper::create() {
  // sky.vert is the screen-filling triangle every full-screen pass uses.
  auto program = gl::ShaderProgram::build("sky.vert", "tone_map.frag");
  if (!program) return program.error();
  return ToneMapper(std::move(*program));
}

void ToneMapper::draw(const gl::RenderTarget& hdr, const gl::RenderTarget& output,
                      float exposure) const {
  output.bind();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  program_.use();
  program_.set("u_hdr", 0);
  program_.set("u_exposure", exposure);
  glBindTextureUnit(0, hdr.color_texture());
  glBindVertexArray(vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace tarn::render
