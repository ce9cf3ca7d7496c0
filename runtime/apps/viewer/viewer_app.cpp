#include "viewer/viewer_app.h"

#include <epoxy/gl.h>
#include <unistd.h>
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cfloat>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "common/shared_options.h"
#include "gl/gl_context.h"
#include "gl/render_target.h"
#include "imgui_layer/imgui_layer.h"
#include "level/framing.h"
#include "level/level_io.h"
#include "reflect/trace.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"
#include "world/fixed_step.h"
#include "world/world.h"

namespace tarn::viewer {

namespace {

// The window's key for effect k of kWaterEffectFlags: 1-9 for the first nine, 0 for the
// tenth, then F2, F3, ... (F1 is the HUD's); effect_key_name is what the HUD shows for it.
int effect_key(size_t k) {
  if (k < 9) return GLFW_KEY_1 + static_cast<int>(k);
  if (k == 9) return GLFW_KEY_0;
  return GLFW_KEY_F2 + static_cast<int>(k - 10);
}
std::string effect_key_name(size_t k) {
  if (k < 9) return std::to_string(k + 1);
  if (k == 9) return "0";
  return "F" + std::to_string(k - 8);
}

using apps::report;

// A ripple from a click or --drop: a bump this wide and high, clearly visible from the
// default views, that the simulation spreads as a ring.
constexpr float kDropRadiusM = 3.0f;
constexpr float kDropAmplitudeM = 0.8f;
// The viewer draws one view of its world.
constexpr world::ViewId kView = 0;
// A left press and release that moved at most this far is a click, not a drag.
constexpr double kClickSlopPx = 3.0;

// Resident memory in bytes: the second field of /proc/self/statm, in pages. 0 if unreadable.
size_t resident_bytes() {
  std::FILE* statm = std::fopen("/proc/self/statm", "r");
  if (!statm) return 0;
  unsigned long total_pages = 0, resident_pages = 0;
  const int read = std::fscanf(statm, "%lu %lu", &total_pages, &resident_pages);
  std::fclose(statm);
  return read == 2
             ? static_cast<size_t>(resident_pages) * static_cast<size_t>(::sysconf(_SC_PAGESIZE))
             : 0;
}

// --memory-report: resident memory once the warm-up (the first tenth of the frames) is over,
// then every kEveryFrames frames and at the end; the report is the largest growth over the
// warm-up's sample, so a leak shows even if the last sample happens to be low.
class MemoryReport {
 public:
  static constexpr int kEveryFrames = 100;
  explicit MemoryReport(int frames) : warm_up_frames_(std::max(1, frames / 10)) {}
  // Called before frame `frame` is drawn, and with the frame count after the last.
  void sample(int frame) {
    if (frame < warm_up_frames_) return;
    const bool end_of_warm_up = frame == warm_up_frames_;
    if (!end_of_warm_up && (frame - warm_up_frames_) % kEveryFrames != 0 && frame != last_) return;
    const size_t now = resident_bytes();
    if (end_of_warm_up) warm_bytes_ = now;
    peak_bytes_ = std::max(peak_bytes_, now);
    end_bytes_ = now;
    last_frame_ = frame;
  }
  void set_last(int frames) { last_ = frames; }
  std::string line() const {
    auto mb = [](size_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); };
    const double growth = warm_bytes_ > 0 ? 100.0 * (mb(peak_bytes_) / mb(warm_bytes_) - 1.0) : 0.0;
    char text[256];
    std::snprintf(text, sizeof text,
                  "resident memory: %.1f MB after %d warm-up frame(s), %.1f MB at frame %d, "
                  "largest %.1f MB: growth %+.2f %%",
                  mb(warm_bytes_), warm_up_frames_, mb(end_bytes_), last_frame_, mb(peak_bytes_),
                  growth);
    return text;
  }

 private:
  int warm_up_frames_;
  int last_ = -1;
  int last_frame_ = 0;
  size_t warm_bytes_ = 0, peak_bytes_ = 0, end_bytes_ = 0;
};

// The overlay's memory of recent frames, for its plots and capture flashes.
struct OverlayHistory {
  static constexpr int kFrames = 240;
  std::array<float, kFrames> captures{};
  std::array<float, kFrames> frame_ms{};
  int next = 0;
  std::map<int, double> last_capture_s;  // group id → when it was last captured

  void record(const reflect::CapturePlan& plan, double frame_ms_now, double now_s) {
    captures[static_cast<size_t>(next)] = static_cast<float>(plan.captured_groups.size());
    frame_ms[static_cast<size_t>(next)] = static_cast<float>(frame_ms_now);
    next = (next + 1) % kFrames;
    for (int group : plan.captured_groups)
      last_capture_s[group] = now_s;
  }
};

// Where the camera comes from each frame.
enum class CameraMode { kOrbit, kFly, kPath };

struct ViewState {
  CameraMode mode = CameraMode::kOrbit;
  OrbitRig orbit;
  FlyRig fly;
  std::string path_name;
  double path_start_s = 0.0;
  float fly_speed_m_s = 20.0f;
  bool hud = true;
  bool overlay = false;  // the reflection scheduler's overlay (O)
  double scroll = 0.0;   // wheel steps since last frame (from the GLFW callback)
  glm::dvec2 last_cursor_px{0.0};
  bool left_was_down = false;
  // Clicks come from the button callback, in event order and at the cursor position of the
  // release, so several clicks within one slow frame each land where they were made.
  std::optional<glm::dvec2> press_px;  // where the left button went down (callback)
  bool left_down = false;              // the left button's state after the last event
  int left_presses = 0;                // presses since the last frame read them
  std::vector<glm::dvec2> clicks_px;   // clicks to handle this frame (window pixels)
  // Shortcut presses not yet handled, from the key callback: a tap shorter than a frame and
  // two taps in successive frames both count.
  std::array<int, GLFW_KEY_LAST + 1> key_presses{};
};

// True once per press of a key, one press a frame (a second waits for the next frame), unless
// ImGui has the keyboard.
bool key_pressed(ViewState& view, int key) {
  int& presses = view.key_presses[static_cast<size_t>(key)];
  if (presses == 0) return false;
  --presses;
  return !ImGui::GetIO().WantCaptureKeyboard;
}

class Viewer {
 public:
  Viewer(const ViewerOptions& options, LoadedLevel loaded)
      : options_(options), loaded_(std::move(loaded)) {}

  // The --drop ripples, dropped before frame 0 is drawn (headless and window alike).
  void drop_initial_ripples(world::World& world) const {
    for (const DropPoint& point : options_.drops) {
      if (!world.drop(glm::vec2(point.x_m, point.z_m), kDropRadiusM, kDropAmplitudeM)) {
        std::fprintf(stderr, "warning: --drop %g,%g is not on free water of any surface\n",
                     static_cast<double>(point.x_m), static_cast<double>(point.z_m));
      }
    }
  }

  const Level& level() const { return loaded_.level; }
  world::WorldOptions world_options() const {
    world::WorldOptions options;
    options.water.wave_surfaces_on_gpu = options_.gpu_water;
    options.level_folder = loaded_.folder;  // the props' assets are relative to it
    return options;
  }
  float far_m() const { return far_plane_for(level().terrain); }

  // The command line's overrides of the level's schedule and effects, the exposure and the
  // terrain's error bound.
  void configure(world::World& world, render::SceneRenderer& scene) const {
    scene.set_exposure(options_.exposure);
    scene.set_terrain_error_px(options_.terrain_error_px);
    scene.set_water_lod_px(options_.water_lod_px);
    world.set_schedule(options_.schedule.applied_to(world.schedule()));
    world.set_measured_occlusion(!options_.no_occlusion);
    // Headless runs are repeatable: the occlusion counts a plan uses are waited for.
    scene.set_occlusion_readback_waits(options_.headless);
    RenderSettings settings = world.render_settings();
    if (options_.effects) settings.effects = *options_.effects;
    world.set_render_settings(settings);
    if (options_.heights_view_m) scene.set_heights_view(*options_.heights_view_m);
    scene.set_reflection_lookup(options_.reflection_march ? render::ReflectionLookup::kMarch
                                                          : render::ReflectionLookup::kPlain);
  }

  CameraState camera_at(const ViewState& view, double t_s, float aspect) const {
    switch (view.mode) {
      case CameraMode::kPath:
        return camera_on_path(level().cameras.at(view.path_name), t_s - view.path_start_s, aspect,
                              far_m());
      case CameraMode::kFly:
        return view.fly.camera(kDefaultFovYDeg, aspect, far_m());
      case CameraMode::kOrbit:
        break;
    }
    return view.orbit.camera(kDefaultFovYDeg, aspect, far_m());
  }

  ViewState initial_view(float aspect) const {
    ViewState view;
    view.orbit = frame_whole_terrain(level().terrain, kDefaultFovYDeg, aspect);
    view.fly_speed_m_s =
        static_cast<float>(std::max(level().terrain.size_m.x, level().terrain.size_m.y)) / 20.0f;
    if (options_.camera) {
      view.mode = CameraMode::kPath;
      view.path_name = *options_.camera;
    }
    return view;
  }

  int run_headless();
  int run_window();

 private:
  Status save_screenshot(const gl::RenderTarget& target, const std::string& path) const {
    return render::write_png_rgb8(path, target.width(), target.height(), target.read_rgb8());
  }
  // --sequence: the folder exists (made if need be) before the first frame is drawn.
  Status prepare_sequence() const {
    if (!options_.sequence_dir) return Ok{};
    std::error_code error;
    std::filesystem::create_directories(*options_.sequence_dir, error);
    if (error)
      return Error{*options_.sequence_dir, "", "cannot create the folder: " + error.message()};
    return Ok{};
  }
  // Where frame N of the --sequence goes, or none when it is not one of them.
  std::optional<std::string> sequence_path(int frame) const {
    if (!options_.sequence_dir || frame % options_.sequence_every != 0) return std::nullopt;
    char name[32];
    std::snprintf(name, sizeof name, "frame-%05d.png", frame);
    return (std::filesystem::path(*options_.sequence_dir) / name).string();
  }
  void handle_input(GLFWwindow* window, ViewState& view, double dt_s);
  void draw_hud(const ViewState& view, double frame_ms, double fps,
                const RenderSettings& settings) const;
  void draw_overlay(const world::World& world, const render::SceneRenderer& scene,
                    const OverlayHistory& history, double now_s) const;

  const ViewerOptions& options_;
  LoadedLevel loaded_;
};

int Viewer::run_headless() {
  if (Status ready = prepare_sequence(); !ready) return report(ready.error());
  auto context = gl::HeadlessContext::create();
  if (!context) return report(context.error());
  world::PropAssets assets;
  auto world = world::World::create(level(), assets, world_options());
  if (!world) return report(world.error());
  auto scene = render::SceneRenderer::create(level(), assets, loaded_.folder);
  if (!scene) return report(scene.error());
  configure(*world, *scene);
  gl::RenderTarget target(options_.width, options_.height);
  const float aspect = static_cast<float>(options_.width) / static_cast<float>(options_.height);
  const ViewState view = initial_view(aspect);
  const int frames = options_.frames.value_or(1);
  const double dt_s = options_.dt_s.value_or(kDefaultHeadlessDtS);

  const auto start = std::chrono::steady_clock::now();
  drop_initial_ripples(*world);
  std::ostringstream trace;
  MemoryReport memory(frames);
  memory.set_last(frames);
  for (int frame = 0; frame < frames; ++frame) {
    if (options_.memory_report) memory.sample(frame);
    const double t_s = frame * dt_s;   // fixed steps: the same command gives the same image
    if (frame > 0) world->step(dt_s);  // frame k shows the water after k steps
    if (Status drawn =
            render::render_view(*world, kView, camera_at(view, t_s, aspect), t_s, *scene, target);
        !drawn) {
      return report(drawn.error());
    }
    if (const auto path = sequence_path(frame)) {
      if (Status saved = save_screenshot(target, *path); !saved) return report(saved.error());
    }
    if (options_.trace_jsonl)
      trace << reflect::trace_line(frame, t_s, *world->last_plan(kView)) << "\n";
  }
  glFinish();
  if (options_.trace_jsonl) {
    if (Status written = reflect::write_trace_file(*options_.trace_jsonl, trace.str()); !written) {
      return report(written.error());
    }
  }
  const double total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %d frame(s) at %dx%d, %.1f ms per frame (%s), %s\n", level().name.c_str(),
              frames, options_.width, options_.height, total_ms / frames,
              gl::describe_current_context().c_str(),
              gl::describe_gl_errors((*context)->gl_errors()).c_str());
  if (options_.memory_report) {
    memory.sample(frames);
    std::printf("%s\n", memory.line().c_str());
  }
  if (Status clean = gl::check_no_gl_errors((*context)->gl_errors()); !clean) {
    return report(clean.error());
  }
  if (options_.screenshot_png) {
    if (Status saved = save_screenshot(target, *options_.screenshot_png); !saved) {
      return report(saved.error());
    }
    std::printf("wrote %s\n", options_.screenshot_png->c_str());
  }
  return 0;
}

void Viewer::handle_input(GLFWwindow* window, ViewState& view, double dt_s) {
  const ImGuiIO& io = ImGui::GetIO();
  glm::dvec2 cursor_px{0.0};
  glfwGetCursorPos(window, &cursor_px.x, &cursor_px.y);
  const auto dx = static_cast<float>(cursor_px.x - view.last_cursor_px.x);
  const auto dy = static_cast<float>(cursor_px.y - view.last_cursor_px.y);
  view.last_cursor_px = cursor_px;
  const bool mouse_free = !io.WantCaptureMouse;
  // Dragging rotates the camera by the cursor's motion while the button stays down: down at
  // the last frame, down now, and not pressed again in between (two quick clicks within a
  // slow frame are not a drag from one to the other).
  const bool left_held =
      mouse_free && view.left_was_down && view.left_down && view.left_presses == 0;
  view.left_was_down = mouse_free && view.left_down;
  view.left_presses = 0;
  const bool pan =
      mouse_free && (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                     glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS);
  const float scroll = mouse_free ? static_cast<float>(view.scroll) : 0.0f;
  view.scroll = 0.0;
  constexpr float kRadPerPixel = 0.005f;

  if (view.mode == CameraMode::kOrbit) {
    if (left_held) view.orbit.rotate(-dx * kRadPerPixel, dy * kRadPerPixel);
    if (pan) {
      const float m_per_px = view.orbit.distance_m * 0.0015f;
      view.orbit.pan(-dx * m_per_px, dy * m_per_px);
    }
    if (scroll != 0.0f) view.orbit.zoom(std::pow(0.88f, scroll));
  } else if (view.mode == CameraMode::kFly) {
    if (left_held || pan) view.fly.rotate(-dx * kRadPerPixel, dy * kRadPerPixel);
    if (scroll != 0.0f)
      view.fly_speed_m_s = std::clamp(view.fly_speed_m_s * std::pow(1.2f, scroll), 0.5f, 2000.0f);
    if (!io.WantCaptureKeyboard) {
      auto down = [&](int key) { return glfwGetKey(window, key) == GLFW_PRESS ? 1.0f : 0.0f; };
      const float fast = down(GLFW_KEY_LEFT_SHIFT) > 0.0f ? 4.0f : 1.0f;
      const glm::vec3 move(down(GLFW_KEY_D) - down(GLFW_KEY_A), down(GLFW_KEY_E) - down(GLFW_KEY_Q),
                           down(GLFW_KEY_W) - down(GLFW_KEY_S));
      view.fly.move(move * view.fly_speed_m_s * fast * static_cast<float>(dt_s));
    }
  }
}

void Viewer::draw_hud(const ViewState& view, double frame_ms, double fps,
                      const RenderSettings& settings) const {
  if (!view.hud) return;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.55f);
  ImGui::Begin("HUD", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav);
  ImGui::Text("%s", level().name.c_str());
  ImGui::Text("%.1f fps  %.2f ms", fps, frame_ms);
  const char* mode = view.mode == CameraMode::kOrbit ? "orbit"
                     : view.mode == CameraMode::kFly ? "fly"
                                                     : "path";
  if (view.mode == CameraMode::kPath) {
    ImGui::Text("camera: path '%s'", view.path_name.c_str());
  } else {
    ImGui::Text("camera: %s", mode);
  }
  ImGui::TextDisabled("Tab orbit/fly  C camera paths  R reset  F1 HUD  O reflections overlay");
  std::string effects;
  for (size_t k = 0; k < kWaterEffectFlags.size(); ++k) {
    effects += effect_key_name(k) + (settings.effects.*kWaterEffectFlags[k].flag ? "+" : "-") + " ";
  }
  ImGui::TextDisabled("effects %s  H heights  F12 screenshot  Esc quit", effects.c_str());
  ImGui::End();
}

int Viewer::run_window() {
  if (Status ready = prepare_sequence(); !ready) return report(ready.error());
  auto window =
      gl::Window::create(options_.width, options_.height, "tarn-viewer — " + level().name);
  if (!window) return report(window.error());
  GLFWwindow* handle = (*window)->handle();
  world::PropAssets assets;
  auto world = world::World::create(level(), assets, world_options());
  if (!world) return report(world.error());
  auto scene = render::SceneRenderer::create(level(), assets, loaded_.folder);
  if (!scene) return report(scene.error());
  configure(*world, *scene);

  int fb_width = 0, fb_height = 0;
  (*window)->framebuffer_size(fb_width, fb_height);
  auto target = std::make_unique<gl::RenderTarget>(std::max(fb_width, 1), std::max(fb_height, 1));
  ViewState view =
      initial_view(static_cast<float>(fb_width) / static_cast<float>(std::max(fb_height, 1)));

  glfwGetCursorPos(handle, &view.last_cursor_px.x, &view.last_cursor_px.y);
  // A tap shorter than a frame (llvmpipe frames can take 100 ms) must still move the fly
  // camera: sticky keys keep a press readable until glfwGetKey has seen it. Shortcuts are
  // counted by the key callback instead.
  glfwSetInputMode(handle, GLFW_STICKY_KEYS, GLFW_TRUE);
  // The same for the right and middle buttons (pan); the left one is read from its callback.
  glfwSetInputMode(handle, GLFW_STICKY_MOUSE_BUTTONS, GLFW_TRUE);
  // Callbacks installed before ImGui's are chained by it.
  glfwSetWindowUserPointer(handle, &view);
  glfwSetKeyCallback(handle, [](GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS || key < 0 || key > GLFW_KEY_LAST) return;
    ++static_cast<ViewState*>(glfwGetWindowUserPointer(w))->key_presses[static_cast<size_t>(key)];
  });
  glfwSetScrollCallback(handle, [](GLFWwindow* w, double, double y) {
    static_cast<ViewState*>(glfwGetWindowUserPointer(w))->scroll += y;
  });
  // A click is a press and release that barely moved and that ImGui did not take.
  glfwSetMouseButtonCallback(handle, [](GLFWwindow* w, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;

    auto& state = *static_cast<ViewState*>(glfwGetWindowUserPointer(w));
    glm::dvec2 cursor_px{0.0};
    glfwGetCursorPos(w, &cursor_px.x, &cursor_px.y);
    state.left_down = action == GLFW_PRESS;
    if (action == GLFW_PRESS) ++state.left_presses;
    if (action == GLFW_PRESS) {
      state.press_px =
          ImGui::GetIO().WantCaptureMouse ? std::nullopt : std::optional<glm::dvec2>(cursor_px);
    } else if (action == GLFW_RELEASE && state.press_px) {
      if (glm::length(cursor_px - *state.press_px) <= kClickSlopPx) {
        state.clicks_px.push_back(cursor_px);
      }
      state.press_px.reset();
    }
  });
  std::optional<imgui_layer::ImGuiLayer> imgui;
  imgui.emplace(handle);

  std::vector<std::string> path_names;
  for (const auto& [name, path] : level().cameras)
    path_names.push_back(name);
  int screenshot_count = 0;
  auto pressed = [&](int key) { return key_pressed(view, key); };

  // With --dt every frame takes one step of it, as headless runs do; otherwise the water
  // takes fixed 1/60 s steps for the time that passed.
  world::FixedStep water_clock;
  drop_initial_ripples(*world);
  std::ostringstream trace;
  OverlayHistory history;
  view.overlay = options_.overlay;

  int exit_code = 0;
  const auto start = std::chrono::steady_clock::now();
  double last_s = 0.0, sim_time_s = 0.0, frame_ms = 0.0, fps = 0.0;
  for (int frame = 0; !(*window)->should_close(); ++frame) {
    if (options_.frames && frame >= *options_.frames) break;
    glfwPollEvents();
    const double now_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double real_dt_s = frame == 0 ? 0.0 : now_s - last_s;
    last_s = now_s;
    const double dt_s = options_.dt_s.value_or(real_dt_s);
    if (frame > 0) sim_time_s += dt_s;  // frame k shows t = k * dt, as in headless runs
    if (real_dt_s > 0.0) {
      frame_ms = frame_ms * 0.9 + real_dt_s * 1000.0 * 0.1;  // smoothed for reading
      fps = 1000.0 / frame_ms;
    }

    (*window)->framebuffer_size(fb_width, fb_height);
    if (fb_width > 0 && fb_height > 0 &&
        (fb_width != target->width() || fb_height != target->height())) {
      target = std::make_unique<gl::RenderTarget>(fb_width, fb_height);
    }
    const float aspect = static_cast<float>(target->width()) / static_cast<float>(target->height());

    if (pressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(handle, GLFW_TRUE);
    if (pressed(GLFW_KEY_F1)) view.hud = !view.hud;
    if (pressed(GLFW_KEY_O)) view.overlay = !view.overlay;
    if (pressed(GLFW_KEY_H)) {
      const float shown_m =
          options_.heights_view_m.value_or(render::WaterRenderer::kDefaultHeightsViewM);
      scene->set_heights_view(scene->heights_view() > 0.0f ? 0.0f : shown_m);
      std::printf("heights view %s\n", scene->heights_view() > 0.0f ? "on" : "off");
      std::fflush(stdout);
    }
    for (size_t k = 0; k < kWaterEffectFlags.size(); ++k) {
      if (!pressed(effect_key(k))) continue;
      RenderSettings settings = world->render_settings();
      bool& flag = settings.effects.*kWaterEffectFlags[k].flag;
      flag = !flag;
      world->set_render_settings(settings);
      std::printf("%s %s\n", kWaterEffectFlags[k].label().c_str(), flag ? "on" : "off");
      std::fflush(stdout);
    }
    if (pressed(GLFW_KEY_R)) {
      view.orbit = frame_whole_terrain(level().terrain, kDefaultFovYDeg, aspect);
      view.mode = CameraMode::kOrbit;
    }
    if (pressed(GLFW_KEY_TAB)) {
      // Hand the current pose over, so switching never jumps.
      const CameraState current = camera_at(view, sim_time_s, aspect);
      if (view.mode == CameraMode::kOrbit || view.mode == CameraMode::kPath) {
        view.fly.position_m = current.position_m;
        view.fly.yaw_rad = std::atan2(-current.forward.x, -current.forward.z);
        view.fly.pitch_rad = -std::asin(std::clamp(current.forward.y, -1.0f, 1.0f));
        view.mode = CameraMode::kFly;
      } else {
        view.orbit.yaw_rad = view.fly.yaw_rad;
        view.orbit.pitch_rad = view.fly.pitch_rad;
        view.orbit.target_m = current.position_m + current.forward * view.orbit.distance_m;
        view.mode = CameraMode::kOrbit;
      }
    }
    if (pressed(GLFW_KEY_C) && !path_names.empty()) {
      auto it = std::find(path_names.begin(), path_names.end(), view.path_name);
      const bool next_exists =
          view.mode == CameraMode::kPath && it != path_names.end() && it + 1 != path_names.end();
      view.path_name = next_exists ? *(it + 1) : path_names.front();
      view.mode = CameraMode::kPath;
      view.path_start_s = sim_time_s;
    }
    handle_input(handle, view, dt_s);

    const CameraState camera = camera_at(view, sim_time_s, aspect);
    for (const glm::dvec2 click_px : view.clicks_px) {
      // Window pixels (top-left origin) to normalised device coordinates.
      int window_w = 0, window_h = 0;
      glfwGetWindowSize(handle, &window_w, &window_h);
      const glm::vec2 ndc(static_cast<float>(2.0 * click_px.x / std::max(window_w, 1) - 1.0),
                          static_cast<float>(1.0 - 2.0 * click_px.y / std::max(window_h, 1)));
      if (auto hit = world->pick_water(world::ray_through_ndc(camera, ndc))) {
        world->drop(glm::vec2(hit->point_m.x, hit->point_m.z), kDropRadiusM, kDropAmplitudeM);
        const int id = hit->surface_id;
        const WaterSurface* surface = level().water.find(id);
        // A line per ripple: from far away a ripple is only a few pixels, so say where it went.
        std::printf("ripple at (%.1f, %.1f) m on %s\n", static_cast<double>(hit->point_m.x),
                    static_cast<double>(hit->point_m.z), surface ? surface->name.c_str() : "water");
        std::fflush(stdout);
      }
    }
    view.clicks_px.clear();
    if (options_.dt_s) {
      if (frame > 0) world->step(*options_.dt_s);
    } else {
      for (int s = water_clock.advance(real_dt_s); s > 0; --s)
        world->step(water_clock.step_s);
    }

    if (Status drawn = render::render_view(*world, kView, camera, sim_time_s, *scene, *target);
        !drawn) {
      return report(drawn.error());
    }
    history.record(*world->last_plan(kView), frame_ms, sim_time_s);
    if (options_.trace_jsonl) {
      trace << reflect::trace_line(frame, sim_time_s, *world->last_plan(kView)) << "\n";
    }
    const bool last_frame = options_.frames && frame + 1 == *options_.frames;
    if (options_.screenshot_png && last_frame) {
      if (Status saved = save_screenshot(*target, *options_.screenshot_png); !saved) {
        report(saved.error());
      }
    }
    if (pressed(GLFW_KEY_F12)) {
      const std::string name = "tarn-screenshot-" + std::to_string(++screenshot_count) + ".png";
      if (Status saved = save_screenshot(*target, name); saved) {
        std::printf("wrote %s\n", name.c_str());
      } else {
        report(saved.error());
      }
    }

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_width, fb_height);
    target->blit_to(0, fb_width, fb_height);
    imgui->begin_frame();
    draw_hud(view, frame_ms, fps, world->render_settings());
    if (view.overlay) draw_overlay(*world, *scene, history, sim_time_s);
    imgui->end_frame();
    // A minimised window can have no pixels: that frame of the sequence is left out.
    if (const auto path = sequence_path(frame); path && fb_width > 0 && fb_height > 0) {
      // What the window shows, HUD and overlay included, read before the swap.
      const Status saved = render::write_png_rgb8(
          *path, fb_width, fb_height, gl::read_framebuffer_rgb8(0, GL_BACK, fb_width, fb_height));
      if (!saved) {
        exit_code = report(saved.error());
        break;
      }
    }
    (*window)->swap_buffers();
  }

  imgui.reset();
  if (options_.trace_jsonl) {
    if (Status written = reflect::write_trace_file(*options_.trace_jsonl, trace.str()); !written) {
      return report(written.error());
    }
  }
  if (Status clean = gl::check_no_gl_errors((*window)->gl_errors()); !clean) {
    return report(clean.error());
  }
  return exit_code;
}

void Viewer::draw_overlay(const world::World& world, const render::SceneRenderer& scene,
                          const OverlayHistory& history, double now_s) const {
  const reflect::CapturePlan& plan = *world.last_plan(kView);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 10.0f, 10.0f), ImGuiCond_Always,
                          ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("Reflections", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav);
  const reflect::ScheduleOptions& schedule = world.schedule();
  ImGui::Text("policy %s, %d captures/frame%s", to_string(schedule.policy),
              schedule.budget.captures_per_frame, schedule.interpolate ? "" : ", no interp");
  ImGui::Text("captured now: %zu   predicted %.2f ms   GPU %.2f ms", plan.captured_groups.size(),
              plan.predicted_ms, scene.last_capture_gpu_ms());
  // Bars are priorities relative to the largest this frame; a captured group flashes and
  // fades over 0.4 s, so the order in which groups refresh can be watched.
  double top = 1e-9;
  for (const reflect::GroupPlan& g : plan.groups)
    top = std::max(top, g.priority + g.grade);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (const reflect::GroupPlan& g : plan.groups) {
    const WaterSurface* surface = level().water.find(g.id);
    const auto captured = history.last_capture_s.find(g.id);
    const double since_s =
        captured == history.last_capture_s.end() ? 1e9 : now_s - captured->second;
    const float flash = static_cast<float>(std::clamp(1.0 - since_s / 0.4, 0.0, 1.0));
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float width = 160.0f, height = ImGui::GetTextLineHeight();
    const auto fill = static_cast<float>((g.captured ? 1.0 : g.priority / top) * width);
    const ImU32 color =
        !g.visible
            ? IM_COL32(90, 90, 90, 255)
            : ImGui::GetColorU32(ImVec4(0.25f + 0.75f * flash, 0.55f + 0.45f * flash, 0.9f, 1.0f));
    draw->AddRectFilled(at, ImVec2(at.x + width, at.y + height), IM_COL32(30, 30, 30, 200));
    draw->AddRectFilled(at, ImVec2(at.x + std::max(fill, 1.0f), at.y + height), color);
    ImGui::Dummy(ImVec2(width, height));
    ImGui::SameLine();
    ImGui::Text("%-12s w %.2f  grade %.3f", surface ? surface->name.c_str() : "?", g.blend.w,
                g.grade);
  }
  // The ring buffers start at `next`; ImGui's plots take an offset for exactly that.
  ImGui::PlotHistogram(
      "captures", history.captures.data(), OverlayHistory::kFrames, history.next, nullptr, 0.0f,
      1.25f * static_cast<float>(std::max(1, schedule.budget.captures_per_frame)), ImVec2(240, 40));
  ImGui::PlotLines("frame ms", history.frame_ms.data(), OverlayHistory::kFrames, history.next,
                   nullptr, 0.0f, FLT_MAX, ImVec2(240, 40));
  ImGui::End();
}

}  // namespace

int run_viewer(const ViewerOptions& options) {
  auto loaded = load_level(options.level_path);
  if (!loaded) return report(loaded.error());
  for (const std::string& warning : loaded->warnings) {
    std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
  if (options.camera) {
    auto path = apps::find_camera_path(loaded->level, options.level_path, *options.camera);
    if (!path) return report(path.error());
  }
  Viewer viewer(options, std::move(*loaded));
  return options.headless ? viewer.run_headless() : viewer.run_window();
}

}  // namespace tarn::viewer
