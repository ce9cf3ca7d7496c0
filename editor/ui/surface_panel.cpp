#include "ui/surface_panel.h"

#include <imgui.h>

#include <cstdio>
#include <string>

#include "level/level_schema.h"
#include "ui/mask_overlay.h"

namespace tarn::editor {

void draw_surface_properties(const WaterSurface& selected, LevelEditor& editor,
                             SurfaceNameField& name_field, EditCoalescing& slider_edits,
                             StatusLine& status) {
  // A copy: an edit replaces the level's surface list, which `selected` points into.
  WaterSurface surface = selected;
  const int id = surface.id;
  ImGui::PushID(id);
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);

  if (name_field.surface_id != id || !ImGui::IsAnyItemActive()) {
    std::snprintf(name_field.text, sizeof name_field.text, "%s", surface.name.c_str());
    name_field.surface_id = id;
  }
  ImGui::InputText("Name", name_field.text, sizeof name_field.text);
  item_tooltip("The surface's name, in the list, the status line and undo (Enter renames)");
  if (ImGui::IsItemDeactivatedAfterEdit() && name_field.text[0] != '\0')
    editor.rename_surface(id, name_field.text);

  if (drag_control(ControlId::kSurfaceLevel, surface.level_m, 0.05f, status))
    editor.set_surface_level(id, surface.level_m, slider_edits.continues_previous());

  if (ImGui::CollapsingHeader("Fog", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool changed = colour_control(ControlId::kFogColour, "Colour", surface.fog.color);
    bool coalesce = changed && slider_edits.continues_previous();
    if (drag_control(ControlId::kFogDensity, surface.fog.density, 0.002f, status)) {
      changed = true;
      coalesce = slider_edits.continues_previous();
    }
    if (changed) editor.set_fog(id, surface.fog, coalesce);
  }

  if (ImGui::CollapsingHeader("Simulation", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool changed = false, coalesce = false;
    int model = surface.sim.model == SimModel::kWave ? 0 : 1;
    const bool model_changed = ImGui::Combo("Model", &model, "wave\0columns\0");
    item_tooltip("wave: the 9-point wave equation; columns: water columns on springs, smoothed");
    if (model_changed) {
      surface.sim.model = model == 0 ? SimModel::kWave : SimModel::kColumns;
      changed = true;
    }
    if (drag_control(ControlId::kCellSize, surface.sim.cell_m, 0.01f, status)) {
      changed = true;
      coalesce = slider_edits.continues_previous();
    }
    if (drag_control(ControlId::kWaveSpeed, surface.sim.wave_speed, 0.05f, status)) {
      changed = true;
      coalesce = slider_edits.continues_previous();
    }
    if (drag_control(ControlId::kDamping, surface.sim.damping, 0.0005f, status)) {
      changed = true;
      coalesce = slider_edits.continues_previous();
    }
    if (changed) editor.set_sim(id, surface.sim, coalesce);
    // The editor's and the viewer's step (world::FixedStep's), with this surface's numbers.
    ImGui::PushTextWrapPos(0.0f);  // the hint is longer than the panel is wide
    ImGui::TextDisabled("%s", stability_hint(surface.sim, world::FixedStep{}.step_s).c_str());
    ImGui::PopTextWrapPos();
    item_tooltip("The Courant number of one 1/60 s step; above the limit the step is split");
  }

  if (ImGui::CollapsingHeader("Reflection", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool changed = false, coalesce = false;
    if (drag_control(ControlId::kReflectionImportance, surface.reflection.importance, 0.01f,
                     status)) {
      changed = true;
      coalesce = slider_edits.continues_previous();
    }
    if (drag_control(ControlId::kReflectionScale, surface.reflection.scale, 0.005f, status)) {
      changed = true;
      coalesce = slider_edits.continues_previous();
    }
    if (changed) editor.set_reflection(id, surface.reflection, coalesce);
  }
  ImGui::PopItemWidth();
  ImGui::PopID();
}

std::optional<int> draw_surfaces_section(LevelEditor& editor, ToolState& tools,
                                         SurfaceNameField& name_field, EditCoalescing& slider_edits,
                                         StatusLine& status) {
  const Level& level = editor.level();
  std::optional<int> clicked;
  ImGui::BeginChild("surface list", ImVec2(0.0f, ImGui::GetTextLineHeightWithSpacing() * 6.5f),
                    true);
  for (const WaterSurface& surface : level.water.surfaces) {
    ImGui::PushID(surface.id);
    ImGui::ColorButton("##tint", imgui_colour(surface_tint(surface.id)),
                       ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker,
                       ImVec2(ImGui::GetTextLineHeight(), ImGui::GetTextLineHeight()));
    ImGui::SameLine();
    char label[200];
    std::snprintf(label, sizeof label, "%s  (id %d, %.1f m)", surface.name.c_str(), surface.id,
                  surface.level_m);
    if (ImGui::Selectable(label, surface.id == editor.selected_surface_id())) {
      editor.select_surface(surface.id);
      clicked = surface.id;
    }
    ImGui::PopID();
  }
  ImGui::EndChild();
  if (ImGui::Button(tools.place_surface_armed ? "Click the terrain..." : "New surface")) {
    tools.place_surface_armed = !tools.place_surface_armed;
    if (tools.place_surface_armed)
      status.show_while("click the terrain where the new surface goes (Esc cancels)",
                        StatusCause::kPlacingSurface);
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Adds a surface at the clicked ground height plus the offset");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(60.0f);
  drag_control(ControlId::kNewSurfaceOffset, tools.new_surface_offset_m, 0.05f, status);
  if (const WaterSurface* selected = editor.selected_surface()) {
    ImGui::SameLine();
    const bool delete_pressed = ImGui::Button("Delete");
    item_tooltip("Removes the selected surface and its water (Ctrl+Z brings it back)");
    if (delete_pressed) {
      const std::string name = selected->name;
      editor.delete_surface(selected->id);
      status.show("deleted " + name + " (Ctrl+Z brings it back)");
    }
  }

  ImGui::Separator();
  if (const WaterSurface* selected = editor.selected_surface()) {
    draw_surface_properties(*selected, editor, name_field, slider_edits, status);
  } else {
    ImGui::TextDisabled("No surface selected: add one to paint water.");
  }
  return clicked;
}

}  // namespace tarn::editor
