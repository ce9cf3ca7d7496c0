#pragma once
// The editor application's state and frame loop (private to editor/ui; editor_app.h is the
// public entry). One EditorSession owns the window, the open Document (editor/model), the
// runtime's SceneRenderer showing it, the mask overlay, the viewport camera and the panels.
//
// Per frame: poll GLFW (callbacks queue key, button, cursor and wheel events, so a click or
// drag shorter than a slow llvmpipe frame is still seen in order), start the ImGui frame, apply
// queued viewport input (strokes go to the model at once), lay out the panels, update the
// world in place if the level changed and no stroke is active, render the scene only when
// something it shows changed (the priority plot records the plan that was drawn), draw the overlay
// over a copy of it, then ImGui on top.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl_context.h"
#include "gl/render_target.h"
#include "model/document.h"
#include "model/heightmap_proposal.h"
#include "model/recent_files.h"
#include "reflect/reflection_scheduler.h"
#include "render/scene_renderer.h"
#include "world/fixed_step.h"
#include "world/world.h"
#include "ui/busy_stages.h"
#include "ui/commands.h"
#include "ui/editor_options.h"
#include "ui/editor_state.h"
#include "ui/surface_panel.h"
#include "ui/edit_widgets.h"
#include "ui/mask_overlay.h"
#include "ui/status_line.h"
#include "ui/viewer_launcher.h"
#include "ui/viewport_camera.h"

struct GLFWwindow;

namespace tarn::editor {

// One GLFW input event, in the order it arrived. Positions are window pixels, y down.
struct InputEvent {
  enum class Kind { kKey, kButton, kMove, kScroll };
  Kind kind = Kind::kMove;
  int code = 0;    // GLFW key or mouse button
  int action = 0;  // GLFW_PRESS, GLFW_RELEASE or GLFW_REPEAT
  int mods = 0;    // GLFW_MOD_* at the time of the event
  glm::dvec2 cursor_px{0.0};
  double scroll_steps = 0.0;
};

// A rectangle in window pixels, y down.
struct PixelRect {
  float x = 0, y = 0, width = 0, height = 0;
  bool contains(glm::dvec2 p) const {
    return p.x >= x && p.y >= y && p.x < x + width && p.y < y + height;
  }
};

// A recovery copy found at start, with what the offer shows about it.
struct RecoveryOffer {
  RecoveryInfo info;
  std::string copy_time;                 // local time the copy was autosaved
  std::string level_time;                // local time the level on disk was saved; empty when none
  std::vector<std::string> differences;  // describe_level_differences() lines, or why not
};

class EditorSession {
 public:
  EditorSession(const EditorOptions& options, std::unique_ptr<gl::Window> window);
  ~EditorSession();
  EditorSession(const EditorSession&) = delete;
  EditorSession& operator=(const EditorSession&) = delete;

  // Opens the command line's level (if any), then runs until the user quits. Returns the exit
  // code.
  int run();

 private:
  // The editor's world has one view: the viewport.
  static constexpr world::ViewId kViewportView = 0;
  // What to do once the unsaved-changes question is answered (or a pending Save As succeeds).
  enum class Pending { kNone, kQuit, kOpen, kNew };
  // kFly: the right button held, looking around and flying on W A S D Q E (Shift faster).
  enum class Drag { kNone, kStroke, kRotate, kPan, kFly, kProp, kLevel, kFlowStroke };
  // --- The Flow tool (editor_flow_tool.cpp) ---
  void begin_flow_drag(LevelEditor& editor, const std::optional<glm::dvec3>& ground_m);
  void end_flow_drag();
  void draw_flow_speed_slider();

  // --- Frame loop pieces (editor_session.cpp) ---
  void install_callbacks();
  void hold_short_key_taps();
  void handle_events(const std::vector<InputEvent>& events);
  void handle_key(const InputEvent& event);  // the pressed chord's command, if it takes it
  // What each command of the table does and when it is enabled (commands.h).
  void bind_commands();
  void handle_viewport_button(const InputEvent& event);
  void handle_viewport_move(glm::dvec2 cursor_px);
  void handle_scroll(const InputEvent& event);
  // --- The camera's habits (editor_camera_input.cpp) ---
  // While the right button is held: the fly keys held now move the camera for `dt_s` seconds.
  void fly_camera(double dt_s);
  // True for the keys fly mode takes while the right button is held (W A S D Q E).
  bool is_fly_key(int key) const;
  // F: frames the selected prop when it was selected last, else the selected surface's painted
  // water; the status line (and stdout, for scripts) says what was framed, or why nothing.
  void frame_selected();
  void frame_surface(int surface_id);
  // Which of the surface and the prop was selected last (what F frames).
  void track_selection();
  // Left presses, for double-clicks: llvmpipe frames are slow enough that both clicks of a
  // double-click can land in one frame, which ImGui sees as one click.
  void note_left_press(glm::dvec2 cursor_px);
  // A click on a row of the surface list: framed when it completes a double-click.
  void surface_row_clicked(int surface_id);
  void update_brush_cursor();
  void sync_scene(double now_s);
  void render_viewport(int fb_width, int fb_height);
  void draw_no_level_hint() const;
  PixelRect layout_viewport() const;

  // --- Documents and files ---
  // Opens `path` in stages between frames (busy_): reading the files, building the mask
  // overlay, building the water and renderer, drawing the first view; the status line names
  // each while it runs.
  void open_level(const std::filesystem::path& path);
  void set_document(Document document);
  void request(Pending pending);  // asks about unsaved changes first when dirty
  void continue_pending();
  bool save();  // true on success; shows the error otherwise
  bool save_as(const std::filesystem::path& folder);
  // save() / save_as() as a stage of busy_, after a frame whose status line says "saving";
  // then what was pending goes on (stage_save: only when `then_continue_pending`).
  void stage_save(bool then_continue_pending);
  void stage_save_as(const std::filesystem::path& folder);
  // Runs the stage of busy_ the last frame showed; prints the work's timings when it is done.
  bool run_busy_stage();
  // The status line's note when the undo history dropped its oldest steps (its memory limit).
  void report_dropped_undo_steps();
  // Save As from the dialog: asks first when `folder` holds another level, then saves and goes
  // on with what was pending.
  void request_save_as(const std::filesystem::path& folder);
  // File > Export: the level as it is now (saved or not) to a .glb/.gltf; the status line
  // says what was written, or the error.
  void export_gltf(const std::filesystem::path& out);
  // After a save or save-as into `folder`: the error (for a folder this process may not write,
  // the offer to Save As elsewhere), or the recent files and the status line.
  bool finish_save(const Status& saved, const std::filesystem::path& folder);
  // Autosaved copies under the recovery root: offered, or removed when identical to the level.
  void find_recoveries();
  void play();
  void undo();
  void redo();
  void autosave(double now_s);
  void show_error(const std::string& message);
  void set_status(const std::string& message);
  // A message that goes once `cause` ends (status_line.h).
  void set_status_while(const std::string& message, StatusCause cause);
  // Once a frame: which causes of status messages still hold.
  StatusCauses status_causes() const;
  void update_spill_preview();
  void clear_spill_preview();
  // The status bar's readout of the Fill tool's preview: spill level and size, or why none.
  std::string spill_readout() const;
  void update_title();

  // --- Level drag, eyedropper, brush settings, fills that ask (water_tools.cpp) ---
  // Alt+left press with the Select tool: starts dragging the selected surface's level.
  void start_level_drag(const InputEvent& event);
  // The level follows the cursor's height on screen; Shift held runs over the spill level.
  void update_level_drag(glm::dvec2 cursor_px);
  void finish_level_drag();  // one undo step; the status line says what changed
  void cancel_level_drag();
  void eyedrop_level();  // the L key: the selected surface's level from the ground under the cursor
  BrushSettings brush_settings(bool take_from_others) const;
  void begin_paint_stroke(bool take_from_others);
  void end_paint_stroke();  // the status line counts samples taken from other surfaces
  void draw_brush_settings();
  // "12 painted samples dry" for the selected surface, recounted only when the level changes.
  std::string dry_samples_readout();
  // A fill to spill from the Fill tool's click; a fill that would reach the terrain's edge
  // asks first ("Fill to the edge?", Enter / Esc) unless `confirmed`.
  void fill_to_spill_at(glm::dvec2 point_m, bool run_into_other_surfaces, bool confirmed);
  void draw_edge_fill_modal();

  // --- Panels and modals (editor_panels.cpp) ---
  void draw_menu_bar();
  void draw_tools_and_surfaces_panel(const PixelRect& rect);
  void draw_simulation_and_schedule_panel(const PixelRect& rect);
  void draw_water_rendering_settings();
  // The terrain view's switches and contour interval (under Mask tint).
  void draw_terrain_view_settings();
  void draw_status_bar(const PixelRect& rect);
  void draw_modals();
  // Reads the New dialog's image when its path names a file not read yet, and proposes from it.
  void update_new_level_proposal();
  void create_new_level();
  // The water and props back to the level's start (the Reset water button).
  void reset_water();
  // The save questions: replace another level (Save As), folder not writable (editor_session.cpp).
  void draw_save_modals();

  // --- State ---
  const EditorOptions& options_;
  CommandBindings commands_;  // bound once, by bind_commands
  std::unique_ptr<gl::Window> window_;
  GLFWwindow* handle_ = nullptr;
  SessionConfig session_config_;
  RecentFiles recent_;
  ViewerLauncher launcher_;
  size_t viewer_running_ = 0;  // viewers Play started that still run (launcher_.reap())
  PlayScratch play_scratch_;   // unsaved levels played from here; removed on exit
  std::optional<Document> document_;
  // Long work (open, save) staged between frames; input is ignored while it is active.
  BusyStages busy_;
  std::optional<Document> opened_document_;  // read by the open's first stage, not shown yet
  size_t undo_steps_dropped_reported_ = 0;   // the document's history's dropped_steps() said

  // Rendering: the world takes committed changes in place (only surfaces whose samples or
  // settings changed restart); scene_target_ keeps the last scene image so idle frames only
  // redraw the overlay and the UI.
  world::PropAssets prop_assets_;  // the level's glTF assets, loaded once for world and renderer
  std::optional<world::World> world_;
  std::optional<render::SceneRenderer> scene_;
  std::optional<MaskOverlay> overlay_;
  std::unique_ptr<gl::RenderTarget> scene_target_;
  std::unique_ptr<gl::RenderTarget> composite_target_;
  uint64_t scene_change_count_ = 0;  // the editor's change_count() the world was synced to
  bool scene_needs_render_ = true;
  double last_scene_build_s_ = -1.0;
  double scene_build_ms_ = 0.0;
  CameraState last_rendered_camera_;
  bool overlay_has_positions_ = false;  // the overlay's position buffer matches the camera

  ViewportCamera camera_;
  PixelRect viewport_;
  bool camera_framed_ = false;
  // The selection as last seen, and whether the prop was the one chosen last.
  int seen_surface_id_ = -1;
  int seen_prop_ = -1;
  bool prop_selected_last_ = false;
  double last_left_press_s_ = -1e9;  // glfwGetTime() of the last left press, when not a double's
  glm::dvec2 last_left_press_px_{0.0};
  double double_click_s_ = -1e9;  // when the last double-click's second press came

  // Input.
  std::vector<InputEvent> events_;
  std::vector<int> held_keys_;   // keys held down for ImGui past a release (one frame)
  bool escape_pressed_ = false;  // this frame's events held an Esc press
  bool enter_pressed_ = false;
  glm::dvec2 cursor_px_{0.0};
  Drag drag_ = Drag::kNone;
  glm::dvec2 drag_last_px_{0.0};
  std::optional<glm::dvec3> brush_point_m_;  // where the cursor meets the terrain
  // The Fill tool's preview under the cursor (fill to spill), recomputed only when the cursor
  // leaves the previewed basin, the level changes or Alt (run into other surfaces) toggles.
  struct SpillPreview {
    bool valid = false;
    glm::ivec2 sample{-1};
    bool run_into_other_surfaces = false;
    uint64_t change_count = 0;
    std::optional<LevelEditor::SpillFill> fill;
    std::vector<uint8_t> in_basin;  // mask-sized: 1 on the previewed basin's samples
  };
  SpillPreview spill_preview_;
  // The level drag: where it began on screen and the metres one pixel moves the level.
  glm::dvec2 level_drag_start_px_{0.0};
  double level_drag_m_per_px_ = 0.05;
  // A fill waiting for its "Fill to the edge?" answer.
  struct EdgeFillQuestion {
    glm::dvec2 point_m{0.0};
    bool run_into_other_surfaces = false;
    double level_m = 0.0;
  };
  std::optional<EdgeFillQuestion> edge_fill_question_;
  struct DryCount {
    uint64_t change_count = ~uint64_t{0};
    int surface_id = -1;
    size_t samples = 0;
  };
  DryCount dry_count_;

  // The plain state the panels and tools share (editor_state.h).
  ToolState tools_;
  ViewToggles view_;
  PropTools props_;
  SimPreview sim_;
  SchedulePreview schedule_;
  EditCoalescing slider_edits_;  // one slider drag is one undo step

  // Modals and messages.
  Pending pending_ = Pending::kNone;
  std::filesystem::path pending_open_path_;
  std::optional<Level> pending_new_level_;
  bool quit_ = false;
  std::vector<std::string> modal_requests_;  // popups to open this frame
  std::string error_message_;
  StatusLine status_;  // set_status / set_status_while; causes checked once a frame
  char path_input_[1024] = {};
  char export_input_[1024] = {};
  char heightmap_input_[1024] = {};
  char new_name_input_[128] = "Untitled";
  // File > New from heightmap: the cell size and heights proposed from the image last read
  // (heightmap_proposal.h), which the user may change before Create.
  double new_cell_m_ = kDefaultNewCellM;
  double new_height_m_[2] = {0.0, 80.0};
  std::string new_heightmap_read_path_;  // the path last read (or tried), so each is read once
  std::optional<Heightmap> new_heightmap_;
  std::optional<HeightmapProposal> new_proposal_;
  std::string new_heightmap_error_;
  SurfaceNameField surface_name_;
  std::vector<RecoveryOffer> recoveries_;
  std::filesystem::path replace_folder_;       // Save As target awaiting "Replace level?"
  std::filesystem::path not_writable_folder_;  // the folder a save was refused by
  std::string title_;

  // Frame times, for the status bar and the summary printed on exit.
  double frame_ms_smoothed_ = 0.0;
  std::vector<double> frame_ms_all_;
  std::vector<double> frame_ms_painting_;
  std::vector<double> world_update_ms_;  // each sync of the world with the level (mouse-ups, ...)
};

}  // namespace tarn::editor
