#include "ui/viewport_camera.h"

#include <algorithm>
#include <cmath>

#include "level/framing.h"
#include "level/terrain_grid.h"
#include "level/water_bounds.h"

namespace tarn::editor {

namespace {
constexpr float kRadPerPixel = 0.005f;
constexpr float kZoomPerStep = 0.88f;
// OrbitRig::zoom's limits, so a zoom toward a point moves the target by the factor it applied.
constexpr float kMinDistanceM = 1.0f;
constexpr float kMaxDistanceM = 20000.0f;
constexpr float kFlySpeedPerDistance = 0.5f;  // per second
constexpr float kMinFlySpeedMPerS = 2.0f;
}  // namespace

std::optional<FrameSphere> painted_surface_sphere(const Level& level, int surface_id) {
  if (!level.water.find(surface_id)) return std::nullopt;
  const MaskBounds bounds = painted_bounds_of(level.water.mask, surface_id);
  if (bounds.empty()) return std::nullopt;
  const glm::dvec2 low = sample_position_m(level.terrain, bounds.min_i, bounds.min_j);
  const glm::dvec2 high = sample_position_m(level.terrain, bounds.max_i, bounds.max_j);
  const double level_m = level.water.find(surface_id)->level_m;
  FrameSphere sphere;
  sphere.centre_m = glm::vec3(glm::dvec3(0.5 * (low.x + high.x), level_m, 0.5 * (low.y + high.y)));
  sphere.radius_m = static_cast<float>(0.5 * glm::length(high - low));
  return sphere;
}

FrameSphere prop_sphere(const Prop& prop, glm::vec3 bounds_min_m, glm::vec3 bounds_max_m) {
  const float scale = static_cast<float>(prop.scale);
  FrameSphere sphere;
  sphere.centre_m = glm::vec3(prop.position_m) +
                    glm::vec3(0.0f, 0.5f * (bounds_min_m.y + bounds_max_m.y) * scale, 0.0f);
  sphere.radius_m = 0.5f * glm::length(bounds_max_m - bounds_min_m) * scale;
  return sphere;
}

void ViewportCamera::frame(const Terrain& terrain, float aspect) {
  fov_y_deg_ = kDefaultFovYDeg;
  far_m_ = far_plane_for(terrain);
  orbit_ = frame_whole_terrain(terrain, fov_y_deg_, aspect);
}

void ViewportCamera::frame_sphere(const FrameSphere& sphere, float aspect) {
  const float half_fov_y = glm::radians(fov_y_deg_) * 0.5f;
  const float half_fov_x = std::atan(std::tan(half_fov_y) * std::max(aspect, 1e-3f));
  const float radius_m = std::max(sphere.radius_m, kMinFrameRadiusM);
  orbit_.target_m = sphere.centre_m;
  orbit_.distance_m =
      std::clamp(radius_m / (kFrameFill * std::sin(std::min(half_fov_y, half_fov_x))),
                 kMinDistanceM, kMaxDistanceM);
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

void ViewportCamera::look_px(float dx_px, float dy_px) {
  if (top_down_) return;
  const glm::vec3 eye = eye_m();
  // Same directions as tarn-viewer's fly look: drag right turns right, drag down looks down.
  orbit_.rotate(-dx_px * kRadPerPixel, dy_px * kRadPerPixel);
  orbit_.target_m =
      eye + direction_from_angles(orbit_.yaw_rad, orbit_.pitch_rad) * orbit_.distance_m;
}

void ViewportCamera::zoom_steps(float steps) {
  orbit_.zoom(std::pow(kZoomPerStep, steps));
}

void ViewportCamera::zoom_steps_toward(float steps, glm::vec3 point_m) {
  const float before_m = orbit_.distance_m;
  orbit_.zoom(std::pow(kZoomPerStep, steps));
  // The factor the clamped zoom applied, for the target too: eye and target scale about the
  // point alike, so the view keeps its direction and the point its pixel.
  const float applied = orbit_.distance_m / before_m;
  orbit_.target_m = point_m + (orbit_.target_m - point_m) * applied;
}

void ViewportCamera::fly_step(const FlyKeys& keys, double dt_s) {
  if (!keys.any() || !(dt_s > 0.0)) return;
  const float step_m = fly_speed_m_per_s(keys.fast) * static_cast<float>(dt_s);
  if (top_down_) {
    // Screen up is world -z, screen right +x; up raises the view (the target stays on the map).
    orbit_.target_m.x += keys.right * step_m;
    orbit_.target_m.z -= keys.forward * step_m;
    orbit_.distance_m =
        std::clamp(orbit_.distance_m + keys.up * step_m, kMinDistanceM, kMaxDistanceM);
    return;
  }
  const glm::vec3 forward = direction_from_angles(orbit_.yaw_rad, orbit_.pitch_rad);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  orbit_.target_m +=
      (forward * keys.forward + right * keys.right + glm::vec3(0.0f, 1.0f, 0.0f) * keys.up) *
      step_m;
}

float ViewportCamera::fly_speed_m_per_s(bool fast) const {
  const float speed = std::max(kMinFlySpeedMPerS, kFlySpeedPerDistance * orbit_.distance_m);
  return fast ? speed * kFastFactor : speed;
}

glm::vec3 ViewportCamera::eye_m() const {
  return camera(1.0f).position_m;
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
