// The viewport camera's habits from Unity, Unreal and Blender, as the session feeds them (the
// math is ViewportCamera's, in viewport_camera.cpp): fly mode while the right button is held,
// F and the surface list's double-click framing the selection.

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

#include "ui/editor_session.h"

namespace tarn::editor {

namespace {
// A slow frame (a world rebuild on llvmpipe) flies at most this long in one step, so letting go
// of a key never overshoots by a second's flight.
constexpr double kMaxFlyStepS = 0.25;
// Two left presses this close in time and space are a double-click (ImGui's 0.3 s, plus a slow
// frame: the presses are timed as the frames take them).
constexpr double kDoubleClickS = 0.5;
constexpr double kDoubleClickPx = 6.0;
}  // namespace

bool EditorSession::is_fly_key(int key) const {
  return key == GLFW_KEY_W || key == GLFW_KEY_A || key == GLFW_KEY_S || key == GLFW_KEY_D ||
         key == GLFW_KEY_Q || key == GLFW_KEY_E;
}

void EditorSession::fly_camera(double dt_s) {
  if (drag_ != Drag::kFly) return;
  auto held = [this](int key) { return glfwGetKey(handle_, key) == GLFW_PRESS ? 1.0f : 0.0f; };
  FlyKeys keys;
  keys.forward = held(GLFW_KEY_W) - held(GLFW_KEY_S);
  keys.right = held(GLFW_KEY_D) - held(GLFW_KEY_A);
  keys.up = held(GLFW_KEY_E) - held(GLFW_KEY_Q);
  keys.fast = held(GLFW_KEY_LEFT_SHIFT) + held(GLFW_KEY_RIGHT_SHIFT) > 0.0f;
  camera_.fly_step(keys, std::min(dt_s, kMaxFlyStepS));
}

void EditorSession::note_left_press(glm::dvec2 cursor_px) {
  const double now_s = glfwGetTime();
  if (now_s - last_left_press_s_ < kDoubleClickS &&
      glm::distance(cursor_px, last_left_press_px_) <= kDoubleClickPx) {
    double_click_s_ = now_s;
    last_left_press_s_ = -1e9;  // a third press starts the next double-click
    return;
  }
  last_left_press_s_ = now_s;
  last_left_press_px_ = cursor_px;
}

void EditorSession::surface_row_clicked(int surface_id) {
  // The row's click comes on the release, up to a frame after the second press.
  if (glfwGetTime() - double_click_s_ >= kDoubleClickS) return;
  double_click_s_ = -1e9;
  frame_surface(surface_id);
}

void EditorSession::track_selection() {
  if (!document_) return;
  const int surface_id = document_->editor().selected_surface_id();
  if (props_.selected_prop != seen_prop_) {
    seen_prop_ = props_.selected_prop;
    prop_selected_last_ = seen_prop_ >= 0;
  }
  if (surface_id != seen_surface_id_) {
    seen_surface_id_ = surface_id;
    prop_selected_last_ = false;
  }
}

void EditorSession::frame_selected() {
  if (!document_) return;
  track_selection();
  const Level& level = document_->level();
  const int prop_index = props_.selected_prop;
  if (prop_selected_last_ && prop_index >= 0 && prop_index < static_cast<int>(level.props.size())) {
    const Prop& prop = level.props[static_cast<size_t>(prop_index)];
    const std::filesystem::path folder = document_->has_folder() ? document_->folder() : ".";
    const assets::Asset* asset = prop_assets_.find(folder, prop.asset);
    // An asset that did not load is framed as a 2 m box.
    const FrameSphere sphere = asset ? prop_sphere(prop, asset->bounds_min_m, asset->bounds_max_m)
                                     : prop_sphere(prop, glm::vec3(-1.0f), glm::vec3(1.0f));
    camera_.frame_sphere(sphere, viewport_.width / viewport_.height);
    set_status("framed " + prop.asset);
    const OrbitRig& view = camera_.orbit();
    std::printf("framed prop %d %s: camera target (%.2f, %.2f, %.2f) m, distance %.2f m\n",
                prop_index, prop.asset.c_str(), view.target_m.x, view.target_m.y, view.target_m.z,
                view.distance_m);
    std::fflush(stdout);
    return;
  }
  frame_surface(document_->editor().selected_surface_id());
}

void EditorSession::frame_surface(int surface_id) {
  if (!document_) return;
  const Level& level = document_->level();
  const WaterSurface* surface = level.water.find(surface_id);
  if (!surface) {
    set_status("nothing to frame: select a surface or a prop first");
    return;
  }
  const std::optional<FrameSphere> sphere = painted_surface_sphere(level, surface_id);
  if (!sphere) {
    set_status("nothing to frame: " + surface->name + " has no water painted yet");
    return;
  }
  camera_.frame_sphere(*sphere, viewport_.width / viewport_.height);
  set_status("framed " + surface->name);
  // One line for scripts (the e2e test checks the camera ends on the surface's bounds).
  const OrbitRig& view = camera_.orbit();
  std::printf(
      "framed surface %d %s: camera target (%.2f, %.2f, %.2f) m, distance %.2f m; painted "
      "water radius %.2f m\n",
      surface_id, surface->name.c_str(), view.target_m.x, view.target_m.y, view.target_m.z,
      view.distance_m, sphere->radius_m);
  std::fflush(stdout);
}

}  // namespace tarn::editor
