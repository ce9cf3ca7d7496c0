// The editor model: brush strokes, erase and fill give exact masks (expectations computed here
// in integer arithmetic, not with the model's helpers); undo and redo restore the level byte for
// byte; undo memory is bounded by the tiles a stroke changed; the document's dirty state, saves
// that fail without harming the old files, autosave and recovery, recent files; picking.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <random>
#include <set>
#include <utility>

#include "level/level_images.h"
#include "level/level_io.h"
#include "level/level_schema.h"
#include "document_fixture.h"
#include "level_fixture.h"
#include "model/brush.h"
#include "model/document.h"
#include "model/level_editor.h"
#include "model/recent_files.h"
#include "model/slider_range.h"

namespace tarn::editor {
namespace {

namespace fs = std::filesystem;
using tarn::testing::grid_level;
using tarn::testing::make_small_level;
using tarn::testing::read_text;
using tarn::testing::ScratchDir;
using tarn::testing::write_text;

// A w x h grid with samples `spacing_m` apart (exactly representable spacings only), flat at
// `height_value` (0..1 of height_m [0, 100]), all dry, surfaces 1 "A" at 10 m and 2 "B" at 20 m.
uint16_t id_at(const LevelEditor& editor, int i, int j) {
  return editor.level().water.mask.at(i, j);
}

// Samples (i, j) of a grid with spacing 1/2 m covered by a disc, in quarter metres:
// position (2i, 2j), centre (cx_q, cz_q), radius r_q, all integers, so the test is exact.
bool covered_q(int i, int j, int cx_q, int cz_q, int r_q) {
  const long dx = 2L * i - cx_q;
  const long dz = 2L * j - cz_q;
  return dx * dx + dz * dz <= static_cast<long>(r_q) * r_q;
}

// --- Brush ---

TEST(EditorBrush, OneDabPaintsExactlyTheSamplesInsideTheCircle) {
  LevelEditor editor(grid_level(64, 48, 0.5));
  ASSERT_EQ(editor.selected_surface_id(), 1);
  // Centre (10.25, 7.5) m = (41, 30) quarter metres, radius 3 m = 12 quarter metres.
  editor.begin_stroke(BrushMode::kPaint, 3.0);
  editor.stroke_to({10.25, 7.5});
  EXPECT_TRUE(editor.end_stroke());
  int painted = 0;
  for (int j = 0; j < 48; ++j) {
    for (int i = 0; i < 64; ++i) {
      const uint16_t expected = covered_q(i, j, 41, 30, 12) ? 1 : 0;
      ASSERT_EQ(id_at(editor, i, j), expected) << "sample " << i << ", " << j;
      painted += expected;
    }
  }
  EXPECT_GT(painted, 100);
}

TEST(EditorBrush, RandomDabsCoverExactlyWhatTheCoverageRuleSays) {
  // An awkward spacing (0.37 m) and random centres and radii, each dab against the per-sample
  // rule of brush.h, so the row-run shortcut of the brush can never drop or add a sample.
  Level level = grid_level(97, 83, 1.0);
  level.terrain.size_m = {96 * 0.37, 82 * 0.37};
  std::mt19937 random(7);
  std::uniform_real_distribution<double> x(-2.0, 38.0);
  std::uniform_real_distribution<double> z(-2.0, 32.0);
  std::uniform_real_distribution<double> radius(0.05, 9.0);
  for (int k = 0; k < 200; ++k) {
    LevelEditor editor(level);
    const glm::dvec2 center{x(random), z(random)};
    const double r = radius(random);
    editor.begin_stroke(BrushMode::kPaint, r);
    editor.stroke_to(center);
    editor.end_stroke();
    for (int j = 0; j < 83; ++j) {
      for (int i = 0; i < 97; ++i) {
        const glm::dvec2 sample{i * (96 * 0.37 / 96), j * (82 * 0.37 / 82)};
        const double dx = sample.x - center.x;
        const double dz = sample.y - center.y;
        ASSERT_EQ(id_at(editor, i, j), dx * dx + dz * dz <= r * r ? 1 : 0)
            << "dab " << k << " sample " << i << ", " << j;
      }
    }
  }
}

TEST(EditorBrush, DabOverTheEdgeIsClippedToTheTerrain) {
  LevelEditor editor(grid_level(32, 32, 0.5));
  editor.begin_stroke(BrushMode::kPaint, 2.0);
  editor.stroke_to({0.0, 15.5});  // (0, 62) quarter metres, radius 8
  editor.end_stroke();
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i)
      ASSERT_EQ(id_at(editor, i, j), covered_q(i, j, 0, 62, 8) ? 1 : 0) << i << ", " << j;
}

// Surface 2 painted at (40, 40) q, then surface 1 at (56, 40) q (radius 16 q each), taking 2's
// samples or not; then an erase with 2 selected over both at (48, 40) q, radius 12 q.
void paint_two_discs_and_erase(LevelEditor& editor, bool take_from_others) {
  ASSERT_TRUE(editor.select_surface(2));
  editor.begin_stroke(BrushMode::kPaint, 4.0);
  editor.stroke_to({10.0, 10.0});
  editor.end_stroke();
  ASSERT_TRUE(editor.select_surface(1));
  BrushSettings brush;
  brush.radius_m = 4.0;
  brush.take_from_others = take_from_others;
  editor.begin_stroke(BrushMode::kPaint, brush);
  editor.stroke_to({14.0, 10.0});
  editor.end_stroke();
  size_t overlap = 0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i)
      overlap += covered_q(i, j, 40, 40, 16) && covered_q(i, j, 56, 40, 16) ? 1 : 0;
  ASSERT_GT(overlap, 0u);
  EXPECT_EQ(editor.stroke_taken_from_others(), take_from_others ? overlap : 0u);
  ASSERT_TRUE(editor.select_surface(2));
  editor.begin_stroke(BrushMode::kErase, 3.0);
  editor.stroke_to({12.0, 10.0});
  editor.end_stroke();
}

TEST(EditorBrush, PaintLeavesOtherSurfacesAloneAndEraseClearsOnlyTheSelectedOne) {
  LevelEditor editor(grid_level(64, 64, 0.5));
  paint_two_discs_and_erase(editor, false);
  for (int j = 0; j < 64; ++j) {
    for (int i = 0; i < 64; ++i) {
      uint16_t expected = 0;
      if (covered_q(i, j, 56, 40, 16)) expected = 1;
      if (covered_q(i, j, 40, 40, 16)) expected = 2;  // painted first, kept
      if (expected == 2 && covered_q(i, j, 48, 40, 12)) expected = 0;
      ASSERT_EQ(id_at(editor, i, j), expected) << i << ", " << j;
    }
  }
}

TEST(EditorBrush, PaintTakingFromOthersOverwritesThemAndCountsThem) {
  LevelEditor editor(grid_level(64, 64, 0.5));
  paint_two_discs_and_erase(editor, true);
  for (int j = 0; j < 64; ++j) {
    for (int i = 0; i < 64; ++i) {
      uint16_t expected = 0;
      if (covered_q(i, j, 40, 40, 16)) expected = 2;
      if (covered_q(i, j, 56, 40, 16)) expected = 1;
      if (expected == 2 && covered_q(i, j, 48, 40, 12)) expected = 0;
      ASSERT_EQ(id_at(editor, i, j), expected) << i << ", " << j;
    }
  }
}

TEST(EditorBrush, StrengthPaintsThatShareOfTheDiscAndRepeatedStrokesBuildUp) {
  LevelEditor editor(grid_level(128, 128, 0.5));
  ASSERT_TRUE(editor.select_surface(1));
  BrushSettings brush;
  brush.radius_m = 20.0;
  brush.strength = 0.3;
  size_t disc = 0;
  for (int j = 0; j < 128; ++j)
    for (int i = 0; i < 128; ++i)
      disc += covered_q(i, j, 128, 128, 80) ? 1 : 0;
  auto painted = [&] {
    return static_cast<size_t>(std::count(editor.level().water.mask.ids.begin(),
                                          editor.level().water.mask.ids.end(), uint16_t{1}));
  };
  editor.begin_stroke(BrushMode::kPaint, brush);
  editor.stroke_to({32.0, 32.0});
  const size_t once = painted();
  const std::vector<uint16_t> after_one_dab = editor.level().water.mask.ids;
  // Dabbing the same stroke over the same place again decides nothing anew there.
  editor.stroke_to({32.0, 32.5});
  editor.stroke_to({32.0, 32.0});
  for (int j = 0; j < 128; ++j) {
    for (int i = 0; i < 128; ++i) {
      if (covered_q(i, j, 128, 128, 80)) {
        ASSERT_EQ(id_at(editor, i, j), after_one_dab[static_cast<size_t>(j) * 128 + i]);
      }
    }
  }
  editor.cancel_stroke();
  EXPECT_NEAR(static_cast<double>(once) / static_cast<double>(disc), 0.3, 0.03);
  editor.begin_stroke(BrushMode::kPaint, brush);
  editor.stroke_to({32.0, 32.0});
  editor.end_stroke();
  EXPECT_NEAR(static_cast<double>(painted()) / static_cast<double>(disc), 0.3, 0.03);
  editor.begin_stroke(BrushMode::kPaint, brush);
  editor.stroke_to({32.0, 32.0});
  editor.end_stroke();
  // A second independent pass: 1 - 0.7^2 of the disc.
  EXPECT_NEAR(static_cast<double>(painted()) / static_cast<double>(disc), 0.51, 0.03);
}

TEST(EditorBrush, FalloffPaintsTheInnerDiscFullyAndThinsTowardsTheRim) {
  LevelEditor editor(grid_level(128, 128, 0.5));
  ASSERT_TRUE(editor.select_surface(1));
  BrushSettings brush;
  brush.radius_m = 20.0;
  brush.hardness = 0.5;
  editor.begin_stroke(BrushMode::kPaint, brush);
  editor.stroke_to({32.0, 32.0});
  editor.end_stroke();
  size_t inner = 0, inner_painted = 0, outer = 0, outer_painted = 0;
  for (int j = 0; j < 128; ++j) {
    for (int i = 0; i < 128; ++i) {
      const bool wet = id_at(editor, i, j) == 1;
      if (covered_q(i, j, 128, 128, 40)) {
        ++inner;
        inner_painted += wet ? 1 : 0;
      } else if (!covered_q(i, j, 128, 128, 72) && covered_q(i, j, 128, 128, 80)) {
        ++outer;  // 0.9 .. 1 of the radius: at most 20 % painted
        outer_painted += wet ? 1 : 0;
      } else if (!covered_q(i, j, 128, 128, 80)) {
        ASSERT_FALSE(wet) << i << ", " << j;
      }
    }
  }
  EXPECT_EQ(inner_painted, inner);
  EXPECT_GT(outer_painted, 0u);
  EXPECT_LT(static_cast<double>(outer_painted) / static_cast<double>(outer), 0.2);
}

TEST(EditorBrush, FastDragLeavesNoGaps) {
  LevelEditor editor(grid_level(256, 64, 0.5));
  // Two mouse positions 100 m apart with a 2 m brush: the dabs between them must join up.
  editor.begin_stroke(BrushMode::kPaint, 2.0);
  editor.stroke_to({10.0, 16.0});
  editor.stroke_to({110.0, 16.0});
  editor.end_stroke();
  for (int j = 0; j < 64; ++j) {
    for (int i = 0; i < 256; ++i) {
      // Distance in metres from sample (i/2, j/2) to the segment z = 16, x in [10, 110].
      const double x = i * 0.5;
      const double z = j * 0.5;
      const double dx = x < 10.0 ? 10.0 - x : (x > 110.0 ? x - 110.0 : 0.0);
      const double distance = std::sqrt(dx * dx + (z - 16.0) * (z - 16.0));
      // With dabs at most r/2 apart every sample within sqrt(r^2 - (r/4)^2) = 1.93 m of the
      // segment is covered; nothing beyond r is.
      if (distance <= 1.9) {
        ASSERT_EQ(id_at(editor, i, j), 1) << i << ", " << j;
      }
      if (distance > 2.0) {
        ASSERT_EQ(id_at(editor, i, j), 0) << i << ", " << j;
      }
    }
  }
}

TEST(EditorBrush, WildPointsAndRadiiPaintNothingOrClipSafely) {
  const Level original = grid_level(32, 32, 0.5);
  LevelEditor editor(original);
  editor.begin_stroke(BrushMode::kPaint, 2.0);
  editor.stroke_to({1e300, -1e300});
  editor.stroke_to({std::nan(""), 3.0});
  EXPECT_FALSE(editor.end_stroke());
  EXPECT_EQ(editor.level(), original);
  EXPECT_TRUE(dab_bounds(original.terrain, {1e300, 5.0}, 1.0).empty());
  EXPECT_EQ(dab_bounds(original.terrain, {5.0, 5.0}, 1e300), (SampleRect{0, 0, 31, 31}));
  EXPECT_EQ(nearest_sample(original.terrain, {std::nan(""), 1e300}), glm::ivec2(0, 31));
}

TEST(EditorBrush, DabPointsAreAtMostTheSpacingApart) {
  const std::vector<glm::dvec2> points = dab_points_between({0.0, 0.0}, {10.0, 0.0}, 1.5);
  ASSERT_EQ(points.size(), 7u);  // ceil(10 / 1.5)
  glm::dvec2 previous{0.0, 0.0};
  for (const glm::dvec2& p : points) {
    EXPECT_LE(glm::length(p - previous), 1.5 + 1e-12);
    previous = p;
  }
  EXPECT_EQ(points.back(), glm::dvec2(10.0, 0.0));
  EXPECT_TRUE(dab_points_between({3.0, 4.0}, {3.0, 4.0}, 1.0).empty());
}

TEST(EditorBrush, NothingIsPaintedWithoutASelectedSurface) {
  LevelEditor editor(grid_level(32, 32, 0.5));
  ASSERT_TRUE(editor.select_surface(0));
  editor.begin_stroke(BrushMode::kPaint, 3.0);
  editor.stroke_to({8.0, 8.0});
  EXPECT_FALSE(editor.end_stroke());
  EXPECT_FALSE(editor.can_undo());
  EXPECT_EQ(editor.level(), LevelEditor(grid_level(32, 32, 0.5)).level());
  EXPECT_FALSE(editor.select_surface(99));
}

TEST(EditorBrush, ChangedRegionCoversTheDabForPartialUploads) {
  LevelEditor editor(grid_level(64, 64, 0.5));
  (void)editor.take_changed_mask_region();
  editor.begin_stroke(BrushMode::kPaint, 1.0);
  const SampleRect changed = editor.stroke_to({8.0, 8.0});  // samples 14..18
  editor.end_stroke();
  EXPECT_EQ(changed, (SampleRect{14, 14, 18, 18}));
  EXPECT_EQ(editor.take_changed_mask_region(), changed);
  EXPECT_TRUE(editor.take_changed_mask_region().empty());
}

// --- Strokes and undo ---

TEST(EditorUndo, AStrokeIsOneUndoStep) {
  const Level original = grid_level(128, 128, 0.5);
  LevelEditor editor(original);
  editor.begin_stroke(BrushMode::kPaint, 2.0);
  for (int k = 0; k < 50; ++k)
    editor.stroke_to({5.0 + k, 5.0 + 0.5 * k});
  EXPECT_TRUE(editor.stroke_active());
  EXPECT_TRUE(editor.end_stroke());
  EXPECT_EQ(editor.history().size(), 1u);
  EXPECT_EQ(editor.undo_label(), "Paint (A)");
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.level(), original);
  EXPECT_FALSE(editor.can_undo());
}

TEST(EditorUndo, CancelledStrokePutsTheMaskBackAndRecordsNothing) {
  const Level original = grid_level(64, 64, 0.5);
  LevelEditor editor(original);
  editor.begin_stroke(BrushMode::kPaint, 2.0);
  editor.stroke_to({5.0, 5.0});
  editor.stroke_to({25.0, 25.0});
  ASSERT_NE(editor.level(), original);
  editor.cancel_stroke();
  EXPECT_EQ(editor.level(), original);
  EXPECT_FALSE(editor.can_undo());
}

TEST(EditorUndo, UndoAndRedoRestoreEveryStateExactly) {
  LevelEditor editor(grid_level(200, 150, 0.5, 0.0625f));
  std::vector<Level> states{editor.level()};
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> x(0.0, 99.5);
  std::uniform_real_distribution<double> z(0.0, 74.5);
  std::uniform_real_distribution<double> radius(0.3, 6.0);
  auto stroke = [&](BrushMode mode) {
    editor.begin_stroke(mode, radius(random));
    for (int k = 0; k < 8; ++k)
      editor.stroke_to({x(random), z(random)});
    if (editor.end_stroke()) states.push_back(editor.level());
  };
  stroke(BrushMode::kPaint);
  stroke(BrushMode::kPaint);
  ASSERT_TRUE(editor.select_surface(2));
  stroke(BrushMode::kPaint);
  ASSERT_TRUE(editor.select_surface(1));
  stroke(BrushMode::kErase);
  ASSERT_GT(editor.flood_fill({99.0, 74.0}, 7.0), 0u);
  states.push_back(editor.level());
  ASSERT_TRUE(editor.delete_surface(2));
  states.push_back(editor.level());
  ASSERT_NE(editor.add_surface(3.5), 0);
  states.push_back(editor.level());
  ASSERT_TRUE(editor.rename_surface(1, "Mill pond"));
  states.push_back(editor.level());
  ASSERT_TRUE(editor.set_fog(1, FogSettings{{0.2, 0.3, 0.4}, 0.5}));
  states.push_back(editor.level());
  ScheduleSettings schedule = editor.level().schedule;
  schedule.captures_per_frame = 5;
  ASSERT_TRUE(editor.set_schedule(schedule));
  states.push_back(editor.level());
  stroke(BrushMode::kPaint);

  for (size_t k = states.size() - 1; k > 0; --k) {
    ASSERT_TRUE(editor.undo());
    ASSERT_TRUE(editor.level() == states[k - 1]) << "after undoing step " << k;
  }
  EXPECT_FALSE(editor.undo());
  for (size_t k = 1; k < states.size(); ++k) {
    ASSERT_TRUE(editor.redo());
    ASSERT_TRUE(editor.level() == states[k]) << "after redoing step " << k;
  }
  EXPECT_FALSE(editor.redo());
}

TEST(EditorUndo, ANewEditCutsTheRedoHistory) {
  LevelEditor editor(grid_level(64, 64, 0.5));
  for (int k = 0; k < 3; ++k) {
    editor.begin_stroke(BrushMode::kPaint, 1.0);
    editor.stroke_to({5.0 + 8 * k, 5.0});
    ASSERT_TRUE(editor.end_stroke());
  }
  ASSERT_TRUE(editor.undo());
  ASSERT_TRUE(editor.undo());
  EXPECT_TRUE(editor.can_redo());
  EXPECT_TRUE(editor.rename_surface(2, "Other"));
  EXPECT_FALSE(editor.can_redo());
  EXPECT_FALSE(editor.redo());
  EXPECT_EQ(editor.history().size(), 2u);
}

TEST(EditorUndo, MemoryPerStrokeIsTheChangedTilesBeforeAndAfter) {
  const int side = 300;  // 5 x 5 tiles, the last row and column 44 samples wide
  LevelEditor editor(grid_level(side, side, 1.0));
  const WaterMask before = editor.level().water.mask;
  editor.begin_stroke(BrushMode::kPaint, 3.0);
  editor.stroke_to({60.0, 60.0});
  editor.stroke_to({140.0, 70.0});
  editor.stroke_to({290.0, 297.0});
  ASSERT_TRUE(editor.end_stroke());
  const WaterMask& after = editor.level().water.mask;

  // The tiles holding a changed sample, found by comparing the masks.
  std::set<std::pair<int, int>> changed_tiles;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i)
      if (before.at(i, j) != after.at(i, j)) changed_tiles.insert({i / 64, j / 64});
  size_t expected_bytes = 0;
  for (const auto& [tx, ty] : changed_tiles) {
    const int w = std::min(64, side - tx * 64);
    const int h = std::min(64, side - ty * 64);
    expected_bytes += 2u * 2u * static_cast<size_t>(w) * h;  // before + after, 2 bytes each
  }
  const EditStep& step = editor.history().undo_step();
  EXPECT_EQ(step.mask.tiles.size(), changed_tiles.size());
  EXPECT_EQ(step.mask.memory_bytes(), expected_bytes);
  EXPECT_LT(changed_tiles.size(), 25u);  // far from the whole mask
  EXPECT_LE(editor.undo_memory_bytes(), expected_bytes + 4096);
}

TEST(EditorUndo, OldestStepsGoWhenTheMemoryLimitIsPassed) {
  LevelEditor editor(grid_level(256, 256, 1.0));
  editor.set_undo_memory_limit_bytes(3 * 16384 + 4096);  // three one-tile steps
  for (int k = 0; k < 4; ++k) {
    editor.begin_stroke(BrushMode::kPaint, 2.0);
    editor.stroke_to({32.0 + 64.0 * k, 32.0});  // one tile each
    ASSERT_TRUE(editor.end_stroke());
  }
  EXPECT_EQ(editor.history().size(), 3u);
  EXPECT_LE(editor.undo_memory_bytes(), 3u * 16384u + 4096u);
  while (editor.undo()) {
  }
  EXPECT_EQ(id_at(editor, 32, 32), 1);  // the first stroke can no longer be undone
  EXPECT_EQ(id_at(editor, 96, 32), 0);
}

TEST(EditorUndo, StrokeThatChangesNothingRecordsNothing) {
  LevelEditor editor(grid_level(64, 64, 0.5));
  editor.begin_stroke(BrushMode::kPaint, 2.0);
  editor.stroke_to({8.0, 8.0});
  ASSERT_TRUE(editor.end_stroke());
  editor.begin_stroke(BrushMode::kPaint, 2.0);
  editor.stroke_to({8.0, 8.0});  // the same samples again
  EXPECT_FALSE(editor.end_stroke());
  EXPECT_EQ(editor.history().size(), 1u);
}

// --- Fill ---

// 40 x 30 samples, 1 m apart: a basin at 6.25 m (value 1/16), a ridge at column 20 and an
// island (5..7, 5..7) at 50 m. Surface 2 painted along row 20 of the left basin.
Level basin_level() {
  Level level = grid_level(40, 30, 1.0, 0.0625f);
  Heightmap& map = level.terrain.heightmap;
  for (int j = 0; j < 30; ++j)
    map.values[static_cast<size_t>(j) * 40 + 20] = 0.5f;
  for (int j = 5; j <= 7; ++j)
    for (int i = 5; i <= 7; ++i)
      map.values[static_cast<size_t>(j) * 40 + i] = 0.5f;
  for (int i = 0; i < 20; ++i)
    level.water.mask.ids[static_cast<size_t>(20) * 40 + i] = 2;
  return level;
}

TEST(EditorFill, FillsTheConnectedRegionBelowTheLevelWithOtherSurfacesAsWalls) {
  LevelEditor editor(basin_level());
  EXPECT_EQ(editor.flood_fill({3.0, 3.0}, 10.0), 20u * 20u - 9u);
  for (int j = 0; j < 30; ++j) {
    for (int i = 0; i < 40; ++i) {
      uint16_t expected = 0;
      const bool island = i >= 5 && i <= 7 && j >= 5 && j <= 7;
      if (i < 20 && j < 20 && !island) expected = 1;
      if (i < 20 && j == 20) expected = 2;
      ASSERT_EQ(id_at(editor, i, j), expected) << i << ", " << j;
    }
  }
  EXPECT_EQ(editor.undo_label(), "Fill (A)");
}

TEST(EditorFill, TerrainAtOrAboveTheLevelIsNotFilled) {
  LevelEditor editor(basin_level());
  EXPECT_EQ(editor.flood_fill({3.0, 3.0}, 6.25), 0u);    // equal is not below
  EXPECT_EQ(editor.flood_fill({6.0, 6.0}, 10.0), 0u);    // the island
  EXPECT_EQ(editor.flood_fill({-1.0, 3.0}, 100.0), 0u);  // off the terrain
  EXPECT_FALSE(editor.can_undo());
}

TEST(EditorFill, ARidgeBelowTheLevelJoinsBothBasins) {
  LevelEditor editor(basin_level());
  EXPECT_EQ(editor.flood_fill({30.0, 3.0}, 60.0), 40u * 30u - 20u);  // all but row 20's wall
}

// --- Surfaces ---

TEST(EditorSurfaces, NewSurfaceAtTheClickedHeightPlusOffsetGetsAFreshIdAndIsSelected) {
  Level level = grid_level(11, 11, 1.0);
  for (int j = 0; j < 11; ++j)
    for (int i = 0; i < 11; ++i)
      level.terrain.heightmap.values[static_cast<size_t>(j) * 11 + i] =
          0.01f * static_cast<float>(i);
  LevelEditor editor(level);
  const int id = editor.add_surface_at({4.5, 2.0}, 0.75);
  EXPECT_EQ(id, 3);
  ASSERT_NE(editor.selected_surface(), nullptr);
  EXPECT_EQ(editor.selected_surface()->id, 3);
  EXPECT_EQ(editor.selected_surface()->name, "Water 3");
  // Bilinear between x = 4 and 5: 100 m * 0.045 = 4.5 m, plus 0.75 m.
  EXPECT_NEAR(editor.selected_surface()->level_m, 5.25, 1e-5);
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.level().water.find(3), nullptr);
  EXPECT_EQ(editor.selected_surface_id(), 1);  // the selection falls back to the first
}

TEST(EditorSurfaces, DeleteClearsTheSurfacesSamplesAndUndoBringsThemBack) {
  LevelEditor editor(basin_level());
  const Level before = editor.level();
  ASSERT_TRUE(editor.delete_surface(2));
  EXPECT_EQ(editor.level().water.find(2), nullptr);
  for (uint16_t id : editor.level().water.mask.ids)
    ASSERT_NE(id, 2);
  EXPECT_FALSE(editor.delete_surface(2));
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.level(), before);
}

TEST(EditorSurfaces, RenameSetLevelAndPropertiesAreUndoable) {
  LevelEditor editor(grid_level(16, 16, 1.0));
  EXPECT_TRUE(editor.rename_surface(1, "Duck pond"));
  EXPECT_FALSE(editor.rename_surface(1, "Duck pond"));  // no change, no step
  EXPECT_TRUE(editor.set_surface_level(1, 12.5));
  SimSettings sim;
  sim.model = SimModel::kColumns;
  sim.damping = 0.95;
  EXPECT_TRUE(editor.set_sim(1, sim));
  EXPECT_TRUE(editor.set_reflection(1, ReflectionSettings{0.25, 2.0}));
  const WaterSurface& s = *editor.level().water.find(1);
  EXPECT_EQ(s.name, "Duck pond");
  EXPECT_EQ(s.level_m, 12.5);
  EXPECT_EQ(s.sim.model, SimModel::kColumns);
  EXPECT_EQ(s.reflection.scale, 0.25);
  EXPECT_EQ(editor.history().size(), 4u);
  for (int k = 0; k < 4; ++k)
    ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.level(), grid_level(16, 16, 1.0));
}

TEST(EditorSurfaces, ValuesTheLevelFormatRefusesAreRefused) {
  LevelEditor editor(grid_level(16, 16, 1.0));
  EXPECT_FALSE(editor.set_surface_level(1, std::nan("")));
  EXPECT_FALSE(editor.set_fog(1, FogSettings{{1.5, 0.0, 0.0}, 0.1}));
  EXPECT_FALSE(editor.set_fog(1, FogSettings{{0.5, 0.0, 0.0}, -1.0}));
  SimSettings sim;
  sim.damping = 1.5;
  EXPECT_FALSE(editor.set_sim(1, sim));
  EXPECT_FALSE(editor.set_reflection(1, ReflectionSettings{0.0, 1.0}));
  ScheduleSettings schedule;
  schedule.captures_per_frame = 65;
  EXPECT_FALSE(editor.set_schedule(schedule));
  EXPECT_FALSE(editor.set_fog(42, FogSettings{}));
  EXPECT_FALSE(editor.can_undo());
}

// The surface panel's sliders stop at slider_lowest() of their decimals: for the two
// ranges that exclude their minimum (damping 4 decimals, reflection scale 2) that end must be
// a value the model accepts, not the refused 0 a slider clamped to [min, max] rested on.
TEST(EditorSurfaces, TheSlidersLowestDampingAndScaleAreValuesTheModelAccepts) {
  LevelEditor editor(grid_level(16, 16, 1.0));
  SimSettings sim;
  sim.damping = slider_lowest(schema::kDampingRange, 4);
  EXPECT_DOUBLE_EQ(sim.damping, 0.0001);
  EXPECT_TRUE(editor.set_sim(1, sim));
  EXPECT_EQ(editor.level().water.find(1)->sim.damping, sim.damping);
  sim.damping = 0.0;
  EXPECT_FALSE(editor.set_sim(1, sim));
  const double lowest_scale = slider_lowest(schema::kReflectionScaleRange, 2);
  EXPECT_DOUBLE_EQ(lowest_scale, 0.01);
  EXPECT_TRUE(editor.set_reflection(1, ReflectionSettings{lowest_scale, 1.0}));
  // A range that holds its minimum keeps it as the slider's end.
  EXPECT_EQ(slider_lowest(schema::kFogDensityRangePerM, 3), 0.0);
}

TEST(EditorSurfaces, ScheduleAndRenderSettingsAreUndoable) {
  LevelEditor editor(grid_level(16, 16, 1.0));
  ScheduleSettings schedule;
  schedule.policy = SchedulePolicy::kNearest;
  schedule.budget_ms = 1.5;
  EXPECT_TRUE(editor.set_schedule(schedule));
  RenderSettings render;
  render.effects.fog = false;
  render.distortion = 0.1;
  EXPECT_TRUE(editor.set_render(render));
  render.distortion = 0.5;  // beyond the format's [0, 0.25]
  EXPECT_FALSE(editor.set_render(render));
  EXPECT_EQ(editor.level().schedule, schedule);
  EXPECT_FALSE(editor.level().render.effects.fog);
  ASSERT_TRUE(editor.undo());
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.level(), grid_level(16, 16, 1.0));
}

TEST(EditorSurfaces, CoalescedSliderEditsAreOneStep) {
  LevelEditor editor(grid_level(16, 16, 1.0));
  const Level original = editor.level();
  FogSettings fog = original.water.find(1)->fog;
  for (int k = 1; k <= 10; ++k) {
    fog.density = 0.1 * k;
    ASSERT_TRUE(editor.set_fog(1, fog, /*coalesce=*/k > 1));
  }
  EXPECT_EQ(editor.history().size(), 1u);
  EXPECT_DOUBLE_EQ(editor.level().water.find(1)->fog.density, 1.0);
  // Another surface's slider starts a new step even when coalescing.
  ASSERT_TRUE(editor.set_fog(2, fog, true));
  EXPECT_EQ(editor.history().size(), 2u);
  ASSERT_TRUE(editor.undo());
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.level(), original);
}

// --- Document: dirty state and saves ---

struct EditorDocumentTest : DocumentFixture {
  std::vector<std::string> folder_listing() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(level_folder))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

TEST_F(EditorDocumentTest, DirtyAfterAnEditAndCleanAgainWhenUndoneToTheSavedState) {
  Document document = open_document();
  EXPECT_FALSE(document.dirty());
  EXPECT_EQ(document.title(), "pond");
  paint(document, {20.0, 16.0});
  EXPECT_TRUE(document.dirty());
  EXPECT_EQ(document.title(), "pond *");
  ASSERT_TRUE(document.editor().undo());
  EXPECT_FALSE(document.dirty());
  ASSERT_TRUE(document.editor().redo());
  EXPECT_TRUE(document.dirty());
}

TEST_F(EditorDocumentTest, ActiveStrokeMakesItDirty) {
  Document document = open_document();
  document.editor().begin_stroke(BrushMode::kPaint, 2.0);
  EXPECT_FALSE(document.dirty());
  document.editor().stroke_to({10.0, 10.0});
  EXPECT_TRUE(document.dirty());
}

TEST_F(EditorDocumentTest, SaveCleansAndUndoAfterASaveMakesItDirty) {
  Document document = open_document();
  paint(document, {20.0, 16.0});
  ASSERT_TRUE(document.save().ok());
  EXPECT_FALSE(document.dirty());
  auto reloaded = load_level(level_folder);
  ASSERT_TRUE(reloaded.ok()) << reloaded.error().message();
  EXPECT_EQ(reloaded->level.water.mask, document.level().water.mask);
  ASSERT_TRUE(document.editor().undo());
  EXPECT_TRUE(document.dirty());
  ASSERT_TRUE(document.editor().redo());
  EXPECT_FALSE(document.dirty());
}

TEST_F(EditorDocumentTest, CoalescingAfterASaveStartsANewStep) {
  Document document = open_document();
  FogSettings fog;
  fog.density = 0.3;
  ASSERT_TRUE(document.editor().set_fog(1, fog));
  ASSERT_TRUE(document.save().ok());
  fog.density = 0.4;
  ASSERT_TRUE(document.editor().set_fog(1, fog, /*coalesce=*/true));
  EXPECT_TRUE(document.dirty());
  ASSERT_TRUE(document.editor().undo());
  EXPECT_FALSE(document.dirty());  // back at the saved 0.3
}

TEST_F(EditorDocumentTest, UntitledLevelIsDirtyAndSaveAsksForAFolder) {
  Document document = Document::create_untitled(make_small_level(), config, 0.0);
  EXPECT_TRUE(document.dirty());
  EXPECT_EQ(document.title(), "Untitled *");
  const Status saved = document.save();
  ASSERT_FALSE(saved.ok());
  EXPECT_NE(saved.error().reason.find("Save As"), std::string::npos);
  ASSERT_TRUE(document.save_as(dir / "new-pond").ok());
  EXPECT_FALSE(document.dirty());
  EXPECT_EQ(document.folder(), dir / "new-pond");
  EXPECT_TRUE(load_level(dir / "new-pond").ok());
}

TEST_F(EditorDocumentTest, SaveAsBringsThePropAssetsAlong) {
  write_text(level_folder / "props/rock.glb", "glTF stand-in");
  Document document = open_document();
  ASSERT_TRUE(document.save_as(dir / "copy").ok());
  EXPECT_EQ(read_text(dir / "copy/props/rock.glb"), "glTF stand-in");
}

TEST_F(EditorDocumentTest, SaveAsOverAnotherLevelReplacesItsSameNamedPropAssetAndKeepsItAsBak) {
  // The other level has its own props/rock.glb: the saved level must show this level's rock.
  write_text(level_folder / "props/rock.glb", "this level's rock");
  write_text(dir / "other/props/rock.glb", "the other level's rock");
  write_text(dir / "other/props/tree.glb", "the other level's tree");
  Document document = open_document();
  ASSERT_FALSE(document.level().props.empty());
  ASSERT_EQ(document.level().props[0].asset, "props/rock.glb");
  ASSERT_TRUE(document.save_as(dir / "other").ok());
  EXPECT_EQ(read_text(dir / "other/props/rock.glb"), "this level's rock");
  EXPECT_EQ(read_text(dir / "other/props/rock.glb.bak"), "the other level's rock");
  EXPECT_EQ(read_text(dir / "other/props/tree.glb"), "the other level's tree");  // not ours
  // A same-named asset with the same bytes is left as it is, with no backup.
  write_text(dir / "same/props/rock.glb", "this level's rock");
  ASSERT_TRUE(document.save_as(dir / "same").ok());
  EXPECT_EQ(read_text(dir / "same/props/rock.glb"), "this level's rock");
  EXPECT_FALSE(fs::exists(dir / "same/props/rock.glb.bak"));
}

TEST_F(EditorDocumentTest, FailedSaveWithAFileInTheWayOfTheFolderKeepsDirty) {
  Document document = open_document();
  paint(document, {20.0, 16.0});
  write_text(dir / "blocked", "not a folder");
  const Status saved = document.save_as(dir / "blocked");
  ASSERT_FALSE(saved.ok());
  EXPECT_NE(saved.error().message().find("blocked"), std::string::npos) << saved.error().message();
  EXPECT_TRUE(document.dirty());
  EXPECT_EQ(document.folder(), level_folder);
  EXPECT_EQ(read_text(dir / "blocked"), "not a folder");
  // A folder below a file fails the same way.
  EXPECT_FALSE(document.save_as(dir / "blocked" / "inner").ok());
}

TEST_F(EditorDocumentTest, FailedSaveWithAFolderInTheWayOfABackupLeavesTheOldFilesIntact) {
  Document document = open_document();
  paint(document, {20.0, 16.0});
  const std::string json_before = read_text(level_folder / "level.json");
  const std::string mask_before = read_text(level_folder / "water.png");
  // save_level keeps each old file as <name>.bak; a non-empty folder there blocks the save.
  write_text(level_folder / "terrain.png.bak" / "keep", "x");
  const std::vector<std::string> listing = folder_listing();
  const Status saved = document.save();
  ASSERT_FALSE(saved.ok());
  EXPECT_TRUE(document.dirty());
  EXPECT_EQ(read_text(level_folder / "level.json"), json_before);
  EXPECT_EQ(read_text(level_folder / "water.png"), mask_before);
  EXPECT_EQ(folder_listing(), listing);  // no temporary files left behind
  auto reloaded = load_level(level_folder);
  ASSERT_TRUE(reloaded.ok()) << reloaded.error().message();
  EXPECT_EQ(reloaded->level.water.mask, make_small_level().water.mask);
}

TEST_F(EditorDocumentTest, FailedSaveIntoAReadOnlyFolderLeavesTheOldFilesIntact) {
  Document document = open_document();
  paint(document, {20.0, 16.0});
  const std::string json_before = read_text(level_folder / "level.json");
  const std::string mask_before = read_text(level_folder / "water.png");
  fs::permissions(level_folder, fs::perms::owner_read | fs::perms::owner_exec |
                                    fs::perms::group_read | fs::perms::group_exec |
                                    fs::perms::others_read | fs::perms::others_exec);
  // Root writes into read-only folders, so the save runs in a child that has given up root
  // (user nobody can read the folder but not write it either way).
  EXPECT_EXIT(
      {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) std::_Exit(2);
        const Status saved = document.save();
        const bool intact = read_text(level_folder / "level.json") == json_before &&
                            read_text(level_folder / "water.png") == mask_before;
        std::_Exit(!saved.ok() && document.dirty() && intact ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
  fs::permissions(level_folder, fs::perms::owner_all, fs::perm_options::add);
}

// --- Autosave and recovery ---

TEST_F(EditorDocumentTest, AutosaveRunsOnlyWhenDueDirtyAndChangedAndNeverCleans) {
  config.autosave_interval_s = 120.0;
  Document document = open_document(1000.0);
  EXPECT_FALSE(document.autosave_due(1200.0));  // clean
  paint(document, {20.0, 16.0});
  EXPECT_FALSE(document.autosave_due(1119.0));
  auto saved = document.autosave(1119.0);
  ASSERT_TRUE(saved.ok());
  EXPECT_FALSE(*saved);
  saved = document.autosave(1120.0);
  ASSERT_TRUE(saved.ok()) << saved.error().message();
  EXPECT_TRUE(*saved);
  EXPECT_TRUE(document.dirty());
  EXPECT_TRUE(fs::is_regular_file(document.recovery_folder() / "level.json"));
  EXPECT_TRUE(fs::is_regular_file(document.recovery_folder() / "recovery.json"));
  EXPECT_EQ(document.recovery_folder().parent_path(), config.recovery_root);
  EXPECT_FALSE(document.autosave_due(1500.0));  // nothing changed since
  paint(document, {4.0, 4.0});
  EXPECT_FALSE(document.autosave_due(1239.0));
  EXPECT_TRUE(document.autosave_due(1240.0));
}

TEST_F(EditorDocumentTest, AutosaveIntervalIsConfigurableAndZeroTurnsItOff) {
  config.autosave_interval_s = 5.0;
  Document document = open_document(0.0);
  paint(document, {20.0, 16.0});
  EXPECT_TRUE(document.autosave_due(5.0));
  document.set_autosave_interval_s(0.0);
  EXPECT_FALSE(document.autosave_due(1e9));
}

TEST_F(EditorDocumentTest, FailedAutosaveReturnsTheErrorAndRetriesAfterAnInterval) {
  write_text(dir / "recovery", "a file where the recovery folder should be");
  Document document = open_document(0.0);
  paint(document, {20.0, 16.0});
  auto saved = document.autosave(120.0);
  ASSERT_FALSE(saved.ok());
  EXPECT_TRUE(document.dirty());
  EXPECT_FALSE(document.autosave_due(121.0));
  EXPECT_TRUE(document.autosave_due(240.0));
}

TEST_F(EditorDocumentTest, RecoveryNewerThanTheLevelIsFoundAndRecoversTheAutosavedLevel) {
  Document document = open_document(0.0);
  EXPECT_FALSE(find_recovery(config, level_folder));
  paint(document, {20.0, 16.0});
  ASSERT_TRUE(document.write_recovery(0.0).ok());
  const Level autosaved = document.level();
  // Make the order of the writes unambiguous whatever the file system's time resolution.
  const auto level_time = fs::last_write_time(level_folder / "level.json");
  fs::last_write_time(document.recovery_folder() / "level.json",
                      level_time + std::chrono::seconds(5));

  const auto found = find_recovery(config, level_folder);
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(found->newer_than_level);
  EXPECT_EQ(found->level_folder, fs::absolute(level_folder).lexically_normal());
  auto recovered = Document::recover(*found, config, 10.0);
  ASSERT_TRUE(recovered.ok()) << recovered.error().message();
  EXPECT_TRUE(recovered->dirty());
  EXPECT_EQ(recovered->level().water, autosaved.water);
  EXPECT_EQ(fs::absolute(recovered->folder()), fs::absolute(level_folder).lexically_normal());

  // Saving the recovered level writes it over the old one and removes the recovery.
  ASSERT_TRUE(recovered->save().ok());
  EXPECT_FALSE(recovered->dirty());
  EXPECT_FALSE(fs::exists(found->recovery_folder));
  auto reloaded = load_level(level_folder);
  ASSERT_TRUE(reloaded.ok());
  // The changed mask is saved under a content name (water-<hash>.png): the samples and the
  // surfaces are the autosaved ones.
  EXPECT_EQ(reloaded->level.water.mask, autosaved.water.mask);
  EXPECT_EQ(reloaded->level.water.surfaces, autosaved.water.surfaces);
}

TEST_F(EditorDocumentTest, RecoveryOlderThanTheLevelIsNotOffered) {
  Document document = open_document(0.0);
  paint(document, {20.0, 16.0});
  ASSERT_TRUE(document.write_recovery(0.0).ok());
  const auto recovery_time = fs::last_write_time(document.recovery_folder() / "level.json");
  fs::last_write_time(level_folder / "level.json", recovery_time + std::chrono::seconds(5));
  EXPECT_FALSE(find_recovery(config, level_folder));
  const std::vector<RecoveryInfo> all = list_recoveries(config);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_FALSE(all[0].newer_than_level);
}

TEST_F(EditorDocumentTest, SaveAndDiscardRemoveTheRecovery) {
  Document document = open_document(0.0);
  paint(document, {20.0, 16.0});
  ASSERT_TRUE(document.write_recovery(0.0).ok());
  ASSERT_TRUE(fs::exists(document.recovery_folder()));
  ASSERT_TRUE(document.save().ok());
  EXPECT_FALSE(fs::exists(document.recovery_folder()));
  paint(document, {4.0, 4.0});
  ASSERT_TRUE(document.write_recovery(0.0).ok());
  ASSERT_TRUE(document.discard_recovery().ok());
  EXPECT_FALSE(fs::exists(document.recovery_folder()));
  EXPECT_TRUE(document.dirty());
}

TEST_F(EditorDocumentTest, UntitledRecoveriesAreListedAndDiscardRefusesOtherFolders) {
  config.untitled_recovery_name = "untitled-42";
  Document untitled = Document::create_untitled(make_small_level(), config, 0.0);
  ASSERT_TRUE(untitled.write_recovery(0.0).ok());
  Document named = open_document(0.0);
  paint(named, {20.0, 16.0});
  ASSERT_TRUE(named.write_recovery(0.0).ok());
  const std::vector<RecoveryInfo> all = list_recoveries(config);
  ASSERT_EQ(all.size(), 2u);
  const auto untitled_it = std::find_if(all.begin(), all.end(), [](const RecoveryInfo& r) {
    return r.recovery_folder.filename() == "untitled-42";
  });
  ASSERT_NE(untitled_it, all.end());
  EXPECT_TRUE(untitled_it->level_folder.empty());
  EXPECT_TRUE(untitled_it->newer_than_level);
  EXPECT_FALSE(discard_recovery(RecoveryInfo{level_folder, {}, false}).ok());
  // A folder whose recovery.json is not one is not listed.
  write_text(config.recovery_root / "odd" / "recovery.json", "{ \"format\": 3 }");
  write_text(config.recovery_root / "odd" / "level.json", "{}");
  EXPECT_EQ(list_recoveries(config).size(), 2u);
  EXPECT_TRUE(fs::exists(level_folder / "level.json"));
}

TEST_F(EditorDocumentTest, ALevelOpenedThroughALinkSharesItsRecoveryFolder) {
  fs::create_directory_symlink(level_folder, dir / "link");
  EXPECT_EQ(recovery_folder_for(config, dir / "link"), recovery_folder_for(config, level_folder));
  EXPECT_EQ(recovery_folder_for(config, level_folder.string() + "/"),
            recovery_folder_for(config, level_folder));
  EXPECT_NE(recovery_folder_for(config, dir / "elsewhere" / "pond"),
            recovery_folder_for(config, level_folder));
}

TEST(EditorDocument, RecoveryRootFollowsXdgStateHomeThenHome) {
  EXPECT_EQ(default_recovery_root("/state", "/home/u"), fs::path("/state/tarn/recovery"));
  EXPECT_EQ(default_recovery_root(nullptr, "/home/u"),
            fs::path("/home/u/.local/state/tarn/recovery"));
  EXPECT_EQ(default_recovery_root("relative", "/home/u"),
            fs::path("/home/u/.local/state/tarn/recovery"));
  EXPECT_TRUE(default_recovery_root(nullptr, nullptr).empty());
}

// --- New level from a heightmap ---

TEST(EditorDocument, NewLevelFromAHeightmapImage) {
  ScratchDir dir;
  Heightmap map;
  map.width = 40;
  map.height = 30;
  map.format = SampleFormat::kUint16;
  for (int k = 0; k < 40 * 30; ++k)
    map.values.push_back(static_cast<float>(k % 40) / 39.0f);
  ASSERT_TRUE(write_heightmap(map, dir / "hills.tif", "hills.tif").ok());
  NewLevelOptions options;
  options.name = "Hills";
  options.size_m = {390.0, 290.0};
  auto level = new_level_from_heightmap(dir / "hills.tif", options);
  ASSERT_TRUE(level.ok()) << level.error().message();
  EXPECT_EQ(level->name, "Hills");
  EXPECT_EQ(level->terrain.heightmap_file, "terrain.tif");
  EXPECT_EQ(level->water.mask.width, 40);
  EXPECT_EQ(level->water.mask.height, 30);
  EXPECT_EQ(std::count(level->water.mask.ids.begin(), level->water.mask.ids.end(), 0), 40 * 30);
  ASSERT_EQ(level->water.surfaces.size(), 1u);
  EXPECT_EQ(level->water.surfaces[0].name, "Water 1");
  EXPECT_NEAR(level->water.surfaces[0].level_m, 80.0 * 12.0 / 39.0, 1e-3);  // 30th percentile
  Document document = Document::create_untitled(std::move(*level), SessionConfig{}, 0.0);
  ASSERT_TRUE(document.save_as(dir / "hills").ok());
  EXPECT_TRUE(load_level(dir / "hills").ok());
}

TEST(EditorDocument, NewLevelFromAMissingImageNamesIt) {
  auto level = new_level_from_heightmap("/nonexistent/dir/height.png", NewLevelOptions{});
  ASSERT_FALSE(level.ok());
  EXPECT_NE(level.error().message().find("/nonexistent/dir/height.png"), std::string::npos);
}

// --- Recent files ---

TEST(EditorRecentFiles, NewestFirstWithoutDuplicatesAndAtMostTen) {
  ScratchDir dir;
  RecentFiles recent(dir / "config/recent.json");
  for (int k = 0; k < 12; ++k)
    recent.add(dir / ("level" + std::to_string(k)));
  recent.add(dir / "level5/");
  recent.add(dir / "level7" / "level.json");
  ASSERT_EQ(recent.levels().size(), kMaxRecentFiles);
  EXPECT_EQ(recent.levels()[0], dir / "level7");
  EXPECT_EQ(recent.levels()[1], dir / "level5");
  EXPECT_EQ(recent.levels()[2], dir / "level11");
  EXPECT_EQ(std::count(recent.levels().begin(), recent.levels().end(), dir / "level5"), 1);
  recent.remove(dir / "level5");
  EXPECT_EQ(recent.levels()[1], dir / "level11");
}

TEST(EditorRecentFiles, PersistsAndReloads) {
  ScratchDir dir;
  RecentFiles recent(dir / "config/tarn/recent.json");
  EXPECT_TRUE(recent.load().ok());  // missing: empty
  EXPECT_TRUE(recent.levels().empty());
  recent.add(dir / "a");
  recent.add(dir / "b");
  ASSERT_TRUE(recent.save().ok());
  RecentFiles again(dir / "config/tarn/recent.json");
  ASSERT_TRUE(again.load().ok());
  EXPECT_EQ(again.levels(), recent.levels());
}

TEST(EditorRecentFiles, MalformedFileIsAnErrorAndAnEmptyList) {
  ScratchDir dir;
  write_text(dir / "recent.json", "{ \"format\": \"tarn-recent-files\", \"version\": 1, ");
  RecentFiles recent(dir / "recent.json");
  const Status loaded = recent.load();
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message().find("recent.json"), std::string::npos);
  EXPECT_TRUE(recent.levels().empty());
  write_text(dir / "recent.json",
             "{ \"format\": \"tarn-recent-files\", \"version\": 1, \"levels\": [3] }");
  EXPECT_FALSE(recent.load().ok());
  write_text(dir / "recent.json", "{ \"format\": 3, \"version\": 1, \"levels\": [] }");
  EXPECT_FALSE(recent.load().ok());
  write_text(dir / "recent.json", "[1, 2]");
  EXPECT_FALSE(recent.load().ok());
}

TEST(EditorRecentFiles, DefaultPathFollowsXdgConfigHomeThenHome) {
  EXPECT_EQ(default_recent_files_path("/cfg", "/home/u"), fs::path("/cfg/tarn/recent.json"));
  EXPECT_EQ(default_recent_files_path(nullptr, "/home/u"),
            fs::path("/home/u/.config/tarn/recent.json"));
  EXPECT_EQ(default_recent_files_path("", "/home/u"), fs::path("/home/u/.config/tarn/recent.json"));
  EXPECT_TRUE(default_recent_files_path(nullptr, nullptr).empty());
}

// --- Props ---------------------------------------------------------------------------------

TEST(EditorProps, PlaceMoveAndDeleteAreUndoableStepsAndADragIsOne) {
  const Level original = grid_level(64, 64, 0.5);
  LevelEditor editor(original);
  Prop crate;
  crate.asset = "props/crate.glb";
  crate.position_m = {10.0, 2.0, 12.0};
  crate.floating = true;
  const int index = editor.add_prop(crate);
  ASSERT_EQ(index, 0);
  EXPECT_EQ(editor.undo_label(), "Place prop (crate.glb)");
  // A mouse drag: many moves, one step that goes back to where the drag started.
  for (int k = 1; k <= 20; ++k) {
    Prop moved = editor.level().props[0];
    moved.position_m.x = 10.0 + k;
    moved.yaw_deg = 3.0 * k;
    ASSERT_TRUE(editor.set_prop(0, moved, /*coalesce=*/k > 1));
  }
  EXPECT_EQ(editor.history().size(), 2u);
  EXPECT_EQ(editor.level().props[0].position_m.x, 30.0);
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.level().props[0], crate);
  ASSERT_TRUE(editor.redo());
  EXPECT_EQ(editor.level().props[0].yaw_deg, 60.0);
  ASSERT_TRUE(editor.delete_prop(0));
  EXPECT_TRUE(editor.level().props.empty());
  ASSERT_TRUE(editor.undo());
  ASSERT_EQ(editor.level().props.size(), 1u);
  EXPECT_EQ(editor.level().props[0].position_m.x, 30.0);
  while (editor.undo()) {
  }
  EXPECT_EQ(editor.level(), original);
}

TEST(EditorProps, InvalidPropsAndIndicesAreRefusedAndRecordNothing) {
  LevelEditor editor(grid_level(32, 32, 0.5));
  Prop bad;
  bad.asset = "";
  EXPECT_EQ(editor.add_prop(bad), -1);
  bad.asset = "/abs/rock.glb";
  EXPECT_EQ(editor.add_prop(bad), -1);
  Prop rock;
  rock.asset = "rock.glb";
  rock.scale = 0.0;
  EXPECT_EQ(editor.add_prop(rock), -1);
  rock.scale = 1.0;
  rock.position_m.y = std::nan("");
  EXPECT_EQ(editor.add_prop(rock), -1);
  rock.position_m.y = 1.0;
  ASSERT_EQ(editor.add_prop(rock), 0);
  EXPECT_FALSE(editor.set_prop(3, rock));
  EXPECT_FALSE(editor.set_prop(0, rock)) << "no change, no step";
  EXPECT_FALSE(editor.delete_prop(1));
  EXPECT_EQ(editor.history().size(), 1u);
}

}  // namespace
}  // namespace tarn::editor
