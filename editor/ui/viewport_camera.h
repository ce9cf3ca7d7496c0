#pragma once
// The editor viewport's camera: an orbit around a target, or a top-down view straight onto the
// terrain (T toggles). Plain values in, a CameraState out; no GL, no input library.

#include "core/camera.h"
#include "level/level.h"

namespace tarn::editor {

class ViewportCamera {
 public:
  // Frames the whole terrain, as tarn-viewer's start view does.
  void frame(const Terrain& terrain, float aspect);

  bool top_down() const { return top_down_; }
  void set_top_down(bool on) { top_down_ = on; }

  // Drags in viewport pixels. Rotating is orbit-only (in top-down it pans instead, so a
  // right drag never tilts the map view).
  void rotate_px(float dx_px, float dy_px);
  void pan_px(float dx_px, float dy_px, float viewport_height_px);
  // Wheel steps: positive zooms in.
  void zoom_steps(float steps);

  CameraState camera(float aspect) const;
  const OrbitRig& orbit() const { return orbit_; }

 private:
  OrbitRig orbit_;
  float fov_y_deg_ = 55.0f;
  float far_m_ = 4000.0f;
  bool top_down_ = false;
};

}  // namespace tarn::editor
