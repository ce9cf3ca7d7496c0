#include "ui/edit_widgets.h"

#include <cstdio>
#include <string>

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

namespace {

std::string printf_format(const Control& control) {
  return "%." + std::to_string(control.decimals) + "f";
}

// After a widget that does not clamp typed values: the value limited to the control's range.
bool take_limited(const Control& control, bool edited, double& value, double before,
                  StatusLine& status) {
  if (!edited) return false;
  const LimitedValue limited = limit_typed_value(control, value, before);
  value = limited.value;
  if (!limited.message.empty()) status.show(limited.message);
  return value != before;
}

}  // namespace

void item_tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

void item_tooltip(const Control& control) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", control_tooltip(control).c_str());
}

bool drag_control(ControlId id, double& value, float speed, StatusLine& status) {
  const Control& c = control(id);
  const double before = value, min = control_lowest(c), max = c.range->max;
  // No ImGuiSliderFlags_AlwaysClamp: a typed value comes through and is limited (and said) here.
  const bool edited = ImGui::DragScalar(control_label(c).c_str(), ImGuiDataType_Double, &value,
                                        speed, &min, &max, printf_format(c).c_str());
  item_tooltip(c);
  return take_limited(c, edited, value, before, status);
}

bool slider_control(ControlId id, double& value, StatusLine& status, bool logarithmic) {
  const Control& c = control(id);
  const double before = value, min = control_lowest(c), max = c.range->max;
  const bool edited =
      ImGui::SliderScalar(control_label(c).c_str(), ImGuiDataType_Double, &value, &min, &max,
                          printf_format(c).c_str(), logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
  item_tooltip(c);
  return take_limited(c, edited, value, before, status);
}

bool slider_control(ControlId id, float& value, StatusLine& status) {
  double wide = value;
  if (!slider_control(id, wide, status)) return false;
  value = static_cast<float>(wide);
  return true;
}

bool slider_control(ControlId id, int& value, StatusLine& status) {
  const Control& c = control(id);
  const int before = value;
  const int min = static_cast<int>(c.range->min), max = static_cast<int>(c.range->max);
  const bool edited = ImGui::SliderInt(control_label(c).c_str(), &value, min, max);
  item_tooltip(c);
  double limited = value;
  if (!take_limited(c, edited, limited, before, status)) {
    value = before;
    return false;
  }
  value = static_cast<int>(limited);
  return true;
}

bool colour_control(ControlId id, const char* label, glm::dvec3& rgb) {
  const bool edited = colour_edit(label, rgb);
  item_tooltip(control(id));
  return edited;
}

bool colour_edit(const char* label, glm::dvec3& rgb) {
  float colour[3] = {static_cast<float>(rgb.r), static_cast<float>(rgb.g),
                     static_cast<float>(rgb.b)};
  if (!ImGui::ColorEdit3(label, colour, ImGuiColorEditFlags_Float)) return false;
  rgb = glm::clamp(glm::dvec3(colour[0], colour[1], colour[2]), 0.0, 1.0);
  return true;
}

}  // namespace tarn::editor
