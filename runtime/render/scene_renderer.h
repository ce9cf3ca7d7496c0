#pragma once
// Draws one frame of a level into a render target: sky, terrain, then water. Takes the
// camera and time as values and decides nothing about which camera or when.

#include "core/camera.h"
#include "gl/render_target.h"
#include "level/level.h"
#include "render/scene_lighting.h"
#include "render/sky_renderer.h"
#include "render/terrain_renderer.h"
#include "render/water_placeholder_renderer.h"

namespace tarn::render {

struct FrameInput {
  CameraState camera;
  double time_s = 0.0;
};

class SceneRenderer {
 public:
  static Result<SceneRenderer> create(const Level& level);
  void render(const FrameInput& frame, const gl::RenderTarget& target) const;
  const SceneLighting& lighting() const { return lighting_; }

 private:
  SceneRenderer(SkyRenderer sky, TerrainRenderer terrain, WaterPlaceholderRenderer water)
      : sky_(std::move(sky)), terrain_(std::move(terrain)), water_(std::move(water)) {}
  SceneLighting lighting_;
  SkyRenderer sky_;
  TerrainRenderer terrain_;
  WaterPlaceholderRenderer water_;
};

}  // namespace tarn::render
