#include "render/gpu_wave_sim.h"

#include <algorithm>
#include <cmath>

namespace tarn::render {

namespace {

// wave_step.comp's local size, and the cells each invocation walks down its column.
constexpr int kStepGroupX = 32, kStepGroupY = 2, kStepRows = 8;
constexpr int kDropGroup = 8;  // wave_drop.comp's local size

gl::Texture make_r32f(int width, int height, const float* texels) {
  gl::Texture texture = gl::make_texture(GL_TEXTURE_2D);
  glTextureStorage2D(texture.get(), 1, GL_R32F, width, height);
  glTextureParameteri(texture.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(texture.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(texture.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(texture.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(texture.get(), 0, 0, 0, width, height, GL_RED, GL_FLOAT, texels);
  return texture;
}

GLuint groups(int cells, int group) {
  return static_cast<GLuint>((cells + group - 1) / group);
}

// What later passes may do with the textures a dispatch wrote: load them as images in the
// next dispatch, sample them in a vertex shader, read them back.
constexpr GLbitfield kAfterWrite = GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                                   GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT;

}  // namespace

GpuWaveSim::GpuWaveSim(const sim::HeightField& initial, gl::ShaderProgram step,
                       gl::ShaderProgram drop)
    : width_(initial.width()),
      height_(initial.height()),
      params_(initial.params()),
      origin_m_(initial.origin_m()),
      step_program_(std::move(step)),
      drop_program_(std::move(drop)) {
  const auto heights = initial.heights();
  const auto velocities = initial.velocities();
  const auto pinned = initial.pinned();
  std::vector<float> free(pinned.size());
  std::transform(pinned.begin(), pinned.end(), free.begin(),
                 [](uint8_t p) { return p ? 0.0f : 1.0f; });
  const std::vector<float> zeros(heights.size(), 0.0f);
  u_[0] = make_r32f(width_, height_, heights.data());
  u_[1] = make_r32f(width_, height_, zeros.data());
  v_[0] = make_r32f(width_, height_, velocities.data());
  v_[1] = make_r32f(width_, height_, zeros.data());
  free_ = make_r32f(width_, height_, free.data());
}

Result<GpuWaveSim> GpuWaveSim::create(const sim::HeightField& initial) {
  if (initial.params().model != sim::Model::kWave) {
    return Error{"", "sim.model",
                 std::string("the GPU steps only the wave model, not ") +
                     sim::to_string(initial.params().model)};
  }
  auto step = gl::ShaderProgram::build_compute("wave_step.comp");
  if (!step) return step.error();
  auto drop = gl::ShaderProgram::build_compute("wave_drop.comp");
  if (!drop) return drop.error();
  return GpuWaveSim(initial, std::move(*step), std::move(*drop));
}

void GpuWaveSim::step(double dt_s) {
  // The same float arithmetic as sim::HeightField::step and substep, so the uniforms match
  // the CPU's constants bit for bit.
  last_substeps_ = sim::substeps_for(params_, dt_s);
  const auto dt = static_cast<float>(dt_s / last_substeps_);
  const float h = params_.cell_m;
  const float c = params_.wave_speed;
  const float damping = std::pow(params_.damping, 1.0f / static_cast<float>(last_substeps_));
  const float k = c * c * dt / (h * h);

  step_program_.use();
  step_program_.set("u_size", glm::ivec2(width_, height_));
  step_program_.set("u_damping", damping);
  step_program_.set("u_k", k);
  step_program_.set("u_dt", dt);
  glBindImageTexture(2, free_.get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  for (int s = 0; s < last_substeps_; ++s) {
    const int next = 1 - current_;
    glBindImageTexture(0, u_[current_].get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
    glBindImageTexture(1, v_[current_].get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
    glBindImageTexture(3, u_[next].get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    glBindImageTexture(4, v_[next].get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    glDispatchCompute(groups(width_, kStepGroupX), groups(height_, kStepGroupY * kStepRows), 1);
    glMemoryBarrier(kAfterWrite);
    current_ = next;
  }
}

void GpuWaveSim::add_drop(glm::vec2 point_m, float radius_m, float amplitude_m) {
  // The same cells and grid coordinates as sim::HeightField::add_drop.
  const sim::DropCells cells =
      sim::drop_cells(origin_m_, params_.cell_m, width_, height_, point_m, radius_m);
  if (cells.empty()) return;  // entirely off the grid

  drop_program_.use();
  drop_program_.set("u_first_cell", glm::ivec2(cells.i0, cells.j0));
  drop_program_.set("u_last_cell", glm::ivec2(cells.i1, cells.j1));
  drop_program_.set("u_centre_cells", cells.centre_cells);
  drop_program_.set("u_radius_cells", cells.radius_cells);
  drop_program_.set("u_amplitude_m", amplitude_m);
  glBindImageTexture(0, u_[current_].get(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32F);
  glBindImageTexture(2, free_.get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  glDispatchCompute(groups(cells.i1 - cells.i0 + 1, kDropGroup),
                    groups(cells.j1 - cells.j0 + 1, kDropGroup), 1);
  glMemoryBarrier(kAfterWrite);
}

std::vector<float> GpuWaveSim::download(GLuint texture) const {
  std::vector<float> texels(static_cast<size_t>(width_) * height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTextureImage(texture, 0, GL_RED, GL_FLOAT,
                    static_cast<GLsizei>(texels.size() * sizeof(float)), texels.data());
  return texels;
}

std::vector<float> GpuWaveSim::download_heights() const {
  return download(u_[current_].get());
}

std::vector<float> GpuWaveSim::download_velocities() const {
  return download(v_[current_].get());
}

}  // namespace tarn::render
