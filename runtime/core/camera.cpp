#include "core/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace tarn {

namespace {
constexpr float kMaxPitchRad = 1.55f;  // just short of straight up/down, keeps look_at stable
}

glm::mat4 CameraState::view() const {
  return glm::lookAt(position_m, position_m + forward, up);
}

glm::mat4 CameraState::projection() const {
  return glm::perspective(glm::radians(fov_y_deg), aspect, near_m, far_m);
}

CameraState look_at(glm::vec3 eye, glm::vec3 target, float fov_y_deg, float aspect) {
  CameraState camera;
  camera.position_m = eye;
  glm::vec3 dir = target - eye;
  const float length = glm::length(dir);
  camera.forward = length > 0.0f ? dir / length : glm::vec3(0.0f, 0.0f, -1.0f);
  camera.up = std::abs(camera.forward.y) > 0.999f ? glm::vec3(0.0f, 0.0f, -1.0f)
                                                  : glm::vec3(0.0f, 1.0f, 0.0f);
  camera.fov_y_deg = fov_y_deg;
  camera.aspect = aspect;
  return camera;
}

glm::vec3 direction_from_angles(float yaw_rad, float pitch_rad) {
  const float c = std::cos(pitch_rad);
  return {-std::sin(yaw_rad) * c, -std::sin(pitch_rad), -std::cos(yaw_rad) * c};
}

void OrbitRig::rotate(float d_yaw_rad, float d_pitch_rad) {
  yaw_rad += d_yaw_rad;
  pitch_rad = std::clamp(pitch_rad + d_pitch_rad, -kMaxPitchRad, kMaxPitchRad);
}

void OrbitRig::zoom(float factor) {
  distance_m = std::clamp(distance_m * factor, 1.0f, 20000.0f);
}

void OrbitRig::pan(float right_m, float up_m) {
  const glm::vec3 forward = direction_from_angles(yaw_rad, pitch_rad);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  const glm::vec3 up = glm::cross(right, forward);
  target_m += right * right_m + up * up_m;
}

CameraState OrbitRig::camera(float fov_y_deg, float aspect, float far_m) const {
  const glm::vec3 forward = direction_from_angles(yaw_rad, pitch_rad);
  CameraState state = look_at(target_m - forward * distance_m, target_m, fov_y_deg, aspect);
  state.far_m = far_m;
  return state;
}

glm::vec3 FlyRig::forward() const {
  return direction_from_angles(yaw_rad, pitch_rad);
}

void FlyRig::rotate(float d_yaw_rad, float d_pitch_rad) {
  yaw_rad += d_yaw_rad;
  pitch_rad = std::clamp(pitch_rad + d_pitch_rad, -kMaxPitchRad, kMaxPitchRad);
}

void FlyRig::move(glm::vec3 local_m) {
  const glm::vec3 f = forward();
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0.0f, 1.0f, 0.0f)));
  position_m += right * local_m.x + glm::vec3(0.0f, local_m.y, 0.0f) + f * local_m.z;
}

CameraState FlyRig::camera(float fov_y_deg, float aspect, float far_m) const {
  CameraState state = look_at(position_m, position_m + forward(), fov_y_deg, aspect);
  state.far_m = far_m;
  return state;
}

}  // namespace tarn
