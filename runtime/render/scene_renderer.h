#pragma once
// Draws one frame of a level into a render target: sky, terrain, then water displaced by its
// simulation, which this object owns and steps when told to. Takes the camera, time and
// step sizes as values and decides nothing about which camera or when.

#include <filesystem>
#include <memory>
#include <optional>

#include "core/camera.h"
#include "gl/render_target.h"
#include "level/level.h"
#include "render/prop_renderer.h"
#include "render/scene_lighting.h"
#include "render/sky_renderer.h"
#include "render/terrain_renderer.h"
#include "render/tone_mapper.h"
#include "render/water_placeholder_renderer.h"
#include "render/water_simulation.h"

namespace tarn::render {

struct FrameInput {
  CameraState camera;
  double time_s = 0.0;
};

struct SceneOptions {
  WaterSimOptions water;  // CPU simulation by default: repeatable bit for bit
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

  // Renders into an RGBA16F target of target's size, then tone-maps into target. Not const:
  // CPU-simulated heights that changed are uploaded as the water is drawn.
  void render(const FrameInput& frame, const gl::RenderTarget& target);
  const SceneLighting& lighting() const { return lighting_; }
  void set_exposure(float exposure) { lighting_.exposure = exposure; }

 private:
  SceneRenderer(SkyRenderer sky, TerrainRenderer terrain, WaterSimulation water_sim,
                WaterPlaceholderRenderer water, ToneMapper tone_mapper)
      : sky_(std::move(sky)),
        terrain_(std::move(terrain)),
        water_sim_(std::move(water_sim)),
        water_(std::move(water)),
        tone_mapper_(std::move(tone_mapper)) {}
  SceneLighting lighting_;
  SkyRenderer sky_;
  TerrainRenderer terrain_;
  std::optional<PropRenderer> props_;  // set in create(), after the water simulation
  WaterSimulation water_sim_;
  WaterPlaceholderRenderer water_;
  ToneMapper tone_mapper_;
  std::unique_ptr<gl::RenderTarget> hdr_;  // the scene in linear light, sized to the output
};

}  // namespace tarn::render
