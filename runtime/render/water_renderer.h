#pragma once
// Painted water as a grid mesh per surface over its simulation cells, displaced by the
// simulated heights (vertex texture fetch), cut to the painted mask, and shaded with
// reflection, refraction, Fresnel, depth fog and the sun's highlight (shaders/water.frag).
// It draws what it is handed: the scene copy, the cut-off mask and each surface's captures.

#include <map>
#include <span>
#include <vector>

#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "level/level.h"
#include "render/render_view.h"
#include "render/scene_lighting.h"
#include "render/water_heights.h"
#include "world/frame_state.h"

namespace tarn::render {

// The reflection one surface shows: its group's two latest captures and the blend weight.
struct SurfaceReflection {
  GLuint texture_a = 0, texture_b = 0;  // 0 = none (the sky stands in)
  glm::mat4 view_projection_a{1.0f}, view_projection_b{1.0f};
  float w = 0.0f;  // weight of b
};

// Everything the water pass reads besides the surfaces themselves.
struct WaterPassInputs {
  GLuint scene_color = 0;  // the opaque pass (HDR), copied before water is drawn
  GLuint scene_depth = 0;
  GLuint cutoff = 0;  // R8, 1 where water is nearest
  glm::mat4 view{1.0f};
  glm::mat4 inverse_projection{1.0f};
  glm::vec2 viewport_size{1.0f};
  double time_s = 0.0;
};

class WaterRenderer {
 public:
  // The shaders and textures for a level's terrain size.
  static Result<WaterRenderer> create(const Level& level);

  // Takes the frame's mask, surfaces (a grid per surface, one vertex per simulation cell,
  // rebuilt when a surface's layout changes) and effect settings; carries out its GPU water
  // work. Call once per frame before drawing it.
  Status sync(const world::FrameState& frame);
  // The cut-off mask: call with the scene's depth bound for testing (not writing) and an R8
  // target cleared to 0.
  void draw_cutoff(const RenderView& view, const world::FrameState& frame);
  // Draws every surface, opaque (refraction is composited in the shader), depth tested.
  // `reflections` holds one entry per surface of the frame's water, in its order. CPU
  // surfaces upload changed heights as they are drawn.
  void draw(const RenderView& view, const SceneLighting& lighting, const world::FrameState& frame,
            const WaterPassInputs& inputs, std::span<const SurfaceReflection> reflections);
  // The GPU-simulated heights of a surface (see WaterHeights::gpu_heights).
  std::vector<float> gpu_heights(int surface_id) const { return heights_.gpu_heights(surface_id); }
  // A debug view: each surface coloured by its simulated height instead of shaded, grey at
  // the still level, full red (above) or blue (below) at saturate_m; 0 turns it off.
  void set_heights_view(float saturate_m) { heights_view_m_ = saturate_m; }
  // The saturation the viewer's and the editor's H key use unless told otherwise.
  static constexpr float kDefaultHeightsViewM = 0.05f;
  float heights_view() const { return heights_view_m_; }

 private:
  // A surface's triangles over its cells (they depend only on its size in cells).
  struct Grid {
    uint64_t layout_version = 0;
    gl::Buffer indices;
    GLsizei index_count = 0;
  };
  WaterRenderer(gl::ShaderProgram shade, gl::ShaderProgram cutoff)
      : shade_(std::move(shade)), cutoff_(std::move(cutoff)) {}
  void set_grid_uniforms(const gl::ShaderProgram& program,
                         const world::WaterSimulation::Surface& s) const;
  void draw_grids(const gl::ShaderProgram& program, const RenderView& view,
                  const world::FrameState& frame, std::span<const SurfaceReflection> reflections);

  gl::ShaderProgram shade_;
  gl::ShaderProgram cutoff_;
  gl::Texture mask_;
  glm::ivec2 mask_size_{0};
  uint64_t mask_version_ = 0;  // the frame mask version mask_ holds
  gl::Texture detail_slopes_;
  gl::VertexArray vao_;        // attribute-less: vertices come from gl_VertexID and the heights
  std::map<int, Grid> grids_;  // by surface id
  WaterHeights heights_;
  glm::vec2 terrain_size_m_{0.0f};
  RenderSettings settings_;
  float heights_view_m_ = 0.0f;
};

}  // namespace tarn::render
