#include "level/framing.h"

#include <algorithm>
#include <cmath>

#include "level/camera_path.h"

namespace tarn {

OrbitRig frame_whole_terrain(const Terrain& terrain, float fov_y_deg, float aspect) {
  const glm::vec2 size(terrain.size_m);
  const glm::vec2 heights(terrain.height_m);
  OrbitRig rig;
  rig.target_m = {size.x * 0.5f, heights.x + (heights.y - heights.x) * 0.3f, size.y * 0.5f};
  rig.yaw_rad = 0.65f;   // looking from +z, +x towards the centre
  rig.pitch_rad = 0.5f;  // about 29 degrees down: the far edge sits below the horizon
  // Fit the terrain's bounding sphere into the narrower of the two fields of view.
  const float radius = 0.5f * std::sqrt(size.x * size.x + size.y * size.y);
  const float half_fov_y = glm::radians(fov_y_deg) * 0.5f;
  const float half_fov_x = std::atan(std::tan(half_fov_y) * aspect);
  rig.distance_m = 0.8f * radius / std::sin(std::min(half_fov_y, half_fov_x));
  return rig;
}

float far_plane_for(const Terrain& terrain) {
  const glm::vec2 size(terrain.size_m);
  return std::max(1000.0f, 4.0f * (size.x + size.y));
}

CameraState camera_on_path(const CameraPath& path, double t_s, float aspect, float far_m) {
  const CameraPose pose = sample_camera_path(path, t_s);
  CameraState camera = look_at(glm::vec3(pose.position_m), glm::vec3(pose.look_at_m),
                               static_cast<float>(path.fov_deg), aspect);
  camera.far_m = far_m;
  return camera;
}

}  // namespace tarn
