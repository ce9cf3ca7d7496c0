// The editor's command table (editor/ui/commands.h): chords parse and print back, each chord
// runs exactly one command, menus have labels, and the bindings run only enabled commands and
// only for the presses a command takes (repeats, keys typed into a text field).
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "ui/commands.h"

namespace tarn::editor {
namespace {

TEST(EditorCommands, ChordsParseAndPrintBack) {
  for (const char* text : {"P", "[", "]", "0", "Space", "Esc", "F1", "F5", "F10", "F12", "Ctrl+Z",
                           "Ctrl+Shift+Z", "Ctrl+Shift+S", "Ctrl+Alt+Super+Q"}) {
    const std::optional<KeyChord> chord = parse_chord(text);
    ASSERT_TRUE(chord) << text;
    EXPECT_EQ(chord_text(*chord), text);
  }
  EXPECT_EQ(parse_chord("Ctrl+Shift+Z"), (KeyChord{'Z', kModCtrl | kModShift}));
  EXPECT_EQ(parse_chord("F5"), (KeyChord{key::kF1 + 4, 0}));
  EXPECT_EQ(parse_chord("Esc"), (KeyChord{key::kEscape, 0}));
}

TEST(EditorCommands, TextThatIsNoChordIsRefused) {
  for (const char* text : {"", "p", "Ctrl+", "+Z", "Ctrl+Ctrl+Z", "Shift+Ctrl+Z", "Hyper+Z", "F0",
                           "F13", "F1x", "Right drag", "Ctrl+Wheel", "Escape", "Z+Ctrl"}) {
    EXPECT_FALSE(parse_chord(text)) << "'" << text << "'";
  }
  EXPECT_EQ(count_chords("Ctrl+Shift+Z, Ctrl+Y"), 2u);
  EXPECT_EQ(count_chords(""), 0u);
  EXPECT_FALSE(count_chords("Ctrl+Z,Ctrl+Y"));
  EXPECT_TRUE(parse_chords("Ctrl+Z, Wheel").empty());
}

TEST(EditorCommands, EveryChordRunsExactlyOneCommand) {
  std::map<std::string, CommandId> owner;
  size_t chords = 0;
  for (const Command& command : editor_commands()) {
    for (const KeyChord& chord : parse_chords(command.keys)) {
      ++chords;
      const auto [it, fresh] = owner.emplace(chord_text(chord), command.id);
      EXPECT_TRUE(fresh) << chord_text(chord) << " is bound to two commands";
      EXPECT_EQ(command_for_chord(chord), command.id) << chord_text(chord);
    }
  }
  EXPECT_EQ(chords, 26u);  // every key the README lists, [ and ] apart, redo's two
  // F frames the selection, as in Unity, Unreal and Blender; the Fill tool moved to G.
  EXPECT_EQ(command_for_chord({'F', 0}), CommandId::kFrameSelected);
  EXPECT_EQ(command_for_chord({'G', 0}), CommandId::kFillTool);
  EXPECT_FALSE(command_for_chord({'Q', 0}));          // Q alone is not Ctrl+Q
  EXPECT_FALSE(command_for_chord({'P', kModCtrl}));   // nor is Ctrl+P Paint
  EXPECT_FALSE(command_for_chord({'Z', kModShift}));  // nor Shift+Z undo
  // Lock keys GLFW may report are no modifier.
  EXPECT_EQ(command_for_chord({'S', kModCtrl | 0x10 | 0x20}), CommandId::kSave);
}

TEST(EditorCommands, EveryRowIsOneKindAndEveryMenuItemHasALabel) {
  std::set<CommandId> ids;
  for (const Command& command : editor_commands()) {
    EXPECT_TRUE(ids.insert(command.id).second);
    EXPECT_EQ(&editor::command(command.id), &command);
    EXPECT_FALSE(command.help.empty()) << static_cast<int>(command.id);
    EXPECT_FALSE(!command.keys.empty() && !command.gesture.empty())
        << command.keys << ": a row has keys or a gesture, not both";
    if (command.menu != Menu::kNone) {
      EXPECT_FALSE(command.label.empty()) << command.help;
    }
    if (!command.gesture.empty()) {
      EXPECT_EQ(command.menu, Menu::kNone) << command.gesture;
    }
    // Something must reach it: a key, a gesture or a menu.
    EXPECT_TRUE(!input_text(command).empty() || command.menu != Menu::kNone) << command.help;
  }
  EXPECT_EQ(ids.size(), kCommandCount);
}

TEST(EditorCommands, BindingsRunOnlyEnabledCommands) {
  CommandBindings bindings;
  int saves = 0;
  bool has_document = false;
  EXPECT_FALSE(bindings.press({'S', kModCtrl}, false, false)) << "an unbound command runs";
  bindings.bind(CommandId::kSave,
                {.run = [&] { ++saves; }, .enabled = [&] { return has_document; }});
  EXPECT_FALSE(bindings.enabled(CommandId::kSave));
  EXPECT_FALSE(bindings.press({'S', kModCtrl}, false, false));
  EXPECT_FALSE(bindings.run(CommandId::kSave));
  EXPECT_EQ(saves, 0);
  has_document = true;
  EXPECT_TRUE(bindings.press({'S', kModCtrl}, false, false));
  EXPECT_TRUE(bindings.run(CommandId::kSave));
  EXPECT_EQ(saves, 2);
  EXPECT_FALSE(bindings.press({'S', 0}, false, false)) << "S is the Select tool, not Save";
  EXPECT_EQ(saves, 2);
}

TEST(EditorCommands, RepeatsAndTypingReachOnlyTheCommandsThatTakeThem) {
  CommandBindings bindings;
  std::map<CommandId, int> runs;
  for (CommandId id : {CommandId::kUndo, CommandId::kSave, CommandId::kPaintTool,
                       CommandId::kBrushLarger, CommandId::kHelp})
    bindings.bind(id, {.run = [&runs, id] { ++runs[id]; }});
  // A held key repeats undo and the brush radius, not Save, a tool or Help.
  EXPECT_TRUE(bindings.press({'Z', kModCtrl}, true, false));
  EXPECT_TRUE(bindings.press({']', 0}, true, false));
  EXPECT_FALSE(bindings.press({'S', kModCtrl}, true, false));
  EXPECT_FALSE(bindings.press({'P', 0}, true, false));
  EXPECT_FALSE(bindings.press({key::kF1, 0}, true, false));
  // While a text field has the keyboard, its letters and its Ctrl+Z are its own.
  EXPECT_FALSE(bindings.press({'P', 0}, false, true));
  EXPECT_FALSE(bindings.press({'Z', kModCtrl}, false, true));
  EXPECT_FALSE(bindings.press({']', 0}, false, true));
  EXPECT_TRUE(bindings.press({'S', kModCtrl}, false, true));
  EXPECT_TRUE(bindings.press({key::kF1, 0}, false, true));
  EXPECT_EQ(runs, (std::map<CommandId, int>{{CommandId::kUndo, 1},
                                            {CommandId::kBrushLarger, 1},
                                            {CommandId::kSave, 1},
                                            {CommandId::kHelp, 1}}));
}

TEST(EditorCommands, LabelsAndTogglesComeFromTheBindingWhenItHasThem) {
  CommandBindings bindings;
  bool playing = false;
  EXPECT_EQ(bindings.label(CommandId::kSaveAs), "Save as...");
  EXPECT_FALSE(bindings.checked(CommandId::kMaskTint));
  bindings.bind(CommandId::kPlayWater,
                {.run = [&] { playing = !playing; },
                 .live_label = [&] { return std::string(playing ? "Pause" : "Play"); }});
  bindings.bind(CommandId::kMaskTint, {.run = [] {}, .checked = [] { return true; }});
  EXPECT_EQ(bindings.label(CommandId::kPlayWater), "Play");
  EXPECT_TRUE(bindings.press({key::kSpace, 0}, false, false));
  EXPECT_EQ(bindings.label(CommandId::kPlayWater), "Pause");
  EXPECT_EQ(bindings.checked(CommandId::kMaskTint), true);
}

}  // namespace
}  // namespace tarn::editor
