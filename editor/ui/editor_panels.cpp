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
#include "level/level_images.h"
#include "ui/edit_widgets.h"
#include "ui/props_panel.h"
#include "ui/schedule_panel.h"
#include "ui/surface_panel.h"

namespace tarn::editor {

namespace {

constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

// "Paint": the label of the command that picks the tool.
std::string_view tool_name(Tool tool) {
  for (const auto& [id, each] : kToolCommands)
    if (each == tool) return command(id).label;
  return "?";
}

}  // namespace

void EditorSession::draw_menu_bar() {
  slider_edits_.end_when_idle();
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
    draw_command_menu(menu, commands_, escape_pressed_, open_recent_after_open);
  if (ImGui::SmallButton(sim_.playing ? "Pause" : "Play water"))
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
    item_tooltip(std::string(command(tool).help).c_str());
    if (active) ImGui::PopStyleColor();
  }
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  slider_control(ControlId::kBrushRadius, tools_.brush_radius_m, status_, true);
  draw_brush_settings();
  if (tools_.tool == Tool::kFlow) draw_flow_speed_slider();
  ImGui::Checkbox(command_button_label(commands_, CommandId::kMaskTint).c_str(), &view_.show_mask);
  item_tooltip(std::string(command(CommandId::kMaskTint).help).c_str());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  slider_control(ControlId::kMaskOpacity, view_.mask_opacity, status_);
  draw_terrain_view_settings();

  ImGui::Separator();
  ImGui::TextUnformatted("Surfaces");
  if (!document_) {
    ImGui::TextDisabled("No level open.");
    ImGui::End();
    return;
  }
  if (const std::optional<int> clicked =
          draw_surfaces_section(document_->editor(), tools_, surface_name_, slider_edits_, status_))
    surface_row_clicked(*clicked);
  ImGui::End();
}

void EditorSession::draw_terrain_view_settings() {
  TerrainView& terrain = view_.terrain;
  bool on = terrain.on;
  if (ImGui::Checkbox(command_button_label(commands_, CommandId::kTerrainView).c_str(), &on))
    commands_.run(CommandId::kTerrainView);
  item_tooltip(std::string(command(CommandId::kTerrainView).help).c_str());
  if (!terrain.on) return;
  ImGui::Checkbox("Contours", &terrain.contours);
  item_tooltip("Lines of equal ground height, every fifth stronger");
  ImGui::SameLine();
  ImGui::Checkbox("Slope", &terrain.slope_shading);
  item_tooltip("Steep ground shaded red: clear when flat, full at 45 degrees and steeper");
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  drag_control(ControlId::kContourInterval, terrain.contour_interval_m, 0.05f, status_);
}

void EditorSession::draw_simulation_and_schedule_panel(const PixelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
  ImGui::Begin("Simulation and schedule", nullptr, kPanelFlags);
  if (ImGui::Button(command_button_label(commands_, CommandId::kPlayWater).c_str()))
    commands_.run(CommandId::kPlayWater);
  ImGui::SameLine();
  if (ImGui::Button("Reset water")) commands_.run(CommandId::kResetWater);
  item_tooltip(std::string(command(CommandId::kResetWater).help).c_str());
  ImGui::SameLine();
  ImGui::Text("t = %.1f s", sim_.time_s);
  ImGui::TextDisabled("last edit taken by the world in %.0f ms", scene_build_ms_);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("after each stroke or edit; the tint shows strokes at once meanwhile");
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
  slider_control(ControlId::kRippleRadius, sim_.ripple_radius_m, status_);
  slider_control(ControlId::kRippleHeight, sim_.ripple_amplitude_m, status_);
  const std::string select_hint =
      command_button_label(commands_, CommandId::kSelectTool, "Select tool") +
      ": click water to drop a ripple.";
  ImGui::TextWrapped("%s", select_hint.c_str());

  if (document_) draw_props_panel(props_, *document_, slider_edits_, status_);

  ImGui::Separator();
  ImGui::TextUnformatted("Reflection schedule");
  if (document_) draw_schedule_settings(document_->editor(), schedule_, status_, slider_edits_);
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
    item_tooltip(("The level's " + std::string(kWaterEffectFlags[k].name) +
                  " effect on / off (tarn-viewer starts with it; key " + std::to_string(k + 1) +
                  " in the viewer for the first ten)")
                     .c_str());
  }
  if (drag_control(ControlId::kFresnelExponent, render.fresnel_exponent, 0.05f, status_)) {
    changed = true;
    coalesce = slider_edits_.continues_previous();
  }
  if (drag_control(ControlId::kDistortion, render.distortion, 0.001f, status_)) {
    changed = true;
    coalesce = slider_edits_.continues_previous();
  }
  // The terrain's material layers (render.terrain_material), used while terrain materials
  // is on.
  if (ImGui::TreeNode("Terrain material")) {
    TerrainMaterial& m = render.terrain_material;
    const auto edited = [&](bool widget_changed) {
      if (!widget_changed) return;
      changed = true;
      coalesce = slider_edits_.continues_previous();
    };
    edited(colour_control(ControlId::kTerrainColour, "Grass", m.grass_color));
    edited(colour_control(ControlId::kTerrainColour, "Dry grass", m.dry_color));
    edited(colour_control(ControlId::kTerrainColour, "Rock", m.rock_color));
    edited(colour_control(ControlId::kTerrainColour, "Shore", m.shore_color));
    edited(drag_control(ControlId::kRockSlope, m.rock_slope_deg, 0.2f, status_));
    edited(drag_control(ControlId::kShoreBand, m.shore_band_m, 0.05f, status_));
    edited(drag_control(ControlId::kWetBand, m.wet_band_m, 0.01f, status_));
    edited(drag_control(ControlId::kCoarseDetail, m.detail_scales_m.x, 0.1f, status_));
    edited(drag_control(ControlId::kFineDetail, m.detail_scales_m.y, 0.01f, status_));
    ImGui::TreePop();
  }
  if (drag_control(ControlId::kToneBalance, render.tone_balance_strength, 0.005f, status_)) {
    changed = true;
    coalesce = slider_edits_.continues_previous();
  }
  if (drag_control(ControlId::kFoamDecay, render.foam_decay_per_s, 0.01f, status_)) {
    changed = true;
    coalesce = slider_edits_.continues_previous();
  }
  if (drag_control(ControlId::kCausticsDepth, render.caustics_depth_m, 0.05f, status_)) {
    changed = true;
    coalesce = slider_edits_.continues_previous();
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

void EditorSession::draw_status_bar(const PixelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
  ImGui::Begin("##status", nullptr, kPanelFlags | ImGuiWindowFlags_NoDecoration);
  const std::string_view tool = tool_name(tools_.tool);
  ImGui::TextUnformatted(tool.data(), tool.data() + tool.size());
  ImGui::SameLine(0.0f, 16.0f);
  ImGui::Text("brush %.1f m", tools_.brush_radius_m);
  ImGui::SameLine(0.0f, 16.0f);
  if (document_) {
    const WaterSurface* surface = document_->editor().selected_surface();
    ImGui::Text("surface: %s", surface ? surface->name.c_str() : "none");
    ImGui::SameLine(0.0f, 16.0f);
    if (brush_point_m_) {
      ImGui::Text("x %.1f z %.1f m, ground %.1f m", brush_point_m_->x, brush_point_m_->z,
                  brush_point_m_->y);
      const std::string spill = spill_readout();
      if (!spill.empty()) {
        ImGui::SameLine(0.0f, 16.0f);
        ImGui::TextUnformatted(spill.c_str());
      }
    } else {
      ImGui::TextDisabled("cursor off terrain");
    }
    ImGui::SameLine(0.0f, 16.0f);
    ImGui::Text("%s", document_->dirty() ? "unsaved" : "saved");
    if (const std::string dry = dry_samples_readout(); !dry.empty()) {
      ImGui::SameLine(0.0f, 16.0f);
      ImGui::TextUnformatted(dry.c_str());
    }
  }
  ImGui::SameLine(0.0f, 16.0f);
  ImGui::Text("%.1f ms/frame", frame_ms_smoothed_);
  if (document_ && view_.terrain.on && view_.terrain.contours) {
    ImGui::SameLine(0.0f, 16.0f);
    ImGui::Text("contours every %s m", format_control_value(control(ControlId::kContourInterval),
                                                            view_.terrain.contour_interval_m)
                                           .c_str());
  }
  if (!status_.text().empty()) {
    ImGui::SameLine(0.0f, 16.0f);
    if (status_.is_error()) {
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", status_.text().c_str());
    } else {
      ImGui::TextUnformatted(status_.text().c_str());
    }
  }
  ImGui::End();
}

void EditorSession::update_new_level_proposal() {
  const std::string path = heightmap_input_;
  if (path == new_heightmap_read_path_) return;
  // Only a path naming a file is read (not every half-typed one); each path once.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    new_heightmap_.reset();
    new_proposal_.reset();
    new_heightmap_error_.clear();
    return;
  }
  new_heightmap_read_path_ = path;
  auto heightmap = read_heightmap(path, path);
  if (!heightmap) {
    new_heightmap_.reset();
    new_proposal_.reset();
    new_heightmap_error_ = heightmap.error().message();
    return;
  }
  new_heightmap_error_.clear();
  new_proposal_ = propose_new_level(*heightmap, new_cell_m_);
  new_heightmap_ = std::move(*heightmap);
  new_height_m_[0] = new_proposal_->height_m.x;
  new_height_m_[1] = new_proposal_->height_m.y;
}

void EditorSession::create_new_level() {
  NewLevelOptions options;
  options.name = new_name_input_[0] ? new_name_input_ : "Untitled";
  options.height_m = {new_height_m_[0], new_height_m_[1]};
  const bool proposed =
      new_heightmap_ && new_proposal_ && new_heightmap_read_path_ == heightmap_input_;
  if (proposed) options.size_m = new_proposal_->size_m;
  // Not a file the dialog could read: reading it again gives the error naming it.
  Result<Level> level =
      proposed ? new_level_from_heightmap(std::move(*new_heightmap_), heightmap_input_, options)
               : new_level_from_heightmap(heightmap_input_, options);
  new_heightmap_.reset();
  new_proposal_.reset();
  new_heightmap_read_path_.clear();
  if (!level) {
    show_error(level.error().message());
    return;
  }
  pending_new_level_ = std::move(*level);
  request(Pending::kNew);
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
  draw_edge_fill_modal();

  centre_next();
  if (ImGui::BeginPopupModal("Open level", nullptr, kModalFlags)) {
    ImGui::TextUnformatted("Level folder (or its level.json):");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(520.0f);
    const bool entered = ImGui::InputText("##path", path_input_, sizeof path_input_,
                                          ImGuiInputTextFlags_EnterReturnsTrue);
    // Opens a path as the Open button does: the unsaved-changes question first, then the level
    // (or its one-line error in the status line).
    auto open_path = [this](const std::filesystem::path& path) {
      pending_open_path_ = path;
      ImGui::CloseCurrentPopup();
      request(Pending::kOpen);
    };
    if (!recent_.levels().empty()) {
      ImGui::TextDisabled("Recent (click to open):");
      for (const std::filesystem::path& level : recent_.levels()) {
        if (ImGui::Selectable(level.c_str())) {
          open_path(level);
          break;
        }
      }
    }
    if (ImGui::Button("Open") || entered) open_path(path_input_);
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
  if (ImGui::BeginPopupModal("Export glTF", nullptr, kModalFlags)) {
    ImGui::TextUnformatted("Export to a .glb, or a .gltf with its buffers inside it:");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(520.0f);
    const bool entered = ImGui::InputText("##export", export_input_, sizeof export_input_,
                                          ImGuiInputTextFlags_EnterReturnsTrue);
    if ((ImGui::Button("Export") || entered) && export_input_[0] != '\0') {
      ImGui::CloseCurrentPopup();
      export_gltf(export_input_);
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape_pressed_) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  centre_next();
  if (ImGui::BeginPopupModal("New level from heightmap", nullptr, kModalFlags)) {
    ImGui::TextUnformatted("Heightmap image (PNG, EXR, TIFF... any format OpenImageIO reads):");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(520.0f);
    ImGui::InputText("##heightmap", heightmap_input_, sizeof heightmap_input_);
    update_new_level_proposal();
    if (!new_heightmap_error_.empty()) {
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "error: %s",
                         new_heightmap_error_.c_str());
    }
    ImGui::SetNextItemWidth(300.0f);
    ImGui::InputText("Name", new_name_input_, sizeof new_name_input_);
    ImGui::SetNextItemWidth(300.0f);
    const double min_cell = kNewCellRangeM.min, max_cell = kNewCellRangeM.max;
    if (ImGui::DragScalar("Cell size (m)", ImGuiDataType_Double, &new_cell_m_, 0.01f, &min_cell,
                          &max_cell, "%.2f", ImGuiSliderFlags_AlwaysClamp) &&
        new_proposal_) {
      new_proposal_ = with_cell_size(*new_proposal_, new_cell_m_);
    }
    if (new_proposal_) {
      ImGui::TextDisabled("%s", new_proposal_->size_text().c_str());
    } else {
      ImGui::TextDisabled("the size follows from the image's samples and the cell size");
    }
    ImGui::SetNextItemWidth(300.0f);
    ImGui::DragScalarN("Height of black, white (m)", ImGuiDataType_Double, new_height_m_, 2, 0.5f,
                       nullptr, nullptr, "%.1f");
    if (new_proposal_) {
      new_proposal_->height_m = {new_height_m_[0], new_height_m_[1]};
      ImGui::TextDisabled("%s", new_proposal_->height_text().c_str());
    }
    // Enter creates, as Enter answers the other questions.
    if (ImGui::Button("Create") || enter_pressed_) {
      ImGui::CloseCurrentPopup();
      create_new_level();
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
    if (ImGui::Button("Save") || enter_pressed_) {  // Enter / Esc as the other questions
      ImGui::CloseCurrentPopup();
      stage_save(true);  // with no folder yet, Save As asks where, then goes on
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
