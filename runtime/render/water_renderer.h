#pragma once
// Painted water as a grid mesh per surface over its simulation cells, displaced by the
// simulated heights (vertex texture fetch) and lit with normals from them, cut to the
// painted mask. The shading is a stand-in until the water renderer (reflection,
// refraction, fog) lands.

#include <vector>

#include "core/camera.h"
#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "level/level.h"
#include "level/water_bounds.h"
#include "render/scene_lighting.h"
#include "render/water_simulation.h"

namespace tarn::render {

class WaterPlaceholderRenderer {
 public:
  // One grid per surface of `water` (their cell layouts are fixed from here on).
  static Result<WaterPlaceholderRenderer> create(const Level& level, const WaterSimulation& water);
  // Blended over the opaque scene with depth test on and depth writes off. Takes the
  // simulation non-const because CPU surfaces upload changed heights as they are drawn.
  void draw(const CameraState& camera, const SceneLighting& lighting, WaterSimulation& water) const;

 private:
  struct Grid {
    glm::vec4 outer_m;  // x0, z0, x1, z1: where the grid's outer ring of vertices is drawn
    gl::Buffer indices;
    GLsizei index_count = 0;
  };
  explicit WaterPlaceholderRenderer(gl::ShaderProgram program) : program_(std::move(program)) {}
  gl::ShaderProgram program_;
  gl::Texture mask_;
  gl::VertexArray vao_;      // attribute-less: vertices come from gl_VertexID and the heights
  std::vector<Grid> grids_;  // one per WaterSimulation surface
  glm::vec2 terrain_size_m_{0.0f};
};

}  // namespace tarn::render
