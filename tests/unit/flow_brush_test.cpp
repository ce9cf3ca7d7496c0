// The Flow brush through the editor model (editor/model/flow_brush.h, LevelEditor's flow
// stroke): a drag paints speed times its direction into the selected surface's samples only,
// one stroke is one undo step, undo of the first stroke takes the flow map away (format
// version 1 again), and a painted flow saves and loads as version 2.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "level/level_io.h"
#include "level_fixture.h"
#include "model/flow_brush.h"
#include "model/level_editor.h"

namespace tarn::editor {
namespace {

using tarn::testing::grid_level;
using tarn::testing::read_text;
using tarn::testing::ScratchDir;

// 32 x 16 samples 1 m apart; surface 1 paints the left half, surface 2 the right half.
LevelEditor two_pond_editor() {
  Level level = grid_level(32, 16, 1.0);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 32; ++i)
      level.water.mask.ids[static_cast<size_t>(j) * 32 + i] = i < 16 ? 1 : 2;
  LevelEditor editor(level);
  EXPECT_EQ(editor.selected_surface_id(), 1);
  return editor;
}

TEST(FlowBrush, StrokeVelocityIsSpeedAlongTheDrag) {
  const auto v = stroke_velocity({1.0, 1.0}, {4.0, 5.0}, 2.0);
  ASSERT_TRUE(v);
  EXPECT_FLOAT_EQ(v->x, 1.2f);
  EXPECT_FLOAT_EQ(v->y, 1.6f);
  EXPECT_FALSE(stroke_velocity({1.0, 1.0}, {1.0, 1.0}, 2.0));
}

TEST(FlowBrush, ADragPaintsItsDirectionIntoTheSelectedSurfaceOnly) {
  LevelEditor editor = two_pond_editor();
  ASSERT_TRUE(editor.level().water.flow.empty());
  editor.begin_flow_stroke(3.0, 1.5);
  // The first point only places the brush.
  EXPECT_TRUE(editor.flow_stroke_to({4.0, 8.0}).empty());
  EXPECT_TRUE(editor.level().water.flow.empty());
  // A drag along +x across both ponds.
  EXPECT_FALSE(editor.flow_stroke_to({28.0, 8.0}).empty());
  EXPECT_TRUE(editor.end_flow_stroke());
  const Level& level = editor.level();
  ASSERT_FALSE(level.water.flow.empty());
  int flowing = 0;
  for (int j = 0; j < 16; ++j) {
    for (int i = 0; i < 32; ++i) {
      const glm::vec2 v = level.water.flow.at(i, j);
      if (level.water.mask.at(i, j) != 1) {
        EXPECT_EQ(v, glm::vec2(0.0f)) << "surface 2 at " << i << ", " << j;
        continue;
      }
      // Surely under the brush: within 2 m of the path's line (dabs 1.5 m apart, radius 3 m).
      if (std::abs(j - 8) <= 2 && i >= 4) {
        EXPECT_EQ(v, glm::vec2(1.5f, 0.0f)) << i << ", " << j;
      }
      // Never beyond the radius from the path.
      if (std::abs(j - 8) > 3 || i < 1) {
        EXPECT_EQ(v, glm::vec2(0.0f)) << i << ", " << j;
      }
      if (v != glm::vec2(0.0f)) {
        EXPECT_EQ(v, glm::vec2(1.5f, 0.0f));
        ++flowing;
      }
    }
  }
  EXPECT_GT(flowing, 50);
  EXPECT_EQ(required_format_version(level), 2);
}

TEST(FlowBrush, OneStrokeIsOneUndoStepAndUndoingTheFirstTakesTheMapAway) {
  LevelEditor editor = two_pond_editor();
  const Level original = editor.level();
  editor.begin_flow_stroke(2.0, 1.0);
  editor.flow_stroke_to({2.0, 4.0});
  editor.flow_stroke_to({6.0, 4.0});
  editor.flow_stroke_to({6.0, 10.0});  // turns: the second segment paints +z
  ASSERT_TRUE(editor.end_flow_stroke());
  EXPECT_EQ(editor.undo_label(), "Paint flow (A)");
  EXPECT_EQ(editor.level().water.flow.at(6, 9), glm::vec2(0.0f, 1.0f));
  const Level one_stroke = editor.level();

  editor.begin_flow_stroke(2.0, 3.0);
  editor.flow_stroke_to({10.0, 12.0});
  editor.flow_stroke_to({10.0, 2.0});  // -z at 3 m/s
  ASSERT_TRUE(editor.end_flow_stroke());
  EXPECT_EQ(editor.level().water.flow.at(10, 7), glm::vec2(0.0f, -3.0f));

  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.level(), one_stroke);
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.level(), original);
  EXPECT_TRUE(editor.level().water.flow.empty());
  EXPECT_EQ(required_format_version(editor.level()), 1);
  ASSERT_TRUE(editor.redo());
  EXPECT_EQ(editor.level(), one_stroke);
  ASSERT_TRUE(editor.redo());
  EXPECT_EQ(editor.level().water.flow.at(10, 7), glm::vec2(0.0f, -3.0f));
}

TEST(FlowBrush, CancelledOrEmptyStrokesRecordNothing) {
  LevelEditor editor = two_pond_editor();
  const Level original = editor.level();
  editor.begin_flow_stroke(2.0, 1.0);
  editor.flow_stroke_to({2.0, 4.0});
  editor.flow_stroke_to({8.0, 4.0});
  editor.cancel_flow_stroke();
  EXPECT_EQ(editor.level(), original);
  EXPECT_FALSE(editor.can_undo() && editor.undo_label().starts_with("Paint flow"));
  // Over the other surface's water only: nothing of surface 1 changes, no step, no map.
  editor.begin_flow_stroke(2.0, 1.0);
  editor.flow_stroke_to({20.0, 4.0});
  editor.flow_stroke_to({28.0, 4.0});
  EXPECT_FALSE(editor.end_flow_stroke());
  EXPECT_EQ(editor.level(), original);
}

TEST(FlowBrush, SpeedIsClampedToTheFormatsRange) {
  LevelEditor editor = two_pond_editor();
  editor.begin_flow_stroke(2.0, 50.0);
  editor.flow_stroke_to({2.0, 4.0});
  editor.flow_stroke_to({8.0, 4.0});
  ASSERT_TRUE(editor.end_flow_stroke());
  EXPECT_EQ(editor.level().water.flow.at(5, 4),
            glm::vec2(static_cast<float>(schema::kMaxFlowSpeedMPerS), 0.0f));
}

TEST(FlowBrush, APaintedStreamSavesAsVersionTwoAndLoadsBack) {
  LevelEditor editor = two_pond_editor();
  editor.begin_flow_stroke(3.0, 0.75);
  editor.flow_stroke_to({2.0, 8.0});
  editor.flow_stroke_to({14.0, 8.0});
  ASSERT_TRUE(editor.end_flow_stroke());
  ScratchDir dir;
  ASSERT_TRUE(save_level(editor.level(), dir.path()).ok());
  EXPECT_EQ(nlohmann::json::parse(read_text(dir / "level.json"))["version"], 2);
  auto loaded = load_level(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  // 0.75 m/s is 2457.5 steps of 16 bits: within half a step.
  EXPECT_NEAR(loaded->level.water.flow.at(8, 8).x, 0.75f, 0.5 * 10.0 / 32767);
  EXPECT_EQ(loaded->level.water.flow.at(8, 8).y, 0.0f);
}

}  // namespace
}  // namespace tarn::editor
