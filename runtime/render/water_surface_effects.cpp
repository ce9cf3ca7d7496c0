#include "render/water_surface_effects.h"

#include <algorithm>

#include "sim/caustics.h"

namespace tarn::render {

namespace {
// foam_update.comp's work group.
constexpr int kFoamGroup = 8;

// The longest simulated time one foam update takes: a surface waking after a long sleep (or a
// paused editor resuming) must not decay or grow foam as if it had been stepped all along.
constexpr double kMaxFoamStepS = 1.0;

gl::Texture r32f_texture(int width, int height, GLint filter) {
  gl::Texture t = gl::make_texture(GL_TEXTURE_2D);
  glTextureStorage2D(t.get(), 1, GL_R32F, width, height);
  glTextureParameteri(t.get(), GL_TEXTURE_MIN_FILTER, filter);
  glTextureParameteri(t.get(), GL_TEXTURE_MAG_FILTER, filter);
  glTextureParameteri(t.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(t.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  const float zero = 0.0f;
  glClearTexImage(t.get(), 0, GL_RED, GL_FLOAT, &zero);
  return t;
}

std::vector<float> read_r32f(GLuint texture, int width, int height) {
  std::vector<float> out(static_cast<size_t>(width) * height);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTextureImage(texture, 0, GL_RED, GL_FLOAT, static_cast<GLsizei>(out.size() * sizeof(float)),
                    out.data());
  return out;
}
}  // namespace

Result<WaterSurfaceEffects> WaterSurfaceEffects::create() {
  auto foam = gl::ShaderProgram::build_compute("foam_update.comp");
  if (!foam) return foam.error();
  auto caustics = gl::ShaderProgram::build("caustics.vert", "caustics.frag");
  if (!caustics) return caustics.error();
  return WaterSurfaceEffects(std::move(*foam), std::move(*caustics));
}

void WaterSurfaceEffects::sync(const world::WaterSimulation& water) {
  std::map<int, Entry> kept;
  for (const world::WaterSimulation::Surface& s : water.surfaces()) {
    auto old = entries_.find(s.id);
    if (old != entries_.end() && old->second.layout_version == s.layout_version &&
        old->second.width == s.width && old->second.height == s.height) {
      kept.emplace(s.id, std::move(old->second));
      continue;
    }
    Entry e;
    e.layout_version = s.layout_version;
    e.width = s.width;
    e.height = s.height;
    kept.emplace(s.id, std::move(e));
  }
  entries_ = std::move(kept);
}

void WaterSurfaceEffects::update_foam(const world::WaterSimulation::Surface& s, GLuint heights,
                                      double water_time_s, const sim::FoamRule& rule) {
  Entry& e = entries_.at(s.id);
  if (!e.previous_heights) {
    e.previous_heights = r32f_texture(e.width, e.height, GL_NEAREST);
    e.foam[0] = r32f_texture(e.width, e.height, GL_LINEAR);
    e.foam[1] = r32f_texture(e.width, e.height, GL_LINEAR);
    // The first update only records the heights: a speed needs two.
    glCopyImageSubData(heights, GL_TEXTURE_2D, 0, 0, 0, 0, e.previous_heights.get(), GL_TEXTURE_2D,
                       0, 0, 0, 0, e.width, e.height, 1);
    e.foam_time_s = water_time_s;
    return;
  }
  const double dt_s = std::min(water_time_s - e.foam_time_s, kMaxFoamStepS);
  e.foam_time_s = water_time_s;
  if (!(dt_s > 0.0)) return;
  const gl::ShaderProgram& p = foam_program_;
  p.use();
  p.set("u_heights", 0);
  p.set("u_foam_before", 1);
  p.set("u_grid_size", glm::ivec2(e.width, e.height));
  p.set("u_cell_m", s.cell_m);
  p.set("u_dt_s", static_cast<float>(dt_s));
  p.set("u_onset_speed_m_per_s", rule.onset_speed_m_per_s);
  p.set("u_onset_slope", rule.onset_slope);
  p.set("u_growth_per_s", rule.growth_per_s);
  p.set("u_decay_per_s", rule.decay_per_s);
  glBindTextureUnit(0, heights);
  glBindTextureUnit(1, e.foam[e.current].get());
  glBindImageTexture(0, e.previous_heights.get(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32F);
  glBindImageTexture(1, e.foam[1 - e.current].get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  glDispatchCompute((e.width + kFoamGroup - 1) / kFoamGroup,
                    (e.height + kFoamGroup - 1) / kFoamGroup, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                  GL_TEXTURE_UPDATE_BARRIER_BIT);
  glBindTextureUnit(0, 0);
  glBindTextureUnit(1, 0);
  e.current = 1 - e.current;
}

void WaterSurfaceEffects::clear_foam() {
  for (auto& [id, e] : entries_) {
    e.previous_heights.reset();
    e.foam[0].reset();
    e.foam[1].reset();
    e.current = 0;
  }
}

void WaterSurfaceEffects::splat_caustics(const world::WaterSimulation::Surface& s, GLuint heights,
                                         glm::vec3 towards_sun, float depth_m, GLuint vertex_array,
                                         GLuint grid_indices, GLsizei index_count) {
  Entry& e = entries_.at(s.id);
  const int map_w = e.width * kCausticsTexelsPerCell, map_h = e.height * kCausticsTexelsPerCell;
  if (!e.light) {
    e.light = r32f_texture(map_w, map_h, GL_LINEAR);
    e.light_target = gl::make_framebuffer();
    glNamedFramebufferTexture(e.light_target.get(), GL_COLOR_ATTACHMENT0, e.light.get(), 0);
  }
  const gl::ShaderProgram& p = caustics_program_;
  p.use();
  p.set("u_heights", 0);
  p.set("u_grid_size", glm::ivec2(e.width, e.height));
  p.set("u_cell_m", s.cell_m);
  p.set("u_texels_per_cell", kCausticsTexelsPerCell);
  p.set("u_towards_sun", towards_sun);
  p.set("u_depth_m", depth_m);
  p.set("u_still_shift_per_m", sim::still_shift_per_m(towards_sun));
  glBindTextureUnit(0, heights);
  glBindFramebuffer(GL_FRAMEBUFFER, e.light_target.get());
  glViewport(0, 0, map_w, map_h);
  const float dark[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  glClearNamedFramebufferfv(e.light_target.get(), GL_COLOR, 0, dark);
  const GLboolean depth_test = glIsEnabled(GL_DEPTH_TEST), cull = glIsEnabled(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);  // folded triangles (where rays cross) carry light too
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glBindVertexArray(vertex_array);
  glVertexArrayElementBuffer(vertex_array, grid_indices);
  glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_BLEND);
  if (depth_test) glEnable(GL_DEPTH_TEST);
  if (cull) glEnable(GL_CULL_FACE);
  glBindTextureUnit(0, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

GLuint WaterSurfaceEffects::foam(int surface_id) const {
  const auto it = entries_.find(surface_id);
  return it == entries_.end() ? 0 : it->second.foam[it->second.current].get();
}

GLuint WaterSurfaceEffects::caustics(int surface_id) const {
  const auto it = entries_.find(surface_id);
  return it == entries_.end() ? 0 : it->second.light.get();
}

std::vector<float> WaterSurfaceEffects::read_foam(int surface_id) const {
  const auto it = entries_.find(surface_id);
  if (it == entries_.end() || !it->second.previous_heights) return {};
  return read_r32f(it->second.foam[it->second.current].get(), it->second.width, it->second.height);
}

std::vector<float> WaterSurfaceEffects::read_caustics(int surface_id) const {
  const auto it = entries_.find(surface_id);
  if (it == entries_.end() || !it->second.light) return {};
  return read_r32f(it->second.light.get(), it->second.width * kCausticsTexelsPerCell,
                   it->second.height * kCausticsTexelsPerCell);
}

}  // namespace tarn::render
