// The Flow tool (editor_session.h, "The Flow tool"): a left drag paints the selected surface's
// flow through the editor model's flow stroke (one undo step per drag), and the speed slider.

#include <imgui.h>

#include <cstdio>

#include "level/level_schema.h"
#include "ui/editor_session.h"

namespace tarn::editor {

void EditorSession::begin_flow_drag(LevelEditor& editor,
                                    const std::optional<glm::dvec3>& ground_m) {
  if (!editor.selected_surface()) {
    set_status("select or add a surface first (Surfaces panel)");
    return;
  }
  editor.begin_flow_stroke(tools_.brush_radius_m, tools_.flow_speed_m_s);
  if (ground_m) editor.flow_stroke_to({ground_m->x, ground_m->z});
  drag_ = Drag::kFlowStroke;
}

void EditorSession::end_flow_drag() {
  drag_ = Drag::kNone;
  if (!document_) return;
  LevelEditor& editor = document_->editor();
  const WaterSurface* surface = editor.selected_surface();
  if (editor.end_flow_stroke()) {
    char speed[32];
    std::snprintf(speed, sizeof speed, "%.2f m/s", tools_.flow_speed_m_s);
    set_status(std::string("painted flow at ") + speed + " on " +
               (surface ? surface->name : std::string("?")));
  } else {
    set_status("no flow painted: drag over the selected surface's water");
  }
}

void EditorSession::draw_flow_speed_slider() {
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  slider_control(ControlId::kFlowSpeed, tools_.flow_speed_m_s, status_);
}

}  // namespace tarn::editor
