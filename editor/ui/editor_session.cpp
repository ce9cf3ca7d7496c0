#include "ui/editor_session.h"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>  // GetTopMostPopupModal: ImGui 1.86 has no public query for it
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numeric>

#include "imgui_layer/imgui_layer.h"
#include "level/level_io.h"
#include "level_tool/gltf_export.h"
#include "ui/command_ui.h"
#include "world/picking.h"

namespace tarn::editor {

using world::pick_placement;
using world::pick_terrain;
using world::pick_water;
using world::PlacementHit;
using world::Ray;
using world::ray_through_pixel;
using world::TerrainHit;
using world::WaterHit;

namespace {

// While a slider is dragged, the water is rebuilt at most this often (a rebuild re-creates the
// simulation, tens of milliseconds on llvmpipe).
constexpr double kSliderRebuildIntervalS = 0.25;
// Idle frames wait for input at most this long, so timers (autosave, status fade) still run.
constexpr double kIdleWaitS = 0.1;

std::filesystem::path temp_root() {
  std::error_code ec;
  std::filesystem::path root = std::filesystem::temp_directory_path(ec);
  return ec ? std::filesystem::path("/tmp") : root;
}

// "2026-12-16 21:40:03" in local time.
std::string local_time_text(std::filesystem::file_time_type time) {
  const std::time_t seconds =
      std::chrono::system_clock::to_time_t(std::chrono::file_clock::to_sys(time));
  std::tm parts{};
  localtime_r(&seconds, &parts);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &parts);
  return text;
}

bool same_camera(const CameraState& a, const CameraState& b) {
  return a.position_m == b.position_m && a.forward == b.forward && a.up == b.up &&
         a.fov_y_deg == b.fov_y_deg && a.aspect == b.aspect && a.far_m == b.far_m &&
         a.near_m == b.near_m;
}

bool any_popup_open() {
  return ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
}

// A modal dialog takes the keys; an open menu does not hold them: a command's key still runs
// it, and Esc closes the menu (draw_menu_bar). Under a slow frame a menu's click, Esc and Ctrl+Q
// can all arrive in one frame: keys dropped while any popup was open left the editor ignoring
// Ctrl+Q with a menu open until it was clicked away (found by the random-input run).
bool modal_open() {
  return ImGui::GetTopMostPopupModal() != nullptr;
}

std::vector<InputEvent>& queue_of(GLFWwindow* window) {
  return *static_cast<std::vector<InputEvent>*>(glfwGetWindowUserPointer(window));
}

glm::dvec2 cursor_of(GLFWwindow* window) {
  glm::dvec2 p{0.0};
  glfwGetCursorPos(window, &p.x, &p.y);
  return p;
}

}  // namespace

EditorSession::EditorSession(const EditorOptions& options, std::unique_ptr<gl::Window> window)
    : options_(options),
      window_(std::move(window)),
      handle_(window_->handle()),
      recent_(default_recent_files_path(std::getenv("XDG_CONFIG_HOME"), std::getenv("HOME"))),
      launcher_(executable_folder() / "tarn-viewer"),
      play_scratch_(temp_root()) {
  // Play copies of editors that crashed (only folders this tool marked as its own).
  if (const size_t removed = remove_stale_play_folders(temp_root()); removed > 0)
    std::printf("removed %zu play folder(s) left by editors that did not exit\n", removed);
  session_config_.recovery_root =
      default_recovery_root(std::getenv("XDG_STATE_HOME"), std::getenv("HOME"));
  session_config_.autosave_interval_s = options_.autosave_interval_s;
  // Two editors at once must not share the recovery of their untitled levels.
  session_config_.untitled_recovery_name = "untitled-" + std::to_string(::getpid());
  bind_commands();
}

EditorSession::~EditorSession() = default;

void EditorSession::install_callbacks() {
  // Installed before ImGui's backend, which chains to them. Every event is queued with the
  // cursor position and modifiers of its moment.
  glfwSetWindowUserPointer(handle_, &events_);
  glfwSetKeyCallback(handle_, [](GLFWwindow* w, int key, int, int action, int mods) {
    queue_of(w).push_back({InputEvent::Kind::kKey, key, action, mods, cursor_of(w), 0.0});
  });
  glfwSetMouseButtonCallback(handle_, [](GLFWwindow* w, int button, int action, int mods) {
    queue_of(w).push_back({InputEvent::Kind::kButton, button, action, mods, cursor_of(w), 0.0});
  });
  glfwSetCursorPosCallback(handle_, [](GLFWwindow* w, double x, double y) {
    queue_of(w).push_back({InputEvent::Kind::kMove, 0, 0, 0, {x, y}, 0.0});
  });
  glfwSetScrollCallback(handle_, [](GLFWwindow* w, double, double y) {
    const bool ctrl = glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                      glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    queue_of(w).push_back(
        {InputEvent::Kind::kScroll, 0, 0, ctrl ? GLFW_MOD_CONTROL : 0, cursor_of(w), y});
  });
}

int EditorSession::run() {
  install_callbacks();  // before ImGui's backend, which chains to them
  std::optional<imgui_layer::ImGuiLayer> imgui;
  imgui.emplace(handle_);
  ImGui::GetStyle().WindowRounding = 0.0f;  // the panels tile the window edge to edge

  if (Status loaded = recent_.load(); !loaded)
    set_status("recent files: " + loaded.error().message());
  if (!options_.level_path.empty()) open_level(options_.level_path);
  find_recoveries();

  double last_s = glfwGetTime();
  bool stage_ran = false;  // this frame ran a stage of busy_
  while (!quit_) {
    const bool animating = sim_.playing || drag_ != Drag::kNone || scene_needs_render_ ||
                           !modal_requests_.empty() || busy_.active() ||
                           (document_ && document_->editor().change_count() != scene_change_count_);
    if (animating) {
      glfwPollEvents();
    } else {
      glfwWaitEventsTimeout(kIdleWaitS);
    }
    const double now_s = glfwGetTime();
    const double frame_ms = (now_s - last_s) * 1000.0;
    last_s = now_s;
    // Idle waits are not frame times: only frames that had work to do count, and a frame that
    // ran a stage of an open or save is that work's time, not a frame's.
    if ((animating || !events_.empty()) && !stage_ran) {
      frame_ms_smoothed_ =
          frame_ms_smoothed_ == 0.0 ? frame_ms : frame_ms_smoothed_ * 0.9 + frame_ms * 0.1;
      // The summary covers the most recent frames only, so a long session stays small.
      constexpr size_t kMaxFrameSamples = 100000;
      for (std::vector<double>* samples : {&frame_ms_all_, &frame_ms_painting_}) {
        if (samples->size() >= kMaxFrameSamples)
          samples->erase(samples->begin(), samples->begin() + kMaxFrameSamples / 2);
      }
      frame_ms_all_.push_back(frame_ms);
      if (drag_ == Drag::kStroke) frame_ms_painting_.push_back(frame_ms);
    }

    hold_short_key_taps();
    if (glfwWindowShouldClose(handle_) && !busy_.active()) {  // asked once the work is done
      glfwSetWindowShouldClose(handle_, GLFW_FALSE);
      request(Pending::kQuit);
    }

    int fb_width = 0, fb_height = 0;
    window_->framebuffer_size(fb_width, fb_height);
    imgui->begin_frame();
    viewport_ = layout_viewport();
    stage_ran = run_busy_stage();

    std::vector<InputEvent> events;
    events.swap(events_);
    // Nothing edits the level between the work's stages; releases still end drags.
    if (busy_.active()) {
      std::erase_if(events, [](const InputEvent& event) {
        return event.kind != InputEvent::Kind::kButton || event.action != GLFW_RELEASE;
      });
    }
    handle_events(events);
    fly_camera(frame_ms / 1000.0);
    track_selection();
    report_dropped_undo_steps();
    update_brush_cursor();
    update_spill_preview();

    ImGui::BeginDisabled(busy_.active());
    draw_menu_bar();
    const float top = viewport_.y;
    const float bottom = viewport_.y + viewport_.height;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    draw_tools_and_surfaces_panel({0.0f, top, viewport_.x, bottom - top});
    draw_simulation_and_schedule_panel({viewport_.x + viewport_.width, top,
                                        display.x - viewport_.x - viewport_.width, bottom - top});
    ImGui::EndDisabled();
    if (busy_.active()) set_status(busy_.status_line());
    draw_status_bar({0.0f, bottom, display.x, display.y - bottom});
    draw_help_window(view_.help_open);
    if (!document_ && !busy_.active()) draw_no_level_hint();  // an open says so in the status
    draw_modals();

    if (!busy_.active()) {
      autosave(now_s);
      sync_scene(now_s);
    }
    viewer_running_ = launcher_.reap();
    status_.update(status_causes());
    update_title();

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_width, fb_height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.08f, 0.09f, 0.10f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    render_viewport(fb_width, fb_height);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_width, fb_height);
    imgui->end_frame();
    window_->swap_buffers();
    busy_.frame_shown();
  }

  imgui.reset();
  // A normal exit leaves no recovery copy of a clean document (a dirty one only reaches here
  // through the unsaved-changes question, whose every answer deals with its copy).
  if (document_) {
    if (auto dropped = document_->drop_recovery_if_clean(); !dropped)
      std::fprintf(stderr, "warning: %s\n", dropped.error().message().c_str());
  }

  auto summary = [](std::vector<double> ms) {
    if (ms.empty()) return std::string("none");
    std::sort(ms.begin(), ms.end());
    const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
    char text[128];
    std::snprintf(text, sizeof text, "%zu, mean %.1f ms, median %.1f ms, p95 %.1f ms", ms.size(),
                  mean, ms[ms.size() / 2], ms[std::min(ms.size() - 1, ms.size() * 95 / 100)]);
    return std::string(text);
  };
  std::printf("frames: %s; while painting: %s; world updates: %s; %s\n",
              summary(frame_ms_all_).c_str(), summary(frame_ms_painting_).c_str(),
              summary(world_update_ms_).c_str(),
              gl::describe_gl_errors(window_->gl_errors()).c_str());
  if (Status clean = gl::check_no_gl_errors(window_->gl_errors()); !clean) {
    std::fprintf(stderr, "error: %s\n", clean.error().message().c_str());
    return 1;
  }
  return 0;
}

void EditorSession::hold_short_key_taps() {
  // ImGui 1.86 reads key state, not key events: a tap whose press and release both arrive in
  // one poll (quick fingers, slow llvmpipe frames, xdotool) would never reach a text field as
  // Enter, Backspace or Ctrl+A. Such keys stay down for ImGui for one frame.
  ImGuiIO& io = ImGui::GetIO();
  constexpr int kKeys = static_cast<int>(sizeof io.KeysDown / sizeof io.KeysDown[0]);
  for (int key : held_keys_) {
    if (glfwGetKey(handle_, key) == GLFW_RELEASE) io.KeysDown[key] = false;
  }
  held_keys_.clear();
  for (const InputEvent& event : events_) {
    if (event.kind != InputEvent::Kind::kKey || event.action != GLFW_PRESS) continue;
    if (event.code < 0 || event.code >= kKeys || io.KeysDown[event.code]) continue;
    io.KeysDown[event.code] = true;
    held_keys_.push_back(event.code);
  }
  io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
  io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
  io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
  io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
}

PixelRect EditorSession::layout_viewport() const {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float menu_h = ImGui::GetFrameHeight();
  const float status_h = ImGui::GetFrameHeight() + 6.0f;
  // Side panels take a fixed share of narrow windows and at most 320 px of wide ones.
  const float left_w = std::min(320.0f, std::floor(display.x * 0.25f));
  const float right_w = std::min(300.0f, std::floor(display.x * 0.23f));
  return {left_w, menu_h, std::max(display.x - left_w - right_w, 16.0f),
          std::max(display.y - menu_h - status_h, 16.0f)};
}

// --- Input ---

void EditorSession::handle_events(const std::vector<InputEvent>& events) {
  // Modal dialogs answer Esc and Enter from the events, not ImGui's key-down state, so a key
  // whose release went to another window (the viewer, say) cannot keep closing them.
  escape_pressed_ = enter_pressed_ = false;
  for (const InputEvent& event : events) {
    if (event.kind == InputEvent::Kind::kKey && event.action == GLFW_PRESS) {
      escape_pressed_ = escape_pressed_ || event.code == GLFW_KEY_ESCAPE;
      enter_pressed_ =
          enter_pressed_ || event.code == GLFW_KEY_ENTER || event.code == GLFW_KEY_KP_ENTER;
    }
    if (event.kind == InputEvent::Kind::kButton && event.action == GLFW_PRESS &&
        event.code == GLFW_MOUSE_BUTTON_LEFT)
      note_left_press(event.cursor_px);
    switch (event.kind) {
      case InputEvent::Kind::kKey:
        if (event.action != GLFW_RELEASE) handle_key(event);
        break;
      case InputEvent::Kind::kButton:
        handle_viewport_button(event);
        break;
      case InputEvent::Kind::kMove:
        handle_viewport_move(event.cursor_px);
        break;
      case InputEvent::Kind::kScroll:
        handle_scroll(event);
        break;
    }
  }
}

void EditorSession::handle_key(const InputEvent& event) {
  if (modal_open()) return;  // a modal takes its keys through ImGui
  if (drag_ == Drag::kFly && is_fly_key(event.code)) return;  // flying, not picking a tool
  // Keys typed into a text field are the field's, except the commands that say otherwise.
  commands_.press(chord_from_glfw(event.code, event.mods), event.action == GLFW_REPEAT,
                  ImGui::GetIO().WantTextInput);
}

void EditorSession::bind_commands() {
  auto has_document = [this] { return document_.has_value(); };
  for (const auto& [id, tool] : kToolCommands) {
    commands_.bind(id, {.run = [this, tool] { tools_.tool = tool; },
                        .checked = [this, tool] { return tools_.tool == tool; }});
  }
  commands_.bind(CommandId::kBrushSmaller,
                 {.run = [this] { tools_.scale_brush(1.0 / ToolState::kBrushStep); }});
  commands_.bind(CommandId::kBrushLarger,
                 {.run = [this] { tools_.scale_brush(ToolState::kBrushStep); }});
  commands_.bind(CommandId::kTopDown, {.run = [this] { camera_.set_top_down(!camera_.top_down()); },
                                       .checked = [this] { return camera_.top_down(); }});
  commands_.bind(CommandId::kResetView, {.run =
                                             [this] {
                                               camera_.frame(document_->level().terrain,
                                                             viewport_.width / viewport_.height);
                                             },
                                         .enabled = has_document});
  commands_.bind(CommandId::kFrameSelected,
                 {.run = [this] { frame_selected(); }, .enabled = has_document});
  commands_.bind(CommandId::kMaskTint, {.run = [this] { view_.show_mask = !view_.show_mask; },
                                        .checked = [this] { return view_.show_mask; }});
  commands_.bind(CommandId::kHeightsView, {.run =
                                               [this] {
                                                 view_.show_heights = !view_.show_heights;
                                                 scene_needs_render_ = true;
                                               },
                                           .checked = [this] { return view_.show_heights; }});
  commands_.bind(CommandId::kTerrainView, {.run = [this] { view_.terrain.on = !view_.terrain.on; },
                                           .checked = [this] { return view_.terrain.on; }});
  commands_.bind(CommandId::kPlayWater,
                 {.run = [this] { sim_.playing = !sim_.playing; },
                  .live_label = [this] { return std::string(sim_.playing ? "Pause" : "Play"); }});
  commands_.bind(CommandId::kCancel, {.run = [this] {
                   tools_.place_surface_armed = false;
                   props_.place_prop_armed = false;
                   props_.move_prop_armed = false;
                   cancel_level_drag();
                   if (document_ && document_->editor().stroke_active()) {
                     document_->editor().cancel_stroke();
                     drag_ = Drag::kNone;
                     set_status("stroke cancelled");
                   }
                   if (document_ && document_->editor().flow_stroke_active()) {
                     document_->editor().cancel_flow_stroke();
                     drag_ = Drag::kNone;
                     set_status("flow stroke cancelled");
                   }
                 }});
  // Undo and redo: enabled while there is a step to take, labelled with what it is.
  auto history_step = [this](bool is_undo) -> CommandBinding {
    auto can_step = [this, is_undo] {
      return document_ &&
             (is_undo ? document_->editor().can_undo() : document_->editor().can_redo());
    };
    return {.run = [this, is_undo] { is_undo ? undo() : redo(); },
            .enabled = can_step,
            .live_label =
                [this, is_undo, can_step] {
                  const std::string verb = is_undo ? "Undo" : "Redo";
                  if (!can_step()) return verb;
                  const LevelEditor& editor = document_->editor();
                  return verb + " " + (is_undo ? editor.undo_label() : editor.redo_label());
                }};
  };
  commands_.bind(CommandId::kUndo, history_step(true));
  commands_.bind(CommandId::kRedo, history_step(false));
  commands_.bind(CommandId::kNewLevel,
                 {.run = [this] { modal_requests_.push_back("New level from heightmap"); }});
  commands_.bind(CommandId::kOpenLevel,
                 {.run = [this] { modal_requests_.push_back("Open level"); }});
  commands_.bind(CommandId::kSave, {.run = [this] { stage_save(false); }, .enabled = has_document});
  commands_.bind(CommandId::kSaveAs, {.run =
                                          [this] {
                                            std::snprintf(path_input_, sizeof path_input_, "%s",
                                                          document_->folder().c_str());
                                            modal_requests_.push_back("Save level as");
                                          },
                                      .enabled = has_document});
  commands_.bind(
      CommandId::kExport,
      {.run =
           [this] {
             const std::filesystem::path folder =
                 document_->has_folder() ? document_->folder() : std::filesystem::current_path();
             std::snprintf(export_input_, sizeof export_input_, "%s",
                           (folder.parent_path() / (folder.filename().string() + ".glb")).c_str());
             modal_requests_.push_back("Export glTF");
           },
       .enabled = has_document});
  commands_.bind(CommandId::kPlay, {.run = [this] { play(); }, .enabled = has_document});
  commands_.bind(CommandId::kHelp, {.run = [this] { view_.help_open = !view_.help_open; },
                                    .checked = [this] { return view_.help_open; }});
  commands_.bind(CommandId::kQuit, {.run = [this] { request(Pending::kQuit); }});
  commands_.bind(
      CommandId::kEyedropper,
      {.run = [this] { eyedrop_level(); },
       .enabled = [this] { return document_ && document_->editor().selected_surface(); }});
  commands_.bind(CommandId::kResetWater,
                 {.run = [this] { reset_water(); }, .enabled = has_document});
}

void EditorSession::handle_viewport_button(const InputEvent& event) {
  cursor_px_ = event.cursor_px;
  if (event.action == GLFW_RELEASE) {
    if (drag_ == Drag::kStroke && event.code == GLFW_MOUSE_BUTTON_LEFT) {
      if (document_) end_paint_stroke();
      drag_ = Drag::kNone;
    } else if (drag_ == Drag::kLevel && event.code == GLFW_MOUSE_BUTTON_LEFT) {
      if (document_) finish_level_drag();
    } else if (drag_ == Drag::kFlowStroke && event.code == GLFW_MOUSE_BUTTON_LEFT) {
      end_flow_drag();
    } else if (drag_ == Drag::kProp && event.code == GLFW_MOUSE_BUTTON_LEFT) {
      drag_ = Drag::kNone;
      props_.move_prop_armed = false;
      if (document_) document_->editor().break_coalescing();
    } else if ((drag_ == Drag::kRotate || drag_ == Drag::kPan || drag_ == Drag::kFly) &&
               event.code != GLFW_MOUSE_BUTTON_LEFT) {
      drag_ = Drag::kNone;
    }
    return;
  }
  if (drag_ != Drag::kNone || !document_) return;
  if (!viewport_.contains(event.cursor_px) || ImGui::GetIO().WantCaptureMouse || any_popup_open())
    return;
  drag_last_px_ = event.cursor_px;
  if (event.code == GLFW_MOUSE_BUTTON_RIGHT) {
    drag_ = (event.mods & GLFW_MOD_SHIFT) ? Drag::kPan
            : (event.mods & GLFW_MOD_ALT) ? Drag::kRotate
                                          : Drag::kFly;
    return;
  }
  if (event.code == GLFW_MOUSE_BUTTON_MIDDLE) {
    drag_ = Drag::kPan;
    return;
  }
  if (event.code != GLFW_MOUSE_BUTTON_LEFT) return;

  LevelEditor& editor = document_->editor();
  const CameraState camera = camera_.camera(viewport_.width / viewport_.height);
  const glm::dvec2 pixel = event.cursor_px - glm::dvec2(viewport_.x, viewport_.y);
  const Ray ray = ray_through_pixel(camera, pixel, {viewport_.width, viewport_.height});
  const std::optional<TerrainHit> ground = pick_terrain(editor.level().terrain, ray);

  if (props_.place_prop_armed && props_.selected_asset >= 0 &&
      props_.selected_asset < static_cast<int>(props_.asset_files.size())) {
    const std::optional<PlacementHit> at = pick_placement(editor.level(), ray);
    if (!at) return;
    props_.place_prop_armed = false;
    Prop prop;
    prop.asset = props_.asset_files[static_cast<size_t>(props_.selected_asset)];
    prop.position_m = at->point_m;
    prop.floating = at->on_water;
    props_.selected_prop = editor.add_prop(prop);
    set_status(props_.selected_prop < 0
                   ? "that asset path cannot be placed"
                   : "placed " + prop.asset + (prop.floating ? " (floating)" : ""));
    return;
  }
  if (props_.move_prop_armed && props_.selected_prop >= 0 &&
      props_.selected_prop < static_cast<int>(editor.level().props.size())) {
    drag_ = Drag::kProp;
    props_.prop_drag_started = false;
    return;
  }
  if (tools_.place_surface_armed) {
    if (!ground) return;
    tools_.place_surface_armed = false;
    const int id =
        editor.add_surface_at({ground->point_m.x, ground->point_m.z}, tools_.new_surface_offset_m);
    if (id == 0) {
      show_error("every surface id (1..65535) is in use");
    } else {
      // Ready to give it water: Fill stays Fill, anything else becomes Paint.
      if (tools_.tool != Tool::kFill) tools_.tool = Tool::kPaint;
      set_status("added surface " + std::to_string(id) + ": paint or fill it now");
    }
    return;
  }
  switch (tools_.tool) {
    case Tool::kPaint:
    case Tool::kErase:
      if (!editor.selected_surface()) {
        set_status("select or add a surface first (Surfaces panel)");
        return;
      }
      begin_paint_stroke((event.mods & GLFW_MOD_ALT) != 0);
      if (ground) editor.stroke_to({ground->point_m.x, ground->point_m.z});
      drag_ = Drag::kStroke;
      break;
    case Tool::kFill: {
      if (!ground) return;
      const glm::dvec2 point_m{ground->point_m.x, ground->point_m.z};
      if (event.mods & GLFW_MOD_SHIFT) {
        // Shift: the low ground below the selected surface's own level, as before fill to spill.
        const WaterSurface* surface = editor.selected_surface();
        if (!surface) {
          set_status("Shift+click fills below the selected surface's level: select one first");
          return;
        }
        const size_t filled = editor.flood_fill(point_m, surface->level_m);
        set_status(filled == 0
                       ? "nothing to fill there: the ground is not below " + surface->name
                       : "filled " + std::to_string(filled) + " samples of " + surface->name);
        return;
      }
      fill_to_spill_at(point_m, (event.mods & GLFW_MOD_ALT) != 0, false);
      break;
    }
    case Tool::kFlow:
      begin_flow_drag(editor, ground ? std::optional<glm::dvec3>(ground->point_m) : std::nullopt);
      break;
    case Tool::kSelect: {
      if (event.mods & GLFW_MOD_ALT) {
        start_level_drag(event);
        return;
      }
      const std::optional<WaterHit> water = pick_water(editor.level(), ray);
      if (!water) return;
      editor.select_surface(water->surface_id);
      if (world_ && world_->drop(glm::vec2(water->point_m.x, water->point_m.z),
                                 sim_.ripple_radius_m, sim_.ripple_amplitude_m)) {
        scene_needs_render_ = true;
      }
      break;
    }
  }
}

void EditorSession::handle_viewport_move(glm::dvec2 cursor_px) {
  const glm::dvec2 delta = cursor_px - drag_last_px_;
  cursor_px_ = cursor_px;
  drag_last_px_ = cursor_px;
  switch (drag_) {
    case Drag::kNone:
      break;
    case Drag::kRotate:
      camera_.rotate_px(static_cast<float>(delta.x), static_cast<float>(delta.y));
      break;
    case Drag::kPan:
      camera_.pan_px(static_cast<float>(delta.x), static_cast<float>(delta.y), viewport_.height);
      break;
    case Drag::kFly:  // looks around; the map view has nothing to look at but pans
      if (camera_.top_down()) {
        camera_.pan_px(static_cast<float>(delta.x), static_cast<float>(delta.y), viewport_.height);
      } else {
        camera_.look_px(static_cast<float>(delta.x), static_cast<float>(delta.y));
      }
      break;
    case Drag::kProp: {
      if (!document_ || !viewport_.contains(cursor_px)) break;
      LevelEditor& editor = document_->editor();
      if (props_.selected_prop < 0 ||
          props_.selected_prop >= static_cast<int>(editor.level().props.size()))
        break;
      const CameraState camera = camera_.camera(viewport_.width / viewport_.height);
      const Ray ray = ray_through_pixel(camera, cursor_px - glm::dvec2(viewport_.x, viewport_.y),
                                        {viewport_.width, viewport_.height});
      const std::optional<PlacementHit> at = pick_placement(editor.level(), ray);
      if (!at) break;
      Prop moved = editor.level().props[static_cast<size_t>(props_.selected_prop)];
      moved.position_m = at->point_m;
      // The whole drag is one undo step.
      if (editor.set_prop(static_cast<size_t>(props_.selected_prop), moved,
                          props_.prop_drag_started))
        props_.prop_drag_started = true;
      break;
    }
    case Drag::kLevel:
      if (document_) update_level_drag(cursor_px);
      break;
    case Drag::kFlowStroke:
    case Drag::kStroke: {
      if (!document_ || !viewport_.contains(cursor_px)) break;
      LevelEditor& editor = document_->editor();
      const CameraState camera = camera_.camera(viewport_.width / viewport_.height);
      const Ray ray = ray_through_pixel(camera, cursor_px - glm::dvec2(viewport_.x, viewport_.y),
                                        {viewport_.width, viewport_.height});
      if (auto ground = pick_terrain(editor.level().terrain, ray)) {
        const glm::dvec2 point_m{ground->point_m.x, ground->point_m.z};
        if (drag_ == Drag::kFlowStroke) {
          editor.flow_stroke_to(point_m);
        } else {
          editor.stroke_to(point_m);
        }
      }
      break;
    }
  }
}

void EditorSession::handle_scroll(const InputEvent& event) {
  if (!viewport_.contains(event.cursor_px) || ImGui::GetIO().WantCaptureMouse) return;
  if (event.mods & GLFW_MOD_CONTROL) {
    tools_.scale_brush(std::pow(ToolState::kBrushStep, event.scroll_steps));
    return;
  }
  // Toward the water or ground under the cursor; over the sky, toward the view's centre.
  const float steps = static_cast<float>(event.scroll_steps);
  std::optional<PlacementHit> under;
  if (document_) {
    const CameraState camera = camera_.camera(viewport_.width / viewport_.height);
    const Ray ray =
        ray_through_pixel(camera, event.cursor_px - glm::dvec2(viewport_.x, viewport_.y),
                          {viewport_.width, viewport_.height});
    under = pick_placement(document_->level(), ray);
  }
  if (under) {
    camera_.zoom_steps_toward(steps, glm::vec3(under->point_m));
  } else {
    camera_.zoom_steps(steps);
  }
}

void EditorSession::update_brush_cursor() {
  brush_point_m_.reset();
  if (!document_ || !viewport_.contains(cursor_px_)) return;
  if (drag_ != Drag::kStroke && (ImGui::GetIO().WantCaptureMouse || any_popup_open())) return;
  const CameraState camera = camera_.camera(viewport_.width / viewport_.height);
  const Ray ray = ray_through_pixel(camera, cursor_px_ - glm::dvec2(viewport_.x, viewport_.y),
                                    {viewport_.width, viewport_.height});
  if (auto ground = pick_terrain(document_->level().terrain, ray)) brush_point_m_ = ground->point_m;
}

void EditorSession::clear_spill_preview() {
  if (spill_preview_.valid && overlay_ && spill_preview_.fill) overlay_->clear_preview();
  spill_preview_.valid = false;
  spill_preview_.fill.reset();
}

void EditorSession::update_spill_preview() {
  const bool wanted = document_ && brush_point_m_ && tools_.tool == Tool::kFill &&
                      !tools_.place_surface_armed && !props_.place_prop_armed &&
                      !props_.move_prop_armed && drag_ == Drag::kNone && !ImGui::GetIO().KeyShift;
  if (!wanted) {
    clear_spill_preview();
    return;
  }
  const LevelEditor& editor = document_->editor();
  const Terrain& terrain = editor.level().terrain;
  const glm::dvec2 point_m{brush_point_m_->x, brush_point_m_->z};
  const glm::ivec2 sample = nearest_sample(terrain, point_m);
  const bool run_into = ImGui::GetIO().KeyAlt;
  const size_t index = static_cast<size_t>(sample.y) * terrain.heightmap.width + sample.x;
  SpillPreview& preview = spill_preview_;
  const bool same_state = preview.valid && preview.run_into_other_surfaces == run_into &&
                          preview.change_count == editor.change_count();
  // Anywhere in the same basin the preview is the same: keep it.
  if (same_state && (sample == preview.sample ||
                     (index < preview.in_basin.size() && preview.in_basin[index] != 0))) {
    return;
  }
  if (preview.fill) {
    for (const uint32_t old : preview.fill->basin.samples)
      preview.in_basin[old] = 0;
  }
  preview.valid = true;
  preview.sample = sample;
  preview.run_into_other_surfaces = run_into;
  preview.change_count = editor.change_count();
  preview.fill = editor.preview_spill(point_m, run_into);
  preview.in_basin.resize(editor.level().water.mask.ids.size(), 0);
  if (preview.fill) {
    for (const uint32_t in : preview.fill->basin.samples)
      preview.in_basin[in] = 1;
  }
  if (overlay_) {
    // The ghost covers only what would change: a grown surface's own water shows as itself.
    std::vector<uint32_t> changing;
    if (preview.fill) {
      const WaterMask& mask = editor.level().water.mask;
      const uint16_t own = static_cast<uint16_t>(preview.fill->surface_id);
      for (const uint32_t in : preview.fill->basin.samples)
        if (!preview.fill->grows_selected || mask.ids[in] != own) changing.push_back(in);
    }
    if (!changing.empty()) {
      overlay_->show_preview(changing, preview.fill->basin.bounds);
    } else {
      overlay_->clear_preview();
    }
  }
}

std::string EditorSession::spill_readout() const {
  const auto& fill = spill_preview_.fill;
  if (!spill_preview_.valid) return "";
  if (!fill) return "no hollow: another surface's water is here (Alt runs into it)";
  if (fill->basin.empty()) {
    return fill->basin.spills_off_edge ? "no hollow: the water runs off the terrain's edge"
                                       : "no hollow here";
  }
  char text[160];
  if (fill->grows_selected && fill->samples_changed == 0) {
    const WaterSurface* surface = document_->editor().selected_surface();
    if (surface && surface->level_m == fill->basin.spill_level_m) {
      std::snprintf(text, sizeof text, "%s is full: its level %.2f m is the spill level",
                    surface->name.c_str(), fill->basin.spill_level_m);
      return text;
    }
  }
  std::snprintf(text, sizeof text, "spill level %.2f m, %zu samples%s%s", fill->basin.spill_level_m,
                fill->samples_changed,
                fill->basin.spills_off_edge ? ", spills at the terrain's edge" : "",
                fill->taken_from_others > 0 ? ", takes water of other surfaces" : "");
  return text;
}

// --- Scene ---

void EditorSession::sync_scene(double now_s) {
  if (!document_) return;
  LevelEditor& editor = document_->editor();
  if (overlay_) {
    // Only the dirty tiles' samples go to the GPU (a 4096² mask is 32 MiB).
    for (const SampleRect& changed : editor.take_changed_mask_rects())
      overlay_->upload_mask(editor.level().water.mask, changed);
    overlay_->upload_levels(editor.level().water.surfaces);
  }
  // The world takes the level once a change is committed: not in the middle of a stroke (the
  // overlay shows the stroke meanwhile), and not every frame of a slider drag.
  const bool changed = editor.change_count() != scene_change_count_ || !scene_;
  const bool throttled = (ImGui::IsAnyItemActive() || drag_ == Drag::kLevel) &&
                         now_s - last_scene_build_s_ < kSliderRebuildIntervalS;
  // A prop being dragged shows as the cursor's marker; the scene follows on release.
  if (changed && !editor.stroke_active() && !throttled && drag_ != Drag::kProp) {
    const auto start = std::chrono::steady_clock::now();
    // Props' asset paths are relative to the level folder (an untitled level has none yet).
    const std::filesystem::path folder = document_->has_folder() ? document_->folder() : ".";
    Status synced = Ok{};
    if (world_ && scene_) {
      synced = world_->update_level(editor.level(), folder, prop_assets_);
      if (synced) scene_->sync_props(editor.level(), prop_assets_, folder);
    } else {
      world::WorldOptions options;
      options.level_folder = folder;
      auto world = world::World::create(editor.level(), prop_assets_, options);
      auto scene = world ? render::SceneRenderer::create(editor.level(), prop_assets_, folder)
                         : Result<render::SceneRenderer>(world.error());
      if (!scene) {
        synced = scene.error();
      } else {
        world_.emplace(std::move(*world));
        scene_.emplace(std::move(*scene));
      }
    }
    if (!synced) set_status("error: " + synced.error().message());
    scene_change_count_ = editor.change_count();
    last_scene_build_s_ = now_s;
    scene_needs_render_ = true;
    scene_build_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (world_update_ms_.size() < 100000) world_update_ms_.push_back(scene_build_ms_);
  }
  if (sim_.playing && world_) {
    const double frame_s = ImGui::GetIO().DeltaTime;
    for (int steps = sim_.clock.advance(frame_s); steps > 0; --steps) {
      world_->step(sim_.clock.step_s);
      sim_.time_s += sim_.clock.step_s;
      scene_needs_render_ = true;
    }
  }
}

void EditorSession::reset_water() {
  // A world made anew from the level: every surface still, every prop where the level puts it.
  world_.reset();
  scene_change_count_ = ~document_->editor().change_count();
  sim_.time_s = 0.0;
}

void EditorSession::render_viewport(int fb_width, int fb_height) {
  if (!document_ || !world_ || !scene_ || !overlay_) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float scale_x = static_cast<float>(fb_width) / std::max(display.x, 1.0f);
  const float scale_y = static_cast<float>(fb_height) / std::max(display.y, 1.0f);
  const int x0 = static_cast<int>(viewport_.x * scale_x);
  const int y0 = static_cast<int>(viewport_.y * scale_y);
  const int width = std::max(1, static_cast<int>(viewport_.width * scale_x));
  const int height = std::max(1, static_cast<int>(viewport_.height * scale_y));
  if (!scene_target_ || scene_target_->width() != width || scene_target_->height() != height) {
    scene_target_ = std::make_unique<gl::RenderTarget>(width, height);
    composite_target_ = std::make_unique<gl::RenderTarget>(width, height);
    scene_needs_render_ = true;
    overlay_has_positions_ = false;
  }
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  if (!camera_framed_) {
    camera_.frame(document_->level().terrain, aspect);
    camera_framed_ = true;
  }
  const CameraState camera = camera_.camera(aspect);
  if (!same_camera(camera, last_rendered_camera_)) scene_needs_render_ = true;
  // While work is staged the last image is shown (the first view is a stage of its own).
  if (scene_needs_render_ && !busy_.active()) {
    scene_->set_heights_view(view_.show_heights ? render::WaterRenderer::kDefaultHeightsViewM
                                                : 0.0f);
    if (Status drawn = render::render_view(*world_, kViewportView, camera, sim_.time_s, *scene_,
                                           *scene_target_);
        !drawn) {
      set_status("error: " + drawn.error().message());
    }
    if (const reflect::CapturePlan* plan = world_->last_plan(kViewportView))
      schedule_.record(*plan);
    if (!same_camera(camera, last_rendered_camera_) || !overlay_has_positions_) {
      overlay_->render_positions(camera, width, height);
      overlay_has_positions_ = true;
    }
    last_rendered_camera_ = camera;
    scene_needs_render_ = false;
  }

  glBlitNamedFramebuffer(scene_target_->framebuffer(), composite_target_->framebuffer(), 0, 0,
                         width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  composite_target_->bind();
  OverlayStyle style;
  style.show_mask = view_.show_mask;
  style.selected_surface_id = document_->editor().selected_surface_id();
  style.mask_opacity = view_.mask_opacity;
  style.terrain = view_.terrain;
  if (spill_preview_.valid && spill_preview_.fill && !spill_preview_.fill->basin.empty() &&
      !any_popup_open()) {
    const Terrain& terrain = document_->level().terrain;
    style.show_preview = true;
    style.spill_point_m =
        glm::vec2(sample_position_m(terrain, spill_preview_.fill->basin.spill_sample.x,
                                    spill_preview_.fill->basin.spill_sample.y));
    const glm::dvec2 spacing = sample_spacing_m(terrain);
    style.spill_marker_radius_m =
        static_cast<float>(std::max(1.5, 3.0 * std::max(spacing.x, spacing.y)));
  }
  BrushOutline brush;
  if (brush_point_m_ && !any_popup_open()) {
    brush.visible = true;
    brush.center_m = {static_cast<float>(brush_point_m_->x), static_cast<float>(brush_point_m_->z)};
    if (props_.place_prop_armed || props_.move_prop_armed || drag_ == Drag::kProp) {
      brush.radius_m = 1.5f;
      brush.color = {1.0f, 0.4f, 1.0f};
    } else if (tools_.place_surface_armed) {
      brush.radius_m = 2.0f;
      brush.color = {0.3f, 0.9f, 1.0f};
    } else if (tools_.tool == Tool::kPaint || tools_.tool == Tool::kErase) {
      brush.radius_m = static_cast<float>(tools_.brush_radius_m);
      brush.color = tools_.tool == Tool::kPaint ? glm::vec3(1.0f) : glm::vec3(1.0f, 0.35f, 0.3f);
    } else if (tools_.tool == Tool::kFlow) {
      brush.radius_m = static_cast<float>(tools_.brush_radius_m);
      brush.color = {0.35f, 0.75f, 1.0f};
    } else if (tools_.tool == Tool::kFill) {
      brush.radius_m = 1.5f;
      brush.color = {1.0f, 0.85f, 0.2f};
    } else {
      brush.visible = false;
    }
  }
  overlay_->draw(style, brush);
  // GL's window origin is the bottom-left corner; the layout's is the top-left.
  glBlitNamedFramebuffer(composite_target_->framebuffer(), 0, 0, 0, width, height, x0,
                         fb_height - y0 - height, x0 + width, fb_height - y0, GL_COLOR_BUFFER_BIT,
                         GL_NEAREST);
}

void EditorSession::draw_no_level_hint() const {
  ImGui::SetNextWindowPos(
      ImVec2(viewport_.x + viewport_.width * 0.5f, viewport_.y + viewport_.height * 0.5f),
      ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::Begin("##no level", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::TextUnformatted("No level open.");
  const std::string hint =
      command_button_label(commands_, CommandId::kNewLevel, "File > New from heightmap") + " or " +
      command_button_label(commands_, CommandId::kOpenLevel, "File > Open") + ".";
  ImGui::TextUnformatted(hint.c_str());
  ImGui::End();
}

// --- Documents and files ---

void EditorSession::open_level(const std::filesystem::path& path) {
  std::filesystem::path shown = path.filename().empty() ? path.parent_path() : path;  // "a/b/"
  if (shown.filename() == "level.json") shown = shown.parent_path();
  const std::string name = shown.filename().string();
  busy_.start(
      "opening " + name,
      {{"reading the level's files",
        [this, path] {
          auto document = Document::open(path, session_config_, glfwGetTime());
          if (!document) {
            show_error(document.error().message());
            busy_.cancel();
            return;
          }
          opened_document_.emplace(std::move(*document));
        }},
       {"building the mask overlay",
        [this] {
          Document& document = *opened_document_;
          for (const std::string& warning : document.warnings())
            std::fprintf(stderr, "warning: %s\n", warning.c_str());
          recent_.add(document.folder());
          if (Status saved = recent_.save(); !saved)
            set_status("recent files: " + saved.error().message());
          set_document(std::move(document));
          opened_document_.reset();
        }},
       {"building the water and the renderer", [this] { sync_scene(glfwGetTime()); }},
       // The scene is drawn here, not in the frame before (no scene renders while work is
       // staged), so the first view's time is this stage's and the summary line comes after it.
       {"drawing the first view", [this] {
          int fb_width = 0, fb_height = 0;
          window_->framebuffer_size(fb_width, fb_height);
          render_viewport(fb_width, fb_height);
          if (document_) set_status("opened " + document_->folder().string());
        }}});
}

void EditorSession::set_document(Document document) {
  if (document_ && document_->editor().stroke_active()) document_->editor().cancel_stroke();
  drag_ = Drag::kNone;
  document_.emplace(std::move(document));
  undo_steps_dropped_reported_ = 0;
  world_.reset();
  scene_.reset();
  overlay_.reset();
  auto overlay = MaskOverlay::create(document_->level());
  if (!overlay) {
    show_error(overlay.error().message());
  } else {
    overlay_.emplace(std::move(*overlay));
  }
  overlay_has_positions_ = false;
  document_->editor().take_changed_mask_rects();  // the overlay has the whole mask already
  scene_change_count_ = ~document_->editor().change_count();  // forces a build
  camera_framed_ = false;
  tools_.tool = Tool::kPaint;  // a drag over the terrain paints the first surface at once
  tools_.place_surface_armed = false;
  view_.terrain.contour_interval_m =
      default_contour_interval_m(document_->level().terrain.height_m);
  surface_name_.surface_id = -1;
  props_ = {};  // the new level's assets and props, scanned when the panel next shows
  schedule_.clear();
  sim_.time_s = 0.0;
}

void EditorSession::request(Pending pending) {
  pending_ = pending;
  if (pending != Pending::kNone && document_ && document_->dirty()) {
    modal_requests_.push_back("Unsaved changes");
    return;
  }
  continue_pending();
}

void EditorSession::continue_pending() {
  const Pending pending = std::exchange(pending_, Pending::kNone);
  switch (pending) {
    case Pending::kNone:
      break;
    case Pending::kQuit:
      quit_ = true;
      break;
    case Pending::kOpen:
      open_level(pending_open_path_);
      break;
    case Pending::kNew:
      if (pending_new_level_) {
        set_document(Document::create_untitled(std::move(*pending_new_level_), session_config_,
                                               glfwGetTime()));
        pending_new_level_.reset();
        set_status("new level: paint or fill water, then File > Save As");
      }
      break;
  }
}

bool EditorSession::save() {
  if (!document_) return false;
  if (!document_->has_folder()) {
    path_input_[0] = '\0';
    modal_requests_.push_back("Save level as");
    return false;
  }
  return finish_save(document_->save(), document_->folder());
}

bool EditorSession::save_as(const std::filesystem::path& folder) {
  if (!document_) return false;
  return finish_save(document_->save_as(folder), folder);
}

void EditorSession::stage_save(bool then_continue_pending) {
  if (!document_ || !document_->has_folder()) {
    save();  // asks where (Save As), which goes on with what is pending
    return;
  }
  busy_.start("saving " + document_->display_name(),
              {{"writing the level's files", [this, then_continue_pending] {
                  if (save() && then_continue_pending) continue_pending();
                }}});
}

void EditorSession::stage_save_as(const std::filesystem::path& folder) {
  if (!document_) return;
  busy_.start("saving " + folder.filename().string(),
              {{"writing the level's files", [this, folder] {
                  if (save_as(folder) && pending_ != Pending::kNone) continue_pending();
                }}});
}

bool EditorSession::run_busy_stage() {
  if (!busy_.run_shown_stage()) return false;
  if (!busy_.active()) {
    // One line for logs and the benchmarks: what the work's stages took.
    std::printf("%s: %s\n", busy_.title().c_str(), busy_.timing_summary().c_str());
    std::fflush(stdout);
  }
  return true;
}

void EditorSession::report_dropped_undo_steps() {
  if (!document_) return;
  const UndoHistory& history = document_->editor().history();
  if (history.dropped_steps() == undo_steps_dropped_reported_) return;
  const size_t dropped = history.dropped_steps() - undo_steps_dropped_reported_;
  undo_steps_dropped_reported_ = history.dropped_steps();
  char text[160];
  std::snprintf(text, sizeof text,
                "undo history over its %zu MiB limit: the %zu oldest step%s dropped, %zu kept",
                history.memory_limit_bytes() >> 20, dropped, dropped == 1 ? " was" : "s were",
                history.size());
  set_status(text);
}

void EditorSession::request_save_as(const std::filesystem::path& folder) {
  if (!document_) return;
  if (document_->save_as_replaces_level(folder)) {
    replace_folder_ = folder;
    modal_requests_.push_back("Replace level?");
    return;
  }
  stage_save_as(folder);
}

void EditorSession::export_gltf(const std::filesystem::path& out) {
  if (!document_) return;
  // Prop assets are found beside the level's folder; a level never saved has none to find.
  const std::filesystem::path folder =
      document_->has_folder() ? document_->folder() : std::filesystem::current_path();
  auto exported = level_tool::export_level_gltf(document_->editor().level(), folder, out, {});
  if (!exported) {
    std::fprintf(stderr, "error: %s\n", exported.error().message().c_str());
    set_status("error: " + exported.error().message());
    return;
  }
  set_status("exported " + level_tool::describe(*exported, out));
}

bool EditorSession::finish_save(const Status& saved, const std::filesystem::path& folder) {
  if (!saved && write_permission_denied(folder)) {
    // Offered Save As elsewhere; what was pending (a quit, say) goes on after that save.
    not_writable_folder_ = folder;
    const std::string message = folder.string() + ": folder is not writable";
    std::fprintf(stderr, "error: %s\n", message.c_str());
    set_status("error: " + message);
    modal_requests_.push_back("Folder not writable");
    return false;
  }
  if (!saved) {
    pending_ = Pending::kNone;  // a failed save never goes on to quit or open
    show_error("save failed, nothing on disk changed: " + saved.error().message());
    return false;
  }
  recent_.add(document_->folder());
  const Status recorded = recent_.save();
  // The save itself worked; a recent-files list that cannot be written only gets a mention.
  set_status("saved " + document_->folder().string() +
             (recorded ? "" : " (recent files: " + recorded.error().message() + ")"));
  std::printf("saved %s\n", document_->folder().c_str());
  std::fflush(stdout);
  return true;
}

void EditorSession::play() {
  if (!document_) return;
  if (document_->editor().stroke_active()) {
    document_->editor().end_stroke();
    drag_ = Drag::kNone;
  }
  std::filesystem::path folder = document_->folder();
  if (!document_->has_folder() || document_->dirty()) {
    // The viewer plays what is on screen: unsaved edits go to a scratch copy, never over the
    // user's files.
    auto scratch = play_scratch_.folder_for(document_->has_folder() ? document_->display_name()
                                                                    : std::string("untitled"));
    Status saved = scratch
                       ? save_level(document_->level(), *scratch, FileTransaction::Backups::kNone)
                       : Status(scratch.error());
    if (!saved) {
      show_error("could not write the copy to play: " + saved.error().message());
      return;
    }
    folder = *scratch;
  }
  auto pid = launcher_.launch(folder);
  if (!pid) {
    show_error(pid.error().message());
    return;
  }
  viewer_running_ = launcher_.reap();
  set_status_while("tarn-viewer playing " + folder.string(), StatusCause::kViewerPlaying);
  std::printf("playing %s in tarn-viewer (pid %d)\n", folder.c_str(), static_cast<int>(*pid));
  std::fflush(stdout);
}

void EditorSession::undo() {
  if (!document_) return;
  drag_ = drag_ == Drag::kStroke || drag_ == Drag::kLevel ? Drag::kNone : drag_;
  const std::string label = document_->editor().undo_label();
  set_status(document_->editor().undo() ? "undid " + label : "nothing to undo");
}

void EditorSession::redo() {
  if (!document_) return;
  drag_ = drag_ == Drag::kStroke || drag_ == Drag::kLevel ? Drag::kNone : drag_;
  const std::string label = document_->editor().redo_label();
  set_status(document_->editor().redo() ? "redid " + label : "nothing to redo");
}

void EditorSession::autosave(double now_s) {
  if (!document_ || document_->editor().stroke_active()) return;
  auto written = document_->autosave(now_s);
  if (!written) {
    set_status("autosave failed: " + written.error().message());
  } else if (*written) {
    set_status("autosaved to " + document_->recovery_folder().string());
  }
}

void EditorSession::find_recoveries() {
  recoveries_.clear();
  for (RecoveryInfo& info : list_recoveries(session_config_)) {
    RecoveryOffer offer;
    auto differences = recovery_differences(info);
    if (differences && differences->empty()) {
      // Equal to the level on disk: it holds no work, so there is nothing to offer.
      if (Status removed = discard_recovery(info); removed) {
        std::printf("removed a recovery copy equal to %s\n", info.level_folder.c_str());
        continue;
      }
    }
    offer.differences =
        differences
            ? std::move(*differences)
            : std::vector<std::string>{"the copy does not load: " + differences.error().message()};
    offer.copy_time = local_time_text(info.copy_time);
    if (info.level_time) offer.level_time = local_time_text(*info.level_time);
    offer.info = std::move(info);
    // One line for scripts and logs: which copy, when, older or not, and what it changes.
    std::string joined;
    for (const std::string& line : offer.differences)
      joined += (joined.empty() ? "" : "; ") + line;
    std::printf(
        "autosaved work found: %s: autosaved %s%s: %s\n",
        offer.info.level_folder.empty() ? "untitled level" : offer.info.level_folder.c_str(),
        offer.copy_time.c_str(),
        offer.info.newer_than_level ? "" : " (older than the level on disk)", joined.c_str());
    recoveries_.push_back(std::move(offer));
  }
  std::fflush(stdout);
  if (!recoveries_.empty()) modal_requests_.push_back("Recover unsaved work");
}

void EditorSession::draw_save_modals() {
  const ImVec2 center(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  constexpr ImGuiWindowFlags kModalFlags =
      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings;

  ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Replace level?", nullptr, kModalFlags)) {
    ImGui::Text("%s already holds a level.", replace_folder_.c_str());
    ImGui::TextUnformatted("Replace it with this one?");
    ImGui::TextDisabled("The files it replaces are kept beside the new ones as <name>.bak;");
    ImGui::TextDisabled("later saves of this level leave those .bak files alone.");
    if (ImGui::Button("Replace") || enter_pressed_) {
      ImGui::CloseCurrentPopup();
      stage_save_as(replace_folder_);
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape_pressed_) {
      pending_ = Pending::kNone;
      set_status("not saved: " + replace_folder_.string() + " left as it was");
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Folder not writable", nullptr, kModalFlags)) {
    ImGui::Text("error: %s: folder is not writable", not_writable_folder_.c_str());
    ImGui::TextUnformatted("Nothing was saved and nothing on disk changed.");
    ImGui::TextUnformatted("Save the level into another folder?");
    if (ImGui::Button("Save As...") || enter_pressed_) {
      ImGui::CloseCurrentPopup();
      std::snprintf(path_input_, sizeof path_input_, "%s", not_writable_folder_.c_str());
      modal_requests_.push_back("Save level as");
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape_pressed_) {
      pending_ = Pending::kNone;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void EditorSession::show_error(const std::string& message) {
  error_message_ = message;
  std::fprintf(stderr, "error: %s\n", message.c_str());
  set_status("error: " + message);
  modal_requests_.push_back("Error");
}

void EditorSession::set_status(const std::string& message) {
  status_.show(message);
}

void EditorSession::set_status_while(const std::string& message, StatusCause cause) {
  status_.show_while(message, cause);
}

StatusCauses EditorSession::status_causes() const {
  return {.viewer_playing = viewer_running_ > 0,
          .placing_surface = tools_.place_surface_armed,
          .placing_prop = props_.place_prop_armed,
          .moving_prop = props_.move_prop_armed || drag_ == Drag::kProp,
          .level_drag = drag_ == Drag::kLevel};
}

void EditorSession::update_title() {
  const std::string title =
      document_ ? "tarn-editor — " + document_->title() : std::string("tarn-editor");
  if (title != title_) {
    window_->set_title(title);
    title_ = title;
  }
}

}  // namespace tarn::editor
