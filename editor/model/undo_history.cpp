#include "model/undo_history.h"

#include <algorithm>
#include <cassert>
#include <cstring>

namespace tarn::editor {

namespace {

size_t surfaces_bytes(const std::optional<std::vector<WaterSurface>>& surfaces) {
  if (!surfaces) return 0;
  size_t bytes = surfaces->capacity() * sizeof(WaterSurface);
  for (const WaterSurface& s : *surfaces)
    bytes += s.name.capacity();
  return bytes;
}

// Copies the samples of tile (tile_x, tile_y) of `mask` into `out` (width x height).
void copy_tile_out(const WaterMask& mask, const TileDelta& tile, std::vector<uint16_t>& out) {
  out.resize(static_cast<size_t>(tile.width) * tile.height);
  const int i0 = tile.tile_x * kUndoTileSide;
  const int j0 = tile.tile_y * kUndoTileSide;
  for (int row = 0; row < tile.height; ++row) {
    const uint16_t* src = mask.ids.data() + static_cast<size_t>(j0 + row) * mask.width + i0;
    std::memcpy(out.data() + static_cast<size_t>(row) * tile.width, src,
                sizeof(uint16_t) * tile.width);
  }
}

void copy_tile_in(WaterMask& mask, const TileDelta& tile, const std::vector<uint16_t>& in) {
  const int i0 = tile.tile_x * kUndoTileSide;
  const int j0 = tile.tile_y * kUndoTileSide;
  for (int row = 0; row < tile.height; ++row) {
    uint16_t* dst = mask.ids.data() + static_cast<size_t>(j0 + row) * mask.width + i0;
    std::memcpy(dst, in.data() + static_cast<size_t>(row) * tile.width,
                sizeof(uint16_t) * tile.width);
  }
}

}  // namespace

size_t MaskDelta::memory_bytes() const {
  size_t bytes = 0;
  for (const TileDelta& tile : tiles)
    bytes += (tile.before.size() + tile.after.size()) * sizeof(uint16_t);
  return bytes;
}

void apply_mask_delta(WaterMask& mask, const MaskDelta& delta, bool forward) {
  for (const TileDelta& tile : delta.tiles)
    copy_tile_in(mask, tile, forward ? tile.after : tile.before);
}

void TileSnapshot::reset(const WaterMask& mask) {
  tiles_x_ = (mask.width + kUndoTileSide - 1) / kUndoTileSide;
  tiles_y_ = (mask.height + kUndoTileSide - 1) / kUndoTileSide;
  slot_of_tile_.assign(static_cast<size_t>(tiles_x_) * tiles_y_, -1);
  touched_.clear();
}

void TileSnapshot::touch(const WaterMask& mask, const SampleRect& rect) {
  if (rect.empty()) return;
  assert(tiles_x_ == (mask.width + kUndoTileSide - 1) / kUndoTileSide);
  const int tx0 = std::max(0, rect.min_i / kUndoTileSide);
  const int ty0 = std::max(0, rect.min_j / kUndoTileSide);
  const int tx1 = std::min(tiles_x_ - 1, rect.max_i / kUndoTileSide);
  const int ty1 = std::min(tiles_y_ - 1, rect.max_j / kUndoTileSide);
  for (int ty = ty0; ty <= ty1; ++ty) {
    for (int tx = tx0; tx <= tx1; ++tx) {
      int& slot = slot_of_tile_[static_cast<size_t>(ty) * tiles_x_ + tx];
      if (slot >= 0) continue;
      TileDelta tile;
      tile.tile_x = tx;
      tile.tile_y = ty;
      tile.width = std::min(kUndoTileSide, mask.width - tx * kUndoTileSide);
      tile.height = std::min(kUndoTileSide, mask.height - ty * kUndoTileSide);
      copy_tile_out(mask, tile, tile.before);
      // The buffer for the bytes after the edit is allocated and written now, while the
      // stroke goes on, so committing copies into memory that is already mapped: page faults
      // on fresh memory made a whole-mask commit take 100+ ms instead of 10.
      tile.after = tile.before;
      slot = static_cast<int>(touched_.size());
      touched_.push_back(std::move(tile));
    }
  }
}

namespace {

// Whether `tile` in `mask` still holds the bytes of `before`, row by row, without a copy.
bool tile_equals(const WaterMask& mask, const TileDelta& tile,
                 const std::vector<uint16_t>& before) {
  const int i0 = tile.tile_x * kUndoTileSide;
  const int j0 = tile.tile_y * kUndoTileSide;
  for (int row = 0; row < tile.height; ++row) {
    const uint16_t* now = mask.ids.data() + static_cast<size_t>(j0 + row) * mask.width + i0;
    if (std::memcmp(now, before.data() + static_cast<size_t>(row) * tile.width,
                    sizeof(uint16_t) * tile.width) != 0) {
      return false;
    }
  }
  return true;
}

void sort_tiles(MaskDelta& delta) {
  std::sort(delta.tiles.begin(), delta.tiles.end(), [](const TileDelta& a, const TileDelta& b) {
    return a.tile_y != b.tile_y ? a.tile_y < b.tile_y : a.tile_x < b.tile_x;
  });
}

}  // namespace

MaskDelta TileSnapshot::diff(const WaterMask& now) const {
  MaskDelta delta;
  for (const TileDelta& tile : touched_) {
    if (tile_equals(now, tile, tile.before)) continue;
    TileDelta changed = tile;
    copy_tile_out(now, tile, changed.after);
    delta.tiles.push_back(std::move(changed));
  }
  sort_tiles(delta);
  return delta;
}

MaskDelta TileSnapshot::take_delta(const WaterMask& now) {
  MaskDelta delta;
  delta.tiles.reserve(touched_.size());
  for (TileDelta& tile : touched_) {
    if (tile_equals(now, tile, tile.before)) continue;
    copy_tile_out(now, tile, tile.after);
    delta.tiles.push_back(std::move(tile));
  }
  touched_.clear();
  std::fill(slot_of_tile_.begin(), slot_of_tile_.end(), -1);
  sort_tiles(delta);
  return delta;
}

void TileSnapshot::restore(WaterMask& mask) const {
  for (const TileDelta& tile : touched_)
    copy_tile_in(mask, tile, tile.before);
}

void apply_flow_delta(FlowMap& flow, const WaterMask& mask, const FlowDelta& delta, bool forward) {
  if (delta.created && !forward) {
    flow = {};
    return;
  }
  if (delta.created && flow.empty()) {
    flow.width = mask.width;
    flow.height = mask.height;
    flow.velocity_m_s.assign(static_cast<size_t>(mask.width) * mask.height, glm::vec2(0.0f));
  }
  const std::vector<glm::vec2>& values = forward ? delta.after : delta.before;
  const int w = delta.rect.max_i - delta.rect.min_i + 1;
  for (int j = delta.rect.min_j; j <= delta.rect.max_j; ++j) {
    for (int i = delta.rect.min_i; i <= delta.rect.max_i; ++i) {
      flow.velocity_m_s[static_cast<size_t>(j) * flow.width + i] =
          values[static_cast<size_t>(j - delta.rect.min_j) * w + (i - delta.rect.min_i)];
    }
  }
}

size_t EditStep::memory_bytes() const {
  size_t bytes = sizeof(EditStep) + label.capacity() + mask.memory_bytes();
  if (flow) bytes += flow->memory_bytes();
  bytes += surfaces_bytes(surfaces_before) + surfaces_bytes(surfaces_after);
  if (name_before) bytes += name_before->capacity();
  if (name_after) bytes += name_after->capacity();
  for (const auto* props : {&props_before, &props_after}) {
    if (*props) bytes += (*props)->capacity() * sizeof(Prop);
  }
  return bytes;
}

void UndoHistory::push(EditStep step) {
  for (size_t k = cursor_; k < steps_.size(); ++k)
    memory_bytes_ -= steps_[k].memory_bytes();
  steps_.erase(steps_.begin() + static_cast<std::ptrdiff_t>(cursor_), steps_.end());
  step.serial = next_serial_++;
  memory_bytes_ += step.memory_bytes();
  steps_.push_back(std::move(step));
  cursor_ = steps_.size();
  // Drop the oldest steps while over the limit; the newest always stays.
  size_t drop = 0;
  while (memory_bytes_ > memory_limit_bytes_ && drop + 1 < steps_.size()) {
    memory_bytes_ -= steps_[drop].memory_bytes();
    bottom_serial_ = steps_[drop].serial;
    ++drop;
  }
  if (drop > 0) {
    steps_.erase(steps_.begin(), steps_.begin() + static_cast<std::ptrdiff_t>(drop));
    cursor_ -= drop;
    dropped_steps_ += drop;
  }
}

void UndoHistory::replace_top(EditStep step) {
  assert(can_undo());
  for (size_t k = cursor_; k < steps_.size(); ++k)
    memory_bytes_ -= steps_[k].memory_bytes();
  steps_.erase(steps_.begin() + static_cast<std::ptrdiff_t>(cursor_), steps_.end());
  EditStep& top = steps_[cursor_ - 1];
  memory_bytes_ -= top.memory_bytes();
  step.serial = next_serial_++;
  memory_bytes_ += step.memory_bytes();
  top = std::move(step);
}

}  // namespace tarn::editor
