#include "render/gpu_wave_sim.h"

#include <algorithm>
#include <cmath>

namespace tarn::render {

namespace {

// wave_step.comp's local size, and the cells each invocation walks down its column.
constexpr int kStepGroupX = 32, kStepGroupY = 2, kStepRows = 8;
constexpr int kDropGroup = 8;  // wave_drop.comp's and wave_advect.comp's local size

gl::Texture make_texture(GLenum format, int width, int height) {
  gl::Texture texture = gl::make_texture(GL_TEXTURE_2D);
  glTextureStorage2D(texture.get(), 1, format, width, height);
  glTextureParameteri(texture.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(texture.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(texture.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(texture.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}

gl::Texture make_r32f(int width, int height, const float* texels) {
  gl::Texture texture = make_texture(GL_R32F, width, height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(texture.get(), 0, 0, 0, width, height, GL_RED, GL_FLOAT, texels);
  return texture;
}

// Image units the shaders bind (wave_*.comp).
constexpr GLuint kInteractionUnit = 5, kDisplayUnit = 6, kFlowUnit = 7;

// The yaw's cosine and sine, as the CPU's footprint and obstacle tests take them.
glm::vec2 cos_sin(float yaw_rad) {
  return {std::cos(yaw_rad), std::sin(yaw_rad)};
}

GLuint groups(int cells, int group) {
  return static_cast<GLuint>((cells + group - 1) / group);
}

// What later passes may do with the textures a dispatch wrote: load them as images in the
// next dispatch, sample them in a vertex shader, read them back.
constexpr GLbitfield kAfterWrite = GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                                   GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT;

}  // namespace

GpuWaveSim::GpuWaveSim(const sim::HeightField& initial, Programs programs)
    : width_(initial.width()),
      height_(initial.height()),
      params_(initial.params()),
      origin_m_(initial.origin_m()),
      programs_(std::move(programs)) {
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
  interaction_ = make_texture(GL_RG32F, width_, height_);
  glClearTexImage(interaction_.get(), 0, GL_RG, GL_FLOAT, nullptr);
  if (!initial.flow().empty()) {
    flow_ = make_texture(GL_RG32F, width_, height_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(flow_.get(), 0, 0, 0, width_, height_, GL_RG, GL_FLOAT,
                        initial.flow().data());
  }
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
  auto obstacle = gl::ShaderProgram::build_compute("wave_obstacle.comp");
  if (!obstacle) return obstacle.error();
  auto footprint = gl::ShaderProgram::build_compute("wave_footprint.comp");
  if (!footprint) return footprint.error();
  auto ripples = gl::ShaderProgram::build_compute("wave_ripples.comp");
  if (!ripples) return ripples.error();
  auto advect = gl::ShaderProgram::build_compute("wave_advect.comp");
  if (!advect) return advect.error();
  Programs programs{std::move(*step),      std::move(*drop),    std::move(*obstacle),
                    std::move(*footprint), std::move(*ripples), std::move(*advect)};
  return GpuWaveSim(initial, std::move(programs));
}

void GpuWaveSim::begin_interaction() {
  if (!interaction_dirty_) return;
  glClearTexImage(interaction_.get(), 0, GL_RG, GL_FLOAT, nullptr);
  glMemoryBarrier(kAfterWrite);
  interaction_dirty_ = false;
}

void GpuWaveSim::draw_obstacle(const sim::ObstacleBox& box) {
  begin_interaction();
  const gl::ShaderProgram& p = programs_.obstacle;
  p.use();
  p.set("u_size", glm::ivec2(width_, height_));
  p.set("u_origin_m", origin_m_);
  p.set("u_cell_m", params_.cell_m);
  p.set("u_centre_m", box.centre_m);
  p.set("u_half_size_m", box.half_size_m);
  p.set("u_cos_sin_yaw", cos_sin(box.yaw_rad));
  glBindImageTexture(kInteractionUnit, interaction_.get(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
  glDispatchCompute(groups(width_, kDropGroup), groups(height_, kDropGroup), 1);
  glMemoryBarrier(kAfterWrite);
  obstacles_drawn_ = true;
}

void GpuWaveSim::draw_footprint(const sim::FootprintPush& push) {
  const sim::Footprint& fp = push.footprint;
  const sim::FootprintCells cells =
      sim::footprint_cells(origin_m_, params_.cell_m, width_, height_, fp);
  if (cells.empty()) return;
  begin_interaction();
  // The same per-footprint values as sim::apply_footprint computes.
  const glm::vec2 velocity_xz(fp.velocity_m_s.x, fp.velocity_m_s.z);
  const float speed = glm::length(velocity_xz);
  const glm::vec2 ahead = speed > 1e-4f ? velocity_xz / speed : glm::vec2(0.0f);
  const float sweep = (speed + std::max(-fp.velocity_m_s.y, 0.0f)) * push.dt_s;
  const gl::ShaderProgram& p = programs_.footprint;
  p.use();
  p.set("u_first_cell", glm::ivec2(cells.i0, cells.j0));
  p.set("u_last_cell", glm::ivec2(cells.i1, cells.j1));
  p.set("u_origin_m", origin_m_);
  p.set("u_cell_m", params_.cell_m);
  p.set("u_centre_m", fp.centre_m);
  p.set("u_half_size_m", fp.half_size_m);
  p.set("u_cos_sin_yaw", cos_sin(fp.yaw_rad));
  p.set("u_bottom_m", fp.bottom_m);
  p.set("u_top_m", fp.top_m);
  p.set("u_speed_m_s", speed);
  p.set("u_ahead", ahead);
  p.set("u_sweep_m", sweep);
  glBindImageTexture(0, u_[current_].get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  glBindImageTexture(2, free_.get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  glBindImageTexture(kInteractionUnit, interaction_.get(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
  glDispatchCompute(1, 1, 1);  // one work group: it sums the volume the footprint removes
  glMemoryBarrier(kAfterWrite);
  footprints_drawn_ = true;
}

void GpuWaveSim::step(double dt_s) {
  // The same float arithmetic as sim::HeightField::step and substep, so the uniforms match
  // the CPU's constants bit for bit.
  // A step without obstacles or footprints must not see an earlier step's (nor must the
  // ripples drawn after it).
  if (!obstacles_drawn_ && !footprints_drawn_) begin_interaction();
  last_substeps_ = sim::substeps_for(params_, dt_s);
  const auto dt = static_cast<float>(dt_s / last_substeps_);
  const float h = params_.cell_m;
  const float c = params_.wave_speed;
  const float damping = std::pow(params_.damping, 1.0f / static_cast<float>(last_substeps_));
  const float k = c * c * dt / (h * h);

  const gl::ShaderProgram& p = programs_.step;
  p.use();
  p.set("u_size", glm::ivec2(width_, height_));
  p.set("u_damping", damping);
  p.set("u_k", k);
  p.set("u_dt", dt);
  p.set("u_read_obstacles", obstacles_drawn_ ? 1 : 0);
  glBindImageTexture(2, free_.get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  glBindImageTexture(kInteractionUnit, interaction_.get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RG32F);
  for (int s = 0; s < last_substeps_; ++s) {
    const int next = 1 - current_;
    p.set("u_add_displacement", s == 0 && footprints_drawn_ ? 1 : 0);
    glBindImageTexture(0, u_[current_].get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
    glBindImageTexture(1, v_[current_].get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
    glBindImageTexture(3, u_[next].get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    glBindImageTexture(4, v_[next].get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    glDispatchCompute(groups(width_, kStepGroupX), groups(height_, kStepGroupY * kStepRows), 1);
    glMemoryBarrier(kAfterWrite);
    current_ = next;
  }
  if (flow_) advect_along_flow(static_cast<float>(dt_s));
  interaction_dirty_ = interaction_dirty_ || obstacles_drawn_ || footprints_drawn_;
  obstacles_drawn_ = footprints_drawn_ = false;
}

void GpuWaveSim::advect_along_flow(float dt_s) {
  const gl::ShaderProgram& p = programs_.advect;
  p.use();
  p.set("u_size", glm::ivec2(width_, height_));
  p.set("u_cells_per_m_s", dt_s / params_.cell_m);  // as the CPU computes it, in float
  p.set("u_read_obstacles", obstacles_drawn_ ? 1 : 0);
  const int next = 1 - current_;
  glBindImageTexture(0, u_[current_].get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  glBindImageTexture(1, v_[current_].get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  glBindImageTexture(2, free_.get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  glBindImageTexture(3, u_[next].get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  glBindImageTexture(4, v_[next].get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  glBindImageTexture(kInteractionUnit, interaction_.get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RG32F);
  glBindImageTexture(kFlowUnit, flow_.get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RG32F);
  glDispatchCompute(groups(width_, kDropGroup), groups(height_, kDropGroup), 1);
  glMemoryBarrier(kAfterWrite);
  current_ = next;
}

void GpuWaveSim::add_drop(glm::vec2 point_m, float radius_m, float amplitude_m) {
  // The same cells and grid coordinates as sim::HeightField::add_drop.
  const sim::DropCells cells =
      sim::drop_cells(origin_m_, params_.cell_m, width_, height_, point_m, radius_m);
  if (cells.empty()) return;  // entirely off the grid

  const gl::ShaderProgram& p = programs_.drop;
  p.use();
  p.set("u_first_cell", glm::ivec2(cells.i0, cells.j0));
  p.set("u_last_cell", glm::ivec2(cells.i1, cells.j1));
  p.set("u_centre_cells", cells.centre_cells);
  p.set("u_radius_cells", cells.radius_cells);
  p.set("u_amplitude_m", amplitude_m);
  glBindImageTexture(0, u_[current_].get(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32F);
  glBindImageTexture(2, free_.get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  glDispatchCompute(groups(cells.i1 - cells.i0 + 1, kDropGroup),
                    groups(cells.j1 - cells.j0 + 1, kDropGroup), 1);
  glMemoryBarrier(kAfterWrite);
}

GLuint GpuWaveSim::display_texture(std::span<const sim::Ripple> ripples, double now_s) {
  if (ripples.empty()) return height_texture();
  if (!display_) display_ = make_texture(GL_R32F, width_, height_);
  // Two vec4 per ripple (wave_ripples.comp); the age as the CPU computes it, in float.
  std::vector<glm::vec4> packed;
  packed.reserve(2 * ripples.size());
  for (const sim::Ripple& r : ripples) {
    packed.emplace_back(r.centre_m, static_cast<float>(now_s - r.born_s), r.amplitude_m);
    packed.emplace_back(r.speed_m_s, r.decay_s, r.width_m, 0.0f);
  }
  const auto bytes = static_cast<GLsizeiptr>(packed.size() * sizeof(glm::vec4));
  if (ripples.size() > ripple_capacity_) {
    ripple_capacity_ = std::max(ripples.size(), 2 * ripple_capacity_);
    ripple_buffer_ = gl::make_buffer();
    glNamedBufferStorage(ripple_buffer_.get(),
                         static_cast<GLsizeiptr>(2 * ripple_capacity_ * sizeof(glm::vec4)), nullptr,
                         GL_DYNAMIC_STORAGE_BIT);
  }
  glNamedBufferSubData(ripple_buffer_.get(), 0, bytes, packed.data());
  const gl::ShaderProgram& p = programs_.ripples;
  p.use();
  p.set("u_size", glm::ivec2(width_, height_));
  p.set("u_origin_m", origin_m_);
  p.set("u_cell_m", params_.cell_m);
  p.set("u_ripple_count", static_cast<int>(ripples.size()));
  glBindImageTexture(0, u_[current_].get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  glBindImageTexture(2, free_.get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
  glBindImageTexture(kInteractionUnit, interaction_.get(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RG32F);
  glBindImageTexture(kDisplayUnit, display_.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  glBindBufferRange(GL_SHADER_STORAGE_BUFFER, 0, ripple_buffer_.get(), 0, bytes);
  glDispatchCompute(groups(width_, kDropGroup), groups(height_, kDropGroup), 1);
  glMemoryBarrier(kAfterWrite);
  return display_.get();
}

size_t GpuWaveSim::memory_bytes() const {
  const size_t cells = static_cast<size_t>(width_) * height_;
  // Five R32F (u and v pairs, free), the RG32F interaction and flow textures, the display one.
  size_t bytes = cells * sizeof(float) * (5 + 2 + (flow_ ? 2 : 0) + (display_ ? 1 : 0));
  bytes += 2 * ripple_capacity_ * sizeof(glm::vec4);
  return bytes;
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
