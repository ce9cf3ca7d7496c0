#include "ui/viewport_camera.h"

#include <cmath>

#include "level/framing.h"

namespace tarn::editor {

namespace {
constexpr float kRadPerPixel = 0.005f;
constexpr float kZoomPerStep = 0.88f;
}  // namespace

void ViewportCamera::frame(const Terrain& terrain, float aspect) {
  fov_y_deg_ = kDefaultFovYDeg;
  far_m_ = far_plane_for(terrain);
  orbit_ = frame_whole_terrain(terrain, fov_y_deg_, aspect);
}

void ViewportCamera::rotate_px(float dx_px, float dy_px) {
  if (top_down_) return;
  orbit_.rotate(-dx_px * kRadPerPixel, dy_px * kRadPerPixel);
}

void ViewportCamera::pan_px(float dx_px, float dy_px, float viewport_height_px) {
  // Metres per pixel at the target's distance, so the point under the cursor follows it.
  const float view_height_m = 2.0f * orbit_.distance_m * std::tan(glm::radians(fov_y_deg_) * 0.5f);
  const float m_per_px = view_height_m / std::max(viewport_height_px, 1.0f);
  if (top_down_) {
    // Screen right is world +x and screen down is world +z (see camera()).
    orbit_.target_m.x -= dx_px * m_per_px;
    orbit_.target_m.z -= dy_px * m_per_px;
    return;
  }
  orbit_.pan(-dx_px * m_per_px, dy_px * m_per_px);
}

void ViewportCamera::zoom_steps(float steps) {
  orbit_.zoom(std::pow(kZoomPerStep, steps));
}

CameraState ViewportCamera::camera(float aspect) const {
  if (!top_down_) return orbit_.camera(fov_y_deg_, aspect, far_m_);
  // Straight down from above the target, north (-z) up on screen, like a map.
  CameraState camera;
  camera.position_m = orbit_.target_m + glm::vec3(0.0f, orbit_.distance_m, 0.0f);
  camera.forward = {0.0f, -1.0f, 0.0f};
  camera.up = {0.0f, 0.0f, -1.0f};
  camera.fov_y_deg = fov_y_deg_;
  camera.aspect = aspect;
  camera.far_m = far_m_;
  return camera;
}

}  // namespace tarn::editor
