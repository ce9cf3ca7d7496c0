#include "ui/props_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "level/level_schema.h"

namespace tarn::editor {

void scan_assets(PropTools& props, const Document& document) {
  props.assets_scanned = true;
  props.asset_files.clear();
  if (!document.has_folder()) return;
  const std::filesystem::path folder = document.folder();
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(
           folder, std::filesystem::directory_options::skip_permission_denied, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".gltf" && ext != ".glb") continue;
    props.asset_files.push_back(std::filesystem::relative(it->path(), folder, ec).generic_string());
  }
  std::sort(props.asset_files.begin(), props.asset_files.end());
  if (props.selected_asset >= static_cast<int>(props.asset_files.size())) props.selected_asset = -1;
}

void draw_props_panel(PropTools& props, Document& document, EditCoalescing& slider_edits,
                      StatusLine& status) {
  ImGui::Separator();
  if (!ImGui::CollapsingHeader("Props")) return;
  LevelEditor& editor = document.editor();
  if (!props.assets_scanned) scan_assets(props, document);
  if (ImGui::Button("Rescan")) scan_assets(props, document);
  item_tooltip("Lists the .gltf and .glb files under the level folder again");
  ImGui::SameLine();
  if (document.has_folder()) {
    ImGui::TextDisabled("%zu .gltf/.glb in the level folder", props.asset_files.size());
  } else {
    ImGui::TextDisabled("save the level to list its assets");
  }
  ImGui::BeginChild("assets", ImVec2(0, 80), true);
  for (size_t k = 0; k < props.asset_files.size(); ++k) {
    if (ImGui::Selectable(props.asset_files[k].c_str(),
                          props.selected_asset == static_cast<int>(k)))
      props.selected_asset = static_cast<int>(k);
  }
  ImGui::EndChild();
  const bool can_place = props.selected_asset >= 0;
  if (!can_place) ImGui::BeginDisabled();
  const bool place_pressed =
      ImGui::Button(props.place_prop_armed ? "Click terrain or water..." : "Place prop");
  item_tooltip("The next click on terrain or water places the chosen asset (on water, floating)");
  if (place_pressed) {
    props.place_prop_armed = !props.place_prop_armed;
    props.move_prop_armed = false;
    if (props.place_prop_armed)
      status.show_while("click the terrain or water where the prop goes",
                        StatusCause::kPlacingProp);
  }
  if (!can_place) ImGui::EndDisabled();

  std::vector<Prop> level_props = editor.level().props;
  if (props.selected_prop >= static_cast<int>(level_props.size())) props.selected_prop = -1;
  ImGui::BeginChild("props", ImVec2(0, 80), true);
  for (size_t k = 0; k < level_props.size(); ++k) {
    char label[320];
    std::snprintf(label, sizeof label, "%zu: %s  (%.0f, %.0f)", k, level_props[k].asset.c_str(),
                  level_props[k].position_m.x, level_props[k].position_m.z);
    if (ImGui::Selectable(label, props.selected_prop == static_cast<int>(k)))
      props.selected_prop = static_cast<int>(k);
  }
  ImGui::EndChild();
  if (props.selected_prop < 0) return;
  const auto index = static_cast<size_t>(props.selected_prop);
  Prop prop = level_props[index];
  bool changed = false, coalesce = false;
  const Control& position = control(ControlId::kPropPosition);
  const double lo = position.range->min, hi = position.range->max;
  if (ImGui::DragScalarN(control_label(position).c_str(), ImGuiDataType_Double, &prop.position_m.x,
                         3, 0.1f, &lo, &hi, "%.2f", ImGuiSliderFlags_AlwaysClamp)) {
    changed = true;
    coalesce = slider_edits.continues_previous();
  }
  item_tooltip(position);
  if (drag_control(ControlId::kPropYaw, prop.yaw_deg, 0.5f, status)) {
    changed = true;
    coalesce = slider_edits.continues_previous();
  }
  if (drag_control(ControlId::kPropScale, prop.scale, 0.01f, status)) {
    changed = true;
    coalesce = slider_edits.continues_previous();
  }
  changed |= ImGui::Checkbox("Floating", &prop.floating);
  item_tooltip("Bobs on the water: buoyancy from floaters through its bounding box");
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Obstacle", &prop.obstacle);
  item_tooltip("Pins the water cells under it: waves reflect off it");
  if (changed) editor.set_prop(index, prop, coalesce);
  const bool move_pressed =
      ImGui::Button(props.move_prop_armed ? "Drag it in the view..." : "Move with mouse");
  item_tooltip("The next left drag in the view moves the prop over ground and water");
  if (move_pressed) {
    props.move_prop_armed = !props.move_prop_armed;
    props.place_prop_armed = false;
    if (props.move_prop_armed)
      status.show_while("left-drag in the view to move the prop over ground and water",
                        StatusCause::kMovingProp);
  }
  ImGui::SameLine();
  if (ImGui::Button("Delete prop")) {
    editor.delete_prop(index);
    props.selected_prop = -1;
    props.move_prop_armed = false;
    status.show("deleted the prop (Ctrl+Z brings it back)");
  }
}

}  // namespace tarn::editor
