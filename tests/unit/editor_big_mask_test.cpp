// The editor model on a Big Valley-sized mask (issue 13 item 4): only the dirty tiles go to the
// GPU, a stroke's undo step is bounded by the area it changed, and the history's total is
// capped by kDefaultUndoMemoryLimitBytes with the oldest steps dropped and counted.

#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "level_fixture.h"
#include "model/dirty_tiles.h"
#include "model/level_editor.h"

namespace tarn::editor {
namespace {

using tarn::testing::grid_level;

constexpr int kBigSide = 4096;  // Big Valley's mask is 4097²; 4096² keeps the tiles whole

// A 4096² level, one sample per metre, whose surfaces' grids stay within the cell budget
// even when one covers the whole mask (4 m cells: 1024² cells).
Level big_level() {
  Level level = grid_level(kBigSide, kBigSide, 1.0);
  for (WaterSurface& s : level.water.surfaces)
    s.sim.cell_m = 4.0;
  return level;
}

size_t area(const SampleRect& rect) {
  return rect.empty() ? 0
                      : static_cast<size_t>(rect.max_i - rect.min_i + 1) *
                            static_cast<size_t>(rect.max_j - rect.min_j + 1);
}

// --- Dirty tiles ---

TEST(DirtyTiles, OneDabGivesItsExactRectangle) {
  DirtyTiles dirty;
  dirty.reset(300, 200);
  dirty.mark(SampleRect{10, 20, 14, 24});
  EXPECT_EQ(dirty.dirty_tile_count(), 1u);
  const std::vector<SampleRect> rects = dirty.take_rects();
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0], (SampleRect{10, 20, 14, 24}));
  EXPECT_TRUE(dirty.empty());
  EXPECT_TRUE(dirty.take_rects().empty());
}

TEST(DirtyTiles, RectanglesAreClippedAndNeighbouringTilesOfARowMerge) {
  DirtyTiles dirty;
  dirty.reset(300, 200);  // 5 x 4 tiles, the last column 44 samples wide, the last row 8
  dirty.mark(SampleRect{-5, 60, 70, 66});      // tiles (0,0), (1,0), (0,1), (1,1)
  dirty.mark(SampleRect{250, 190, 400, 400});  // tile (3,2)..(4,3), clipped to the mask
  EXPECT_EQ(dirty.dirty_tile_count(), 4u + 4u);
  const std::vector<SampleRect> rects = dirty.take_rects();
  ASSERT_EQ(rects.size(), 4u);  // one per tile row that has dirty tiles
  EXPECT_EQ(rects[0], (SampleRect{0, 60, 70, 63}));
  EXPECT_EQ(rects[1], (SampleRect{0, 64, 70, 66}));
  EXPECT_EQ(rects[2], (SampleRect{250, 190, 299, 191}));
  EXPECT_EQ(rects[3], (SampleRect{250, 192, 299, 199}));
}

TEST(DirtyTiles, ADiagonalStrokeAndItsUndoUploadOnlyTheTilesTheyTouched) {
  LevelEditor editor(big_level());
  editor.begin_stroke(BrushMode::kPaint, 16.0);
  for (int k = 0; k <= 64; ++k)
    editor.stroke_to({64.0 * k, 64.0 * k});  // corner to corner
  ASSERT_TRUE(editor.end_stroke());
  const auto uploaded_samples = [](const std::vector<SampleRect>& rects) {
    size_t samples = 0;
    for (const SampleRect& rect : rects)
      samples += area(rect);
    return samples;
  };
  // The stroke's union is the whole mask; its dirty tiles are a band along the diagonal.
  const size_t whole_mask = static_cast<size_t>(kBigSide) * kBigSide;
  const size_t stroke_samples = uploaded_samples(editor.take_changed_mask_rects());
  EXPECT_GT(stroke_samples, 0u);
  EXPECT_LT(stroke_samples, whole_mask / 10);  // 5.2%: runs of 2-3 tiles per row of tiles
  ASSERT_TRUE(editor.undo());
  const size_t undo_samples = uploaded_samples(editor.take_changed_mask_rects());
  EXPECT_GT(undo_samples, 0u);
  EXPECT_LT(undo_samples, whole_mask / 10);
  EXPECT_TRUE(editor.take_changed_mask_rects().empty());
}

// --- Undo memory ---

TEST(BigMaskUndo, AStrokesStepIsBoundedByTheAreaItChanged) {
  LevelEditor editor(big_level());
  const WaterMask before = editor.level().water.mask;
  editor.begin_stroke(BrushMode::kPaint, 16.0);
  for (int k = 0; k <= 40; ++k)
    editor.stroke_to({1000.0 + 10.0 * k, 2000.0 + (k % 10) * 30.0});  // the script's zigzag
  ASSERT_TRUE(editor.end_stroke());
  const WaterMask& after = editor.level().water.mask;
  std::set<std::pair<int, int>> changed_tiles;
  for (int j = 0; j < kBigSide; ++j)
    for (int i = 0; i < kBigSide; ++i)
      if (before.ids[static_cast<size_t>(j) * kBigSide + i] !=
          after.ids[static_cast<size_t>(j) * kBigSide + i]) {
        changed_tiles.insert({i / kUndoTileSide, j / kUndoTileSide});
      }
  ASSERT_FALSE(changed_tiles.empty());
  const size_t tile_bytes = 2u * 2u * kUndoTileSide * kUndoTileSide;  // before + after
  const EditStep& step = editor.history().undo_step();
  EXPECT_EQ(step.mask.tiles.size(), changed_tiles.size());
  EXPECT_EQ(step.mask.memory_bytes(), changed_tiles.size() * tile_bytes);
  EXPECT_LE(editor.undo_memory_bytes(), changed_tiles.size() * tile_bytes + 4096);
  // Two whole-mask copies would be 64 MiB; this drag keeps under 1% of that.
  EXPECT_LT(editor.undo_memory_bytes(), size_t{64 << 20} / 100);
}

TEST(BigMaskUndo, TheHistoryStaysWithinTheDefaultLimitDroppingTheOldestSteps) {
  LevelEditor editor(big_level());
  EXPECT_EQ(editor.history().memory_limit_bytes(), kDefaultUndoMemoryLimitBytes);
  // Each step repaints every sample (a 2900 m dab from the centre reaches the corners), with
  // surfaces 1 and 2 in turn, so each keeps all 4096 tiles: 64 MiB.
  const size_t whole_mask_step = size_t{64} << 20;
  const int steps = static_cast<int>(kDefaultUndoMemoryLimitBytes / whole_mask_step) + 2;
  for (int k = 0; k < steps; ++k) {
    ASSERT_TRUE(editor.select_surface(k % 2 == 0 ? 1 : 2));
    // Taking the other surface's samples, as Alt+drag does (paint alone leaves them).
    BrushSettings brush;
    brush.radius_m = 2900.0;
    brush.take_from_others = true;
    editor.begin_stroke(BrushMode::kPaint, brush);
    editor.stroke_to({2048.0, 2048.0});
    ASSERT_TRUE(editor.end_stroke());
    ASSERT_GE(editor.history().undo_step().mask.memory_bytes(), whole_mask_step);
    EXPECT_LE(editor.undo_memory_bytes(), kDefaultUndoMemoryLimitBytes);
  }
  // Four 64 MiB steps and their small bookkeeping do not fit in 256 MiB: three stay.
  EXPECT_EQ(editor.history().size(), 3u);
  EXPECT_EQ(editor.history().dropped_steps(), static_cast<size_t>(steps) - 3u);
  int undone = 0;
  while (editor.undo())
    ++undone;
  EXPECT_EQ(undone, 3);
  // The oldest kept step painted over a dropped one's water, which stays.
  EXPECT_EQ(editor.level().water.mask.at(0, 0), (steps - 4) % 2 == 0 ? 1 : 2);
}

}  // namespace
}  // namespace tarn::editor
