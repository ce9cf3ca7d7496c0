#pragma once
// The command table's ImGui and GLFW side: a GLFW key press as a chord, the main menu bar's
// menus and the Help window filled from the table (commands.h), and a button's label with its
// shortcut. What each command does is bound by EditorSession::bind_commands.

#include <functional>
#include <string>

#include "ui/commands.h"

namespace tarn::editor {

// A GLFW key and its GLFW_MOD_* bits as the table's chord (lock-key bits dropped).
KeyChord chord_from_glfw(int glfw_key, int glfw_mods);

// One menu of the main menu bar (call between ImGui::BeginMainMenuBar and its end): every
// command of `menu` in the table's order, with its live label, its first chord as the shortcut
// text, a check mark for toggles, greyed when disabled; a click runs it. `after_item`, when
// given, is called after each item (File > Open recent follows Open...). `close`: Esc was
// pressed this frame, so an open menu closes. ImGui 1.86 closes popups on Esc only with
// keyboard navigation on, which would hand the editor's letter keys to the widgets; without
// this a menu left open took every key, Ctrl+Q and Esc included, until clicked away.
void draw_command_menu(Menu menu, const CommandBindings& commands, bool close,
                       const std::function<void(CommandId)>& after_item = {});

// The Help window (F1): every command with keys or a gesture, as the README lists them.
void draw_help_window(bool& open);

// "Paint (P)": a button or checkbox's text for a command, with its first chord; `label` instead
// of the command's own when given (the menu bar's shorter "Play in viewer (F5)").
std::string command_button_label(const CommandBindings& commands, CommandId id,
                                 std::string_view label = {});

}  // namespace tarn::editor
