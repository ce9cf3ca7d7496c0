// The editor's ImGui panels, menus and modal dialogs (EditorSession members; the frame loop and
// input are in editor_session.cpp).

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <cctype>
#include <cstdio>

#include "ui/editor_session.h"
#include "ui/command_ui.h"

namespace tarn::editor {

namespace {

constexpr size_t kPriorityHistoryFrames = 300;
constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

// "Paint": the label of the command that picks the tool.
std::string_view tool_name(Tool tool) {
  for (const auto& [id, each] : kToolCommands)
    if (each == tool) return command(id).label;
  return "?";
}

ImVec4 to_imvec(glm::vec3 rgb) {
  return ImVec4(rgb.r, rgb.g, rgb.b, 1.0f);
}

bool drag_double(const char* label, double& value, float speed, double min, double max,
                 const char* format) {
  return ImGui::DragScalar(label, ImGuiDataType_Double, &value, speed, &min, &max, format,
                           ImGuiSliderFlags_AlwaysClamp);
}

}  // namespace

bool EditorSession::coalesce_with_previous_change() {
  // Called right after a widget reported a change: it continues the previous change when both
  // happened during one activation of the same widget (one slider drag is one undo step).
  const bool continues = edit_in_active_item_ && !ImGui::IsItemActivated();
  edit_in_active_item_ = ImGui::IsItemActive();
  return continues;
}

void EditorSession::draw_menu_bar() {
  if (!ImGui::IsAnyItemActive()) edit_in_active_item_ = false;
  if (!ImGui::BeginMainMenuBar()) return;
  auto open_recent_after_open = [this](CommandId id) {
    if (id != CommandId::kOpenLevel) return;
    if (ImGui::BeginMenu("Open recent", !recent_.levels().empty())) {
      for (const std::filesystem::path& level : recent_.levels()) {
        if (ImGui::MenuItem(level.c_str())) {
          pending_open_path_ = level;
          request(Pending::kOpen);
        }
      }
      ImGui::EndMenu();
    }
  };
  for (Menu menu : kMenus)
    draw_command_menu(menu, commands_, open_recent_after_open);
  if (ImGui::SmallButton(sim_playing_ ? "Pause" : "Play water"))
    commands_.run(CommandId::kPlayWater);
  if (ImGui::SmallButton(
          command_button_label(commands_, CommandId::kPlay, "Play in viewer").c_str()))
    commands_.run(CommandId::kPlay);
  ImGui::EndMainMenuBar();
}

void EditorSession::draw_tools_and_surfaces_panel(const PixelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
  ImGui::Begin("Tools and surfaces", nullptr, kPanelFlags);

  for (const auto& [tool, unused] : kToolCommands) {
    if (tool != kToolCommands[0].first) ImGui::SameLine();
    const bool active = commands_.checked(tool).value_or(false);
    if (active)
      ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(command_button_label(commands_, tool).c_str())) commands_.run(tool);
    if (active) ImGui::PopStyleColor();
  }
  {
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
    double radius = brush_radius_m_;
    const double min = 0.5, max = 200.0;
    if (ImGui::SliderScalar("Brush radius (m)", ImGuiDataType_Double, &radius, &min, &max, "%.1f",
                            ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) {
      brush_radius_m_ = radius;
    }
  }
  ImGui::Checkbox(command_button_label(commands_, CommandId::kMaskTint).c_str(), &show_mask_);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::SliderFloat("##opacity", &mask_opacity_, 0.1f, 0.9f, "opacity %.2f");

  ImGui::Separator();
  ImGui::TextUnformatted("Surfaces");
  if (!document_) {
    ImGui::TextDisabled("No level open.");
    ImGui::End();
    return;
  }
  LevelEditor& editor = document_->editor();
  const Level& level = editor.level();
  ImGui::BeginChild("surface list", ImVec2(0.0f, ImGui::GetTextLineHeightWithSpacing() * 6.5f),
                    true);
  for (const WaterSurface& surface : level.water.surfaces) {
    ImGui::PushID(surface.id);
    ImGui::ColorButton("##tint", to_imvec(surface_tint(surface.id)),
                       ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker,
                       ImVec2(ImGui::GetTextLineHeight(), ImGui::GetTextLineHeight()));
    ImGui::SameLine();
    char label[200];
    std::snprintf(label, sizeof label, "%s  (id %d, %.1f m)", surface.name.c_str(), surface.id,
                  surface.level_m);
    if (ImGui::Selectable(label, surface.id == editor.selected_surface_id()))
      editor.select_surface(surface.id);
    ImGui::PopID();
  }
  ImGui::EndChild();
  if (ImGui::Button(place_surface_armed_ ? "Click the terrain..." : "New surface")) {
    place_surface_armed_ = !place_surface_armed_;
    if (place_surface_armed_) set_status("click the terrain where the new surface goes");
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Adds a surface at the clicked ground height plus the offset");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(60.0f);
  drag_double("offset (m)", new_surface_offset_m_, 0.05f, -20.0, 50.0, "%.2f");
  if (const WaterSurface* selected = editor.selected_surface()) {
    ImGui::SameLine();
    if (ImGui::Button("Delete")) {
      const std::string name = selected->name;
      editor.delete_surface(selected->id);
      set_status("deleted " + name + " (Ctrl+Z brings it back)");
    }
  }

  ImGui::Separator();
  if (const WaterSurface* selected = editor.selected_surface()) {
    draw_surface_properties(*selected);
  } else {
    ImGui::TextDisabled("No surface selected: add one to paint water.");
  }
  ImGui::End();
}

void EditorSession::draw_surface_properties(const WaterSurface& selected) {
  LevelEditor& editor = document_->editor();
  // A copy: an edit replaces the level's surface list, which `selected` points into.
  WaterSurface surface = selected;
  const int id = surface.id;
  ImGui::PushID(id);
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);

  if (rename_surface_id_ != id || !ImGui::IsAnyItemActive()) {
    std::snprintf(rename_input_, sizeof rename_input_, "%s", surface.name.c_str());
    rename_surface_id_ = id;
  }
  ImGui::InputText("Name", rename_input_, sizeof rename_input_);
  if (ImGui::IsItemDeactivatedAfterEdit() && rename_input_[0] != '\0')
    editor.rename_surface(id, rename_input_);

  if (drag_double("Level (m)", surface.level_m, 0.05f, schema::kHeightRangeM.min,
                  schema::kHeightRangeM.max, "%.2f"))
    editor.set_surface_level(id, surface.level_m, coalesce_with_previous_change());

  if (ImGui::CollapsingHeader("Fog", ImGuiTreeNodeFlags_DefaultOpen)) {
    float color[3] = {static_cast<float>(surface.fog.color.r),
                      static_cast<float>(surface.fog.color.g),
                      static_cast<float>(surface.fog.color.b)};
    bool changed = false;
    if (ImGui::ColorEdit3("Colour", color, ImGuiColorEditFlags_Float)) {
      surface.fog.color = glm::dvec3(color[0], color[1], color[2]);
      changed = true;
    }
    bool coalesce = changed && coalesce_with_previous_change();
    if (drag_double("Density (/m)", surface.fog.density, 0.002f, schema::kFogDensityRangePerM.min,
                    schema::kFogDensityRangePerM.max, "%.3f")) {
      changed = true;
      coalesce = coalesce_with_previous_change();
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
    if (drag_double("Cell (m)", surface.sim.cell_m, 0.01f, schema::kCellSizeRangeM.min,
                    schema::kCellSizeRangeM.max, "%.2f")) {
      changed = true;
      coalesce = coalesce_with_previous_change();
    }
    if (drag_double("Wave speed (m/s)", surface.sim.wave_speed, 0.05f,
                    schema::kWaveSpeedRangeMPerS.min, schema::kWaveSpeedRangeMPerS.max, "%.2f")) {
      changed = true;
      coalesce = coalesce_with_previous_change();
    }
    if (drag_double("Damping", surface.sim.damping, 0.0005f, schema::kDampingRange.min,
                    schema::kDampingRange.max, "%.4f")) {
      changed = true;
      coalesce = coalesce_with_previous_change();
    }
    if (changed) editor.set_sim(id, surface.sim, coalesce);
    ImGui::TextDisabled("stable while dt < cell / speed");
  }

  if (ImGui::CollapsingHeader("Reflection", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool changed = false, coalesce = false;
    if (drag_double("Importance", surface.reflection.importance, 0.01f,
                    schema::kImportanceRange.min, schema::kImportanceRange.max, "%.2f")) {
      changed = true;
      coalesce = coalesce_with_previous_change();
    }
    if (drag_double("Scale", surface.reflection.scale, 0.005f, schema::kReflectionScaleRange.min,
                    schema::kReflectionScaleRange.max, "%.2f")) {
      changed = true;
      coalesce = coalesce_with_previous_change();
    }
    if (changed) editor.set_reflection(id, surface.reflection, coalesce);
  }
  ImGui::PopItemWidth();
  ImGui::PopID();
}

void EditorSession::draw_simulation_and_schedule_panel(const PixelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
  ImGui::Begin("Simulation and schedule", nullptr, kPanelFlags);
  if (ImGui::Button(command_button_label(commands_, CommandId::kPlayWater).c_str()))
    commands_.run(CommandId::kPlayWater);
  ImGui::SameLine();
  if (ImGui::Button("Reset water")) commands_.run(CommandId::kResetWater);
  ImGui::SameLine();
  ImGui::Text("t = %.1f s", sim_time_s_);
  ImGui::TextDisabled("last edit taken by the world in %.0f ms", scene_build_ms_);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("after each stroke or edit; the tint shows strokes at once meanwhile");
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::SliderFloat("Ripple radius (m)", &ripple_radius_m_, 0.5f, 20.0f, "%.1f");
  ImGui::SliderFloat("Ripple height (m)", &ripple_amplitude_m_, 0.05f, 3.0f, "%.2f");
  ImGui::TextWrapped("Select tool (S): click water to drop a ripple.");

  draw_props_panel();

  ImGui::Separator();
  ImGui::TextUnformatted("Reflection schedule");
  if (document_) {
    LevelEditor& editor = document_->editor();
    ScheduleSettings schedule = editor.level().schedule;
    bool changed = false, coalesce = false;
    int policy = static_cast<int>(schedule.policy);
    if (ImGui::Combo("Policy", &policy, "graded\0every-frame\0round-robin\0nearest\0")) {
      schedule.policy = static_cast<SchedulePolicy>(policy);
      changed = true;
    }
    if (ImGui::SliderInt("Captures/frame", &schedule.captures_per_frame,
                         schema::kMinCapturesPerFrame, schema::kMaxCapturesPerFrame, "%d",
                         ImGuiSliderFlags_AlwaysClamp)) {
      changed = true;
      coalesce = coalesce_with_previous_change();
    }
    if (drag_double("Budget (ms)", schedule.budget_ms, 0.05f, schema::kBudgetRangeMs.min,
                    schema::kBudgetRangeMs.max, "%.2f")) {
      changed = true;
      coalesce = coalesce_with_previous_change();
    }
    ImGui::TextDisabled("budget 0 = count only");
    struct Weight {
      const char* label;
      double* value;
    };
    const Weight weights[] = {{"Distance weight", &schedule.weights.distance},
                              {"Angle weight", &schedule.weights.angle},
                              {"Area weight", &schedule.weights.area},
                              {"Staleness weight", &schedule.weights.staleness}};
    for (const Weight& weight : weights) {
      if (drag_double(weight.label, *weight.value, 0.01f, schema::kScheduleWeightRange.min,
                      schema::kScheduleWeightRange.max, "%.2f")) {
        changed = true;
        coalesce = coalesce_with_previous_change();
      }
    }
    if (ImGui::Checkbox("Interpolate captures", &schedule.interpolate)) changed = true;
    if (changed) editor.set_schedule(schedule, coalesce);
    draw_priority_plot();
  }
  draw_water_rendering_settings();
  ImGui::PopItemWidth();
  ImGui::End();
}

// The level's water shader switches (level.render): what the game shows, and what the viewer
// starts with.
void EditorSession::draw_water_rendering_settings() {
  if (!document_ || !ImGui::CollapsingHeader("Water rendering")) return;
  LevelEditor& editor = document_->editor();
  RenderSettings render = editor.level().render;
  bool changed = false, coalesce = false;
  for (size_t k = 0; k < kWaterEffectFlags.size(); ++k) {
    const std::string label = kWaterEffectFlags[k].label();
    if (k % 2 == 1) ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
    if (ImGui::Checkbox(label.c_str(), &(render.effects.*kWaterEffectFlags[k].flag)))
      changed = true;
  }
  if (drag_double("Fresnel exponent", render.fresnel_exponent, 0.05f,
                  schema::kFresnelExponentRange.min, schema::kFresnelExponentRange.max, "%.2f")) {
    changed = true;
    coalesce = coalesce_with_previous_change();
  }
  if (drag_double("Distortion", render.distortion, 0.001f, schema::kDistortionRange.min,
                  schema::kDistortionRange.max, "%.3f")) {
    changed = true;
    coalesce = coalesce_with_previous_change();
  }
  if (!changed) return;
  // The shader's switches need no new scene: applied to the one on screen, the water keeps
  // its ripples and no rebuild is paid (undo and redo of them still rebuild).
  const bool scene_in_sync = world_ && scene_change_count_ == editor.change_count();
  if (editor.set_render(render, coalesce) && scene_in_sync) {
    world_->set_render_settings(editor.level().render);
    scene_change_count_ = editor.change_count();
    scene_needs_render_ = true;
  }
}

void EditorSession::record_drawn_plan() {
  const reflect::CapturePlan* plan = world_ ? world_->last_plan(kViewportView) : nullptr;
  if (!plan) return;
  last_plan_ = *plan;
  std::map<int, std::deque<float>> history;
  for (const reflect::GroupPlan& group : last_plan_.groups) {
    std::deque<float>& samples = history[group.id];
    if (auto it = priority_history_.find(group.id); it != priority_history_.end())
      samples = std::move(it->second);
    samples.push_back(static_cast<float>(group.priority));
    while (samples.size() > kPriorityHistoryFrames)
      samples.pop_front();
  }
  priority_history_ = std::move(history);
}

void EditorSession::scan_assets() {
  assets_scanned_ = true;
  asset_files_.clear();
  if (!document_ || !document_->has_folder()) return;
  const std::filesystem::path folder = document_->folder();
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(
           folder, std::filesystem::directory_options::skip_permission_denied, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".gltf" && ext != ".glb") continue;
    asset_files_.push_back(std::filesystem::relative(it->path(), folder, ec).generic_string());
  }
  std::sort(asset_files_.begin(), asset_files_.end());
  if (selected_asset_ >= static_cast<int>(asset_files_.size())) selected_asset_ = -1;
}

void EditorSession::draw_props_panel() {
  if (!document_) return;
  ImGui::Separator();
  if (!ImGui::CollapsingHeader("Props")) return;
  LevelEditor& editor = document_->editor();
  if (!assets_scanned_) scan_assets();
  if (ImGui::Button("Rescan")) scan_assets();
  ImGui::SameLine();
  if (document_->has_folder()) {
    ImGui::TextDisabled("%zu .gltf/.glb in the level folder", asset_files_.size());
  } else {
    ImGui::TextDisabled("save the level to list its assets");
  }
  ImGui::BeginChild("assets", ImVec2(0, 80), true);
  for (size_t k = 0; k < asset_files_.size(); ++k) {
    if (ImGui::Selectable(asset_files_[k].c_str(), selected_asset_ == static_cast<int>(k)))
      selected_asset_ = static_cast<int>(k);
  }
  ImGui::EndChild();
  const bool can_place = selected_asset_ >= 0;
  if (!can_place) ImGui::BeginDisabled();
  if (ImGui::Button(place_prop_armed_ ? "Click terrain or water..." : "Place prop")) {
    place_prop_armed_ = !place_prop_armed_;
    move_prop_armed_ = false;
    if (place_prop_armed_) set_status("click the terrain or water where the prop goes");
  }
  if (!can_place) ImGui::EndDisabled();

  std::vector<Prop> props = editor.level().props;
  if (selected_prop_ >= static_cast<int>(props.size())) selected_prop_ = -1;
  ImGui::BeginChild("props", ImVec2(0, 80), true);
  for (size_t k = 0; k < props.size(); ++k) {
    char label[320];
    std::snprintf(label, sizeof label, "%zu: %s  (%.0f, %.0f)", k, props[k].asset.c_str(),
                  props[k].position_m.x, props[k].position_m.z);
    if (ImGui::Selectable(label, selected_prop_ == static_cast<int>(k)))
      selected_prop_ = static_cast<int>(k);
  }
  ImGui::EndChild();
  if (selected_prop_ < 0) return;
  const auto index = static_cast<size_t>(selected_prop_);
  Prop prop = props[index];
  bool changed = false, coalesce = false;
  const double lo = schema::kPositionRangeM.min, hi = schema::kPositionRangeM.max;
  if (ImGui::DragScalarN("Position (m)", ImGuiDataType_Double, &prop.position_m.x, 3, 0.1f, &lo,
                         &hi, "%.2f")) {
    changed = true;
    coalesce = coalesce_with_previous_change();
  }
  if (drag_double("Yaw (deg)", prop.yaw_deg, 0.5f, schema::kYawRangeDeg.min,
                  schema::kYawRangeDeg.max, "%.1f")) {
    changed = true;
    coalesce = coalesce_with_previous_change();
  }
  if (drag_double("Scale", prop.scale, 0.01f, schema::kPropScaleRange.min,
                  schema::kPropScaleRange.max, "%.2f")) {
    changed = true;
    coalesce = coalesce_with_previous_change();
  }
  changed |= ImGui::Checkbox("Floating", &prop.floating);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Obstacle", &prop.obstacle);
  if (changed) editor.set_prop(index, prop, coalesce);
  if (ImGui::Button(move_prop_armed_ ? "Drag it in the view..." : "Move with mouse")) {
    move_prop_armed_ = !move_prop_armed_;
    place_prop_armed_ = false;
    if (move_prop_armed_)
      set_status("left-drag in the view to move the prop over ground and water");
  }
  ImGui::SameLine();
  if (ImGui::Button("Delete prop")) {
    editor.delete_prop(index);
    selected_prop_ = -1;
    move_prop_armed_ = false;
    set_status("deleted the prop (Ctrl+Z brings it back)");
  }
}

void EditorSession::draw_priority_plot() {
  ImGui::Separator();
  ImGui::Text("Priorities, last %zu frames drawn", kPriorityHistoryFrames);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 size(ImGui::GetContentRegionAvail().x, 110.0f);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y),
                      IM_COL32(20, 22, 26, 255));
  float top = 1e-3f;
  for (const auto& [id, samples] : priority_history_)
    for (float p : samples)
      top = std::max(top, p);
  for (const auto& [id, samples] : priority_history_) {
    std::vector<ImVec2> points;
    for (size_t k = 0; k < samples.size(); ++k) {
      const float x = origin.x + size.x * static_cast<float>(k) / (kPriorityHistoryFrames - 1);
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
    for (const reflect::GroupPlan& group : last_plan_.groups) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(to_imvec(surface_tint(group.id)), "%d", group.id);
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

void EditorSession::draw_status_bar(const PixelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
  ImGui::Begin("##status", nullptr, kPanelFlags | ImGuiWindowFlags_NoDecoration);
  const std::string_view tool = tool_name(tool_);
  ImGui::TextUnformatted(tool.data(), tool.data() + tool.size());
  ImGui::SameLine(0.0f, 16.0f);
  ImGui::Text("brush %.1f m", brush_radius_m_);
  ImGui::SameLine(0.0f, 16.0f);
  if (document_) {
    const WaterSurface* surface = document_->editor().selected_surface();
    ImGui::Text("surface: %s", surface ? surface->name.c_str() : "none");
    ImGui::SameLine(0.0f, 16.0f);
    if (brush_point_m_) {
      ImGui::Text("x %.1f z %.1f m, ground %.1f m", brush_point_m_->x, brush_point_m_->z,
                  brush_point_m_->y);
    } else {
      ImGui::TextDisabled("cursor off terrain");
    }
    ImGui::SameLine(0.0f, 16.0f);
    ImGui::Text("%s", document_->dirty() ? "unsaved" : "saved");
  }
  ImGui::SameLine(0.0f, 16.0f);
  ImGui::Text("%.1f ms/frame", frame_ms_smoothed_);
  if (!status_message_.empty()) {
    ImGui::SameLine(0.0f, 16.0f);
    if (status_message_.starts_with("error")) {
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", status_message_.c_str());
    } else {
      ImGui::TextUnformatted(status_message_.c_str());
    }
  }
  ImGui::End();
}

void EditorSession::draw_modals() {
  for (const std::string& name : modal_requests_)
    ImGui::OpenPopup(name.c_str());
  modal_requests_.clear();
  const ImVec2 center(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  auto centre_next = [&] {
    ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  };
  constexpr ImGuiWindowFlags kModalFlags =
      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings;

  centre_next();
  if (ImGui::BeginPopupModal("Open level", nullptr, kModalFlags)) {
    ImGui::TextUnformatted("Level folder (or its level.json):");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(520.0f);
    const bool entered = ImGui::InputText("##path", path_input_, sizeof path_input_,
                                          ImGuiInputTextFlags_EnterReturnsTrue);
    if (!recent_.levels().empty()) {
      ImGui::TextDisabled("Recent:");
      for (const std::filesystem::path& level : recent_.levels()) {
        if (ImGui::Selectable(level.c_str()))
          std::snprintf(path_input_, sizeof path_input_, "%s", level.c_str());
      }
    }
    if (ImGui::Button("Open") || entered) {
      pending_open_path_ = path_input_;
      ImGui::CloseCurrentPopup();
      request(Pending::kOpen);
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape_pressed_) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  centre_next();
  if (ImGui::BeginPopupModal("Save level as", nullptr, kModalFlags)) {
    ImGui::TextUnformatted("Save into the level folder (created if missing):");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(520.0f);
    const bool entered = ImGui::InputText("##folder", path_input_, sizeof path_input_,
                                          ImGuiInputTextFlags_EnterReturnsTrue);
    if ((ImGui::Button("Save") || entered) && path_input_[0] != '\0') {
      ImGui::CloseCurrentPopup();
      request_save_as(path_input_);  // asks first when the folder holds another level
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape_pressed_) {
      pending_ = Pending::kNone;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  centre_next();
  if (ImGui::BeginPopupModal("New level from heightmap", nullptr, kModalFlags)) {
    ImGui::TextUnformatted("Heightmap image (PNG, EXR, TIFF... any format OpenImageIO reads):");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(520.0f);
    ImGui::InputText("##heightmap", heightmap_input_, sizeof heightmap_input_);
    ImGui::SetNextItemWidth(300.0f);
    ImGui::InputText("Name", new_name_input_, sizeof new_name_input_);
    const double min_size = 1.0, max_size = schema::kTerrainSizeRangeM.max;
    ImGui::SetNextItemWidth(300.0f);
    ImGui::DragScalarN("Size x, z (m)", ImGuiDataType_Double, new_size_m_, 2, 1.0f, &min_size,
                       &max_size, "%.0f");
    ImGui::SetNextItemWidth(300.0f);
    ImGui::DragScalarN("Height of black, white (m)", ImGuiDataType_Double, new_height_m_, 2, 0.5f,
                       nullptr, nullptr, "%.1f");
    if (ImGui::Button("Create")) {
      NewLevelOptions options;
      options.name = new_name_input_[0] ? new_name_input_ : "Untitled";
      options.size_m = {new_size_m_[0], new_size_m_[1]};
      options.height_m = {new_height_m_[0], new_height_m_[1]};
      auto level = new_level_from_heightmap(heightmap_input_, options);
      ImGui::CloseCurrentPopup();
      if (!level) {
        show_error(level.error().message());
      } else {
        pending_new_level_ = std::move(*level);
        request(Pending::kNew);
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape_pressed_) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  centre_next();
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, kModalFlags)) {
    ImGui::Text("%s has unsaved changes.", document_ ? document_->display_name().c_str() : "");
    ImGui::TextUnformatted(pending_ == Pending::kQuit ? "Save them before quitting?"
                                                      : "Save them first?");
    if (ImGui::Button("Save")) {
      ImGui::CloseCurrentPopup();
      if (save()) continue_pending();  // with no folder yet, Save As asks where, then goes on
    }
    ImGui::SameLine();
    if (ImGui::Button("Don't save")) {
      ImGui::CloseCurrentPopup();
      if (document_) {
        if (Status removed = document_->discard_recovery(); !removed)
          std::fprintf(stderr, "warning: %s\n", removed.error().message().c_str());
      }
      continue_pending();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape_pressed_) {
      pending_ = Pending::kNone;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  centre_next();
  if (ImGui::BeginPopupModal("Recover unsaved work", nullptr, kModalFlags)) {
    ImGui::TextUnformatted("Autosaved work was found: tarn-editor did not close normally");
    ImGui::TextUnformatted("(or another tarn-editor is still running).");
    for (size_t k = 0; k < recoveries_.size(); ++k) {
      const RecoveryOffer& offer = recoveries_[k];
      const RecoveryInfo& info = offer.info;
      ImGui::PushID(static_cast<int>(k));
      ImGui::Separator();
      ImGui::Text("%s",
                  info.level_folder.empty() ? "an untitled level" : info.level_folder.c_str());
      if (offer.level_time.empty()) {
        ImGui::Text("autosaved %s", offer.copy_time.c_str());
      } else {
        ImGui::Text("autosaved %s; the level on disk was saved %s", offer.copy_time.c_str(),
                    offer.level_time.c_str());
      }
      if (!info.newer_than_level) {
        ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.2f, 1.0f),
                           "This copy is OLDER than the level on disk: recovering it and saving");
        ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.2f, 1.0f), "would undo what was saved after it.");
      }
      ImGui::TextUnformatted("The copy, against the level on disk:");
      for (const std::string& line : offer.differences)
        ImGui::BulletText("%s", line.c_str());
      ImGui::TextDisabled("%s", info.recovery_folder.c_str());
      if (ImGui::Button("Recover")) {
        auto recovered = Document::recover(info, session_config_, glfwGetTime());
        if (!recovered) {
          show_error(recovered.error().message());
        } else {
          set_document(std::move(*recovered));
          set_status("recovered: save to keep it");
        }
        recoveries_.clear();
        ImGui::CloseCurrentPopup();
      }
      ImGui::SameLine();
      if (ImGui::Button("Discard")) {
        if (Status removed = discard_recovery(info); !removed)
          show_error(removed.error().message());
        recoveries_.erase(recoveries_.begin() + static_cast<std::ptrdiff_t>(k));
        ImGui::PopID();
        break;
      }
      ImGui::PopID();
    }
    ImGui::Separator();
    if (recoveries_.empty() || ImGui::Button("Not now") || escape_pressed_) {
      recoveries_.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  centre_next();
  if (ImGui::BeginPopupModal("Error", nullptr, kModalFlags)) {
    ImGui::PushTextWrapPos(560.0f);
    ImGui::TextUnformatted(error_message_.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK") || enter_pressed_ || escape_pressed_) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  draw_save_modals();
}

}  // namespace tarn::editor
