#pragma once
// Painted water as flat planes at each surface's level, cut to the painted mask. A stand-in
// until the water renderer (reflection, refraction, fog) lands.

#include <vector>

#include "core/camera.h"
#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "level/level.h"
#include "render/scene_lighting.h"

namespace tarn::render {

// Bounds of one surface's painted samples, in sample indices (inclusive).
struct MaskBounds {
  int id = 0;
  int min_i = 0, min_j = 0, max_i = -1, max_j = -1;
  bool empty() const { return max_i < min_i; }
};

// One entry per surface in `water.surfaces` order; empty for surfaces with nothing painted.
std::vector<MaskBounds> painted_bounds(const Water& water);

class WaterPlaceholderRenderer {
 public:
  static Result<WaterPlaceholderRenderer> create(const Level& level);
  // Blended over the opaque scene with depth test on and depth writes off.
  void draw(const CameraState& camera, const SceneLighting& lighting) const;

 private:
  struct Plane {
    int surface_id;
    float level_m;
    glm::vec3 fog_color;
    GLint first_vertex;
  };
  explicit WaterPlaceholderRenderer(gl::ShaderProgram program) : program_(std::move(program)) {}
  gl::ShaderProgram program_;
  gl::Texture mask_;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  std::vector<Plane> planes_;
  glm::vec2 terrain_size_m_{0.0f};
};

}  // namespace tarn::render
