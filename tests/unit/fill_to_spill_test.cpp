// LevelEditor::fill_to_spill: the hollow under a click filled to its spill level as one undo
// step, a new surface or the selected one grown, other surfaces left alone.
#include <gtest/gtest.h>

#include <cmath>

#include "level_fixture.h"
#include "model/level_editor.h"

namespace tarn::editor {
namespace {

constexpr int kSide = 65;           // samples per side, 1 m apart
constexpr double kNotchM = 12.345;  // the notch's bottom in the bowl's rim

bool in_notch(int i, int j) {
  return i > 32 && std::abs(j - 32) <= 1;
}

// A cone (0.5 m per metre) inside a 25 m rim from r = 20 to 24 with a notch to kNotchM along +x,
// a 5 m plain beyond; surfaces A (id 1, 10 m) and B (id 2, 20 m), nothing painted.
Level notched_bowl_level() {
  Level level = testing::grid_level(kSide, kSide, 1.0);
  const double range_m = level.terrain.height_m.y - level.terrain.height_m.x;
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i) {
      const double r = std::hypot(i - 32.0, j - 32.0);
      const double height_m = r < 20 ? 0.5 * r : r <= 24 ? (in_notch(i, j) ? kNotchM : 25.0) : 5.0;
      level.terrain.heightmap.values[static_cast<size_t>(j) * kSide + i] =
          static_cast<float>((height_m - level.terrain.height_m.x) / range_m);
    }
  }
  return level;
}

size_t count_id(const Level& level, uint16_t id) {
  return static_cast<size_t>(
      std::count(level.water.mask.ids.begin(), level.water.mask.ids.end(), id));
}

size_t inside_rim() {
  size_t count = 0;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      count += std::hypot(i - 32.0, j - 32.0) < 20 ? 1 : 0;
  return count;
}

TEST(FillToSpill, AClickInAHollowMakesANewSurfaceAtItsSpillLevelAsOneUndoStep) {
  LevelEditor editor(notched_bowl_level());
  ASSERT_TRUE(editor.select_surface(0));
  const Level before = editor.level();
  const auto fill_result = editor.fill_to_spill({28.0, 35.0}, false);
  ASSERT_TRUE(fill_result.committed());
  const auto& fill = fill_result.fill;
  ASSERT_TRUE(fill);
  EXPECT_EQ(fill->surface_id, 3);
  EXPECT_EQ(editor.selected_surface_id(), 3);
  const WaterSurface* surface = editor.level().water.find(3);
  ASSERT_NE(surface, nullptr);
  EXPECT_NEAR(surface->level_m, kNotchM, 0.01);
  EXPECT_EQ(count_id(editor.level(), 3), inside_rim());
  EXPECT_EQ(fill->samples_changed, inside_rim());
  EXPECT_EQ(editor.undo_label(), "Fill to spill (Water 3)");

  const Level after = editor.level();
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.level(), before);
  EXPECT_FALSE(editor.can_undo());
  ASSERT_TRUE(editor.redo());
  EXPECT_EQ(editor.level(), after);
}

TEST(FillToSpill, ThePreviewChangesNothingAndMatchesTheCommit) {
  LevelEditor editor(notched_bowl_level());
  const Level before = editor.level();
  const auto preview = editor.preview_spill({28.0, 35.0}, false);
  ASSERT_TRUE(preview);
  EXPECT_EQ(editor.level(), before);
  EXPECT_FALSE(editor.can_undo());
  const auto fill_result = editor.fill_to_spill({28.0, 35.0}, false);
  ASSERT_TRUE(fill_result.committed());
  const auto& fill = fill_result.fill;
  ASSERT_TRUE(fill);
  EXPECT_EQ(fill->basin.samples, preview->basin.samples);
  EXPECT_EQ(fill->basin.spill_level_m, preview->basin.spill_level_m);
}

TEST(FillToSpill, AHollowHoldingTheSelectedSurfaceGrowsItToTheSpillLevel) {
  LevelEditor editor(notched_bowl_level());
  ASSERT_TRUE(editor.select_surface(1));
  editor.begin_stroke(BrushMode::kPaint, 2.0);
  editor.stroke_to({32.0, 32.0});
  ASSERT_TRUE(editor.end_stroke());
  const size_t painted = count_id(editor.level(), 1);
  ASSERT_GT(painted, 0u);
  const auto fill_result = editor.fill_to_spill({25.0, 30.0}, false);
  ASSERT_TRUE(fill_result.committed());
  const auto& fill = fill_result.fill;
  ASSERT_TRUE(fill);
  EXPECT_TRUE(fill->grows_selected);
  EXPECT_EQ(fill->surface_id, 1);
  EXPECT_EQ(editor.level().water.surfaces.size(), 2u);
  EXPECT_NEAR(editor.level().water.find(1)->level_m, kNotchM, 0.01);
  EXPECT_EQ(count_id(editor.level(), 1), inside_rim());
  EXPECT_EQ(fill->samples_changed, inside_rim() - painted);
}

TEST(FillToSpill, AnotherSurfaceIsLeftAloneUnlessTheFillMayRunIntoIt) {
  LevelEditor editor(notched_bowl_level());
  // Surface B fills a patch of the bowl's floor and the notch.
  ASSERT_TRUE(editor.select_surface(2));
  editor.begin_stroke(BrushMode::kPaint, 3.0);
  editor.stroke_to({40.0, 32.0});
  ASSERT_TRUE(editor.end_stroke());
  const size_t b_samples = count_id(editor.level(), 2);
  ASSERT_TRUE(editor.select_surface(0));
  const auto fill_result = editor.fill_to_spill({25.0, 30.0}, false);
  ASSERT_TRUE(fill_result.committed());
  const auto& fill = fill_result.fill;
  ASSERT_TRUE(fill);
  EXPECT_EQ(fill->taken_from_others, 0u);
  EXPECT_EQ(count_id(editor.level(), 2), b_samples);
  ASSERT_TRUE(editor.undo());

  ASSERT_TRUE(editor.select_surface(0));
  const auto merged_result = editor.fill_to_spill({25.0, 30.0}, true);
  ASSERT_TRUE(merged_result.committed());
  const auto& merged = merged_result.fill;
  ASSERT_TRUE(merged);
  EXPECT_GT(merged->taken_from_others, 0u);
  EXPECT_EQ(count_id(editor.level(), 2), b_samples - merged->taken_from_others);
}

TEST(FillToSpill, NoHollowNoStep) {
  LevelEditor editor(testing::grid_level(kSide, kSide, 1.0, 0.3f));
  EXPECT_EQ(editor.fill_to_spill({30.0, 30.0}, false).refusal, SpillRefusal::kNoHollow);
  EXPECT_EQ(editor.fill_to_spill({-5.0, 30.0}, false).refusal, SpillRefusal::kOffTerrain);
  EXPECT_FALSE(editor.can_undo());
}

TEST(FillToSpill, ARefusedFillSaysWhyAndKeepsWhatThePreviewFound) {
  LevelEditor editor(notched_bowl_level());
  ASSERT_TRUE(editor.select_surface(0));
  ASSERT_TRUE(editor.fill_to_spill({28.0, 35.0}, false).committed());
  // The same hollow again: the new surface (selected) already fills it to the brim.
  const auto again = editor.fill_to_spill({28.0, 35.0}, false);
  EXPECT_EQ(again.refusal, SpillRefusal::kAlreadyFull);
  ASSERT_TRUE(again.fill);
  EXPECT_NEAR(again.fill->basin.spill_level_m, kNotchM, 0.01);
  // Into that water with another surface selected: a wall.
  ASSERT_TRUE(editor.select_surface(1));
  EXPECT_EQ(editor.fill_to_spill({28.0, 35.0}, false).refusal, SpillRefusal::kInOtherSurface);
  EXPECT_EQ(editor.history().size(), 1u);
}

TEST(FillToSpill, ANewSurfaceGetsTheSameDefaultsAsAddSurface) {
  LevelEditor filled(notched_bowl_level());
  ASSERT_TRUE(filled.select_surface(0));
  const auto result = filled.fill_to_spill({28.0, 35.0}, false);
  ASSERT_TRUE(result.committed());
  LevelEditor added(notched_bowl_level());
  const int id = added.add_surface(result.fill->basin.spill_level_m);
  ASSERT_EQ(id, result.fill->surface_id);
  EXPECT_EQ(*added.level().water.find(id), *filled.level().water.find(id));
  EXPECT_EQ(*added.new_surface_defaults(3.0), *filled.new_surface_defaults(3.0));
  EXPECT_FALSE(added.new_surface_defaults(std::nan("")));
}

}  // namespace
}  // namespace tarn::editor
