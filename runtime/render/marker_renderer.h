#pragma once
// Debug markers: small unlit cubes of one bright colour, drawn in every opaque pass (main view
// and reflection captures alike). Tests place them to check where things land on screen —
// a marker's reflection must appear where mirroring predicts — and they help when tuning.

#include <vector>

#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "render/render_view.h"

namespace tarn::render {

struct Marker {
  glm::vec3 center_m{0.0f};
  float half_size_m = 0.5f;
  glm::vec3 color{1.0f, 0.0f, 1.0f};  // linear HDR, emitted as is (no lighting, no haze)
};

class MarkerRenderer {
 public:
  static Result<MarkerRenderer> create();
  void draw(const RenderView& view, const std::vector<Marker>& markers) const;

 private:
  explicit MarkerRenderer(gl::ShaderProgram program) : program_(std::move(program)) {}
  gl::ShaderProgram program_;
  gl::VertexArray vao_ = gl::make_vertex_array();  // the cube's corners come from gl_VertexID
};

}  // namespace tarn::render
