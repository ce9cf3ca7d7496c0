#pragma once
// Sampling a level's named camera path at a time: Catmull-Rom through the keys' positions
// and look-at points, so a path through few keys still moves smoothly.

#include "level/level.h"

namespace tarn {

struct CameraPose {
  glm::dvec3 position_m{0.0};
  glm::dvec3 look_at_m{0.0};
};

// Pose at time t_s. Before the first key the first pose holds; after the last key the last
// pose holds, or for a looping path time wraps over [t_first, t_last]. The path must have at
// least one key, with strictly increasing times (load_level guarantees both).
CameraPose sample_camera_path(const CameraPath& path, double t_s);

// Seconds from the first key to the last.
double camera_path_duration_s(const CameraPath& path);

}  // namespace tarn
