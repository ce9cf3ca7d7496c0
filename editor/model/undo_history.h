#pragma once
// The undo history: a list of EditSteps with a cursor. Each step holds only what it changed:
// the mask tiles it touched (bytes before and after, per kUndoTileSide-sample tile) and, for
// surface or schedule edits, the small lists before and after. Applying a step backwards or
// forwards copies those bytes back, so undo and redo restore the level exactly.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "level/level.h"
#include "model/brush.h"

namespace tarn::editor {

// Side of an undo tile in samples: 64 x 64 x 2 bytes = 8 KiB per tile and side.
inline constexpr int kUndoTileSide = 64;

// The undo history's memory limit unless set otherwise: 256 MiB. A stroke over every sample of
// a 4096² mask keeps 64 MiB (4096 tiles of 16 KiB, before and after), so four of those fit,
// or about 1170 ordinary 16 m drags on Big Valley (14 tiles each, 229 KiB). Past it the oldest
// steps are dropped (UndoHistory::dropped_steps counts them; the editor's status line says so).
inline constexpr size_t kDefaultUndoMemoryLimitBytes = size_t{256} << 20;

// One tile's samples before and after a step; tiles on the right and bottom edges of the mask
// may be smaller than kUndoTileSide (width = min(64, mask width - tile_x * 64)).
struct TileDelta {
  int tile_x = 0;                // tile column: samples [tile_x * 64, tile_x * 64 + width)
  int tile_y = 0;                // tile row
  int width = 0;                 // samples
  int height = 0;                // samples
  std::vector<uint16_t> before;  // row-major width x height
  std::vector<uint16_t> after;
};

struct MaskDelta {
  std::vector<TileDelta> tiles;  // sorted by (tile_y, tile_x), each tile once
  size_t memory_bytes() const;   // bytes of before + after
  bool empty() const { return tiles.empty(); }
};

// Writes each tile's `after` (forward) or `before` bytes into `mask`.
void apply_mask_delta(WaterMask& mask, const MaskDelta& delta, bool forward);

// Copies of mask tiles as they were before an edit touched them, taken on first touch, so a
// stroke of any length copies each tile at most once.
class TileSnapshot {
 public:
  // Forgets all copies; `mask` gives the grid (tile counts).
  void reset(const WaterMask& mask);
  // Copies every tile overlapping `rect` that has no copy yet. Call before changing samples.
  void touch(const WaterMask& mask, const SampleRect& rect);
  // The touched tiles whose samples differ now, with their before and after bytes.
  MaskDelta diff(const WaterMask& now) const;
  // As diff(), but moves the copies into the delta instead of copying them (cheaper for big
  // strokes) and leaves the snapshot empty, as after reset().
  MaskDelta take_delta(const WaterMask& now);
  // Writes every copied tile back into `mask`.
  void restore(WaterMask& mask) const;

 private:
  int tiles_x_ = 0;
  int tiles_y_ = 0;
  std::vector<int> slot_of_tile_;   // per tile: index into touched_, or -1
  std::vector<TileDelta> touched_;  // `before` filled, `after` allocated (its bytes undefined)
};

// A flow-map edit: the velocities of the rectangle of samples it changed, before and after. A
// stroke that made the level's first flow map (the level had none) records `created`: undoing
// it takes the whole map away again, so the level goes back to format version 1.
struct FlowDelta {
  SampleRect rect;
  bool created = false;
  std::vector<glm::vec2> before, after;  // row-major over rect, m/s
  size_t memory_bytes() const { return (before.size() + after.size()) * sizeof(glm::vec2); }
};

// Writes the delta's `after` (forward) or `before` velocities into `flow` (making or removing
// the map for a delta that `created` it; `mask` gives its size).
void apply_flow_delta(FlowMap& flow, const WaterMask& mask, const FlowDelta& delta, bool forward);

// An undo step's label: what it did and to what, "Paint (Pond 3)", "Set level (North lake)",
// "Place prop (crate.glb)", so "undid ..." and the Edit menu name the surface or prop.
inline std::string step_label(std::string_view verb, std::string_view what) {
  return std::string(verb) + " (" + std::string(what) + ")";
}

// One undo step.
struct EditStep {
  std::string label;  // for menus and the status line: step_label(), or "Edit schedule"
  MaskDelta mask;
  std::optional<std::vector<WaterSurface>> surfaces_before, surfaces_after;
  std::optional<ScheduleSettings> schedule_before, schedule_after;
  std::optional<std::string> name_before, name_after;  // the level's name
  std::optional<RenderSettings> render_before, render_after;
  std::optional<std::vector<Prop>> props_before, props_after;
  std::optional<FlowDelta> flow;
  uint64_t serial = 0;  // set by UndoHistory: unique per recorded (or merged) state
  size_t memory_bytes() const;
};

class UndoHistory {
 public:
  // Records `step` after the cursor, dropping every step that could have been redone.
  // Gives it a fresh serial. Oldest steps are dropped while memory_bytes() > the limit (the
  // newest step always stays).
  void push(EditStep step);
  // Replaces the step just before the cursor (a coalesced slider edit) and gives it a fresh
  // serial. Contract: can_undo().
  void replace_top(EditStep step);
  bool can_undo() const { return cursor_ > 0; }
  bool can_redo() const { return cursor_ < steps_.size(); }
  // The step undo() / redo() would apply; contract: can_undo() / can_redo().
  const EditStep& undo_step() const { return steps_[cursor_ - 1]; }
  const EditStep& redo_step() const { return steps_[cursor_]; }
  // Move the cursor (the caller applies the step it got from undo_step/redo_step).
  void step_back() { --cursor_; }
  void step_forward() { ++cursor_; }

  size_t size() const { return steps_.size(); }
  size_t cursor() const { return cursor_; }
  const std::vector<EditStep>& steps() const { return steps_; }
  // The serial of the step before the cursor; 0 at the bottom (the level as opened).
  uint64_t state_id() const { return cursor_ == 0 ? bottom_serial_ : steps_[cursor_ - 1].serial; }
  size_t memory_bytes() const { return memory_bytes_; }
  size_t memory_limit_bytes() const { return memory_limit_bytes_; }
  void set_memory_limit_bytes(size_t limit) { memory_limit_bytes_ = limit; }
  // Steps dropped off the bottom to stay within the limit, since this history was made.
  size_t dropped_steps() const { return dropped_steps_; }

 private:
  std::vector<EditStep> steps_;
  size_t cursor_ = 0;
  uint64_t next_serial_ = 1;
  uint64_t bottom_serial_ = 0;  // changes when old steps are dropped off the bottom
  size_t memory_bytes_ = 0;
  size_t memory_limit_bytes_ = kDefaultUndoMemoryLimitBytes;
  size_t dropped_steps_ = 0;
};

}  // namespace tarn::editor
