#pragma once
// HDR to display: a screen-filling pass from the scene's RGBA16F colour to the output
// target, with a tunable exposure.

#include "gl/gl_objects.h"
#include "gl/render_target.h"
#include "gl/shader_program.h"

namespace tarn::render {

class ToneMapper {
 public:
  static Result<ToneMapper> create();
  // Draws hdr (same size as output) into output; exposure multiplies the light first.
  void draw(const gl::RenderTarget& hdr, const gl::RenderTarget& output, float exposure) const;

 private:
  explicit ToneMapper(gl::ShaderProgram program) : program_(std::move(program)) {}
  gl::ShaderProgram program_;
  gl::VertexArray vao_ = gl::make_vertex_array();  // attribute-less screen triangle
};

}  // namespace tarn::render
