#pragma once
// The sky behind everything: a screen-filling triangle shaded by view direction.

#include "core/camera.h"
#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "render/render_view.h"
#include "render/scene_lighting.h"

namespace tarn::render {

class SkyRenderer {
 public:
  static Result<SkyRenderer> create();
  // Draws with depth writes off; call first, before opaque geometry.
  void draw(const RenderView& view, const SceneLighting& lighting) const;

 private:
  explicit SkyRenderer(gl::ShaderProgram program) : program_(std::move(program)) {}
  gl::ShaderProgram program_;
  gl::VertexArray vao_ = gl::make_vertex_array();  // attribute-less draw still needs one bound
};

}  // namespace tarn::render
