#pragma once
// The per-surface textures the water shader's caustics and excitement foam read, brought up
// to date once a frame from the simulated heights (docs/water-rendering.md):
// - foam (GPU, shaders/foam_update.comp): an R32F amount per cell, 0..1, grown where the water
//   is excited and decaying over simulated time, by sim/excitement_foam.h's rule; a
//   before/after pair so a flow map can advect it (the hook is foam_source_uv in the shader);
// - caustics (GPU, shaders/caustics.vert/.frag): the sunlight refracted through the heights
//   onto a flat bed at RenderSettings::caustics_depth_m, splatted additively into an R32F
//   light map of kCausticsTexelsPerCell² texels per cell (sim/caustics.h is its CPU
//   reference; 1 = still water's light).
// Surfaces out of the frame's view get no caustics splat; sleeping surfaces keep their foam.

#include <map>
#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"
#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "sim/excitement_foam.h"
#include "world/water_simulation.h"

namespace tarn::render {

class WaterSurfaceEffects {
 public:
  static constexpr int kCausticsTexelsPerCell = 2;

  static Result<WaterSurfaceEffects> create();

  // Brings the textures in line with the frame's surfaces (by id and layout version).
  void sync(const world::WaterSimulation& water);
  // One surface's foam update, with its heights texture this frame, by `rule`. Simulated
  // time that did not advance since the last update (a pause, a sleeping surface) changes
  // nothing; the first update after create or clear_foam only records the heights.
  void update_foam(const world::WaterSimulation::Surface& s, GLuint heights, double water_time_s,
                   const sim::FoamRule& rule);
  // Drops every surface's foam (the effect switched off: it starts afresh when back on).
  void clear_foam();
  // One surface's caustics splat. Changes the framebuffer binding, viewport and blending.
  void splat_caustics(const world::WaterSimulation::Surface& s, GLuint heights,
                      glm::vec3 towards_sun, float depth_m, GLuint vertex_array,
                      GLuint grid_indices, GLsizei index_count);

  // 0 for a surface with none yet.
  GLuint foam(int surface_id) const;
  GLuint caustics(int surface_id) const;
  // Read-backs (they wait for the GPU): the foam per cell, and the light map (width x height
  // texels, row-major), empty for a surface with none.
  std::vector<float> read_foam(int surface_id) const;
  std::vector<float> read_caustics(int surface_id) const;

 private:
  WaterSurfaceEffects(gl::ShaderProgram foam, gl::ShaderProgram caustics)
      : foam_program_(std::move(foam)), caustics_program_(std::move(caustics)) {}
  struct Entry {
    uint64_t layout_version = 0;
    int width = 0, height = 0;  // cells
    gl::Texture previous_heights;
    gl::Texture foam[2];
    int current = 0;            // which of foam[] holds the latest
    double foam_time_s = -1.0;  // simulated time of the last foam update (< 0: none yet)
    gl::Texture light;          // the caustics light map
    gl::Framebuffer light_target;
  };
  gl::ShaderProgram foam_program_;
  gl::ShaderProgram caustics_program_;
  std::map<int, Entry> entries_;  // by surface id
};

}  // namespace tarn::render
