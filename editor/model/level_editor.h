#pragma once
// Edit operations on a Level, every one an undoable step. Pure: no GL, no ImGui, no clocks,
// no file IO (see document.h for files). The UI calls these on clicks and drags and redraws
// from level(); change_count() and take_changed_mask_region() say what to re-upload.
//
// Mask edits (paint, erase, fill, delete surface) change the 16-bit water mask in place; their
// undo step keeps only the tiles of kUndoTileSide x kUndoTileSide samples they changed, each
// as its bytes before and after (so undo memory per step is 2 * 2 bytes * changed tile area).
// Surface and schedule edits keep the surface list or the schedule before and after (small).
//
// Conventions (see also brush.h):
// - World points are metres on the terrain plane: x along the heightmap's columns, z along its
//   rows, sample (i, j) at (i * size_x / (width - 1), j * size_z / (height - 1)).
// - Paint writes the selected surface's id into every sample the brush covers, whatever was
//   there (painting one lake over another takes those samples over).
// - Erase sets to 0 only the covered samples that hold the *selected* surface's id, so erasing
//   the edge of one lake never eats a neighbouring one. (Select the other one to erase it.)
// - Fill: from the sample nearest a terrain point, the 4-connected region of samples whose
//   terrain height is strictly below the water level and which are dry or already hold the
//   selected surface; samples of other surfaces are walls, so a fill never swallows another lake.
// - A new edit after undo cuts the redo history.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "level/level.h"
#include "level/level_schema.h"
#include "level/spill_basin.h"
#include "model/brush.h"
#include "model/undo_history.h"

namespace tarn::editor {

enum class BrushMode { kPaint, kErase };

class LevelEditor {
 public:
  // Takes a validated level (load_level's, or new_level_from_heightmap's). Selects the first
  // surface, if any.
  explicit LevelEditor(Level level);

  const Level& level() const { return level_; }

  // --- Selection (not an undo step) ---
  // The selected surface's id, 0 when there is none. Paint, erase and fill use it.
  int selected_surface_id() const { return selected_id_; }
  // Selects `id` if such a surface exists (returns false otherwise, selection unchanged);
  // 0 selects nothing.
  bool select_surface(int id);
  const WaterSurface* selected_surface() const;

  // --- Brush strokes: begin_stroke, stroke_to..., end_stroke is ONE undo step ---
  // Starts a stroke with a round brush of `radius_m` metres (> 0). Nothing is painted yet.
  // An unfinished stroke is ended first. With no surface selected the stroke paints nothing.
  void begin_stroke(BrushMode mode, double radius_m);
  // Moves the brush to world point `point_m` (x, z metres) and dabs there; the first call of a
  // stroke dabs once, later calls also dab along the segment from the previous point with a
  // spacing of at most radius/2, so fast drags leave no gaps. Changes the mask at once (the UI
  // sees it in level()). Returns the samples changed by this call (empty if none).
  SampleRect stroke_to(glm::dvec2 point_m);
  // Commits the stroke as one undo step (only if it changed something). Returns true if a step
  // was recorded. A stroke that would take the level's simulation grids past the schema's cell
  // budget (schema::kMaxSimulationCells) is taken back instead, as cancel_stroke does.
  bool end_stroke();
  bool stroke_active() const { return stroke_.has_value(); }
  // Whether the active stroke has changed any sample so far.
  bool stroke_has_changes() const { return stroke_ && !stroke_->changed.empty(); }
  // Puts the mask back as it was at begin_stroke and records nothing (e.g. Esc mid-drag).
  void cancel_stroke();

  // --- Fill and surfaces: each call is one undo step (none if nothing changed) ---
  // Fills from the sample nearest `point_m` (see the rule above) with the selected surface.
  // Returns the number of samples changed; 0 (and no step) when no surface is selected, the
  // point lies off the terrain, the terrain there is not below `water_level_m`, or the fill
  // would exceed the simulation's cell budget (the mask is then left as it was).
  size_t flood_fill(glm::dvec2 point_m, double water_level_m);

  // Fill to spill (spill_basin.h): the hollow that water poured at `point_m` runs into, filled
  // up to its spill level, as ONE undo step. The surface it goes to: the selected one when the
  // basin holds some of its water (it is grown and its level set to the spill level), else a new
  // surface at the spill level (named "Water <id>", selected). Other surfaces' samples are
  // walls unless `run_into_other_surfaces` (then they are taken over and counted).
  // preview_spill computes what fill_to_spill would do, changing nothing.
  struct SpillFill {
    SpillBasin basin;
    int surface_id = 0;          // the surface grown, or 0 for a new one (preview)
    size_t samples_changed = 0;  // samples whose id changes
    size_t taken_from_others = 0;
    bool grows_selected = false;
  };
  std::optional<SpillFill> preview_spill(glm::dvec2 point_m, bool run_into_other_surfaces) const;
  // The committed fill (surface_id set), or nullopt with no step when there is nothing to fill
  // (off the terrain, no hollow, nothing would change), a new surface would pass
  // schema::kMaxSurfaces, the level lies outside schema::kHeightRangeM, or the fill would take
  // the simulation past its cell budget.
  std::optional<SpillFill> fill_to_spill(glm::dvec2 point_m, bool run_into_other_surfaces);

  // Adds a surface at the terrain height under `point_m` (bilinear, metres) plus `offset_m`,
  // with a fresh id (one more than the largest used, or the smallest free one after 65535) and
  // the name "Water <id>"; selects it. Returns the id, or 0 when the level already has
  // schema::kMaxSurfaces surfaces or the level lies outside schema::kHeightRangeM.
  int add_surface_at(glm::dvec2 point_m, double offset_m);
  // Adds a surface at `level_m`, otherwise as above.
  int add_surface(double level_m);
  // The id add_surface would give a new surface, or 0 when all 65535 are used.
  int next_free_surface_id() const;
  // Renames / removes / changes a surface; false (no step) if `id` does not exist or nothing
  // changes. delete_surface also clears its samples in the mask (undo brings them back);
  // if it was selected the first remaining surface is selected.
  bool rename_surface(int id, const std::string& name);
  bool delete_surface(int id);
  bool set_surface_level(int id, double level_m, bool coalesce = false);
  // Replaces every property of surface `id` except its id (name, level, fog, sim,
  // reflection) with `settings`'; the id in `settings` is ignored. These setters return false
  // (and change nothing) when a value lies outside the level schema (level_schema.h: NaN, fog
  // colour outside [0, 1], damping outside (0, 1], a cell size that takes the simulation past
  // its cell budget, ...), the rules load_level and save_level apply, so an edit can never
  // make a level that will not save; the UI clamps its sliders to the schema's ranges.
  //
  // `coalesce`: while a slider is being dragged, pass true on every change after the first:
  // consecutive coalescing edits of the same surface merge into one undo step (until another
  // kind of edit, an undo, or mark_saved() comes between).
  bool set_fog(int id, const FogSettings& fog, bool coalesce = false);
  bool set_sim(int id, const SimSettings& sim, bool coalesce = false);
  bool set_reflection(int id, const ReflectionSettings& reflection, bool coalesce = false);
  bool set_schedule(const ScheduleSettings& schedule, bool coalesce = false);
  // The water shader's switches and constants (level.render).
  bool set_render(const RenderSettings& render, bool coalesce = false);
  bool set_level_name(const std::string& name);

  // --- Props (glTF assets placed in the level) ---
  // Adds a prop (asset path relative to the level folder) and returns its index into
  // level().props; -1 when the prop breaks the level schema (schema::validate_prop: an empty,
  // absolute or "../" asset path, a position, yaw, scale or density out of range, path keys
  // out of order or range). One undo step.
  int add_prop(const Prop& prop);
  // Replaces prop `index` (move, rotate, scale, flags). `coalesce` as for the surface setters:
  // a whole mouse drag or slider drag is one undo step. False for a bad index or prop.
  bool set_prop(size_t index, const Prop& prop, bool coalesce = false);
  bool delete_prop(size_t index);

  // --- Flow brush (flow_brush.h; level_editor_flow.cpp): begin, to..., end is ONE undo step ---
  // Starts a flow stroke on the selected surface with a brush of `radius_m` metres painting
  // `speed_m_s` (clamped into [0, schema::kMaxFlowSpeedMPerS]) along the drag. An unfinished
  // mask or flow stroke is ended first. The level's first stroke makes its flow map (still
  // water), so the level becomes format version 2.
  void begin_flow_stroke(double radius_m, double speed_m_s);
  // Moves the brush to `point_m` and paints along the segment from the previous point; the
  // first call only places the brush. Returns the samples changed by this call.
  SampleRect flow_stroke_to(glm::dvec2 point_m);
  // Records the stroke as one undo step ("Paint flow on <surface>") if it changed anything.
  bool end_flow_stroke();
  // Puts the flow back as it was at begin_flow_stroke and records nothing.
  void cancel_flow_stroke();
  bool flow_stroke_active() const { return flow_stroke_.has_value(); }

  // --- Undo / redo ---
  bool can_undo() const;
  bool can_redo() const;
  // Labels for menus ("Paint", "Fill", "Rename surface", ...); empty when there is none.
  std::string undo_label() const;
  std::string redo_label() const;
  // An active stroke is ended first. Return false when there is nothing to undo / redo.
  bool undo();
  bool redo();
  const UndoHistory& history() const { return history_; }

  // --- Change tracking for the UI and the document ---
  // Grows by one on every change to level() (edit, undo, redo, stroke dab).
  uint64_t change_count() const { return change_count_; }
  // The union of mask samples changed since the last call (for partial texture uploads), then
  // forgets it. Empty when the mask did not change.
  SampleRect take_changed_mask_region();
  // Identifies the current state in the undo history: equal values mean the same level
  // contents. The document stores it on save to tell whether the level is dirty.
  uint64_t state_id() const;
  // Ends coalescing, so the next slider edit starts a new step (call after saving).
  void break_coalescing() { coalesce_open_ = false; }

  // Bytes the whole undo history holds (tile bytes plus surface lists), for the status bar.
  size_t undo_memory_bytes() const { return history_.memory_bytes(); }
  // Oldest steps are dropped while the history holds more than this (default 1 GiB; the
  // newest step always stays).
  void set_undo_memory_limit_bytes(size_t limit) { history_.set_memory_limit_bytes(limit); }

 private:
  struct Stroke {
    BrushMode mode = BrushMode::kPaint;
    double radius_m = 1.0;
    uint16_t id = 0;
    std::optional<glm::dvec2> last_point_m;
    TileSnapshot snapshot;  // tiles as they were before the stroke first touched them
    SampleRect changed;
  };

  struct FlowStroke {
    double radius_m = 1.0;
    double speed_m_s = 1.0;
    uint16_t id = 0;
    std::optional<glm::dvec2> last_point_m;
    FlowMap before;  // the map at begin_flow_stroke (empty when the level had none)
    SampleRect changed;
  };

  void record(EditStep step, bool coalesce, int coalesce_surface, int coalesce_kind);
  void apply(const EditStep& step, bool forward);
  void note_mask_change(const SampleRect& rect);
  void fix_selection();
  WaterSurface* find_surface(int id);
  bool set_surface_kind(int id, const WaterSurface& settings, bool coalesce, int kind);
  bool edit_surfaces(const std::string& label, std::vector<WaterSurface> after, bool coalesce,
                     int coalesce_surface, int coalesce_kind);
  SampleRect dab(const glm::dvec2& center_m);

  Level level_;
  int selected_id_ = 0;
  std::optional<Stroke> stroke_;
  std::optional<FlowStroke> flow_stroke_;
  UndoHistory history_;
  uint64_t change_count_ = 0;
  SampleRect changed_region_;
  bool coalesce_open_ = false;
  int coalesce_surface_ = 0;
  int coalesce_kind_ = 0;
};

}  // namespace tarn::editor
