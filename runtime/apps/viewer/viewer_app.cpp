#include "viewer/viewer_app.h"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "gl/gl_context.h"
#include "gl/render_target.h"
#include "level/framing.h"
#include "level/level_io.h"
#include "render/fixed_step.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"

namespace tarn::viewer {

namespace {

int report(const Error& error) {
  std::fprintf(stderr, "error: %s\n", error.message().c_str());
  return 1;
}

// A ripple from a click or --drop: a bump this wide and high, clearly visible from the
// default views, that the simulation spreads as a ring.
constexpr float kDropRadiusM = 3.0f;
constexpr float kDropAmplitudeM = 0.8f;
// A left press and release that moved at most this far is a click, not a drag.
constexpr double kClickSlopPx = 3.0;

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
  double scroll = 0.0;  // wheel steps since last frame (from the GLFW callback)
  glm::dvec2 last_cursor_px{0.0};
  bool left_was_down = false;
  glm::dvec2 press_px{0.0};            // where the left button went down
  double press_travel_px = 0.0;        // furthest the cursor got from there while down
  std::optional<glm::dvec2> click_px;  // a click to handle this frame (window pixels)
  std::array<bool, GLFW_KEY_LAST + 1> key_was_down{};  // for edge-triggered shortcuts
};

// True on the frame a key goes down, unless ImGui has the keyboard.
bool key_pressed(GLFWwindow* window, ViewState& view, int key) {
  const bool down = glfwGetKey(window, key) == GLFW_PRESS;
  const bool edge = down && !view.key_was_down[static_cast<size_t>(key)];
  view.key_was_down[static_cast<size_t>(key)] = down;
  return edge && !ImGui::GetIO().WantCaptureKeyboard;
}

class Viewer {
 public:
  Viewer(const ViewerOptions& options, LoadedLevel loaded)
      : options_(options), loaded_(std::move(loaded)) {}

  // The --drop ripples, dropped before frame 0 is drawn (headless and window alike).
  void drop_initial_ripples(render::SceneRenderer& scene) const {
    for (const DropPoint& point : options_.drops) {
      if (!scene.drop(glm::vec2(point.x_m, point.z_m), kDropRadiusM, kDropAmplitudeM)) {
        std::fprintf(stderr, "warning: --drop %g,%g is not on free water of any surface\n",
                     static_cast<double>(point.x_m), static_cast<double>(point.z_m));
      }
    }
  }

  const Level& level() const { return loaded_.level; }
  render::SceneOptions scene_options() const {
    render::SceneOptions scene;
    scene.water.backend =
        options_.gpu_water ? render::WaterBackend::kGpu : render::WaterBackend::kCpu;
    scene.level_folder = loaded_.folder;  // the props' assets are relative to it
    return scene;
  }
  float far_m() const { return far_plane_for(level().terrain); }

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
  void handle_input(GLFWwindow* window, ViewState& view, double dt_s);
  void draw_hud(const ViewState& view, double frame_ms, double fps) const;

  const ViewerOptions& options_;
  LoadedLevel loaded_;
};

int Viewer::run_headless() {
  auto context = gl::HeadlessContext::create();
  if (!context) return report(context.error());
  auto scene = render::SceneRenderer::create(level(), scene_options());
  if (!scene) return report(scene.error());
  scene->set_exposure(options_.exposure);
  gl::RenderTarget target(options_.width, options_.height);
  const float aspect = static_cast<float>(options_.width) / static_cast<float>(options_.height);
  const ViewState view = initial_view(aspect);
  const int frames = options_.frames.value_or(1);
  const double dt_s = options_.dt_s.value_or(kDefaultHeadlessDtS);

  const auto start = std::chrono::steady_clock::now();
  drop_initial_ripples(*scene);
  for (int frame = 0; frame < frames; ++frame) {
    const double t_s = frame * dt_s;         // fixed steps: the same command gives the same image
    if (frame > 0) scene->step_water(dt_s);  // frame k shows the water after k steps
    scene->render({camera_at(view, t_s, aspect), t_s}, target);
  }
  glFinish();
  const double total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %d frame(s) at %dx%d, %.1f ms per frame (%s)\n", level().name.c_str(), frames,
              options_.width, options_.height, total_ms / frames,
              gl::describe_current_context().c_str());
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
  const bool left = mouse_free && glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  // A click is a press and release that barely moved; dragging rotates the camera instead,
  // by the cursor's motion while the button stays down (not the motion before the press:
  // with sticky buttons a whole click can fall between two frames).
  const bool left_held = left && view.left_was_down;
  view.click_px.reset();
  if (left && !view.left_was_down) {
    view.press_px = cursor_px;
    view.press_travel_px = 0.0;
  } else if (left) {
    view.press_travel_px = std::max(view.press_travel_px, glm::length(cursor_px - view.press_px));
  } else if (view.left_was_down && view.press_travel_px <= kClickSlopPx) {
    view.click_px = cursor_px;
  }
  view.left_was_down = left;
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

void Viewer::draw_hud(const ViewState& view, double frame_ms, double fps) const {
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
  ImGui::TextDisabled("Tab orbit/fly  C camera paths  R reset  F1 HUD  F12 screenshot  Esc quit");
  ImGui::End();
}

int Viewer::run_window() {
  auto window =
      gl::Window::create(options_.width, options_.height, "tarn-viewer — " + level().name);
  if (!window) return report(window.error());
  GLFWwindow* handle = (*window)->handle();
  auto scene = render::SceneRenderer::create(level(), scene_options());
  if (!scene) return report(scene.error());
  scene->set_exposure(options_.exposure);

  int fb_width = 0, fb_height = 0;
  (*window)->framebuffer_size(fb_width, fb_height);
  auto target = std::make_unique<gl::RenderTarget>(std::max(fb_width, 1), std::max(fb_height, 1));
  ViewState view =
      initial_view(static_cast<float>(fb_width) / static_cast<float>(std::max(fb_height, 1)));

  glfwGetCursorPos(handle, &view.last_cursor_px.x, &view.last_cursor_px.y);
  // A tap shorter than a frame (llvmpipe frames can take 100 ms) must still count: sticky
  // keys keep a press readable until glfwGetKey has seen it.
  glfwSetInputMode(handle, GLFW_STICKY_KEYS, GLFW_TRUE);
  glfwSetInputMode(handle, GLFW_STICKY_MOUSE_BUTTONS, GLFW_TRUE);  // so is a quick click
  // Callbacks installed before ImGui's are chained by it.
  glfwSetWindowUserPointer(handle, &view);
  glfwSetScrollCallback(handle, [](GLFWwindow* w, double, double y) {
    static_cast<ViewState*>(glfwGetWindowUserPointer(w))->scroll += y;
  });
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(handle, true);
  ImGui_ImplOpenGL3_Init("#version 450 core");

  std::vector<std::string> path_names;
  for (const auto& [name, path] : level().cameras)
    path_names.push_back(name);
  int screenshot_count = 0;
  auto pressed = [&](int key) { return key_pressed(handle, view, key); };

  // With --dt every frame takes one step of it, as headless runs do; otherwise the water
  // takes fixed 1/60 s steps for the time that passed.
  render::FixedStep water_clock;
  drop_initial_ripples(*scene);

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
    if (view.click_px) {
      // Window pixels (top-left origin) to normalised device coordinates.
      int window_w = 0, window_h = 0;
      glfwGetWindowSize(handle, &window_w, &window_h);
      const glm::vec2 ndc(static_cast<float>(2.0 * view.click_px->x / std::max(window_w, 1) - 1.0),
                          static_cast<float>(1.0 - 2.0 * view.click_px->y / std::max(window_h, 1)));
      if (auto hit = scene->water().pick(render::camera_ray(camera, ndc))) {
        scene->drop(glm::vec2(hit->point_m.x, hit->point_m.z), kDropRadiusM, kDropAmplitudeM);
        const int id = scene->water().surfaces()[static_cast<size_t>(hit->surface_index)].id;
        const WaterSurface* surface = level().water.find(id);
        // A line per ripple: from far away a ripple is only a few pixels, so say where it went.
        std::printf("ripple at (%.1f, %.1f) m on %s\n", static_cast<double>(hit->point_m.x),
                    static_cast<double>(hit->point_m.z), surface ? surface->name.c_str() : "water");
        std::fflush(stdout);
      }
    }
    if (options_.dt_s) {
      if (frame > 0) scene->step_water(*options_.dt_s);
    } else {
      for (int s = water_clock.advance(real_dt_s); s > 0; --s)
        scene->step_water(water_clock.step_s);
    }

    scene->render({camera, sim_time_s}, *target);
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
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    draw_hud(view, frame_ms, fps);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    (*window)->swap_buffers();
  }

  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return 0;
}

}  // namespace

int run_viewer(const ViewerOptions& options) {
  auto loaded = load_level(options.level_path);
  if (!loaded) return report(loaded.error());
  for (const std::string& warning : loaded->warnings) {
    std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
  if (options.camera && !loaded->level.cameras.count(*options.camera)) {
    std::string names;
    for (const auto& [name, path] : loaded->level.cameras)
      names += (names.empty() ? "" : ", ") + name;
    return report(Error{level_json_path(options.level_path).string(), "--camera " + *options.camera,
                        "no camera path of that name (the level has: " +
                            (names.empty() ? std::string("none") : names) + ")"});
  }
  Viewer viewer(options, std::move(*loaded));
  return options.headless ? viewer.run_headless() : viewer.run_window();
}

}  // namespace tarn::viewer
