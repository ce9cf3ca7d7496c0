// The editor's plain state (editor/ui/editor_state.h): the brush radius stays in its range
// however often it is scaled, and the schedule preview keeps at most kHistoryFrames priorities
// per group and forgets groups that left the plan.
#include <gtest/gtest.h>

#include "ui/editor_state.h"

namespace tarn::editor {
namespace {

TEST(EditorState, TheBrushRadiusStaysInItsRange) {
  ToolState tools;
  tools.scale_brush(ToolState::kBrushStep);
  EXPECT_DOUBLE_EQ(tools.brush_radius_m, 6.0 * ToolState::kBrushStep);
  for (int k = 0; k < 100; ++k)
    tools.scale_brush(ToolState::kBrushStep);
  EXPECT_EQ(tools.brush_radius_m, ToolState::kMaxBrushRadiusM);
  for (int k = 0; k < 100; ++k)
    tools.scale_brush(1.0 / ToolState::kBrushStep);
  EXPECT_EQ(tools.brush_radius_m, ToolState::kMinBrushRadiusM);
}

reflect::CapturePlan plan_of(std::initializer_list<std::pair<int, double>> priorities) {
  reflect::CapturePlan plan;
  for (const auto& [id, priority] : priorities) {
    reflect::GroupPlan group;
    group.id = id;
    group.priority = priority;
    plan.groups.push_back(group);
  }
  return plan;
}

TEST(EditorState, ThePriorityHistoryIsCappedAndForgetsGroupsThatLeft) {
  SchedulePreview preview;
  for (size_t frame = 0; frame < SchedulePreview::kHistoryFrames + 50; ++frame)
    preview.record(plan_of({{1, static_cast<double>(frame)}, {2, 0.5}}));
  ASSERT_EQ(preview.priority_history.size(), 2u);
  const std::deque<float>& one = preview.priority_history.at(1);
  ASSERT_EQ(one.size(), SchedulePreview::kHistoryFrames);
  EXPECT_EQ(one.front(), 50.0f);  // the oldest kept
  EXPECT_EQ(one.back(), static_cast<float>(SchedulePreview::kHistoryFrames + 49));

  preview.record(plan_of({{2, 0.25}}));
  EXPECT_EQ(preview.priority_history.count(1), 0u);
  EXPECT_EQ(preview.priority_history.at(2).back(), 0.25f);
  EXPECT_EQ(preview.last_plan.groups.size(), 1u);
  preview.clear();
  EXPECT_TRUE(preview.priority_history.empty());
  EXPECT_TRUE(preview.last_plan.groups.empty());
}

}  // namespace
}  // namespace tarn::editor
