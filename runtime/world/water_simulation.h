#pragma once
// The simulated water of a level, with no GL: one height field per painted surface, stepped
// with a fixed dt on a thread pool, the props that float on it, sail over it and push it, and
// the heights each surface is drawn with (simulation plus the props' wake ripples). Surfaces
// of the wave model may instead be simulated by a GPU (render::GpuWater): the world then keeps
// their geometry and still heights, and queues the steps and drops they are due (GpuWork) for
// the renderer to carry out. Time comes in as step sizes; nothing here reads a clock.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "core/error.h"
#include "level/level.h"
#include "sim/height_field.h"
#include "sim/prop_motion.h"
#include "world/picking.h"

namespace tarn::world {

struct WaterSimOptions {
  int threads = 0;  // CPU threads, the calling one included; 0 = one per core, at most 8
  bool wave_surfaces_on_gpu = false;  // see GpuWork
};

// What the GPU owes its surfaces since the last frame: every step, in order, and the drops
// made in between (a drop lands before the steps that follow it, as on the CPU).
struct GpuWork {
  struct Drop {
    int surface_id = 0;
    glm::vec2 point_m{0.0f};
    float radius_m = 0.0f, amplitude_m = 0.0f;
    size_t before_step = 0;  // index into steps_s: the drop comes before that step
  };
  // The props' interaction with a step (the 2007 thesis's interaction image): the GPU draws
  // them into the surface's interaction texture, which that step reads. In the order the CPU
  // would apply them: each step's obstacles, then its footprint pushes.
  struct Push {
    int surface_id = 0;
    sim::FootprintPush push;
    size_t step = 0;  // index into steps_s
  };
  struct Obstacle {
    int surface_id = 0;
    sim::ObstacleBox box;  // box.surface: the surface's index in the world
    size_t step = 0;
  };
  std::vector<double> steps_s;
  std::vector<Drop> drops;
  std::vector<Push> pushes;
  std::vector<Obstacle> obstacles;
  // Surfaces asleep during these steps (WaterSimulation::plan_sleep): they are not stepped.
  std::vector<int> asleep_surface_ids;
  bool empty() const { return steps_s.empty() && drops.empty(); }
};

class WaterSimulation {
 public:
  // One simulated surface, as the renderer draws it.
  struct Surface {
    int id = 0;
    float level_m = 0.0f;
    glm::vec3 fog_color{0.0f};
    float fog_density = 0.0f;   // per metre
    int width = 0, height = 0;  // cells
    glm::vec2 origin_m{0.0f};   // world x, z of cell (0, 0)'s centre
    float cell_m = 1.0f;
    // World x0, z0, x1, z1 of the grid's outer ring of vertices: pulled out to at least one
    // mask sample past the painted bounds, so the mask, not the grid's extent, decides where
    // water ends on screen.
    glm::vec4 outer_m{0.0f};
    bool on_gpu = false;
    uint64_t layout_version = 0;  // changes whenever the surface is rebuilt (its grid with it)
  };

  // Surfaces with nothing painted are left out.
  static Result<WaterSimulation> create(const Level& level, const WaterSimOptions& options = {});

  WaterSimulation(WaterSimulation&&) noexcept;
  WaterSimulation& operator=(WaterSimulation&&) noexcept;
  ~WaterSimulation();

  const std::vector<Surface>& surfaces() const { return surfaces_; }
  // The index into surfaces() of surface `id`, if it is simulated.
  std::optional<size_t> index_of(int id) const;

  // Advances every surface by dt_s (sub-stepped as each one's stability needs), the props
  // first, so their footprints and wakes move this step's water.
  void step(double dt_s);
  // Props that float, follow paths, push water and pin it (obstacles are pinned here, once,
  // on CPU surfaces). On a GPU surface they float on its still heights and its wake ripples;
  // their footprints and obstacles go to the GPU each step (GpuWork).
  void set_props(sim::PropMotion props);
  const sim::PropMotion* props() const;
  // Simulated seconds: the sum of the steps so far (wake ripples are timed by it).
  double time_s() const;
  // Drops a ripple on the surface that has a free cell at point_m (world x, z); false when
  // none does.
  bool drop(glm::vec2 point_m, float radius_m, float amplitude_m);
  // The nearest point where the ray meets a surface's still plane y = level_m on one of its
  // free cells.
  std::optional<WaterHit> pick(const Ray& ray) const;
  // Whether cell (x, z) nearest to point_m is free water on surface `index`.
  bool is_free_at(size_t index, glm::vec2 point_m) const;

  // Rebuilds the listed surfaces from `level` (their samples or settings changed: their water
  // starts still again), adds surfaces newly painted and drops those no longer painted or no
  // longer in the level. Every other surface keeps its state. `level` must have the terrain
  // and mask size the simulation was made with. Obstacle props are pinned on rebuilt surfaces.
  Status rebuild_surfaces(const Level& level, std::span<const int> surface_ids);

  // The surface's field: on the CPU its live state, for a GPU surface its geometry and pinned
  // cells at rest.
  const sim::HeightField& field(size_t index) const;
  // The heights surface `index` is drawn with (row-major, a value per cell): the simulation
  // plus the props' wake ripples at time_s(). Empty for a GPU surface. Computed when asked
  // for after a change (out-of-view surfaces cost nothing).
  std::span<const float> display_heights(size_t index) const;
  // The wake ripples on surface `index` (for a GPU surface, the renderer adds them to its
  // heights there).
  std::span<const sim::Ripple> ripples(size_t index) const;
  // Changes whenever display_heights(index) would (steps, drops, rebuilds).
  uint64_t heights_version(size_t index) const;
  // The GPU's steps and drops since the last call (none unless wave_surfaces_on_gpu).
  GpuWork take_gpu_work();

  // Decides which surfaces the following steps advance, by the level's simulation settings
  // and water_sleep.h's rule, for a camera at time_s. Until the first call every surface is
  // awake. A sleeping surface keeps its state and is not stepped; props float on it without
  // disturbing it (no footprints, no wake ripples: those of the time it slept are not made up
  // later); drops still land on it.
  void plan_sleep(const CameraState& camera, double time_s);
  bool asleep(size_t index) const;
  // Cells the awake surfaces' grids hold together: what one step costs.
  long long awake_cells() const;
  // Bytes of CPU memory surface `index`'s simulation holds: its field, ripples and drawn
  // heights.
  size_t state_bytes(size_t index) const;

 private:
  struct State;
  WaterSimulation(std::vector<Surface> surfaces, std::unique_ptr<State> state);
  std::vector<Surface> surfaces_;
  std::unique_ptr<State> state_;
};

}  // namespace tarn::world
