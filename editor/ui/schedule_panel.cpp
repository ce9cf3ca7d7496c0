#include "ui/schedule_panel.h"

#include <imgui.h>

#include <algorithm>
#include <vector>

#include "level/level_schema.h"
#include "ui/mask_overlay.h"

namespace tarn::editor {

namespace {

// Each group's priority over the frames drawn, in its surface's tint, and the last plan.
void draw_priority_plot(const SchedulePreview& preview) {
  ImGui::Separator();
  ImGui::Text("Priorities, last %zu frames drawn", SchedulePreview::kHistoryFrames);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 size(ImGui::GetContentRegionAvail().x, 110.0f);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y),
                      IM_COL32(20, 22, 26, 255));
  float top = 1e-3f;
  for (const auto& [id, samples] : preview.priority_history)
    for (float p : samples)
      top = std::max(top, p);
  for (const auto& [id, samples] : preview.priority_history) {
    std::vector<ImVec2> points;
    for (size_t k = 0; k < samples.size(); ++k) {
      const float x =
          origin.x + size.x * static_cast<float>(k) / (SchedulePreview::kHistoryFrames - 1);
      const float y = origin.y + size.y - 2.0f - (size.y - 4.0f) * samples[k] / top;
      points.push_back(ImVec2(x, y));
    }
    const glm::vec3 tint = surface_tint(id);
    draw->AddPolyline(points.data(), static_cast<int>(points.size()),
                      IM_COL32(static_cast<int>(tint.r * 255), static_cast<int>(tint.g * 255),
                               static_cast<int>(tint.b * 255), 255),
                      0, 1.5f);
  }
  ImGui::Dummy(size);
  if (ImGui::BeginTable("groups", 4, ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("group");
    ImGui::TableSetupColumn("grade");
    ImGui::TableSetupColumn("priority");
    ImGui::TableSetupColumn("state");
    ImGui::TableHeadersRow();
    for (const reflect::GroupPlan& group : preview.last_plan.groups) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(imgui_colour(surface_tint(group.id)), "%d", group.id);
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", group.grade);
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", group.priority);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(!group.visible ? "hidden" : group.captured ? "captured" : "waiting");
    }
    ImGui::EndTable();
  }
}

}  // namespace

void draw_schedule_settings(LevelEditor& editor, const SchedulePreview& preview, StatusLine& status,
                            EditCoalescing& slider_edits) {
  ScheduleSettings schedule = editor.level().schedule;
  bool changed = false, coalesce = false;
  int policy = static_cast<int>(schedule.policy);
  const bool policy_changed =
      ImGui::Combo("Policy", &policy, "graded\0every-frame\0round-robin\0nearest\0");
  item_tooltip(
      "Which reflections are captured each frame: graded by priority within the budget, every "
      "surface group every frame, in turn, or the nearest first");
  if (policy_changed) {
    schedule.policy = static_cast<SchedulePolicy>(policy);
    changed = true;
  }
  if (slider_control(ControlId::kCapturesPerFrame, schedule.captures_per_frame, status)) {
    changed = true;
    coalesce = slider_edits.continues_previous();
  }
  if (drag_control(ControlId::kBudget, schedule.budget_ms, 0.05f, status)) {
    changed = true;
    coalesce = slider_edits.continues_previous();
  }
  ImGui::TextDisabled("budget 0 = count only");
  struct Weight {
    ControlId control;
    double* value;
  };
  const Weight weights[] = {{ControlId::kDistanceWeight, &schedule.weights.distance},
                            {ControlId::kAngleWeight, &schedule.weights.angle},
                            {ControlId::kAreaWeight, &schedule.weights.area},
                            {ControlId::kStalenessWeight, &schedule.weights.staleness}};
  for (const Weight& weight : weights) {
    if (drag_control(weight.control, *weight.value, 0.01f, status)) {
      changed = true;
      coalesce = slider_edits.continues_previous();
    }
  }
  if (ImGui::Checkbox("Interpolate captures", &schedule.interpolate)) changed = true;
  item_tooltip("Blend each surface's two latest captures, so a new capture fades in");
  if (changed) editor.set_schedule(schedule, coalesce);
  draw_priority_plot(preview);
}

}  // namespace tarn::editor
