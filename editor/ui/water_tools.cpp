// The editor's water tools that go beyond one click: the level drag (Alt+drag with the Select
// tool), the eyedropper (L), the brush's strength and falloff, painting that leaves other
// surfaces alone, and a fill to spill that asks before it reaches the terrain's edge. The rules
// are the model's (editor/model/level_editor.h); this is input, status lines and widgets.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "ui/editor_session.h"
#include "world/picking.h"

namespace tarn::editor {

namespace {

bool shift_held(GLFWwindow* window) {
  return glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
         glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
}

std::string metres(double value_m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f m", value_m);
  return text;
}

}  // namespace

void EditorSession::start_level_drag(const InputEvent& event) {
  LevelEditor& editor = document_->editor();
  const WaterSurface* surface = editor.selected_surface();
  if (!surface) {
    set_status("level drag: select a surface first");
    return;
  }
  if (!editor.begin_level_drag()) {
    set_status("level drag: " + surface->name + " has no water to start from; paint or fill it");
    return;
  }
  // The whole viewport's height spans the terrain's height range.
  const glm::dvec2 range_m = editor.level().terrain.height_m;
  level_drag_m_per_px_ =
      std::clamp((range_m.y - range_m.x) / std::max(viewport_.height, 1.0f), 0.005, 1.0);
  level_drag_start_px_ = event.cursor_px;
  drag_ = Drag::kLevel;
  set_status_while("dragging " + surface->name + "'s level from " +
                       metres(editor.level_drag()->start_level_m) +
                       "; it stops at the spill level " +
                       metres(editor.level_drag()->spill_level_m) + " (Shift runs over it)",
                   StatusCause::kLevelDrag);
}

void EditorSession::update_level_drag(glm::dvec2 cursor_px) {
  LevelEditor& editor = document_->editor();
  if (!editor.level_drag()) return;
  const double wanted_m = editor.level_drag()->start_level_m +
                          (level_drag_start_px_.y - cursor_px.y) * level_drag_m_per_px_;
  const bool run_over = shift_held(handle_);
  const LevelEditor::LevelDrag& drag = editor.drag_level_to(wanted_m, run_over);
  std::string message =
      "level " + metres(drag.level_m) + ", " + std::to_string(drag.samples) + " samples";
  if (drag.snapped) {
    message += ": stopped at the spill level (Shift runs over it)";
  } else if (drag.level_m > drag.spill_level_m) {
    message += ": over the spill level, merging with what it floods (" +
               std::to_string(drag.taken_from_others) + " samples change owner)";
  }
  set_status_while(message, StatusCause::kLevelDrag);
}

void EditorSession::finish_level_drag() {
  drag_ = Drag::kNone;
  LevelEditor& editor = document_->editor();
  if (!editor.level_drag()) return;
  const LevelEditor::LevelDrag drag = *editor.level_drag();
  if (!editor.end_level_drag()) {
    set_status(editor.level_drag() ? ""
                                   : "level drag: nothing changed (or over the simulation's "
                                     "cell budget: taken back)");
    return;
  }
  const WaterSurface* surface = editor.level().water.find(drag.surface_id);
  std::string message = "level of " + (surface ? surface->name : std::string("?")) + " set to " +
                        metres(drag.level_m) + " (" + std::to_string(drag.samples) + " samples";
  if (drag.taken_from_others > 0)
    message += ", merged: " + std::to_string(drag.taken_from_others) +
               " samples changed owner from other surfaces";
  set_status(message + ")");
}

void EditorSession::cancel_level_drag() {
  if (drag_ != Drag::kLevel) return;
  drag_ = Drag::kNone;
  if (document_ && document_->editor().level_drag()) {
    document_->editor().cancel_level_drag();
    set_status("level drag cancelled");
  }
}

void EditorSession::eyedrop_level() {
  if (!document_) return;
  LevelEditor& editor = document_->editor();
  const WaterSurface* surface = editor.selected_surface();
  if (!surface) {
    set_status("eyedropper: select a surface first");
    return;
  }
  if (!brush_point_m_) {
    set_status("eyedropper: put the cursor over the terrain");
    return;
  }
  const std::string name = surface->name;
  if (!editor.set_level_from_ground({brush_point_m_->x, brush_point_m_->z})) {
    set_status("eyedropper: " + name + " is at that height already");
    return;
  }
  set_status("level of " + name + " set to the ground: " +
             metres(editor.level().water.find(editor.selected_surface_id())->level_m));
}

BrushSettings EditorSession::brush_settings(bool take_from_others) const {
  BrushSettings brush;
  brush.radius_m = tools_.brush_radius_m;
  brush.strength = tools_.brush_strength;
  brush.hardness = tools_.brush_hardness;
  brush.take_from_others = take_from_others;
  return brush;
}

void EditorSession::begin_paint_stroke(bool take_from_others) {
  document_->editor().begin_stroke(
      tools_.tool == Tool::kPaint ? BrushMode::kPaint : BrushMode::kErase,
      brush_settings(take_from_others));
}

void EditorSession::end_paint_stroke() {
  LevelEditor& editor = document_->editor();
  const bool recorded = editor.end_stroke();
  const size_t taken = editor.stroke_taken_from_others();
  if (recorded && taken > 0)
    set_status("painted: " + std::to_string(taken) + " samples changed owner from other surfaces");
}

void EditorSession::draw_brush_settings() {
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  slider_control(ControlId::kBrushStrength, tools_.brush_strength, status_);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  slider_control(ControlId::kBrushHardness, tools_.brush_hardness, status_);
}

std::string EditorSession::dry_samples_readout() {
  if (!document_) return "";
  const LevelEditor& editor = document_->editor();
  // Counted after a change, not while a stroke or a drag is in progress (a pass over the mask).
  if (!editor.stroke_active() && !editor.level_drag() &&
      (dry_count_.change_count != editor.change_count() ||
       dry_count_.surface_id != editor.selected_surface_id())) {
    dry_count_ = {editor.change_count(), editor.selected_surface_id(),
                  editor.dry_sample_count(editor.selected_surface_id())};
  }
  if (dry_count_.samples == 0 || dry_count_.surface_id != editor.selected_surface_id()) return "";
  return std::to_string(dry_count_.samples) + " painted samples dry (ground above the level)";
}

void EditorSession::fill_to_spill_at(glm::dvec2 point_m, bool run_into_other_surfaces,
                                     bool confirmed) {
  LevelEditor& editor = document_->editor();
  if (!confirmed) {
    // The hover preview is this fill when it is for this sample; else one flood to ask.
    const glm::ivec2 sample = nearest_sample(editor.level().terrain, point_m);
    const bool hovered = spill_preview_.valid && spill_preview_.sample == sample &&
                         spill_preview_.run_into_other_surfaces == run_into_other_surfaces &&
                         spill_preview_.change_count == editor.change_count();
    const std::optional<LevelEditor::SpillFill> preview =
        hovered ? spill_preview_.fill : editor.preview_spill(point_m, run_into_other_surfaces);
    if (preview && !preview->basin.empty() && preview->basin.spills_off_edge) {
      edge_fill_question_ = {point_m, run_into_other_surfaces, preview->basin.spill_level_m};
      modal_requests_.push_back("Fill to the edge?");
      return;
    }
  }
  const LevelEditor::SpillFillResult result =
      editor.fill_to_spill(point_m, run_into_other_surfaces);
  clear_spill_preview();
  if (!result.committed()) {
    update_spill_preview();
    set_status(std::string("nothing filled: ") + (result.refusal == SpillRefusal::kNoHollow
                                                      ? spill_readout()
                                                      : spill_refusal_text(result.refusal)));
    return;
  }
  const auto& fill = result.fill;
  const WaterSurface* surface = editor.level().water.find(fill->surface_id);
  std::string message = std::string(fill->grows_selected ? "grew " : "filled new surface ") +
                        (surface ? surface->name : std::string("?")) + " to its spill level " +
                        metres(fill->basin.spill_level_m) + " (" +
                        std::to_string(fill->samples_changed) + " samples";
  if (fill->taken_from_others > 0)
    message += ", " + std::to_string(fill->taken_from_others) +
               " samples changed owner from other surfaces";
  set_status(message + ")");
}

void EditorSession::draw_edge_fill_modal() {
  const ImVec2 center(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal("Fill to the edge?", nullptr,
                              ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings))
    return;
  if (!edge_fill_question_ || !document_) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  ImGui::Text("This water would reach the terrain's edge at %.2f m.", edge_fill_question_->level_m);
  ImGui::TextUnformatted("It spills there: in the game it ends as a cliff at the map's border.");
  if (ImGui::Button("Fill") || enter_pressed_) {
    ImGui::CloseCurrentPopup();
    const EdgeFillQuestion question = *edge_fill_question_;
    edge_fill_question_.reset();
    fill_to_spill_at(question.point_m, question.run_into_other_surfaces, true);
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || escape_pressed_) {
    ImGui::CloseCurrentPopup();
    edge_fill_question_.reset();
    set_status("not filled: it would reach the terrain's edge");
  }
  ImGui::EndPopup();
}

}  // namespace tarn::editor
