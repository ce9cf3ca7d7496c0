#include "world/water_simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include "level/water_bounds.h"
#include "sim/surface_domain.h"
#include "sim/thread_pool.h"
#include "world/water_sleep.h"

namespace tarn::world {

// Per surface: the field (the live state on the CPU; for a GPU surface only its geometry and
// pinned cells), its wake ripples and the heights it is drawn with.
struct WaterSimulation::State {
  struct Domain {
    explicit Domain(sim::HeightField f) : field(std::move(f)) {}
    sim::HeightField field;
    sim::RippleLayer ripples;
    bool on_gpu = false;
    std::vector<sim::FootprintPush> queued_pushes;  // a GPU surface's, during a step
    bool awake = true;
    double last_in_view_s = 0.0;  // when it was last in view, for the sleeping rule
    uint64_t version = 1;
    mutable uint64_t display_version = 0;  // the version display_heights holds
    mutable std::vector<float> display;
  };
  std::vector<Domain> domains;
  std::unique_ptr<sim::ThreadPool> pool;  // made on, and used from, the caller's thread
  std::optional<sim::PropMotion> props;
  WaterSimOptions options;
  SimulationSettings settings;  // the level's: the sleeping rule's distance and budget
  GpuWork gpu_work;
  double time_s = 0.0;
  uint64_t next_layout_version = 1;

  // The surfaces as the props see them (all of them, or only those listed). When stepping,
  // a sleeping surface takes no disturbances; obstacles are pinned on every CPU surface.
  enum class Use { kPinning, kStepping };
  std::vector<sim::SurfaceWater> prop_water(const std::vector<Surface>& surfaces, Use use,
                                            std::span<const size_t> only = {}) {
    std::vector<sim::SurfaceWater> water;
    for (size_t k = 0; k < domains.size(); ++k) {
      if (!only.empty() && std::find(only.begin(), only.end(), k) == only.end()) continue;
      // A sleeping surface's field holds its state as it fell asleep: props float on it
      // without disturbing it. A GPU surface's holds its geometry and still heights: its
      // footprints are queued for the GPU, and its obstacles drawn there each step, not pinned.
      Domain& d = domains[k];
      const bool disturbed = use == Use::kPinning ? !d.on_gpu : d.awake;
      water.push_back({surfaces[k].id, surfaces[k].level_m, &d.field,
                       disturbed ? &d.ripples : nullptr, disturbed,
                       d.on_gpu && disturbed ? &d.queued_pushes : nullptr});
    }
    return water;
  }
};

namespace {

// The drawn description of one surface's field.
WaterSimulation::Surface describe(const Level& level, const WaterSurface& s,
                                  const sim::HeightField& field, const MaskBounds& bounds,
                                  bool on_gpu, uint64_t layout_version) {
  WaterSimulation::Surface surface;
  surface.id = s.id;
  surface.level_m = static_cast<float>(s.level_m);
  surface.fog_color = glm::vec3(s.fog.color);
  surface.fog_density = static_cast<float>(s.fog.density);
  surface.width = field.width();
  surface.height = field.height();
  surface.origin_m = field.origin_m();
  surface.cell_m = field.params().cell_m;
  surface.on_gpu = on_gpu;
  surface.layout_version = layout_version;
  const WaterMask& mask = level.water.mask;
  const double dx = level.terrain.size_m.x / (mask.width - 1);
  const double dz = level.terrain.size_m.y / (mask.height - 1);
  glm::vec4 outer(
      surface.origin_m,
      surface.origin_m + glm::vec2(surface.width - 1, surface.height - 1) * surface.cell_m);
  if (!bounds.empty()) {
    outer = glm::vec4(std::min(outer.x, static_cast<float>((bounds.min_i - 1) * dx)),
                      std::min(outer.y, static_cast<float>((bounds.min_j - 1) * dz)),
                      std::max(outer.z, static_cast<float>((bounds.max_i + 1) * dx)),
                      std::max(outer.w, static_cast<float>((bounds.max_j + 1) * dz)));
  }
  surface.outer_m = outer;
  return surface;
}

}  // namespace

WaterSimulation::WaterSimulation(std::vector<Surface> surfaces, std::unique_ptr<State> state)
    : surfaces_(std::move(surfaces)), state_(std::move(state)) {}
WaterSimulation::WaterSimulation(WaterSimulation&&) noexcept = default;
WaterSimulation& WaterSimulation::operator=(WaterSimulation&&) noexcept = default;
WaterSimulation::~WaterSimulation() = default;

Result<WaterSimulation> WaterSimulation::create(const Level& level,
                                                const WaterSimOptions& options) {
  auto state = std::make_unique<State>();
  state->options = options;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  state->pool =
      std::make_unique<sim::ThreadPool>(options.threads > 0 ? options.threads : std::min(cores, 8));
  WaterSimulation water({}, std::move(state));
  std::vector<int> all;
  for (const WaterSurface& s : level.water.surfaces)
    all.push_back(s.id);
  if (Status built = water.rebuild_surfaces(level, all); !built) return built.error();
  return water;
}

Status WaterSimulation::rebuild_surfaces(const Level& level, std::span<const int> surface_ids) {
  state_->settings = level.simulation;
  const std::vector<MaskBounds> bounds = painted_bounds(level.water);
  std::vector<Surface> surfaces;
  std::vector<State::Domain> domains;
  std::vector<size_t> rebuilt;  // indices into the new lists
  for (size_t n = 0; n < level.water.surfaces.size(); ++n) {
    const WaterSurface& s = level.water.surfaces[n];
    if (bounds[n].empty()) continue;  // nothing painted: nothing to simulate or draw
    const std::optional<size_t> old = index_of(s.id);
    const bool listed =
        std::find(surface_ids.begin(), surface_ids.end(), s.id) != surface_ids.end();
    if (old && !listed) {
      surfaces.push_back(surfaces_[*old]);
      domains.push_back(std::move(state_->domains[*old]));
      continue;
    }
    auto field = sim::make_surface_field(level, s, bounds[n]);
    if (!field) return field.error();
    const bool on_gpu =
        state_->options.wave_surfaces_on_gpu && field->params().model == sim::Model::kWave;
    surfaces.push_back(
        describe(level, s, *field, bounds[n], on_gpu, state_->next_layout_version++));
    State::Domain domain(std::move(*field));
    domain.on_gpu = on_gpu;
    // Never in view yet: out of view it sleeps at the first plan, with no grace.
    domain.last_in_view_s = -std::numeric_limits<double>::infinity();
    domain.version = state_->next_layout_version++;
    domains.push_back(std::move(domain));
    rebuilt.push_back(domains.size() - 1);
  }
  surfaces_ = std::move(surfaces);
  state_->domains = std::move(domains);
  if (state_->props && !rebuilt.empty()) {
    std::vector<sim::SurfaceWater> water =
        state_->prop_water(surfaces_, State::Use::kPinning, rebuilt);
    state_->props->pin_obstacles(water);
  }
  return Ok{};
}

std::optional<size_t> WaterSimulation::index_of(int id) const {
  for (size_t k = 0; k < surfaces_.size(); ++k) {
    if (surfaces_[k].id == id) return k;
  }
  return std::nullopt;
}

void WaterSimulation::set_props(sim::PropMotion props) {
  std::vector<sim::SurfaceWater> water = state_->prop_water(surfaces_, State::Use::kPinning);
  props.pin_obstacles(water);
  for (State::Domain& d : state_->domains)
    ++d.version;
  state_->props.emplace(std::move(props));
}

const sim::PropMotion* WaterSimulation::props() const {
  return state_->props ? &*state_->props : nullptr;
}

double WaterSimulation::time_s() const {
  return state_->time_s;
}

void WaterSimulation::step(double dt_s) {
  GpuWork& gpu = state_->gpu_work;
  if (state_->props) {
    // Rigid bodies step at 60 Hz at most, whatever the frame step (a headless --dt 0.1 too).
    std::vector<sim::SurfaceWater> water = state_->prop_water(surfaces_, State::Use::kStepping);
    const size_t gpu_step = gpu.steps_s.size();  // the index this step gets, if any surface
    for (const sim::ObstacleBox& box : state_->props->obstacle_boxes(water)) {
      const State::Domain& d = state_->domains[box.surface];
      if (d.on_gpu && d.awake) gpu.obstacles.push_back({surfaces_[box.surface].id, box, gpu_step});
    }
    const int substeps = std::max(1, static_cast<int>(std::ceil(dt_s * 60.0 - 1e-9)));
    const double h_s = dt_s / substeps;
    for (int k = 0; k < substeps; ++k) {
      state_->props->step(water, state_->time_s + k * h_s, static_cast<float>(h_s));
    }
    for (size_t k = 0; k < state_->domains.size(); ++k) {
      for (const sim::FootprintPush& push : state_->domains[k].queued_pushes)
        gpu.pushes.push_back({surfaces_[k].id, push, gpu_step});
      state_->domains[k].queued_pushes.clear();
    }
  }
  state_->time_s += dt_s;
  bool any_on_gpu = false;
  for (State::Domain& d : state_->domains) {
    d.ripples.expire(state_->time_s);
    if (!d.awake) continue;  // its state waits, unchanged, for it to wake
    if (d.on_gpu) {
      any_on_gpu = true;
    } else {
      d.field.step(dt_s, state_->pool.get());
    }
    ++d.version;
  }
  if (any_on_gpu) gpu.steps_s.push_back(dt_s);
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
    if (d.on_gpu) {
      state_->gpu_work.drops.push_back(
          {surfaces_[k].id, point_m, radius_m, amplitude_m, state_->gpu_work.steps_s.size()});
    } else {
      d.field.add_drop(point_m, radius_m, amplitude_m);
    }
    ++d.version;
    return true;
  }
  return false;
}

std::optional<WaterHit> WaterSimulation::pick(const Ray& ray) const {
  std::optional<WaterHit> best;
  if (std::abs(ray.direction.y) < 1e-9) return best;
  for (size_t k = 0; k < surfaces_.size(); ++k) {
    const double t = (surfaces_[k].level_m - ray.origin_m.y) / ray.direction.y;
    if (!(t > 0.0) || (best && t >= best->distance_m)) continue;
    const glm::dvec3 point = ray.origin_m + t * ray.direction;
    if (!is_free_at(k, glm::vec2(point.x, point.z))) continue;
    best = WaterHit{surfaces_[k].id, point, t};
  }
  return best;
}

const sim::HeightField& WaterSimulation::field(size_t index) const {
  return state_->domains[index].field;
}

std::span<const float> WaterSimulation::display_heights(size_t index) const {
  const State::Domain& d = state_->domains[index];
  if (d.on_gpu) return {};
  if (d.ripples.size() == 0) return d.field.heights();
  if (d.display_version != d.version) {
    // Wake ripples are an analytic layer on top of the simulated heights (disturbances.h).
    const auto u = d.field.heights();
    d.display.assign(u.begin(), u.end());
    d.ripples.accumulate(d.field, d.display, state_->time_s);
    d.display_version = d.version;
  }
  return d.display;
}

std::span<const sim::Ripple> WaterSimulation::ripples(size_t index) const {
  return state_->domains[index].ripples.ripples();
}

uint64_t WaterSimulation::heights_version(size_t index) const {
  return state_->domains[index].version;
}

GpuWork WaterSimulation::take_gpu_work() {
  GpuWork work = std::move(state_->gpu_work);
  state_->gpu_work = {};
  for (size_t k = 0; k < surfaces_.size(); ++k)
    if (state_->domains[k].on_gpu && !state_->domains[k].awake)
      work.asleep_surface_ids.push_back(surfaces_[k].id);
  return work;
}

void WaterSimulation::plan_sleep(const CameraState& camera, double time_s) {
  std::vector<SleepCandidate> candidates;
  candidates.reserve(surfaces_.size());
  for (size_t k = 0; k < surfaces_.size(); ++k) {
    const Surface& s = surfaces_[k];
    const State::Domain& d = state_->domains[k];
    candidates.push_back({s.outer_m, s.level_m, static_cast<long long>(s.width) * s.height, d.awake,
                          d.last_in_view_s});
  }
  const SleepDecision decision = decide_sleep(candidates, camera, time_s, state_->settings);
  for (size_t k = 0; k < surfaces_.size(); ++k) {
    State::Domain& d = state_->domains[k];
    // Falling asleep or waking changes how the surface is drawn (still, or its state).
    if (d.awake != decision.awake[k]) ++d.version;
    d.awake = decision.awake[k];
    d.last_in_view_s = decision.last_in_view_s[k];
  }
}

bool WaterSimulation::asleep(size_t index) const {
  return !state_->domains[index].awake;
}

long long WaterSimulation::awake_cells() const {
  long long cells = 0;
  for (size_t k = 0; k < surfaces_.size(); ++k)
    if (state_->domains[k].awake)
      cells += static_cast<long long>(surfaces_[k].width) * surfaces_[k].height;
  return cells;
}

size_t WaterSimulation::state_bytes(size_t index) const {
  const State::Domain& d = state_->domains[index];
  return d.field.memory_bytes() + d.ripples.size() * sizeof(sim::Ripple) +
         d.display.capacity() * sizeof(float);
}

}  // namespace tarn::world
