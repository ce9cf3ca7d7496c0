#include "ui/command_ui.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

namespace tarn::editor {

// commands.h names keys and modifiers by GLFW's numbers, so a GLFW key needs no translation.
static_assert(key::kSpace == GLFW_KEY_SPACE && key::kEscape == GLFW_KEY_ESCAPE &&
              key::kF1 == GLFW_KEY_F1 && key::kF1 + 11 == GLFW_KEY_F12);
static_assert('A' == GLFW_KEY_A && 'Z' == GLFW_KEY_Z && '0' == GLFW_KEY_0 &&
              '[' == GLFW_KEY_LEFT_BRACKET && ']' == GLFW_KEY_RIGHT_BRACKET);
static_assert(kModShift == GLFW_MOD_SHIFT && kModCtrl == GLFW_MOD_CONTROL &&
              kModAlt == GLFW_MOD_ALT && kModSuper == GLFW_MOD_SUPER);

namespace {

// The first chord of a command's keys ("Ctrl+Shift+Z" of redo's two); empty for none.
std::string first_chord_text(const Command& command) {
  const std::vector<KeyChord> chords = parse_chords(command.keys);
  return chords.empty() ? std::string() : chord_text(chords.front());
}

}  // namespace

KeyChord chord_from_glfw(int glfw_key, int glfw_mods) {
  return {glfw_key, glfw_mods & kChordMods};
}

void draw_command_menu(Menu menu, const CommandBindings& commands, bool close,
                       const std::function<void(CommandId)>& after_item) {
  if (!ImGui::BeginMenu(menu_name(menu))) return;
  if (close) ImGui::CloseCurrentPopup();  // takes effect next frame, with any submenu
  bool first = true;
  for (const Command& command : editor_commands()) {
    if (command.menu != menu) continue;
    if (command.separator_before && !first) ImGui::Separator();
    first = false;
    const std::string label = commands.label(command.id);
    const std::string shortcut = first_chord_text(command);
    if (ImGui::MenuItem(label.c_str(), shortcut.empty() ? nullptr : shortcut.c_str(),
                        commands.checked(command.id).value_or(false),
                        commands.enabled(command.id))) {
      commands.run(command.id);
    }
    if (after_item) after_item(command.id);
  }
  ImGui::EndMenu();
}

void draw_help_window(bool& open) {
  if (!open) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  const std::string title = "Help (" + first_chord_text(command(CommandId::kHelp)) + ")";
  if (ImGui::Begin(title.c_str(), &open,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      for (const Command& command : editor_commands()) {
        const std::string_view input = input_text(command);
        if (input.empty()) continue;
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(input.data(), input.data() + input.size());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(command.help.data(), command.help.data() + command.help.size());
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

std::string command_button_label(const CommandBindings& commands, CommandId id,
                                 std::string_view label) {
  const std::string shortcut = first_chord_text(command(id));
  const std::string text = label.empty() ? commands.label(id) : std::string(label);
  return shortcut.empty() ? text : text + " (" + shortcut + ")";
}

}  // namespace tarn::editor
