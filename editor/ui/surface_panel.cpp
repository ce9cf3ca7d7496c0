#include "ui/surface_panel.h"

#include <imgui.h>

#include <cstdio>
#include <string>

#include "level/level_schema.h"
#include "ui/mask_overlay.h"

namespace tarn::editor {

// How far above (or below) the clicked ground a new surface's level starts, metres.
constexpr schema::Range kNewSurfaceOffsetRangeM{-20.0, 50.0};

void draw_surface_properties(const WaterSurface& selected, LevelEditor& editor,
                             SurfaceNameField& name_field, EditCoalescing& slider_edits) {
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
  if (ImGui::IsItemDeactivatedAfterEdit() && name_field.text[0] != '\0')
    editor.rename_surface(id, name_field.text);

  if (drag_double("Level (m)", surface.level_m, 0.05f, schema::kHeightRangeM, 2))
    editor.set_surface_level(id, surface.level_m, slider_edits.continues_previous());

  if (ImGui::CollapsingHeader("Fog", ImGuiTreeNodeFlags_DefaultOpen)) {
    float color[3] = {static_cast<float>(surface.fog.color.r),
                      static_cast<float>(surface.fog.color.g),
                      static_cast<float>(surface.fog.color.b)};
    bool changed = false;
    if (ImGui::ColorEdit3("Colour", color, ImGuiColorEditFlags_Float)) {
      surface.fog.color = glm::dvec3(color[0], color[1], color[2]);
      changed = true;
    }
    bool coalesce = changed && slider_edits.continues_previous();
    if (drag_double("Density (/m)", surface.fog.density, 0.002f, schema::kFogDensityRangePerM, 3)) {
      changed = true;
      coalesce = slider_edits.continues_previous();
    }
    if (changed) editor.set_fog(id, surface.fog, coalesce);
  }

  if (ImGui::CollapsingHeader("Simulation", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool changed = false, coalesce = false;
    int model = surface.sim.model == SimModel::kWave ? 0 : 1;
    if (ImGui::Combo("Model", &model, "wave\0columns\0")) {
      surface.sim.model = model == 0 ? SimModel::kWave : SimModel::kColumns;
      changed = true;
    }
    if (drag_double("Cell (m)", surface.sim.cell_m, 0.01f, schema::kCellSizeRangeM, 2)) {
      changed = true;
      coalesce = slider_edits.continues_previous();
    }
    if (drag_double("Wave speed (m/s)", surface.sim.wave_speed, 0.05f, schema::kWaveSpeedRangeMPerS,
                    2)) {
      changed = true;
      coalesce = slider_edits.continues_previous();
    }
    if (drag_double("Damping", surface.sim.damping, 0.0005f, schema::kDampingRange, 4)) {
      changed = true;
      coalesce = slider_edits.continues_previous();
    }
    if (changed) editor.set_sim(id, surface.sim, coalesce);
    ImGui::TextDisabled("stable while dt < cell / speed");
  }

  if (ImGui::CollapsingHeader("Reflection", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool changed = false, coalesce = false;
    if (drag_double("Importance", surface.reflection.importance, 0.01f, schema::kImportanceRange,
                    2)) {
      changed = true;
      coalesce = slider_edits.continues_previous();
    }
    if (drag_double("Scale", surface.reflection.scale, 0.005f, schema::kReflectionScaleRange, 2)) {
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
                                         std::string& status) {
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
    if (tools.place_surface_armed) status.assign("click the terrain where the new surface goes");
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Adds a surface at the clicked ground height plus the offset");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(60.0f);
  drag_double("offset (m)", tools.new_surface_offset_m, 0.05f, kNewSurfaceOffsetRangeM, 2);
  if (const WaterSurface* selected = editor.selected_surface()) {
    ImGui::SameLine();
    if (ImGui::Button("Delete")) {
      const std::string name = selected->name;
      editor.delete_surface(selected->id);
      status.assign("deleted " + name + " (Ctrl+Z brings it back)");
    }
  }

  ImGui::Separator();
  if (const WaterSurface* selected = editor.selected_surface()) {
    draw_surface_properties(*selected, editor, name_field, slider_edits);
  } else {
    ImGui::TextDisabled("No surface selected: add one to paint water.");
  }
  return clicked;
}

}  // namespace tarn::editor
