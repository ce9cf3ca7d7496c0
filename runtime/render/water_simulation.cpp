#include "render/water_simulation.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "sim/surface_domain.h"

namespace tarn::render {

Ray camera_ray(const CameraState& camera, glm::vec2 ndc) {
  const glm::mat4 inverse = glm::inverse(camera.view_projection());
  const glm::vec4 near_h = inverse * glm::vec4(ndc, -1.0f, 1.0f);
  const glm::vec4 far_h = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 near_m = glm::vec3(near_h) / near_h.w;
  const glm::vec3 far_m = glm::vec3(far_h) / far_h.w;
  return Ray{near_m, glm::normalize(far_m - near_m)};
}

// Per surface: the CPU field (the live state on the CPU; on the GPU only its geometry and
// pinned mask), the GPU sim when there is one, and the texture CPU heights go to.
struct WaterSimulation::State {
  struct Domain {
    sim::HeightField field;
    std::optional<GpuWaveSim> gpu;
    gl::Texture heights;  // CPU surfaces only
    bool dirty = true;    // CPU heights changed since the last upload
  };
  std::vector<Domain> domains;
  std::unique_ptr<sim::ThreadPool> pool;  // made on, and used from, the caller's thread
  std::optional<sim::PropMotion> props;
  std::vector<sim::RippleLayer> ripples;  // per domain: the props' wakes, drawn on top
  std::vector<float> upload;              // heights + ripples, for the texture
  double time_s = 0.0;

  // The CPU surfaces as the props see them.
  std::vector<sim::SurfaceWater> prop_water(const std::vector<Surface>& surfaces) {
    std::vector<sim::SurfaceWater> water;
    for (size_t k = 0; k < domains.size(); ++k) {
      // A GPU surface's CPU field holds its geometry and still heights: props float on it
      // without disturbing it.
      const bool on_cpu = !domains[k].gpu;
      water.push_back({surfaces[k].id, surfaces[k].level_m, &domains[k].field,
                       on_cpu ? &ripples[k] : nullptr, on_cpu});
    }
    return water;
  }
};

WaterSimulation::WaterSimulation(std::vector<Surface> surfaces, std::unique_ptr<State> state)
    : surfaces_(std::move(surfaces)), state_(std::move(state)) {}
WaterSimulation::WaterSimulation(WaterSimulation&&) noexcept = default;
WaterSimulation& WaterSimulation::operator=(WaterSimulation&&) noexcept = default;
WaterSimulation::~WaterSimulation() = default;

Result<WaterSimulation> WaterSimulation::create(const Level& level,
                                                const WaterSimOptions& options) {
  auto state = std::make_unique<State>();
  std::vector<Surface> surfaces;
  for (const WaterSurface& s : level.water.surfaces) {
    if (std::find(level.water.mask.ids.begin(), level.water.mask.ids.end(), s.id) ==
        level.water.mask.ids.end()) {
      continue;  // nothing painted: nothing to simulate or draw
    }
    auto field = sim::make_surface_field(level, s);
    if (!field) return field.error();
    Surface surface;
    surface.id = s.id;
    surface.level_m = static_cast<float>(s.level_m);
    surface.fog_color = glm::vec3(s.fog.color);
    surface.width = field->width();
    surface.height = field->height();
    surface.origin_m = field->origin_m();
    surface.cell_m = field->params().cell_m;

    State::Domain domain{std::move(*field), std::nullopt, {}, true};
    if (options.backend == WaterBackend::kGpu && domain.field.params().model == sim::Model::kWave) {
      auto gpu = GpuWaveSim::create(domain.field);
      if (!gpu) return gpu.error();
      domain.gpu.emplace(std::move(*gpu));
      surface.on_gpu = true;
    } else {
      domain.heights = gl::make_texture(GL_TEXTURE_2D);
      glTextureStorage2D(domain.heights.get(), 1, GL_R32F, surface.width, surface.height);
      glTextureParameteri(domain.heights.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTextureParameteri(domain.heights.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    state->domains.push_back(std::move(domain));
    surfaces.push_back(surface);
  }
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  state->pool =
      std::make_unique<sim::ThreadPool>(options.threads > 0 ? options.threads : std::min(cores, 8));
  return WaterSimulation(std::move(surfaces), std::move(state));
}

void WaterSimulation::set_props(sim::PropMotion props) {
  state_->ripples.resize(state_->domains.size());
  std::vector<sim::SurfaceWater> water = state_->prop_water(surfaces_);
  props.pin_obstacles(water);
  for (State::Domain& d : state_->domains)
    d.dirty = true;
  state_->props.emplace(std::move(props));
}

const sim::PropMotion* WaterSimulation::props() const {
  return state_->props ? &*state_->props : nullptr;
}

double WaterSimulation::time_s() const {
  return state_->time_s;
}

void WaterSimulation::step(double dt_s) {
  if (state_->props) {
    // Rigid bodies step at 60 Hz at most, whatever the frame step (a headless --dt 0.1 too).
    std::vector<sim::SurfaceWater> water = state_->prop_water(surfaces_);
    const int substeps = std::max(1, static_cast<int>(std::ceil(dt_s * 60.0 - 1e-9)));
    const double h_s = dt_s / substeps;
    for (int k = 0; k < substeps; ++k) {
      state_->props->step(water, state_->time_s + k * h_s, static_cast<float>(h_s));
    }
  }
  state_->time_s += dt_s;
  for (sim::RippleLayer& r : state_->ripples)
    r.expire(state_->time_s);
  for (State::Domain& d : state_->domains) {
    if (d.gpu) {
      d.gpu->step(dt_s);
    } else {
      d.field.step(dt_s, state_->pool.get());
      d.dirty = true;
    }
  }
}

bool WaterSimulation::is_free_at(size_t index, glm::vec2 point_m) const {
  const sim::HeightField& f = state_->domains[index].field;
  const glm::vec2 g = (point_m - f.origin_m()) / f.params().cell_m;
  // Range-check as floats first: a far-away point must not wrap round when cast to int.
  if (!(g.x >= -0.5f && g.y >= -0.5f && g.x < static_cast<float>(f.width()) - 0.5f &&
        g.y < static_cast<float>(f.height()) - 0.5f)) {
    return false;
  }
  const int i = static_cast<int>(std::lround(g.x));
  const int j = static_cast<int>(std::lround(g.y));
  return i >= 0 && j >= 0 && i < f.width() && j < f.height() && !f.is_pinned(i, j);
}

bool WaterSimulation::drop(glm::vec2 point_m, float radius_m, float amplitude_m) {
  for (size_t k = 0; k < state_->domains.size(); ++k) {
    if (!is_free_at(k, point_m)) continue;
    State::Domain& d = state_->domains[k];
    if (d.gpu) {
      d.gpu->add_drop(point_m, radius_m, amplitude_m);
    } else {
      d.field.add_drop(point_m, radius_m, amplitude_m);
      d.dirty = true;
    }
    return true;
  }
  return false;
}

std::optional<WaterHit> WaterSimulation::pick(const Ray& ray) const {
  std::optional<WaterHit> best;
  if (std::abs(ray.direction.y) < 1e-6f) return best;
  for (size_t k = 0; k < surfaces_.size(); ++k) {
    const float t = (surfaces_[k].level_m - ray.origin_m.y) / ray.direction.y;
    if (!(t > 0.0f) || (best && t >= best->distance)) continue;
    const glm::vec3 point = ray.origin_m + t * ray.direction;
    if (!is_free_at(k, glm::vec2(point.x, point.z))) continue;
    best = WaterHit{static_cast<int>(k), point, t};
  }
  return best;
}

GLuint WaterSimulation::height_texture(size_t index) {
  State::Domain& d = state_->domains[index];
  if (d.gpu) return d.gpu->height_texture();
  if (d.dirty) {
    const float* heights = d.field.heights().data();
    // Wake ripples are an analytic layer on top of the simulated heights (disturbances.h).
    if (index < state_->ripples.size() && state_->ripples[index].size() > 0) {
      const auto u = d.field.heights();
      state_->upload.assign(u.begin(), u.end());
      state_->ripples[index].accumulate(d.field, state_->upload, state_->time_s);
      heights = state_->upload.data();
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(d.heights.get(), 0, 0, 0, d.field.width(), d.field.height(), GL_RED,
                        GL_FLOAT, heights);
    d.dirty = false;
  }
  return d.heights.get();
}

std::vector<float> WaterSimulation::heights(size_t index) const {
  const State::Domain& d = state_->domains[index];
  if (d.gpu) return d.gpu->download_heights();
  const auto u = d.field.heights();
  return {u.begin(), u.end()};
}

}  // namespace tarn::render
