#pragma once
// The wave model of sim::HeightField (2008 thesis eq. 3.6) stepped by compute shaders, so a
// renderer can displace water by the heights without a round trip through the CPU.
//
// It steps exactly what the CPU steps: the same 9-point Jacobi stencil, the same sub-steps
// (sim::substeps_for, damping^(1/n) each), pinned cells held at zero. Heights and
// velocities live in R32F textures, each a ping-pong pair; the pinned mask is an R32F
// "free" texture (1 free, 0 pinned). Needs a current OpenGL 4.5 context (compute shaders).

#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"
#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "sim/height_field.h"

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

  // Advances by dt_s in sim::substeps_for(params, dt_s) dispatches, with memory barriers
  // between them and after the last, so the textures are ready to sample or read back.
  void step(double dt_s);
  int last_substeps() const { return last_substeps_; }

  // A smooth bump (cosine profile) of amplitude_m at a world point (x, z); pinned cells stay
  // at zero. The same profile as sim::HeightField::add_drop, computed on the GPU.
  void add_drop(glm::vec2 point_m, float radius_m, float amplitude_m);

  // The current heights u (R32F, width x height, metres above the still level; texel (i, j)
  // is cell (i, j)). Its name alternates between two textures as steps ping-pong: ask again
  // after every step.
  GLuint height_texture() const { return u_[current_].get(); }

  // Read-backs, row-major like sim::HeightField::heights() (they wait for the GPU).
  std::vector<float> download_heights() const;
  std::vector<float> download_velocities() const;

 private:
  GpuWaveSim(const sim::HeightField& initial, gl::ShaderProgram step, gl::ShaderProgram drop);
  std::vector<float> download(GLuint texture) const;

  int width_;
  int height_;
  sim::SimParams params_;
  glm::vec2 origin_m_;
  gl::ShaderProgram step_program_;
  gl::ShaderProgram drop_program_;
  gl::Texture u_[2];
  gl::Texture v_[2];
  gl::Texture free_;
  int current_ = 0;  // which of each pair holds step t
  int last_substeps_ = 0;
};

}  // namespace tarn::render
