#pragma once
// Cameras derived from a level: the default view that frames the whole terrain, and the
// camera of a named path at a time.

#include "core/camera.h"
#include "level/level.h"

namespace tarn {

inline constexpr float kDefaultFovYDeg = 55.0f;

// An orbit around the terrain's centre, from the south-east and above, far enough that the
// whole terrain fits the view.
OrbitRig frame_whole_terrain(const Terrain& terrain, float fov_y_deg, float aspect);

// A far plane that keeps the whole terrain in view from anywhere near it.
float far_plane_for(const Terrain& terrain);

CameraState camera_on_path(const CameraPath& path, double t_s, float aspect, float far_m);

}  // namespace tarn
