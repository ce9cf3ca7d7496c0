#pragma once
// Edit operations on a Level, every one an undoable step. Pure: no GL, no ImGui, no clocks,
// no file IO (see document.h for files). The UI calls these on clicks and drags and redraws
// from level(); change_count() and take_changed_mask_rects() say what to re-upload.
//
// Mask edits (paint, erase, fill, delete surface) change the 16-bit water mask in place; their
// undo step keeps only the tiles of kUndoTileSide x kUndoTileSide samples they changed, each
// as its bytes before and after (so undo memory per step is 2 * 2 bytes * changed tile area).
// Surface and schedule edits keep the surface list or the schedule before and after (small).
//
// Conventions (see also brush.h):
// - World points are metres on the terrain plane: x along the heightmap's columns, z along its
//   rows, sample (i, j) at (i * size_x / (width - 1), j * size_z / (height - 1)).
// - Paint writes the selected surface's id into the samples the brush covers that are dry;
//   samples of other surfaces are left alone unless the stroke's BrushSettings say
//   take_from_others (the user held Alt), and then the stroke counts how many changed owner.
// - Brush strength and falloff on the binary mask (BrushSettings): a covered sample at distance
//   d from the dab's centre is painted with probability strength * falloff(d / radius), where
//   falloff is 1 inside `hardness` of the radius and falls linearly to 0 at the rim. The draw is
//   a hash of the sample and the stroke, so within one stroke a sample is decided once (dabbing
//   over it again changes nothing) and each new stroke over it draws again: coverage builds up
//   stroke by stroke. strength 1, hardness 1 is the plain disc.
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
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "level/level.h"
#include "level/level_schema.h"
#include "level/spill_basin.h"
#include "model/brush.h"
#include "model/dirty_tiles.h"
#include "model/undo_history.h"

namespace tarn::editor {

enum class BrushMode { kPaint, kErase };

struct BrushSettings {
  double radius_m = 1.0;          // > 0
  double strength = 1.0;          // (0, 1]: the chance a covered sample is painted per stroke
  double hardness = 1.0;          // [0, 1]: the share of the radius painted at full strength
  bool take_from_others = false;  // paint may take samples of other surfaces
};

// Why fill_to_spill filled nothing.
enum class SpillRefusal {
  kNone,              // it filled
  kOffTerrain,        // the point lies off the terrain
  kInOtherSurface,    // the point lies in another surface's water (and the fill may not run in)
  kNoHollow,          // no basin holds the point (it drains off the terrain's edge, or is flat)
  kAlreadyFull,       // the selected surface already fills the basin to its spill level
  kTooManySurfaces,   // a new surface would pass schema::kMaxSurfaces or use up every id
  kOutOfHeightRange,  // the spill level lies outside schema::kHeightRangeM
  kOverCellBudget,    // the fill would take the simulation past its cell budget
};
// One line for a status bar or an error: "the point is in no hollow".
const char* spill_refusal_text(SpillRefusal refusal);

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
  // As above with strength, falloff and whether paint may take other surfaces' samples.
  void begin_stroke(BrushMode mode, const BrushSettings& brush);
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
  // Samples the active stroke (or, after end_stroke, the last one) took from other surfaces.
  size_t stroke_taken_from_others() const { return stroke_ ? stroke_->taken : last_stroke_taken_; }

  // Painted-but-dry samples of surface `id`: samples holding its id whose ground is at or above
  // its level, so no water shows there. 0 for an unknown id. One pass over the mask.
  size_t dry_sample_count(int id) const;

  // --- Level drag: begin_level_drag, drag_level_to..., end_level_drag is ONE undo step ---
  // The selected surface's level follows the drag and its mask follows the level: the surface
  // becomes the samples whose ground is strictly below the level, 4-connected to its seed, the
  // lowest-ground sample it held when the drag began (ties: the first in row-major order).
  // Samples of other surfaces are walls. The level stops at the spill level of the basin
  // holding the seed (spill_basin.h, computed once at begin; or at the level the drag began
  // with, when that is higher) unless `run_over_spill`: then it goes on and the surface merges
  // with what it floods, other surfaces' samples included (counted in taken_from_others).
  struct LevelDrag {
    int surface_id = 0;
    glm::ivec2 seed{0, 0};
    double start_level_m = 0.0;
    double spill_level_m = 0.0;    // where the drag stops without run_over_spill
    double level_m = 0.0;          // the level now
    bool snapped = false;          // the last drag_level_to was stopped at the spill level
    size_t samples = 0;            // the surface's samples now
    size_t taken_from_others = 0;  // of those, samples another surface held at begin
  };
  // Starts a drag of the selected surface. False (no drag) when none is selected or it holds
  // no samples (there is no seed). An unfinished stroke or drag is ended first.
  bool begin_level_drag();
  // Moves the level to `level_m` (clamped to schema::kHeightRangeM and, unless run_over_spill,
  // to the spill level) and rebuilds the surface's mask from the seed. Changes level() at once.
  const LevelDrag& drag_level_to(double level_m, bool run_over_spill);
  // Commits the drag as one undo step "Drag level (<name>)" (none when nothing changed; taken
  // back like cancel_level_drag when over the simulation's cell budget). True when recorded.
  bool end_level_drag();
  void cancel_level_drag();
  const std::optional<LevelDrag>& level_drag() const { return level_drag_; }

  // Eyedropper: sets the selected surface's level to the ground height under `point_m`
  // (bilinear), one undo step "Set level (<name>) from the ground". False when no surface is
  // selected, the point is off the terrain or the level would not change.
  bool set_level_from_ground(glm::dvec2 point_m);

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
  // fill_to_spill's answer: committed (refusal kNone, `fill` the committed fill with surface_id
  // set), or refused with no step and the reason; then `fill` is what the preview found (for a
  // readout; nullopt off the terrain or in another surface's water). Callers need no
  // preview_spill of their own to learn why.
  struct SpillFillResult {
    std::optional<SpillFill> fill;
    SpillRefusal refusal = SpillRefusal::kNone;
    bool committed() const { return refusal == SpillRefusal::kNone; }
  };
  SpillFillResult fill_to_spill(glm::dvec2 point_m, bool run_into_other_surfaces);

  // Adds a surface at the terrain height under `point_m` (bilinear, metres) plus `offset_m`,
  // with a fresh id (one more than the largest used, or the smallest free one after 65535) and
  // the name "Water <id>"; selects it. Returns the id, or 0 when the level already has
  // schema::kMaxSurfaces surfaces or the level lies outside schema::kHeightRangeM.
  int add_surface_at(glm::dvec2 point_m, double offset_m);
  // Adds a surface at `level_m`, otherwise as above.
  int add_surface(double level_m);
  // The id add_surface would give a new surface, or 0 when all 65535 are used.
  int next_free_surface_id() const;
  // A new surface's defaults, as add_surface and fill_to_spill make it: the next free id, the
  // name "Water <id>", `level_m` and default settings. nullopt when the level already has
  // schema::kMaxSurfaces surfaces, no id is free or level_m lies outside schema::kHeightRangeM.
  std::optional<WaterSurface> new_surface_defaults(double level_m) const;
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
  // The mask samples changed since the last call, as the rectangles of the dirty tiles
  // (dirty_tiles.h: the UI uploads only these to the GPU), then forgets them. Empty when the
  // mask did not change.
  std::vector<SampleRect> take_changed_mask_rects();
  // As take_changed_mask_rects(), their union (one rectangle).
  SampleRect take_changed_mask_region();
  // Identifies the current state in the undo history: equal values mean the same level
  // contents. The document stores it on save to tell whether the level is dirty.
  uint64_t state_id() const;
  // Ends coalescing, so the next slider edit starts a new step (call after saving).
  void break_coalescing() { coalesce_open_ = false; }

  // Bytes the whole undo history holds (tile bytes plus surface lists), for the status bar.
  size_t undo_memory_bytes() const { return history_.memory_bytes(); }
  // Oldest steps are dropped while the history holds more than this (default
  // kDefaultUndoMemoryLimitBytes, 256 MiB; the newest step always stays, even when larger).
  void set_undo_memory_limit_bytes(size_t limit) { history_.set_memory_limit_bytes(limit); }

 private:
  struct Stroke {
    BrushMode mode = BrushMode::kPaint;
    BrushSettings brush;
    double radius_m = 1.0;
    uint16_t id = 0;
    uint64_t serial = 0;  // seeds the strength / falloff draw
    size_t taken = 0;     // samples taken from other surfaces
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
  // step_label(verb, the name of surface `id`), "surface <id>" when there is none.
  std::string surface_step_label(std::string_view verb, int id) const;
  bool set_surface_kind(int id, const WaterSurface& settings, bool coalesce, int kind);
  bool edit_surfaces(const std::string& label, std::vector<WaterSurface> after, bool coalesce,
                     int coalesce_surface, int coalesce_kind);
  SampleRect dab(const glm::dvec2& center_m);
  // The drag's state at begin: the mask snapshot, the surfaces, the samples the surface held.
  struct LevelDragStart {
    TileSnapshot snapshot;
    std::vector<WaterSurface> surfaces;
    std::vector<uint32_t> own_samples;
    SampleRect own_bounds;
    SampleRect last_bounds;  // the region written by the last drag_level_to
  };

  Level level_;
  int selected_id_ = 0;
  std::optional<Stroke> stroke_;
  uint64_t stroke_serial_ = 0;
  size_t last_stroke_taken_ = 0;
  std::optional<LevelDrag> level_drag_;
  LevelDragStart level_drag_start_;
  std::optional<FlowStroke> flow_stroke_;
  UndoHistory history_;
  uint64_t change_count_ = 0;
  DirtyTiles changed_mask_;  // mask samples changed since take_changed_mask_rects()
  bool coalesce_open_ = false;
  int coalesce_surface_ = 0;
  int coalesce_kind_ = 0;
};

}  // namespace tarn::editor
