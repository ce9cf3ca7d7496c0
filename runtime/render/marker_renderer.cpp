#include "render/marker_renderer.h"

namespace tarn::render {

Result<MarkerRenderer> MarkerRenderer::create() {
  auto program = gl::ShaderProgram::build("marker.vert", "marker.frag");
  if (!program) return program.error();
  return MarkerRenderer(std::move(*program));
}

void MarkerRenderer::draw(const RenderView& view, const std::vector<Marker>& markers) const {
  if (markers.empty()) return;
  program_.use();
  program_.set("u_view_proj", view.view_projection);
  glBindVertexArray(vao_.get());
  // Unculled: the cube is tiny and its winding would flip in mirrored views anyway.
  const GLboolean cull = glIsEnabled(GL_CULL_FACE);
  glDisable(GL_CULL_FACE);
  for (const Marker& m : markers) {
    program_.set("u_center_m", m.center_m);
    program_.set("u_half_size_m", m.half_size_m);
    program_.set("u_color", m.color);
    glDrawArrays(GL_TRIANGLES, 0, 36);
  }
  if (cull) glEnable(GL_CULL_FACE);
}

}  // namespace tarn::render
