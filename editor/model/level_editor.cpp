#include "model/level_editor.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <set>

#include "level/level_schema.h"
#include "level/water_bounds.h"

namespace tarn::editor {

namespace {

// Kinds of coalescing edit: consecutive edits of one kind on one surface merge.
enum CoalesceKind : int {
  kNoCoalescing = 0,
  kLevelEdit,
  kFogEdit,
  kSimEdit,
  kReflectionEdit,
  kScheduleEdit,
  kRenderEdit,
  kPropEdit,
};

// The level schema's rules (level_schema.h), the same load_level and save_level apply, so an
// edit can never make a level that will not save.
bool prop_is_valid(const Prop& p) {
  return schema::validate_prop(p, "prop", "").ok();
}

bool surface_is_valid(const WaterSurface& s) {
  return schema::validate_surface(s, "surface", "").ok();
}

// The prop's name in an undo step: its asset file's name ("crate.glb").
std::string prop_name(const Prop& prop) {
  const size_t slash = prop.asset.find_last_of('/');
  return slash == std::string::npos ? prop.asset : prop.asset.substr(slash + 1);
}

// Whether `surfaces` over the level's terrain and current mask stay within the simulation's
// cell budget (one pass over the mask).
bool within_simulation_budget(const Level& level, const std::vector<WaterSurface>& surfaces) {
  return schema::validate_simulation_budget(level.terrain, surfaces, painted_bounds(level.water),
                                            "")
      .ok();
}

// Whether a brush with strength / falloff paints a covered sample at `distance` (in radii) from
// the dab's centre: a draw in [0, 1) from a hash of the sample and the stroke (splitmix64), so a
// stroke decides each sample once and the result never depends on the order of dabs.
bool brush_paints_sample(const BrushSettings& brush, double distance, uint64_t sample,
                         uint64_t stroke_serial) {
  const double inner = brush.hardness;
  const double falloff =
      distance <= inner ? 1.0 : std::max(0.0, (1.0 - distance) / std::max(1.0 - inner, 1e-9));
  uint64_t z = sample * 0x9E3779B97F4A7C15ull + stroke_serial * 0xD1B54A32D192ED03ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const double draw = static_cast<double>(z >> 11) * 0x1.0p-53;
  return draw < brush.strength * falloff;
}

}  // namespace

const char* spill_refusal_text(SpillRefusal refusal) {
  switch (refusal) {
    case SpillRefusal::kNone:
      return "filled";
    case SpillRefusal::kOffTerrain:
      return "the point is off the terrain";
    case SpillRefusal::kInOtherSurface:
      return "another surface's water is there (Alt runs into it)";
    case SpillRefusal::kNoHollow:
      return "no hollow there";
    case SpillRefusal::kAlreadyFull:
      return "the selected surface already fills it to its spill level";
    case SpillRefusal::kTooManySurfaces:
      return "the level has as many surfaces as it may hold";
    case SpillRefusal::kOutOfHeightRange:
      return "the spill level lies outside the level's height range";
    case SpillRefusal::kOverCellBudget:
      return "the fill would take the level past its simulation cell budget";
  }
  return "";
}

LevelEditor::LevelEditor(Level level) : level_(std::move(level)) {
  changed_mask_.reset(level_.water.mask.width, level_.water.mask.height);
  if (!level_.water.surfaces.empty()) selected_id_ = level_.water.surfaces.front().id;
  // A mask that does not match the heightmap would make every index wrong; load_level and
  // new_level_from_heightmap never produce one.
  assert(level_.water.mask.width == level_.terrain.heightmap.width &&
         level_.water.mask.height == level_.terrain.heightmap.height);
}

bool LevelEditor::select_surface(int id) {
  if (id != 0 && !level_.water.find(id)) return false;
  selected_id_ = id;
  return true;
}

const WaterSurface* LevelEditor::selected_surface() const {
  return selected_id_ == 0 ? nullptr : level_.water.find(selected_id_);
}

WaterSurface* LevelEditor::find_surface(int id) {
  for (WaterSurface& s : level_.water.surfaces)
    if (s.id == id) return &s;
  return nullptr;
}

void LevelEditor::fix_selection() {
  if (selected_id_ != 0 && level_.water.find(selected_id_)) return;
  selected_id_ = level_.water.surfaces.empty() ? 0 : level_.water.surfaces.front().id;
}

void LevelEditor::note_mask_change(const SampleRect& rect) {
  changed_mask_.mark(rect);
}

std::vector<SampleRect> LevelEditor::take_changed_mask_rects() {
  return changed_mask_.take_rects();
}

SampleRect LevelEditor::take_changed_mask_region() {
  SampleRect region;
  for (const SampleRect& rect : changed_mask_.take_rects())
    region.add(rect);
  return region;
}

uint64_t LevelEditor::state_id() const {
  return history_.state_id();
}

// --- Strokes ---

void LevelEditor::begin_stroke(BrushMode mode, double radius_m) {
  BrushSettings brush;
  brush.radius_m = radius_m;
  begin_stroke(mode, brush);
}

void LevelEditor::begin_stroke(BrushMode mode, const BrushSettings& brush) {
  if (stroke_) end_stroke();
  if (level_drag_) end_level_drag();
  Stroke stroke;
  stroke.mode = mode;
  stroke.brush = brush;
  // NaN or out-of-range settings paint the plain disc rather than nothing or everything.
  stroke.brush.strength =
      std::isfinite(brush.strength) ? std::clamp(brush.strength, 0.0, 1.0) : 1.0;
  stroke.brush.hardness =
      std::isfinite(brush.hardness) ? std::clamp(brush.hardness, 0.0, 1.0) : 1.0;
  stroke.radius_m = brush.radius_m > 0.0 && std::isfinite(brush.radius_m) ? brush.radius_m : 0.0;
  stroke.id = static_cast<uint16_t>(selected_id_);
  stroke.serial = ++stroke_serial_;
  last_stroke_taken_ = 0;
  stroke.snapshot.reset(level_.water.mask);
  stroke_ = std::move(stroke);
  coalesce_open_ = false;
}

SampleRect LevelEditor::dab(const glm::dvec2& center_m) {
  Stroke& stroke = *stroke_;
  SampleRect changed;
  if (stroke.id == 0 || stroke.radius_m <= 0.0) return changed;
  const SampleRect box = dab_bounds(level_.terrain, center_m, stroke.radius_m);
  if (box.empty()) return changed;
  WaterMask& mask = level_.water.mask;
  const glm::dvec2 spacing = sample_spacing_m(level_.terrain);
  const double r2 = stroke.radius_m * stroke.radius_m;
  const bool paint = stroke.mode == BrushMode::kPaint;
  const bool take_from_others = stroke.brush.take_from_others;
  const uint16_t own = stroke.id;
  const uint16_t to = paint ? own : 0;
  const bool plain_disc = stroke.brush.strength >= 1.0 && stroke.brush.hardness >= 1.0;
  for (int j = box.min_j; j <= box.max_j; ++j) {
    // Same arithmetic as sample_position_m and dab_covers, so the covered set is exactly theirs.
    const double dz = j * spacing.y - center_m.y;
    const double dz2 = dz * dz;
    if (dz2 > r2) continue;
    auto covers = [&](int i) {
      const double dx = i * spacing.x - center_m.x;
      return dx * dx + dz2 <= r2;
    };
    // The covered samples of a row are one run (the distance grows monotonically away from the
    // centre, rounding included): estimate its ends with a square root, then settle them with
    // the exact test, so the inner loop needs no distance test.
    const double half_m = std::sqrt(r2 - dz2);
    int lo = static_cast<int>(std::clamp(std::ceil((center_m.x - half_m) / spacing.x),
                                         double(box.min_i), double(box.max_i)));
    int hi = static_cast<int>(std::clamp(std::floor((center_m.x + half_m) / spacing.x),
                                         double(box.min_i), double(box.max_i)));
    while (lo > box.min_i && covers(lo - 1))
      --lo;
    while (lo <= hi && !covers(lo))
      ++lo;
    while (hi < box.max_i && covers(hi + 1))
      ++hi;
    while (hi >= lo && !covers(hi))
      --hi;
    if (hi < lo) continue;
    stroke.snapshot.touch(mask, SampleRect{lo, j, hi, j});
    uint16_t* row = mask.ids.data() + static_cast<size_t>(j) * mask.width;
    int first = -1;
    int last = -1;
    for (int i = lo; i <= hi; ++i) {
      // Paint takes dry samples (others' too with take_from_others); erase clears its own id.
      const uint16_t was = row[i];
      const bool change = paint ? was != own && (was == 0 || take_from_others) : was == own;
      if (!change) continue;
      if (!plain_disc) {
        const double dx = i * spacing.x - center_m.x;
        const double distance = std::sqrt(dx * dx + dz2) / stroke.radius_m;
        if (!brush_paints_sample(stroke.brush, distance, static_cast<uint64_t>(j) * mask.width + i,
                                 stroke.serial))
          continue;
      }
      if (was != 0 && paint) ++stroke.taken;
      row[i] = to;
      if (first < 0) first = i;
      last = i;
    }
    if (first >= 0) {
      changed.add(first, j);
      changed.add(last, j);
    }
  }
  return changed;
}

SampleRect LevelEditor::stroke_to(glm::dvec2 point_m) {
  if (!stroke_) return {};
  SampleRect changed;
  if (!std::isfinite(point_m.x) || !std::isfinite(point_m.y)) return changed;
  if (!stroke_->last_point_m) {
    changed.add(dab(point_m));
  } else {
    for (const glm::dvec2& p : dab_points_between(*stroke_->last_point_m, point_m,
                                                  stroke_dab_spacing_m(stroke_->radius_m))) {
      changed.add(dab(p));
    }
  }
  stroke_->last_point_m = point_m;
  if (!changed.empty()) {
    stroke_->changed.add(changed);
    note_mask_change(changed);
    ++change_count_;
  }
  return changed;
}

bool LevelEditor::end_stroke() {
  if (!stroke_) return false;
  Stroke stroke = std::move(*stroke_);
  stroke_.reset();
  last_stroke_taken_ = stroke.taken;
  if (stroke.changed.empty()) return false;
  if (!within_simulation_budget(level_, level_.water.surfaces)) {
    // Painted past what the simulation may hold: the stroke is taken back as if cancelled.
    last_stroke_taken_ = 0;
    stroke.snapshot.restore(level_.water.mask);
    note_mask_change(stroke.changed);
    ++change_count_;
    return false;
  }
  EditStep step;
  step.label = surface_step_label(stroke.mode == BrushMode::kPaint ? "Paint" : "Erase", stroke.id);
  step.mask = stroke.snapshot.take_delta(level_.water.mask);
  if (step.mask.empty()) return false;  // e.g. painted and erased back within one stroke
  history_.push(std::move(step));
  coalesce_open_ = false;
  return true;
}

void LevelEditor::cancel_stroke() {
  if (!stroke_) return;
  const SampleRect changed = stroke_->changed;
  stroke_->snapshot.restore(level_.water.mask);
  stroke_.reset();
  if (!changed.empty()) {
    note_mask_change(changed);
    ++change_count_;
  }
}

// --- Fill ---

size_t LevelEditor::flood_fill(glm::dvec2 point_m, double water_level_m) {
  if (stroke_) end_stroke();
  if (level_drag_) end_level_drag();
  const Terrain& terrain = level_.terrain;
  if (selected_id_ == 0 || !on_terrain(terrain, point_m) || !std::isfinite(water_level_m)) return 0;
  WaterMask& mask = level_.water.mask;
  const uint16_t fill_id = static_cast<uint16_t>(selected_id_);
  const int w = mask.width;
  const int h = mask.height;
  auto fillable = [&](int i, int j) {
    const uint16_t id = mask.ids[static_cast<size_t>(j) * w + i];
    return (id == 0 || id == fill_id) && terrain.sample_height_m(i, j) < water_level_m;
  };
  const glm::ivec2 start = nearest_sample(terrain, point_m);
  if (!fillable(start.x, start.y)) return 0;

  // Scanline fill: each popped seed grows into the whole run of fillable samples on its row,
  // which is changed at once; the rows above and below get one seed per fillable run.
  TileSnapshot snapshot;
  snapshot.reset(mask);
  std::vector<uint8_t> visited(static_cast<size_t>(w) * h, 0);
  std::vector<glm::ivec2> seeds{start};
  size_t changed_count = 0;
  SampleRect changed;
  while (!seeds.empty()) {
    const glm::ivec2 seed = seeds.back();
    seeds.pop_back();
    const size_t row_start = static_cast<size_t>(seed.y) * w;
    if (visited[row_start + seed.x]) continue;
    int left = seed.x;
    int right = seed.x;
    while (left > 0 && !visited[row_start + left - 1] && fillable(left - 1, seed.y))
      --left;
    while (right < w - 1 && !visited[row_start + right + 1] && fillable(right + 1, seed.y))
      ++right;
    snapshot.touch(mask, SampleRect{left, seed.y, right, seed.y});
    for (int i = left; i <= right; ++i) {
      visited[row_start + i] = 1;
      uint16_t& id = mask.ids[row_start + i];
      if (id != fill_id) {
        id = fill_id;
        ++changed_count;
      }
    }
    changed.add(left, seed.y);
    changed.add(right, seed.y);
    for (const int row : {seed.y - 1, seed.y + 1}) {
      if (row < 0 || row >= h) continue;
      const size_t other_start = static_cast<size_t>(row) * w;
      bool in_run = false;
      for (int i = left; i <= right; ++i) {
        const bool open = !visited[other_start + i] && fillable(i, row);
        if (open && !in_run) seeds.push_back({i, row});
        in_run = open;
      }
    }
  }
  if (changed_count == 0) return 0;
  if (!within_simulation_budget(level_, level_.water.surfaces)) {
    snapshot.restore(mask);
    return 0;
  }
  EditStep step;
  step.label = surface_step_label("Fill", fill_id);
  step.mask = snapshot.take_delta(mask);
  history_.push(std::move(step));
  coalesce_open_ = false;
  note_mask_change(changed);
  ++change_count_;
  return changed_count;
}

// --- Fill to spill ---

std::optional<LevelEditor::SpillFill> LevelEditor::preview_spill(
    glm::dvec2 point_m, bool run_into_other_surfaces) const {
  const WaterMask& mask = level_.water.mask;
  // Grow the selected surface when the basin holds some of its water: try with its samples open.
  const uint16_t selected = static_cast<uint16_t>(selected_id_);
  SpillOptions options;
  options.own_id = selected;
  options.other_surfaces_are_walls = !run_into_other_surfaces;
  std::optional<SpillBasin> basin = find_spill_basin(level_.terrain, mask, point_m, options);
  if (!basin) return std::nullopt;
  SpillFill fill;
  fill.grows_selected =
      selected != 0 && std::any_of(basin->samples.begin(), basin->samples.end(),
                                   [&](uint32_t index) { return mask.ids[index] == selected; });
  if (!fill.grows_selected && selected != 0) {
    // A new surface: the selected one's water is a wall like any other's.
    options.own_id = 0;
    basin = find_spill_basin(level_.terrain, mask, point_m, options);
    if (!basin) return std::nullopt;
  }
  fill.surface_id = fill.grows_selected ? selected_id_ : 0;
  for (const uint32_t index : basin->samples) {
    const uint16_t id = mask.ids[index];
    if (fill.grows_selected && id == selected) continue;
    ++fill.samples_changed;
    if (id != 0) ++fill.taken_from_others;
  }
  fill.basin = std::move(*basin);
  return fill;
}

LevelEditor::SpillFillResult LevelEditor::fill_to_spill(glm::dvec2 point_m,
                                                        bool run_into_other_surfaces) {
  if (stroke_) end_stroke();
  if (level_drag_) end_level_drag();
  SpillFillResult result;
  std::optional<SpillFill>& fill = result.fill;
  fill = preview_spill(point_m, run_into_other_surfaces);
  auto refuse = [&](SpillRefusal why) {
    result.refusal = why;
    return result;
  };
  if (!fill) {
    return refuse(on_terrain(level_.terrain, point_m) ? SpillRefusal::kInOtherSurface
                                                      : SpillRefusal::kOffTerrain);
  }
  if (fill->basin.empty()) return refuse(SpillRefusal::kNoHollow);
  if (!schema::kHeightRangeM.contains(fill->basin.spill_level_m))
    return refuse(SpillRefusal::kOutOfHeightRange);
  std::vector<WaterSurface> surfaces = level_.water.surfaces;
  std::string surface_name;
  if (fill->grows_selected) {
    for (WaterSurface& s : surfaces) {
      if (s.id != fill->surface_id) continue;
      if (fill->samples_changed == 0 && s.level_m == fill->basin.spill_level_m)
        return refuse(SpillRefusal::kAlreadyFull);
      s.level_m = fill->basin.spill_level_m;
      surface_name = s.name;
    }
  } else {
    const std::optional<WaterSurface> surface = new_surface_defaults(fill->basin.spill_level_m);
    if (!surface) return refuse(SpillRefusal::kTooManySurfaces);
    fill->surface_id = surface->id;
    surface_name = surface->name;
    surfaces.push_back(*surface);
  }

  WaterMask& mask = level_.water.mask;
  TileSnapshot snapshot;
  snapshot.reset(mask);
  snapshot.touch(mask, fill->basin.bounds);
  const uint16_t fill_id = static_cast<uint16_t>(fill->surface_id);
  for (const uint32_t index : fill->basin.samples)
    mask.ids[index] = fill_id;
  // Surfaces whose every sample was taken over keep their settings (undo brings the samples
  // back); the level is checked as it will be saved.
  if (!within_simulation_budget(level_, surfaces)) {
    snapshot.restore(mask);
    return refuse(SpillRefusal::kOverCellBudget);
  }
  EditStep step;
  step.label = step_label("Fill to spill", surface_name);
  step.mask = snapshot.take_delta(mask);
  step.surfaces_before = level_.water.surfaces;
  step.surfaces_after = surfaces;
  history_.push(std::move(step));
  coalesce_open_ = false;
  level_.water.surfaces = std::move(surfaces);
  selected_id_ = fill->surface_id;
  note_mask_change(fill->basin.bounds);
  ++change_count_;
  return result;
}

// --- Dry samples, level drag, eyedropper ---

size_t LevelEditor::dry_sample_count(int id) const {
  const WaterSurface* surface = level_.water.find(id);
  if (!surface || id == 0) return 0;
  const WaterMask& mask = level_.water.mask;
  const uint16_t target = static_cast<uint16_t>(id);
  size_t dry = 0;
  for (int j = 0; j < mask.height; ++j) {
    const uint16_t* row = mask.ids.data() + static_cast<size_t>(j) * mask.width;
    for (int i = 0; i < mask.width; ++i)
      if (row[i] == target && !(level_.terrain.sample_height_m(i, j) < surface->level_m)) ++dry;
  }
  return dry;
}

bool LevelEditor::begin_level_drag() {
  if (stroke_) end_stroke();
  if (level_drag_) end_level_drag();
  const WaterSurface* surface = selected_surface();
  if (!surface) return false;
  const WaterMask& mask = level_.water.mask;
  const uint16_t own = static_cast<uint16_t>(surface->id);
  LevelDragStart start;
  double seed_height_m = 0.0;
  size_t seed = 0;
  for (size_t index = 0; index < mask.ids.size(); ++index) {
    if (mask.ids[index] != own) continue;
    const int i = static_cast<int>(index % mask.width);
    const int j = static_cast<int>(index / mask.width);
    const double height_m = level_.terrain.sample_height_m(i, j);
    if (start.own_samples.empty() || height_m < seed_height_m) {
      seed_height_m = height_m;
      seed = index;
    }
    start.own_samples.push_back(static_cast<uint32_t>(index));
    start.own_bounds.add(i, j);
  }
  if (start.own_samples.empty()) return false;
  LevelDrag drag;
  drag.surface_id = surface->id;
  drag.seed = {static_cast<int>(seed % mask.width), static_cast<int>(seed / mask.width)};
  drag.start_level_m = drag.level_m = surface->level_m;
  SpillOptions options;
  options.own_id = own;
  const std::optional<SpillBasin> basin = find_spill_basin(
      level_.terrain, mask, sample_position_m(level_.terrain, drag.seed.x, drag.seed.y), options);
  // A surface already standing above its basin's pass may go back to where it was.
  drag.spill_level_m = std::max(basin ? basin->spill_level_m : seed_height_m, drag.start_level_m);
  drag.samples = start.own_samples.size();
  start.snapshot.reset(mask);
  start.surfaces = level_.water.surfaces;
  level_drag_start_ = std::move(start);
  level_drag_ = drag;
  coalesce_open_ = false;
  return true;
}

const LevelEditor::LevelDrag& LevelEditor::drag_level_to(double level_m, bool run_over_spill) {
  LevelDrag& drag = *level_drag_;
  LevelDragStart& start = level_drag_start_;
  if (!std::isfinite(level_m)) return drag;
  level_m = std::clamp(level_m, schema::kHeightRangeM.min, schema::kHeightRangeM.max);
  drag.snapped = !run_over_spill && level_m > drag.spill_level_m;
  if (drag.snapped) level_m = drag.spill_level_m;

  // Back to the mask as it was at begin, less the surface's own samples, then flood from the
  // seed: what the surface holds is always a function of the level alone.
  WaterMask& mask = level_.water.mask;
  start.snapshot.restore(mask);
  start.snapshot.touch(mask, start.own_bounds);
  const uint16_t own = static_cast<uint16_t>(drag.surface_id);
  for (const uint32_t index : start.own_samples)
    mask.ids[index] = 0;
  const int width = mask.width;
  const int height = mask.height;
  auto open = [&](size_t index) {
    const uint16_t id = mask.ids[index];
    return (id == 0 || run_over_spill) && id != own &&
           level_.terrain.sample_height_m(static_cast<int>(index % width),
                                          static_cast<int>(index / width)) < level_m;
  };
  std::vector<uint32_t> region;
  SampleRect bounds;
  const size_t seed = static_cast<size_t>(drag.seed.y) * width + drag.seed.x;
  std::vector<uint8_t> entered(mask.ids.size(), 0);
  if (open(seed)) {
    std::vector<size_t> stack{seed};
    entered[seed] = 1;
    while (!stack.empty()) {
      const size_t index = stack.back();
      stack.pop_back();
      region.push_back(static_cast<uint32_t>(index));
      const int i = static_cast<int>(index % width);
      const int j = static_cast<int>(index / width);
      bounds.add(i, j);
      auto visit = [&](size_t next) {
        if (entered[next] || !open(next)) return;
        entered[next] = 1;
        stack.push_back(next);
      };
      if (i > 0) visit(index - 1);
      if (i + 1 < width) visit(index + 1);
      if (j > 0) visit(index - width);
      if (j + 1 < height) visit(index + width);
    }
  }
  start.snapshot.touch(mask, bounds);
  drag.taken_from_others = 0;
  for (const uint32_t index : region) {
    if (mask.ids[index] != 0) ++drag.taken_from_others;
    mask.ids[index] = own;
  }
  drag.samples = region.size();
  drag.level_m = level_m;
  for (WaterSurface& s : level_.water.surfaces)
    if (s.id == drag.surface_id) s.level_m = level_m;
  note_mask_change(start.own_bounds);
  note_mask_change(start.last_bounds);
  note_mask_change(bounds);
  start.last_bounds = bounds;
  ++change_count_;
  return drag;
}

bool LevelEditor::end_level_drag() {
  if (!level_drag_) return false;
  const LevelDrag drag = *level_drag_;
  level_drag_.reset();
  LevelDragStart start = std::move(level_drag_start_);
  level_drag_start_ = {};
  if (!within_simulation_budget(level_, level_.water.surfaces)) {
    start.snapshot.restore(level_.water.mask);
    level_.water.surfaces = start.surfaces;
    note_mask_change(start.own_bounds);
    note_mask_change(start.last_bounds);
    ++change_count_;
    return false;
  }
  EditStep step;
  const WaterSurface* surface = level_.water.find(drag.surface_id);
  step.label = step_label("Drag level", surface ? surface->name : std::to_string(drag.surface_id));
  step.mask = start.snapshot.take_delta(level_.water.mask);
  if (step.mask.empty() && start.surfaces == level_.water.surfaces) return false;
  step.surfaces_before = std::move(start.surfaces);
  step.surfaces_after = level_.water.surfaces;
  history_.push(std::move(step));
  coalesce_open_ = false;
  return true;
}

void LevelEditor::cancel_level_drag() {
  if (!level_drag_) return;
  level_drag_.reset();
  LevelDragStart start = std::move(level_drag_start_);
  level_drag_start_ = {};
  start.snapshot.restore(level_.water.mask);
  level_.water.surfaces = std::move(start.surfaces);
  note_mask_change(start.own_bounds);
  note_mask_change(start.last_bounds);
  ++change_count_;
}

bool LevelEditor::set_level_from_ground(glm::dvec2 point_m) {
  const WaterSurface* surface = selected_surface();
  if (!surface || !on_terrain(level_.terrain, point_m)) return false;
  WaterSurface changed = *surface;
  changed.level_m = level_.terrain.height_at_m(point_m.x, point_m.y);
  if (changed.level_m == surface->level_m || !surface_is_valid(changed)) return false;
  std::vector<WaterSurface> after = level_.water.surfaces;
  for (WaterSurface& s : after)
    if (s.id == changed.id) s = changed;
  return edit_surfaces(step_label("Set level", changed.name) + " from the ground", std::move(after),
                       false, changed.id, kNoCoalescing);
}

// --- Surfaces ---

std::string LevelEditor::surface_step_label(std::string_view verb, int id) const {
  const WaterSurface* surface = level_.water.find(id);
  return step_label(verb, surface ? surface->name : "surface " + std::to_string(id));
}

bool LevelEditor::edit_surfaces(const std::string& label, std::vector<WaterSurface> after,
                                bool coalesce, int coalesce_surface, int coalesce_kind) {
  if (stroke_) end_stroke();
  if (level_drag_) end_level_drag();
  if (after == level_.water.surfaces) return false;
  EditStep step;
  step.label = label;
  step.surfaces_before = level_.water.surfaces;
  step.surfaces_after = after;
  record(std::move(step), coalesce, coalesce_surface, coalesce_kind);
  level_.water.surfaces = std::move(after);
  fix_selection();
  ++change_count_;
  return true;
}

void LevelEditor::record(EditStep step, bool coalesce, int coalesce_surface, int coalesce_kind) {
  const bool merge = coalesce && coalesce_kind != kNoCoalescing && coalesce_open_ &&
                     coalesce_surface_ == coalesce_surface && coalesce_kind_ == coalesce_kind &&
                     history_.can_undo() && !history_.can_redo();
  if (merge) {
    // Keep the state before the first edit of the drag, take the state after this one.
    const EditStep& top = history_.undo_step();
    step.surfaces_before = top.surfaces_before;
    step.schedule_before = top.schedule_before;
    step.name_before = top.name_before;
    step.render_before = top.render_before;
    step.props_before = top.props_before;
    history_.replace_top(std::move(step));
  } else {
    history_.push(std::move(step));
  }
  coalesce_open_ = coalesce_kind != kNoCoalescing;
  coalesce_surface_ = coalesce_surface;
  coalesce_kind_ = coalesce_kind;
}

int LevelEditor::add_surface_at(glm::dvec2 point_m, double offset_m) {
  const double x = std::isfinite(point_m.x) ? point_m.x : 0.0;
  const double z = std::isfinite(point_m.y) ? point_m.y : 0.0;
  return add_surface(level_.terrain.height_at_m(x, z) + offset_m);
}

int LevelEditor::next_free_surface_id() const {
  std::set<int> used;
  for (const WaterSurface& s : level_.water.surfaces)
    used.insert(s.id);
  const int after_largest = used.empty() ? 1 : *used.rbegin() + 1;
  if (after_largest <= 65535) return after_largest;
  for (int candidate = 1; candidate <= 65535; ++candidate)
    if (!used.count(candidate)) return candidate;
  return 0;
}

std::optional<WaterSurface> LevelEditor::new_surface_defaults(double level_m) const {
  if (!schema::kHeightRangeM.contains(level_m) ||
      level_.water.surfaces.size() >= static_cast<size_t>(schema::kMaxSurfaces)) {
    return std::nullopt;
  }
  const int id = next_free_surface_id();
  if (id == 0) return std::nullopt;
  WaterSurface surface;
  surface.id = id;
  surface.name = "Water " + std::to_string(id);
  surface.level_m = level_m;
  return surface;
}

int LevelEditor::add_surface(double level_m) {
  const std::optional<WaterSurface> surface = new_surface_defaults(level_m);
  if (!surface) return 0;
  const int id = surface->id;
  std::vector<WaterSurface> after = level_.water.surfaces;
  after.push_back(*surface);
  edit_surfaces(step_label("New surface", surface->name), std::move(after), false, id,
                kNoCoalescing);
  selected_id_ = id;
  return id;
}

bool LevelEditor::rename_surface(int id, const std::string& name) {
  const WaterSurface* current = level_.water.find(id);
  if (!current) return false;
  const std::string label = step_label("Rename surface", current->name + " to " + name);
  std::vector<WaterSurface> after = level_.water.surfaces;
  for (WaterSurface& s : after)
    if (s.id == id) s.name = name;
  return edit_surfaces(label, std::move(after), false, id, kNoCoalescing);
}

bool LevelEditor::delete_surface(int id) {
  if (stroke_) end_stroke();
  if (level_drag_) end_level_drag();
  if (!level_.water.find(id)) return false;
  WaterMask& mask = level_.water.mask;
  TileSnapshot snapshot;
  snapshot.reset(mask);
  SampleRect cleared;
  const uint16_t target = static_cast<uint16_t>(id);
  for (int j = 0; j < mask.height; ++j) {
    uint16_t* row = mask.ids.data() + static_cast<size_t>(j) * mask.width;
    for (int i = 0; i < mask.width; ++i) {
      if (row[i] != target) continue;
      int end = i;  // one touch per run of the surface's samples
      while (end + 1 < mask.width && row[end + 1] == target)
        ++end;
      snapshot.touch(mask, SampleRect{i, j, end, j});
      std::fill(row + i, row + end + 1, uint16_t{0});
      cleared.add(i, j);
      cleared.add(end, j);
      i = end;
    }
  }
  EditStep step;
  step.label = step_label("Delete surface", level_.water.find(id)->name);
  step.mask = snapshot.take_delta(mask);
  step.surfaces_before = level_.water.surfaces;
  std::vector<WaterSurface> after = level_.water.surfaces;
  std::erase_if(after, [id](const WaterSurface& s) { return s.id == id; });
  step.surfaces_after = after;
  history_.push(std::move(step));
  coalesce_open_ = false;
  level_.water.surfaces = std::move(after);
  fix_selection();
  note_mask_change(cleared);
  ++change_count_;
  return true;
}

bool LevelEditor::set_surface_level(int id, double level_m, bool coalesce) {
  const WaterSurface* current = level_.water.find(id);
  if (!current) return false;
  WaterSurface changed = *current;
  changed.level_m = level_m;
  return set_surface_kind(id, changed, coalesce, kLevelEdit);
}

bool LevelEditor::set_fog(int id, const FogSettings& fog, bool coalesce) {
  const WaterSurface* current = level_.water.find(id);
  if (!current) return false;
  WaterSurface changed = *current;
  changed.fog = fog;
  return set_surface_kind(id, changed, coalesce, kFogEdit);
}

bool LevelEditor::set_sim(int id, const SimSettings& sim, bool coalesce) {
  const WaterSurface* current = level_.water.find(id);
  if (!current) return false;
  WaterSurface changed = *current;
  changed.sim = sim;
  return set_surface_kind(id, changed, coalesce, kSimEdit);
}

bool LevelEditor::set_reflection(int id, const ReflectionSettings& reflection, bool coalesce) {
  const WaterSurface* current = level_.water.find(id);
  if (!current) return false;
  WaterSurface changed = *current;
  changed.reflection = reflection;
  return set_surface_kind(id, changed, coalesce, kReflectionEdit);
}

bool LevelEditor::set_surface_kind(int id, const WaterSurface& settings, bool coalesce, int kind) {
  if (!level_.water.find(id)) return false;
  WaterSurface changed = settings;
  changed.id = id;
  if (!surface_is_valid(changed)) return false;
  std::vector<WaterSurface> after = level_.water.surfaces;
  bool cell_changed = false;
  for (WaterSurface& s : after) {
    if (s.id != id) continue;
    cell_changed = s.sim.cell_m != changed.sim.cell_m;
    s = changed;
  }
  // A smaller cell grows the surface's grid: refused when the level's grids would exceed the
  // budget (the bounds only need the mask pass when the cell size moves).
  if (cell_changed && !within_simulation_budget(level_, after)) return false;
  // By CoalesceKind: kNoCoalescing, kLevelEdit, kFogEdit, kSimEdit, kReflectionEdit.
  static const char* const kLabels[] = {"Edit surface", "Set level", "Edit fog", "Edit simulation",
                                        "Edit reflection"};
  const char* verb = kind >= 0 && kind <= kReflectionEdit ? kLabels[kind] : "Edit surface";
  return edit_surfaces(step_label(verb, changed.name), std::move(after), coalesce, id, kind);
}

bool LevelEditor::set_schedule(const ScheduleSettings& schedule, bool coalesce) {
  if (stroke_) end_stroke();
  if (schedule == level_.schedule || !schema::validate_schedule(schedule, "").ok()) return false;
  EditStep step;
  step.label = "Edit schedule";
  step.schedule_before = level_.schedule;
  step.schedule_after = schedule;
  record(std::move(step), coalesce, 0, kScheduleEdit);
  level_.schedule = schedule;
  ++change_count_;
  return true;
}

bool LevelEditor::set_render(const RenderSettings& render, bool coalesce) {
  if (stroke_) end_stroke();
  if (render == level_.render || !schema::validate_render(render, "").ok()) return false;
  EditStep step;
  step.label = "Edit water rendering";
  step.render_before = level_.render;
  step.render_after = render;
  record(std::move(step), coalesce, 0, kRenderEdit);
  level_.render = render;
  ++change_count_;
  return true;
}

int LevelEditor::add_prop(const Prop& prop) {
  if (stroke_) end_stroke();
  if (!prop_is_valid(prop)) return -1;
  std::vector<Prop> after = level_.props;
  after.push_back(prop);
  EditStep step;
  step.label = step_label("Place prop", prop_name(prop));
  step.props_before = level_.props;
  step.props_after = after;
  record(std::move(step), false, 0, kNoCoalescing);
  level_.props = std::move(after);
  ++change_count_;
  return static_cast<int>(level_.props.size()) - 1;
}

bool LevelEditor::set_prop(size_t index, const Prop& prop, bool coalesce) {
  if (stroke_) end_stroke();
  if (index >= level_.props.size() || !prop_is_valid(prop) || level_.props[index] == prop) {
    return false;
  }
  std::vector<Prop> after = level_.props;
  after[index] = prop;
  EditStep step;
  step.label = step_label("Edit prop", prop_name(prop));
  step.props_before = level_.props;
  step.props_after = after;
  record(std::move(step), coalesce, static_cast<int>(index) + 1, kPropEdit);
  level_.props = std::move(after);
  ++change_count_;
  return true;
}

bool LevelEditor::delete_prop(size_t index) {
  if (stroke_) end_stroke();
  if (index >= level_.props.size()) return false;
  std::vector<Prop> after = level_.props;
  after.erase(after.begin() + static_cast<std::ptrdiff_t>(index));
  EditStep step;
  step.label = step_label("Delete prop", prop_name(level_.props[index]));
  step.props_before = level_.props;
  step.props_after = after;
  record(std::move(step), false, 0, kNoCoalescing);
  level_.props = std::move(after);
  ++change_count_;
  return true;
}

bool LevelEditor::set_level_name(const std::string& name) {
  if (stroke_) end_stroke();
  if (name == level_.name) return false;
  EditStep step;
  step.label = "Rename level";
  step.name_before = level_.name;
  step.name_after = name;
  record(std::move(step), false, 0, kNoCoalescing);
  level_.name = name;
  ++change_count_;
  return true;
}

// --- Undo / redo ---

bool LevelEditor::can_undo() const {
  return history_.can_undo() || stroke_active() || level_drag_.has_value();
}
bool LevelEditor::can_redo() const {
  return !stroke_active() && !level_drag_ && history_.can_redo();
}

std::string LevelEditor::undo_label() const {
  if (stroke_ && !stroke_->changed.empty())
    return surface_step_label(stroke_->mode == BrushMode::kPaint ? "Paint" : "Erase", stroke_->id);
  return history_.can_undo() ? history_.undo_step().label : std::string();
}

std::string LevelEditor::redo_label() const {
  return can_redo() ? history_.redo_step().label : std::string();
}

void LevelEditor::apply(const EditStep& step, bool forward) {
  apply_mask_delta(level_.water.mask, step.mask, forward);
  changed_mask_.mark(step.mask);  // its tiles, not their bounding box
  const auto& surfaces = forward ? step.surfaces_after : step.surfaces_before;
  if (surfaces) level_.water.surfaces = *surfaces;
  const auto& schedule = forward ? step.schedule_after : step.schedule_before;
  if (schedule) level_.schedule = *schedule;
  const auto& name = forward ? step.name_after : step.name_before;
  if (name) level_.name = *name;
  const auto& render = forward ? step.render_after : step.render_before;
  if (render) level_.render = *render;
  const auto& props = forward ? step.props_after : step.props_before;
  if (props) level_.props = *props;
  if (step.flow) apply_flow_delta(level_.water.flow, level_.water.mask, *step.flow, forward);
  fix_selection();
  ++change_count_;
}

bool LevelEditor::undo() {
  if (stroke_) end_stroke();
  if (level_drag_) end_level_drag();
  if (flow_stroke_) end_flow_stroke();
  coalesce_open_ = false;
  if (!history_.can_undo()) return false;
  apply(history_.undo_step(), false);
  history_.step_back();
  return true;
}

bool LevelEditor::redo() {
  if (stroke_) end_stroke();
  if (level_drag_) end_level_drag();
  if (flow_stroke_) end_flow_stroke();
  coalesce_open_ = false;
  if (!history_.can_redo()) return false;
  apply(history_.redo_step(), true);
  history_.step_forward();
  return true;
}

}  // namespace tarn::editor
