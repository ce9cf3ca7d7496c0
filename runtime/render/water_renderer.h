#pragma once
// Painted water as a grid mesh per surface over its simulation cells, displaced by the
// simulated heights (vertex texture fetch), cut to the painted mask, and shaded with
// reflection, refraction, Fresnel, depth fog and the sun's highlight (shaders/water.frag).
// It draws what it is handed: the scene copy, the cut-off mask and each surface's captures.

#include <span>
#include <vector>

#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "level/level.h"
#include "render/render_view.h"
#include "render/scene_lighting.h"
#include "render/water_simulation.h"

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
  // One grid per surface of `water` (their cell layouts are fixed from here on).
  static Result<WaterRenderer> create(const Level& level, const WaterSimulation& water);

  // The cut-off mask: call with the scene's depth bound for testing (not writing) and an R8
  // target cleared to 0. Non-const `water` as for draw().
  void draw_cutoff(const RenderView& view, WaterSimulation& water) const;
  // Draws every surface, opaque (refraction is composited in the shader), depth tested.
  // `reflections` holds one entry per surface of `water`, in its order. Takes the simulation
  // non-const because CPU surfaces upload changed heights as they are drawn.
  void draw(const RenderView& view, const SceneLighting& lighting, WaterSimulation& water,
            const WaterPassInputs& inputs, std::span<const SurfaceReflection> reflections) const;

  void set_settings(const RenderSettings& settings) { settings_ = settings; }
  const RenderSettings& settings() const { return settings_; }
  // A debug view: each surface coloured by its simulated height instead of shaded, grey at
  // the still level, full red (above) or blue (below) at saturate_m; 0 turns it off.
  void set_heights_view(float saturate_m) { heights_view_m_ = saturate_m; }
  // The saturation the viewer's and the editor's H key use unless told otherwise.
  static constexpr float kDefaultHeightsViewM = 0.05f;
  float heights_view() const { return heights_view_m_; }

 private:
  struct Grid {
    glm::vec4 outer_m;  // x0, z0, x1, z1: where the grid's outer ring of vertices is drawn
    float fog_density = 0.0f;
    gl::Buffer indices;
    GLsizei index_count = 0;
  };
  WaterRenderer(gl::ShaderProgram shade, gl::ShaderProgram cutoff)
      : shade_(std::move(shade)), cutoff_(std::move(cutoff)) {}
  void set_grid_uniforms(const gl::ShaderProgram& program, const WaterSimulation::Surface& s,
                         const Grid& grid) const;
  void draw_grids(const gl::ShaderProgram& program, const RenderView& view, WaterSimulation& water,
                  std::span<const SurfaceReflection> reflections) const;

  gl::ShaderProgram shade_;
  gl::ShaderProgram cutoff_;
  gl::Texture mask_;
  gl::Texture detail_slopes_;
  gl::VertexArray vao_;      // attribute-less: vertices come from gl_VertexID and the heights
  std::vector<Grid> grids_;  // one per WaterSimulation surface
  glm::vec2 terrain_size_m_{0.0f};
  RenderSettings settings_;
  float heights_view_m_ = 0.0f;
};

}  // namespace tarn::render
