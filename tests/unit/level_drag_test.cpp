// LevelEditor's level drag: the selected surface's level follows the drag, its mask is the
// ground below the level connected to its seed, the drag stops at the spill level unless told
// to run over it (then it merges with what it floods), and a whole drag is one undo step. Also
// the painted-but-dry count and the eyedropper.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "level_fixture.h"
#include "model/level_editor.h"

namespace tarn::editor {
namespace {

constexpr int kSide = 65;       // samples per side, 1 m apart
constexpr double kPassM = 8.5;  // the saddle between the two basins, at (33, 32)

double distance_a(int i, int j) {
  return std::hypot(i - 16.0, j - 32.0);
}
double distance_b(int i, int j) {
  return std::hypot(i - 48.0, j - 32.0);
}
bool on_rim(int i, int j) {
  return i < 4 || j < 4 || i > kSide - 5 || j > kSide - 5;
}
// Two cones, A's floor at (16, 32) at 0 m and B's at (48, 32) at 1 m, both 0.5 m per metre,
// meeting in a saddle at kPassM; a 30 m rim all round.
double ground_m(int i, int j) {
  return on_rim(i, j) ? 30.0 : 0.5 * std::min(distance_a(i, j), distance_b(i, j) + 2.0);
}

Level two_basins_level() {
  Level level = testing::grid_level(kSide, kSide, 1.0);
  const double range_m = level.terrain.height_m.y - level.terrain.height_m.x;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      level.terrain.heightmap.values[static_cast<size_t>(j) * kSide + i] =
          static_cast<float>((ground_m(i, j) - level.terrain.height_m.x) / range_m);
  return level;
}

uint16_t id_at(const LevelEditor& editor, int i, int j) {
  return editor.level().water.mask.at(i, j);
}
// The ground as the level stores it (float samples): where ground_m is exactly a level, only
// the stored value says which side of it a sample lies.
double stored_ground_m(const LevelEditor& editor, int i, int j) {
  return editor.level().terrain.sample_height_m(i, j);
}

// Surface A (id 1) at 3 m with a small patch painted on A's floor.
LevelEditor editor_with_a_pond() {
  LevelEditor editor(two_basins_level());
  EXPECT_TRUE(editor.set_surface_level(1, 3.0));
  EXPECT_TRUE(editor.select_surface(1));
  editor.begin_stroke(BrushMode::kPaint, 2.0);
  editor.stroke_to({16.0, 32.0});
  EXPECT_TRUE(editor.end_stroke());
  return editor;
}

TEST(LevelDrag, TheMaskIsTheGroundBelowTheLevelConnectedToTheSeed) {
  LevelEditor editor = editor_with_a_pond();
  ASSERT_TRUE(editor.begin_level_drag());
  EXPECT_EQ(editor.level_drag()->seed, glm::ivec2(16, 32));  // the lowest sample it holds
  const auto& drag = editor.drag_level_to(5.25, false);
  EXPECT_FALSE(drag.snapped);
  EXPECT_EQ(editor.level().water.find(1)->level_m, 5.25);
  size_t expected = 0;
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i) {
      const bool below = distance_a(i, j) < 10.5;  // B's floor below 5.25 m is not connected
      expected += below ? 1 : 0;
      ASSERT_EQ(id_at(editor, i, j), below ? 1 : 0) << i << ", " << j;
    }
  }
  EXPECT_EQ(drag.samples, expected);
  // Lowering it again dries what is now above the level.
  editor.drag_level_to(1.1, false);
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      ASSERT_EQ(id_at(editor, i, j), distance_a(i, j) < 2.2 ? 1 : 0) << i << ", " << j;
}

TEST(LevelDrag, ItStopsAtTheSpillLevel) {
  LevelEditor editor = editor_with_a_pond();
  ASSERT_TRUE(editor.begin_level_drag());
  EXPECT_NEAR(editor.level_drag()->spill_level_m, kPassM, 0.01);
  const auto& drag = editor.drag_level_to(20.0, false);
  EXPECT_TRUE(drag.snapped);
  EXPECT_NEAR(editor.level().water.find(1)->level_m, kPassM, 0.01);
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i) {
      const bool filled = !on_rim(i, j) && i <= 32 && stored_ground_m(editor, i, j) < drag.level_m;
      ASSERT_EQ(id_at(editor, i, j), filled ? 1 : 0) << i << ", " << j;
    }
  }
  EXPECT_EQ(drag.taken_from_others, 0u);
}

TEST(LevelDrag, RunningOverTheSpillLevelMergesWithWhatItFloods) {
  LevelEditor editor = editor_with_a_pond();
  // Surface B (id 2) holds B's floor.
  ASSERT_TRUE(editor.select_surface(2));
  editor.begin_stroke(BrushMode::kPaint, 3.0);
  editor.stroke_to({48.0, 32.0});
  ASSERT_TRUE(editor.end_stroke());
  size_t b_samples = 0;
  for (const uint16_t id : editor.level().water.mask.ids)
    b_samples += id == 2 ? 1 : 0;
  ASSERT_TRUE(editor.select_surface(1));
  ASSERT_TRUE(editor.begin_level_drag());
  const auto& drag = editor.drag_level_to(9.0, true);
  EXPECT_FALSE(drag.snapped);
  EXPECT_EQ(drag.level_m, 9.0);
  EXPECT_EQ(drag.taken_from_others, b_samples);
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      ASSERT_EQ(id_at(editor, i, j), !on_rim(i, j) && stored_ground_m(editor, i, j) < 9.0 ? 1 : 0)
          << i << ", " << j;
  // Without the modifier B's water is a wall and the pass a stop.
  editor.drag_level_to(9.0, false);
  EXPECT_EQ(editor.level_drag()->taken_from_others, 0u);
  EXPECT_EQ(id_at(editor, 48, 32), 2);
}

TEST(LevelDrag, AWholeDragIsOneUndoStepNamedWithTheSurface) {
  LevelEditor editor = editor_with_a_pond();
  const Level before = editor.level();
  const size_t steps = editor.history().size();
  ASSERT_TRUE(editor.begin_level_drag());
  for (double level_m = 3.0; level_m < 7.0; level_m += 0.37)
    editor.drag_level_to(level_m, false);
  ASSERT_TRUE(editor.end_level_drag());
  EXPECT_EQ(editor.history().size(), steps + 1);
  EXPECT_EQ(editor.undo_label(), "Drag level (A)");
  const Level after = editor.level();
  EXPECT_NE(after, before);
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.level(), before);
  ASSERT_TRUE(editor.redo());
  EXPECT_EQ(editor.level(), after);
}

TEST(LevelDrag, ACancelledDragPutsEverythingBackAndADryOrUnselectedSurfaceHasNoDrag) {
  LevelEditor editor = editor_with_a_pond();
  const Level before = editor.level();
  ASSERT_TRUE(editor.begin_level_drag());
  editor.drag_level_to(8.0, false);
  editor.cancel_level_drag();
  EXPECT_EQ(editor.level(), before);
  EXPECT_FALSE(editor.level_drag());
  ASSERT_TRUE(editor.select_surface(2));  // no samples: no seed
  EXPECT_FALSE(editor.begin_level_drag());
  ASSERT_TRUE(editor.select_surface(0));
  EXPECT_FALSE(editor.begin_level_drag());
}

TEST(LevelDrag, PaintedButDrySamplesAreCounted) {
  LevelEditor editor(two_basins_level());
  ASSERT_TRUE(editor.set_surface_level(1, 3.0));
  ASSERT_TRUE(editor.select_surface(1));
  editor.begin_stroke(BrushMode::kPaint, 10.0);
  editor.stroke_to({16.0, 32.0});
  ASSERT_TRUE(editor.end_stroke());
  size_t dry = 0;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      dry += id_at(editor, i, j) == 1 && !(stored_ground_m(editor, i, j) < 3.0) ? 1 : 0;
  ASSERT_GT(dry, 0u);
  EXPECT_EQ(editor.dry_sample_count(1), dry);
  EXPECT_EQ(editor.dry_sample_count(2), 0u);
}

TEST(LevelDrag, TheEyedropperSetsTheLevelFromTheGroundAsOneStep) {
  LevelEditor editor = editor_with_a_pond();
  const size_t steps = editor.history().size();
  ASSERT_TRUE(editor.set_level_from_ground({24.0, 32.0}));  // 8 m from A's floor: 4 m
  EXPECT_NEAR(editor.level().water.find(1)->level_m, 4.0, 1e-4);
  ASSERT_TRUE(editor.set_level_from_ground({26.0, 32.0}));
  EXPECT_NEAR(editor.level().water.find(1)->level_m, 5.0, 1e-4);
  EXPECT_EQ(editor.history().size(), steps + 2);
  EXPECT_EQ(editor.undo_label(), "Set level (A) from the ground");
  EXPECT_FALSE(editor.set_level_from_ground({-3.0, 32.0}));
  ASSERT_TRUE(editor.undo());
  EXPECT_NEAR(editor.level().water.find(1)->level_m, 4.0, 1e-4);
}

}  // namespace
}  // namespace tarn::editor
