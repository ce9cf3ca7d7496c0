#pragma once
// The camera as a plain value: passed into the world (its reflection schedulers and picking)
// and the renderer each frame, never held globally. World units are metres, +Y up, right-handed.

#include <glm/glm.hpp>

namespace tarn {

struct CameraState {
  glm::vec3 position_m{0.0f, 10.0f, 0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit view direction
  glm::vec3 up{0.0f, 1.0f, 0.0f};        // approximate up; re-orthogonalised by view()
  float fov_y_deg = 55.0f;
  float aspect = 16.0f / 9.0f;  // width / height
  float near_m = 0.5f;
  float far_m = 4000.0f;

  glm::mat4 view() const;
  glm::mat4 projection() const;  // OpenGL clip space, depth in [-1, 1]
  glm::mat4 view_projection() const { return projection() * view(); }
};

// A camera at `eye` looking at `target`; falls back to a safe up vector when looking
// straight up or down.
CameraState look_at(glm::vec3 eye, glm::vec3 target, float fov_y_deg, float aspect);

// Orbit camera: yaw/pitch/distance around a target. Angles in radians; yaw 0 looks along -Z,
// positive pitch looks down at the target from above.
struct OrbitRig {
  glm::vec3 target_m{0.0f};
  float yaw_rad = 0.0f;
  float pitch_rad = 0.5f;
  float distance_m = 100.0f;

  void rotate(float d_yaw_rad, float d_pitch_rad);
  void zoom(float factor);              // distance *= factor, clamped
  void pan(float right_m, float up_m);  // moves the target in the view plane
  CameraState camera(float fov_y_deg, float aspect, float far_m) const;
};

// Fly camera: position plus yaw/pitch, moved in its own frame.
struct FlyRig {
  glm::vec3 position_m{0.0f};
  float yaw_rad = 0.0f;
  float pitch_rad = 0.0f;

  glm::vec3 forward() const;
  void rotate(float d_yaw_rad, float d_pitch_rad);
  void move(glm::vec3 local_m);  // x = right, y = world up, z = forward
  CameraState camera(float fov_y_deg, float aspect, float far_m) const;
};

// Direction for yaw/pitch in the convention above (pitch > 0 looks down).
glm::vec3 direction_from_angles(float yaw_rad, float pitch_rad);

}  // namespace tarn
