#pragma once
// Which parts of the water mask changed since the UI last uploaded it, kept per undo tile
// (kUndoTileSide x kUndoTileSide samples, the same grid the undo history copies), each tile
// with the exact rectangle of its changed samples. The UI uploads only those rectangles to the
// GPU (glTextureSubImage2D), so a diagonal stroke or its undo on a 4096² mask sends the tiles it
// touched, not their bounding box (which for a stroke corner to corner is the whole mask).
// Pure: no GL.

#include <cstddef>
#include <vector>

#include "level/terrain_grid.h"
#include "model/undo_history.h"

namespace tarn::editor {

class DirtyTiles {
 public:
  // Forgets everything; a mask of width x height samples gives the tile grid.
  void reset(int width, int height);
  // Marks the samples of `rect` (clipped to the mask) as changed.
  void mark(const SampleRect& rect);
  // Marks every tile of `delta` (an undo or redo), each with its whole tile rectangle.
  void mark(const MaskDelta& delta);
  bool empty() const { return dirty_.empty(); }
  // Tiles holding a changed sample.
  size_t dirty_tile_count() const { return dirty_.size(); }
  // The changed samples as rectangles to upload: per row of tiles, one rectangle per run of
  // neighbouring dirty tiles (the union of their rectangles), sorted by tile row then column.
  // Then forgets them, as reset() does.
  std::vector<SampleRect> take_rects();

 private:
  int width_ = 0;
  int height_ = 0;
  int tiles_x_ = 0;
  int tiles_y_ = 0;
  std::vector<SampleRect> rect_of_tile_;  // per tile: its changed samples (empty: clean)
  std::vector<int> dirty_;                // indices of the tiles whose rect is not empty
};

}  // namespace tarn::editor
