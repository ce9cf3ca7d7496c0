#pragma once
// The editor viewport's camera: an orbit around a target, or a top-down view straight onto the
// terrain (T toggles), with the habits of Unity, Unreal and Blender: the wheel zooms toward the
// point under the cursor, F frames the selection, and while the right button is held the view
// looks around its eye and W A S D (Q / E) fly it. Plain values in, a CameraState out; no GL, no
// input library: the session feeds it pixels, wheel steps, the keys held and the frame's dt.

#include <optional>

#include "core/camera.h"
#include "level/level.h"

namespace tarn::editor {

// A sphere the view should hold whole: what F frames.
struct FrameSphere {
  glm::vec3 centre_m{0.0f};
  float radius_m = 1.0f;
};

// The sphere around a surface's painted samples (their x/z extent, at the surface's level);
// nullopt for an unknown surface or one with nothing painted.
std::optional<FrameSphere> painted_surface_sphere(const Level& level, int surface_id);
// The sphere around a prop whose asset spans [bounds_min_m, bounds_max_m] (asset units, before
// the prop's scale); the yaw is left out, so the sphere is centred above the prop's position.
FrameSphere prop_sphere(const Prop& prop, glm::vec3 bounds_min_m, glm::vec3 bounds_max_m);

// The fly keys held this frame: each axis -1, 0 or +1 (forward W/S, right D/A, up E/Q).
struct FlyKeys {
  float forward = 0.0f;
  float right = 0.0f;
  float up = 0.0f;
  bool fast = false;  // Shift
  bool any() const { return forward != 0.0f || right != 0.0f || up != 0.0f; }
};

class ViewportCamera {
 public:
  // Flying moves this many times faster with Shift held (tarn-viewer's fly camera does the same).
  static constexpr float kFastFactor = 4.0f;
  // The framed sphere fills this share of the narrower field of view's half-angle's sine, so a
  // framed surface has a little ground around it.
  static constexpr float kFrameFill = 0.85f;
  // Nothing smaller is framed closer than a sphere of this radius (a one-sample pond).
  static constexpr float kMinFrameRadiusM = 2.0f;

  // Frames the whole terrain, as tarn-viewer's start view does.
  void frame(const Terrain& terrain, float aspect);
  // Keeps the view's direction (and top-down) and moves it so `sphere` fills the view: the
  // target is the sphere's centre, the distance fits its radius into the narrower field of view.
  void frame_sphere(const FrameSphere& sphere, float aspect);

  bool top_down() const { return top_down_; }
  void set_top_down(bool on) { top_down_ = on; }

  // Drags in viewport pixels. Rotating is orbit-only (in top-down it pans instead, so a
  // right drag never tilts the map view).
  void rotate_px(float dx_px, float dy_px);
  void pan_px(float dx_px, float dy_px, float viewport_height_px);
  // Mouse look (fly mode): turns the view about its eye, the target following in front of it.
  // In top-down it does nothing (the map view never tilts).
  void look_px(float dx_px, float dy_px);
  // Wheel steps: positive zooms in, toward the view's centre.
  void zoom_steps(float steps);
  // Wheel steps toward `point_m`, the point under the cursor: the eye and the target move along
  // their lines to it by the same factor, so it stays under the cursor while the view nears it.
  void zoom_steps_toward(float steps, glm::vec3 point_m);
  // One frame of flying: the eye (and the target with it) moves along the view's forward
  // (W/S, pitch included), its horizontal right (D/A) and the world's up (E/Q) at
  // fly_speed_m_per_s for `dt_s` seconds. In top-down forward is north (screen up) and up
  // raises the view.
  void fly_step(const FlyKeys& keys, double dt_s);
  // Half the distance to the target per second (so a framed pond and the whole terrain both
  // take a couple of seconds to cross), at least 2 m/s; kFastFactor times that with Shift.
  float fly_speed_m_per_s(bool fast) const;

  CameraState camera(float aspect) const;
  const OrbitRig& orbit() const { return orbit_; }
  glm::vec3 eye_m() const;

 private:
  OrbitRig orbit_;
  float fov_y_deg_ = 55.0f;
  float far_m_ = 4000.0f;
  bool top_down_ = false;
};

}  // namespace tarn::editor
