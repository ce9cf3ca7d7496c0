#pragma once
// The terrain as a lit triangle mesh built from the level's heightmap.

#include <vector>

#include "core/camera.h"
#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "level/level.h"
#include "level/terrain_mesh.h"
#include "reflect/view_geometry.h"
#include "render/render_view.h"
#include "render/scene_lighting.h"

namespace tarn::render {

class TerrainRenderer {
 public:
  static Result<TerrainRenderer> create(const Terrain& terrain);
  // Draws the chunks whose bounds meet the view's frustum (the oblique near plane of a
  // reflection capture included, so what lies under the water is culled there too).
  void draw(const RenderView& view, const SceneLighting& lighting) const;

 private:
  TerrainRenderer(gl::ShaderProgram program, glm::vec2 height_range_m)
      : program_(std::move(program)), height_range_m_(height_range_m) {}
  gl::ShaderProgram program_;
  glm::vec2 height_range_m_;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  gl::Buffer indices_;
  std::vector<TerrainChunk> chunks_;
};

// Sets the uniforms of shaders/common/lighting.glsl on a program.
void set_lighting_uniforms(const gl::ShaderProgram& program, glm::vec3 eye_m,
                           const SceneLighting& lighting);

}  // namespace tarn::render
