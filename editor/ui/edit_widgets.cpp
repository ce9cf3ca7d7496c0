#include "ui/edit_widgets.h"

#include <cstdio>

#include <imgui.h>

namespace tarn::editor {

bool EditCoalescing::continues_previous() {
  const bool continues = edit_in_active_item_ && !ImGui::IsItemActivated();
  edit_in_active_item_ = ImGui::IsItemActive();
  return continues;
}

void EditCoalescing::end_when_idle() {
  if (!ImGui::IsAnyItemActive()) edit_in_active_item_ = false;
}

bool drag_double(const char* label, double& value, float speed, const schema::Range& range,
                 int decimals) {
  const double min = slider_lowest(range, decimals), max = range.max;
  char format[16];
  std::snprintf(format, sizeof format, "%%.%df", decimals);
  return ImGui::DragScalar(label, ImGuiDataType_Double, &value, speed, &min, &max, format,
                           ImGuiSliderFlags_AlwaysClamp);
}

bool colour_edit(const char* label, glm::dvec3& rgb) {
  float colour[3] = {static_cast<float>(rgb.r), static_cast<float>(rgb.g),
                     static_cast<float>(rgb.b)};
  if (!ImGui::ColorEdit3(label, colour, ImGuiColorEditFlags_Float)) return false;
  rgb = glm::clamp(glm::dvec3(colour[0], colour[1], colour[2]), 0.0, 1.0);
  return true;
}

}  // namespace tarn::editor
