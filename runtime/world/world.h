#pragma once
// The live state of one level, with no GL: the level itself, its simulated water and props,
// the reflection schedule and a scheduler per view. Apps step it with a fixed dt, edit it in
// place, pick in it, and ask it for each view's FrameState, which render::SceneRenderer draws.
// Time and cameras come in as values.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/error.h"
#include "level/level.h"
#include "reflect/reflection_scheduler.h"
#include "world/frame_state.h"
#include "world/picking.h"
#include "world/prop_assets.h"
#include "world/water_simulation.h"

namespace tarn::world {

struct WorldOptions {
  WaterSimOptions water;                     // CPU simulation by default: repeatable bit for bit
  std::filesystem::path level_folder = ".";  // the props' asset paths are relative to it
  // The constants of each view's reflection scheduler (tarn-bench reflections --tuning). Its
  // occlusion_lag_frames is the world's own, World::kMeasuredOcclusionLagFrames, whatever given:
  // the world decides how late the measured counts arrive.
  reflect::SchedulerTuning scheduler_tuning;
};

class World {
 public:
  // Loads the props' assets into `assets` (shared with the renderer) as needed.
  static Result<World> create(const Level& level, PropAssets& assets,
                              const WorldOptions& options = {});

  const Level& level() const { return *level_; }
  const std::filesystem::path& level_folder() const { return options_.level_folder; }

  // Takes an edited version of the level in place. Surfaces whose painted samples or settings
  // changed are rebuilt (their water starts still again); the others keep their waves. Changed
  // props are placed anew (their motion restarts) and their obstacles re-pinned on every
  // surface. The schedule and render sections are taken as they are. The terrain must be the
  // one the world was made with (a new terrain needs a new World). `level_folder` is where the
  // props' assets are now.
  Status update_level(const Level& level, const std::filesystem::path& level_folder,
                      PropAssets& assets);

  // Advances the water and props by one step of dt_s. Call it with a fixed dt (FixedStep) so
  // the water depends on the number of steps, not on frame times.
  void step(double dt_s);
  // Simulated seconds: the sum of the steps so far.
  double time_s() const { return water_.time_s(); }
  // Drops a ripple on whichever surface has free water at point_m (world x, z); false when
  // none does.
  bool drop(glm::vec2 point_m, float radius_m, float amplitude_m) {
    return water_.drop(point_m, radius_m, amplitude_m);
  }
  // Where a ray meets free (simulated, not pinned) water first.
  std::optional<WaterHit> pick_water(const Ray& ray) const { return water_.pick(ray); }
  const WaterSimulation& water() const { return water_; }

  const reflect::ScheduleOptions& schedule() const { return schedule_; }
  void set_schedule(const reflect::ScheduleOptions& schedule) { schedule_ = schedule; }
  const RenderSettings& render_settings() const { return render_; }
  void set_render_settings(const RenderSettings& settings) { render_ = settings; }

  // Plans `view`'s reflections for a camera at time_s (non-decreasing per view) and returns
  // everything the renderer needs to draw it. The GPU water's work since the last frame goes
  // with it, so draw every frame state made. Valid until the world next changes. view_px, the
  // size the view is drawn at, prices captures not measured yet by their pixels ({0, 0}:
  // unknown, a fixed guess per capture).
  FrameState frame(ViewId view, const CameraState& camera, double time_s,
                   glm::ivec2 view_px = {0, 0});
  // The renderer's measurements, for `view`'s scheduler: capture times (its cost model) and
  // visible water pixels (occlusion).
  void report(ViewId view, const FrameReport& report);
  // Occlusion from the GPU (on by default): frames ask the renderer to count each surface's
  // water pixels that pass the depth test, and each plan takes, as the surfaces' visible_px,
  // the count of the frame kMeasuredOcclusionLagFrames before it (absent surfaces: 0). A plan
  // with no count that recent (the first frames, a count that has not arrived) plans by the
  // bounds alone. Off: always by the bounds.
  void set_measured_occlusion(bool on) { measured_occlusion_ = on; }
  bool measured_occlusion() const { return measured_occlusion_; }
  // How many frames late a measured count reaches a plan: the renderer reads frame N's
  // queries after drawing frame N + 1, and frame N + 2 plans with them. The schedulers'
  // re-test window (SchedulerTuning::occlusion_lag_frames) is this.
  static constexpr int kMeasuredOcclusionLagFrames = 2;
  // The plan `view`'s last frame() made (the one that was drawn), if any.
  const reflect::CapturePlan* last_plan(ViewId view) const;

 private:
  World(const Level& level, WaterSimulation water, const WorldOptions& options)
      : level_(std::make_unique<Level>(level)), water_(std::move(water)), options_(options) {}
  // Props placed anew from the level, their obstacles pinned.
  void place_props(const PropAssets& assets);
  void refresh_reflective_surfaces();

  // On the heap: the props' motion keeps a pointer to its terrain, which must not move when
  // the world does.
  std::unique_ptr<Level> level_;
  WaterSimulation water_;
  WorldOptions options_;
  std::vector<glm::mat4> prop_poses_;  // per level prop
  uint64_t mask_version_ = 1;
  uint64_t flow_version_ = 1;  // FrameState::flow_version: the renderer uploads on a change

  reflect::ScheduleOptions schedule_;
  RenderSettings render_;
  std::vector<reflect::ReflectiveSurface> reflective_surfaces_;
  std::vector<double> reflection_scale_;  // per reflective surface, its capture resolution
  struct View {
    reflect::ReflectionScheduler scheduler;
    reflect::CapturePlan last_plan;
    uint64_t next_frame_index = 0;
    std::optional<MeasuredVisiblePx> visible_px;  // the latest measurement reported
  };
  // The view's state, made with options_.scheduler_tuning on first use.
  View& view_state(ViewId view);
  bool measured_occlusion_ = true;
  std::map<ViewId, View> views_;
};

// The level's placement of a prop: origin at its position, turned by yaw about +Y, scaled.
glm::mat4 prop_placement(const Prop& prop);

}  // namespace tarn::world
