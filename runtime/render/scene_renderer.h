#pragma once
// Draws one frame of a level into a render target: the reflection captures the scheduler
// plans, the opaque scene (sky, terrain, markers) into HDR, a copy of its colour and depth
// for refraction, the water cut-off mask, the water, and the tone map. It owns the water
// simulation and steps it when told to. Takes the camera, time and step sizes as values.

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "core/camera.h"
#include "gl/render_target.h"
#include "level/level.h"
#include "reflect/reflection_scheduler.h"
#include "render/marker_renderer.h"
#include "render/prop_renderer.h"
#include "render/reflection_captures.h"
#include "render/scene_lighting.h"
#include "render/sky_renderer.h"
#include "render/terrain_renderer.h"
#include "render/tone_mapper.h"
#include "render/water_renderer.h"
#include "render/water_simulation.h"

namespace tarn::render {

struct FrameInput {
  CameraState camera;
  double time_s = 0.0;
};

struct SceneOptions {
  WaterSimOptions water;                     // CPU simulation by default: repeatable bit for bit
  std::filesystem::path level_folder = ".";  // the props' asset paths are relative to it
};

class SceneRenderer {
 public:
  static Result<SceneRenderer> create(const Level& level, const SceneOptions& options = {});

  // Advances every water surface by one step of dt_s. Call it with a fixed dt (see
  // FixedStep) so the water depends on the number of steps, not on frame times.
  // The props float, sail and push water in the same step (WaterSimulation::step).
  void step_water(double dt_s) {
    water_sim_.step(dt_s);
    if (props_ && water_sim_.props()) props_->update(*water_sim_.props());
  }
  // Drops a ripple on whichever surface has free water at point_m (world x, z); false when
  // none does.
  bool drop(glm::vec2 point_m, float radius_m, float amplitude_m) {
    return water_sim_.drop(point_m, radius_m, amplitude_m);
  }
  WaterSimulation& water() { return water_sim_; }
  const WaterSimulation& water() const { return water_sim_; }

  // Plans this frame's reflection captures at frame.time_s (non-decreasing from call to
  // call), renders into an RGBA16F target of target's size, then tone-maps into target.
  void render(const FrameInput& frame, const gl::RenderTarget& target);
  // The plan the last render() carried out: captures, grades, priorities and blend weights.
  const reflect::CapturePlan& last_plan() const { return plan_; }
  // GPU milliseconds of the last render()'s captures, summed; 0 until their timer results
  // arrive (a frame or two later), so read it as a trailing figure.
  double last_capture_gpu_ms() const { return last_capture_gpu_ms_; }

  const SceneLighting& lighting() const { return lighting_; }
  void set_exposure(float exposure) { lighting_.exposure = exposure; }
  const reflect::ScheduleOptions& schedule() const { return schedule_; }
  void set_schedule(const reflect::ScheduleOptions& schedule) { schedule_ = schedule; }
  const RenderSettings& render_settings() const { return water_.settings(); }
  void set_render_settings(const RenderSettings& settings) { water_.set_settings(settings); }
  // See WaterRenderer::set_heights_view (a debug view, not a level setting).
  void set_heights_view(float saturate_m) { water_.set_heights_view(saturate_m); }
  float heights_view() const { return water_.heights_view(); }
  void set_markers(std::vector<Marker> markers) { markers_ = std::move(markers); }
  const reflect::ReflectionViewOptions& reflection_view_options() const { return mirror_; }
  // The last render()'s water mask, one byte per pixel (non-zero where water is the nearest
  // thing), top row first like RenderTarget::read_rgb8. Benchmarks score water pixels with it.
  std::vector<uint8_t> read_water_mask() const;

 private:
  SceneRenderer(SkyRenderer sky, TerrainRenderer terrain, MarkerRenderer markers,
                WaterSimulation water_sim, WaterRenderer water, ToneMapper tone_mapper)
      : sky_(std::move(sky)),
        terrain_(std::move(terrain)),
        marker_renderer_(std::move(markers)),
        water_sim_(std::move(water_sim)),
        water_(std::move(water)),
        tone_mapper_(std::move(tone_mapper)) {}
  // Sky, terrain and markers for one view into the bound target (cleared by the caller).
  void draw_opaque(const RenderView& view) const;
  void resize(int width, int height);
  void capture_reflections(const FrameInput& frame, glm::ivec2 size_px);
  std::vector<SurfaceReflection> surface_reflections() const;

  SceneLighting lighting_;
  SkyRenderer sky_;
  TerrainRenderer terrain_;
  std::optional<PropRenderer> props_;  // set in create(), after the water simulation
  MarkerRenderer marker_renderer_;
  WaterSimulation water_sim_;
  WaterRenderer water_;
  ToneMapper tone_mapper_;
  std::vector<Marker> markers_;

  reflect::ReflectionScheduler scheduler_;
  reflect::ScheduleOptions schedule_;
  std::vector<reflect::ReflectiveSurface> reflective_surfaces_;
  std::vector<double> reflection_scale_;  // per reflective surface, its capture resolution
  reflect::ReflectionViewOptions mirror_;
  reflect::CapturePlan plan_;
  ReflectionCaptures captures_;
  double last_capture_gpu_ms_ = 0.0;

  std::unique_ptr<gl::RenderTarget> hdr_;          // the scene in linear light, sized to the output
  std::unique_ptr<gl::RenderTarget> opaque_copy_;  // its colour and depth before water
  gl::Texture cutoff_;                             // R8: 1 where water is nearest
  gl::Framebuffer cutoff_framebuffer_;             // cutoff_ + hdr_'s depth, for testing
};

}  // namespace tarn::render
