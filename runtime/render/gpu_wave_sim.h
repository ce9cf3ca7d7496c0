#pragma once
// The wave model of sim::HeightField (2008 thesis eq. 3.6) stepped by compute shaders, so a
// renderer can displace water by the heights without a round trip through the CPU.
//
// It steps exactly what the CPU steps: the same 9-point Jacobi stencil, the same sub-steps
// (sim::substeps_for, damping^(1/n) each), pinned cells held at zero. Heights and
// velocities live in R32F textures, each a ping-pong pair; the pinned mask is an R32F
// "free" texture (1 free, 0 pinned). Needs a current OpenGL 4.5 context (compute shaders).
//
// Props act on it through an interaction texture (the 2007 thesis's interaction image), RG32F
// with a texel per cell: r = 1 under an obstacle, g = the displacement in metres the props'
// footprints make this step. It is drawn on the GPU before each step (draw_obstacle,
// draw_footprint) from the props' boxes and the heights there, and the step reads it, so the
// heights never make a round trip through the CPU. Wake ripples, an analytic layer on the CPU
// too, are added on the GPU into the heights the water is drawn with (display_texture).

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"
#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "sim/disturbances.h"
#include "sim/height_field.h"
#include "sim/prop_motion.h"

namespace tarn::render {

class GpuWaveSim {
 public:
  // Uploads the field's size, params, pinned mask and current heights and velocities.
  // Fails when the field's model is not the wave model or the compute shaders do not build.
  static Result<GpuWaveSim> create(const sim::HeightField& initial);

  int width() const { return width_; }
  int height() const { return height_; }
  const sim::SimParams& params() const { return params_; }
  glm::vec2 origin_m() const { return origin_m_; }

  // The next step's interaction: the cells under an obstacle's box are held at zero, like
  // pinned ones (sim::pin_obstacle's cells); a footprint pushes the water as
  // sim::apply_footprint(field, push.footprint, push.dt_s) would, reading the heights with the
  // displacement of the footprints drawn before it. Draw the obstacles first. What is drawn
  // is used by the next step() only.
  void draw_obstacle(const sim::ObstacleBox& box);
  void draw_footprint(const sim::FootprintPush& push);

  // Advances by dt_s in sim::substeps_for(params, dt_s) dispatches, with memory barriers
  // between them and after the last, so the textures are ready to sample or read back. The
  // first adds the interaction's displacement; every one holds its obstacles' cells at zero.
  // When the field was made with a flow (HeightField::set_flow), one more dispatch then
  // carries u and v along it by dt_s, as the CPU's step does (wave_advect.comp); without one
  // there is no such dispatch and no flow texture.
  void step(double dt_s);
  int last_substeps() const { return last_substeps_; }

  // A smooth bump (cosine profile) of amplitude_m at a world point (x, z); pinned cells stay
  // at zero. The same profile as sim::HeightField::add_drop, computed on the GPU.
  void add_drop(glm::vec2 point_m, float radius_m, float amplitude_m);

  // The current heights u (R32F, width x height, metres above the still level; texel (i, j)
  // is cell (i, j)). Its name alternates between two textures as steps ping-pong: ask again
  // after every step.
  GLuint height_texture() const { return u_[current_].get(); }
  // The heights plus the wake ripples (their age at now_s), which the water is drawn with:
  // height_texture() itself when there are none, else a texture written here (valid until
  // the next call).
  GLuint display_texture(std::span<const sim::Ripple> ripples, double now_s);
  // Bytes of GPU memory its textures hold.
  size_t memory_bytes() const;

  // Read-backs, row-major like sim::HeightField::heights() (they wait for the GPU).
  std::vector<float> download_heights() const;
  std::vector<float> download_velocities() const;

 private:
  struct Programs {
    gl::ShaderProgram step, drop, obstacle, footprint, ripples, advect;
  };
  GpuWaveSim(const sim::HeightField& initial, Programs programs);
  std::vector<float> download(GLuint texture) const;
  void begin_interaction();
  void advect_along_flow(float dt_s);

  int width_;
  int height_;
  sim::SimParams params_;
  glm::vec2 origin_m_;
  Programs programs_;
  gl::Texture u_[2];
  gl::Texture v_[2];
  gl::Texture free_;
  gl::Texture interaction_;  // RG32F: r obstacle, g displacement (m)
  gl::Texture flow_;         // RG32F: m/s (x, z) per cell; none when the field has no flow
  // Drawn since the last step: obstacles (the step reads r) / footprints (it adds g).
  bool obstacles_drawn_ = false, footprints_drawn_ = false;
  bool interaction_dirty_ = false;  // holds something a step used: clear before drawing again
  gl::Texture display_;             // u plus ripples, made when first needed
  gl::Buffer ripple_buffer_;
  size_t ripple_capacity_ = 0;  // ripples the buffer holds room for
  int current_ = 0;             // which of each pair holds step t
  int last_substeps_ = 0;
};

}  // namespace tarn::render
