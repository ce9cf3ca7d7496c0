#include "model/dirty_tiles.h"

#include <algorithm>

namespace tarn::editor {

void DirtyTiles::reset(int width, int height) {
  width_ = std::max(width, 0);
  height_ = std::max(height, 0);
  tiles_x_ = (width_ + kUndoTileSide - 1) / kUndoTileSide;
  tiles_y_ = (height_ + kUndoTileSide - 1) / kUndoTileSide;
  rect_of_tile_.assign(static_cast<size_t>(tiles_x_) * tiles_y_, SampleRect{});
  dirty_.clear();
}

void DirtyTiles::mark(const SampleRect& rect) {
  const int min_i = std::max(rect.min_i, 0), min_j = std::max(rect.min_j, 0);
  const int max_i = std::min(rect.max_i, width_ - 1), max_j = std::min(rect.max_j, height_ - 1);
  if (max_i < min_i || max_j < min_j) return;
  for (int ty = min_j / kUndoTileSide; ty <= max_j / kUndoTileSide; ++ty) {
    for (int tx = min_i / kUndoTileSide; tx <= max_i / kUndoTileSide; ++tx) {
      const int index = ty * tiles_x_ + tx;
      SampleRect& tile = rect_of_tile_[static_cast<size_t>(index)];
      if (tile.empty()) dirty_.push_back(index);
      // The part of `rect` inside this tile.
      tile.add(std::max(min_i, tx * kUndoTileSide), std::max(min_j, ty * kUndoTileSide));
      tile.add(std::min(max_i, tx * kUndoTileSide + kUndoTileSide - 1),
               std::min(max_j, ty * kUndoTileSide + kUndoTileSide - 1));
    }
  }
}

void DirtyTiles::mark(const MaskDelta& delta) {
  for (const TileDelta& tile : delta.tiles) {
    const int i0 = tile.tile_x * kUndoTileSide, j0 = tile.tile_y * kUndoTileSide;
    mark(SampleRect{i0, j0, i0 + tile.width - 1, j0 + tile.height - 1});
  }
}

std::vector<SampleRect> DirtyTiles::take_rects() {
  std::sort(dirty_.begin(), dirty_.end());  // row-major tile indices: by row, then column
  std::vector<SampleRect> rects;
  for (size_t k = 0; k < dirty_.size(); ++k) {
    const int index = dirty_[k];
    const bool continues_run =
        k > 0 && dirty_[k - 1] == index - 1 && index % tiles_x_ != 0;  // same row, next column
    if (continues_run) {
      rects.back().add(rect_of_tile_[static_cast<size_t>(index)]);
    } else {
      rects.push_back(rect_of_tile_[static_cast<size_t>(index)]);
    }
    rect_of_tile_[static_cast<size_t>(index)] = SampleRect{};
  }
  dirty_.clear();
  return rects;
}

}  // namespace tarn::editor
