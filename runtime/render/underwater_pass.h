#pragma once
// The underwater pass (shaders/underwater_fog.frag): when the eye is in a surface's water,
// every pixel of the HDR scene, its water included, is fogged with that surface's fog over
// the distance its view ray travels before it meets what was drawn there.

#include <glm/glm.hpp>

#include "gl/gl_objects.h"
#include "gl/render_target.h"
#include "gl/shader_program.h"
#include "render/scene_lighting.h"

namespace tarn::render {

class UnderwaterPass {
 public:
  static Result<UnderwaterPass> create();
  // Draws `scene` (colour and depth, same size as output) fogged into output's colour; depth
  // test and writes off. inverse_projection turns the scene's depth into view-space points.
  void draw(const gl::RenderTarget& scene, const gl::RenderTarget& output,
            const glm::mat4& inverse_projection, glm::vec3 eye_m, const SceneLighting& lighting,
            glm::vec3 fog_color, float fog_density_per_m) const;

 private:
  explicit UnderwaterPass(gl::ShaderProgram program) : program_(std::move(program)) {}
  gl::ShaderProgram program_;
  gl::VertexArray vao_ = gl::make_vertex_array();  // attribute-less screen triangle
};

}  // namespace tarn::render
