#pragma once
// The ImGui widgets the editor's panels edit a level with: a clamped double drag, the rule
// that one slider drag is one undo step, and a surface tint as ImGui's colour.

#include <imgui.h>

#include <glm/glm.hpp>

#include "level/level_schema.h"
#include "model/controls.h"
#include "model/slider_range.h"
#include "ui/status_line.h"

namespace tarn::editor {

inline ImVec4 imgui_colour(glm::vec3 rgb) {
  return ImVec4(rgb.r, rgb.g, rgb.b, 1.0f);
}

// Call right after a widget reported a change: true when this change continues the previous
// one, both made during one activation of the same widget, so the model merges them into one
// undo step.
class EditCoalescing {
 public:
  bool continues_previous();
  // Once a frame, before the panels: with no widget active, nothing continues.
  void end_when_idle();

 private:
  bool edit_in_active_item_ = false;
};

// ImGui::DragScalar over a double showing `decimals` decimals, clamped also when typed to
// [slider_lowest(range, decimals), range.max]: never onto a value the range refuses.
bool drag_double(const char* label, double& value, float speed, const schema::Range& range,
                 int decimals);

// ImGui::ColorEdit3 over a linear RGB colour of doubles (components 0..1).
bool colour_edit(const char* label, glm::dvec3& rgb);

// The controls of model/controls.h: labelled "Wave speed (m/s)", the tooltip its unit, range
// and what it does. A drag stays inside the range; a value typed outside it (Ctrl+click) is
// clamped, or kept as it was for NaN, and `status` says so (limit_typed_value). True when the
// value changed.
bool drag_control(ControlId id, double& value, float speed, StatusLine& status);
bool slider_control(ControlId id, double& value, StatusLine& status, bool logarithmic = false);
bool slider_control(ControlId id, float& value, StatusLine& status);
bool slider_control(ControlId id, int& value, StatusLine& status);
// colour_edit labelled and with the tooltip of a colour control (ControlId::kFogColour, ...).
bool colour_control(ControlId id, const char* label, glm::dvec3& rgb);
// The last item's tooltip, when hovered: `text`, or a control's unit, range and help.
void item_tooltip(const char* text);
void item_tooltip(const Control& control);

}  // namespace tarn::editor
