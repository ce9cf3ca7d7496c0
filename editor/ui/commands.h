#pragma once
// The editor's command table: every command tarn-editor offers, once. Each row has an id, the
// label its menu item shows, its default keys (zero or more chords), the menu it appears in (if
// any) and what the Help window and the README say it does. Key handling looks the pressed chord
// up here, the menus are filled from here, the Help window lists it and a test holds the
// README's shortcut table to it. Mouse gestures ("Right drag") are descriptive rows with no chord.
//
// This part is data and lookup only: no GL, no GLFW, no ImGui, unit-tested headless. What a
// command does and when it is enabled are bound by the UI (CommandBindings, filled in
// editor_session.cpp; the menus and the Help window are drawn by command_ui.cpp).

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tarn::editor {

// Key codes use GLFW's numbering, so the UI passes GLFW's key through unchanged (a printable
// key is its upper-case ASCII code; command_ui.cpp checks the named ones against GLFW's).
namespace key {
inline constexpr int kSpace = 32;
inline constexpr int kEscape = 256;
inline constexpr int kF1 = 290;  // F1 .. F12 are kF1 .. kF1 + 11
}  // namespace key

// Modifier bits, GLFW's too. Other bits GLFW may report (Caps Lock, Num Lock) are no modifier.
inline constexpr int kModShift = 0x1;
inline constexpr int kModCtrl = 0x2;
inline constexpr int kModAlt = 0x4;
inline constexpr int kModSuper = 0x8;
inline constexpr int kChordMods = kModShift | kModCtrl | kModAlt | kModSuper;

// One key with the modifiers held: "Ctrl+Shift+Z".
struct KeyChord {
  int key = 0;
  int mods = 0;
  bool operator==(const KeyChord&) const = default;
};

namespace chord_detail {
inline constexpr std::pair<std::string_view, int> kModifierNames[] = {
    {"Ctrl", kModCtrl}, {"Shift", kModShift}, {"Alt", kModAlt}, {"Super", kModSuper}};

constexpr std::optional<int> parse_key(std::string_view name) {
  if (name.size() == 1) {
    const char c = name[0];
    if ((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '[' || c == ']') return c;
    return std::nullopt;
  }
  if (name == "Space") return key::kSpace;
  if (name == "Esc") return key::kEscape;
  if (name.size() >= 2 && name.size() <= 3 && name[0] == 'F' && name[1] >= '1' && name[1] <= '9') {
    int n = name[1] - '0';
    if (name.size() == 3) {
      if (n != 1 || name[2] < '0' || name[2] > '2') return std::nullopt;  // F10 .. F12
      n = 10 + (name[2] - '0');
    }
    return key::kF1 + n - 1;
  }
  return std::nullopt;
}
}  // namespace chord_detail

// "Ctrl+Shift+Z", "[", "F5", "Space", "Esc": modifiers first (Ctrl, Shift, Alt, Super, each at
// most once, in that order), then one key (A-Z, 0-9, [, ], Space, Esc, F1-F12). Anything else is
// no chord. constexpr so the table's chords are checked when it compiles.
constexpr std::optional<KeyChord> parse_chord(std::string_view text) {
  KeyChord chord;
  size_t next_modifier = 0;  // modifiers must come in kModifierNames' order
  for (;;) {
    const size_t plus = text.find('+');
    if (plus == std::string_view::npos) break;
    const std::string_view name = text.substr(0, plus);
    bool known = false;
    for (size_t k = next_modifier; k < std::size(chord_detail::kModifierNames); ++k) {
      if (chord_detail::kModifierNames[k].first == name) {
        chord.mods |= chord_detail::kModifierNames[k].second;
        next_modifier = k + 1;
        known = true;
        break;
      }
    }
    if (!known) return std::nullopt;
    text.remove_prefix(plus + 1);
  }
  const std::optional<int> key = chord_detail::parse_key(text);
  if (!key) return std::nullopt;
  chord.key = *key;
  return chord;
}

// The chord as parse_chord reads it back ("Ctrl+Shift+Z"); "?" for a key it does not know.
std::string chord_text(KeyChord chord);

// The chords of a command's keys text, ", " between them ("Ctrl+Shift+Z, Ctrl+Y"); nullopt when
// one is no chord. Empty text is no chords.
constexpr std::optional<size_t> count_chords(std::string_view keys) {
  size_t count = 0;
  while (!keys.empty()) {
    const size_t comma = keys.find(", ");
    if (!parse_chord(keys.substr(0, comma))) return std::nullopt;
    ++count;
    if (comma == std::string_view::npos) break;
    keys.remove_prefix(comma + 2);
  }
  return count;
}
std::vector<KeyChord> parse_chords(std::string_view keys);

enum class Menu { kNone, kFile, kEdit, kTools, kView, kSimulation };
inline constexpr Menu kMenus[] = {Menu::kFile, Menu::kEdit, Menu::kTools, Menu::kView,
                                  Menu::kSimulation};
const char* menu_name(Menu menu);  // "File"

// In the table's order, which is the Help window's and the README's.
enum class CommandId {
  kPaintTool,
  kEraseTool,
  kFillTool,
  kSelectTool,
  kLevelDrag,
  kEyedropper,
  kFlowTool,
  kBrushSmaller,
  kBrushLarger,
  kBrushWheel,
  kFlyDrag,
  kOrbitDrag,
  kPanDrag,
  kZoomWheel,
  kFrameSelected,
  kTopDown,
  kResetView,
  kMaskTint,
  kHeightsView,
  kTerrainView,
  kPlayWater,
  kCancel,
  kUndo,
  kRedo,
  kNewLevel,
  kOpenLevel,
  kSave,
  kSaveAs,
  kExport,
  kPlay,
  kHelp,
  kQuit,
  kResetWater,
};

struct Command {
  CommandId id;
  std::string_view label = {};    // the menu item ("Save as..."); may be empty for no menu
  std::string_view keys = {};     // default chords, ", " between them; empty for none
  std::string_view gesture = {};  // a mouse gesture, described ("Right drag"); a row with no chord
  std::string_view help = {};     // what it does, as the Help window and the README say it
  Menu menu = Menu::kNone;
  bool separator_before = false;  // a separator above it in its menu
  bool repeats = false;           // a held key's repeats run it again (undo, brush radius)
  bool while_typing = false;      // runs while a text field has the keyboard (Ctrl+S, F1)
};

// Why each flag is what it is: plain keys belong to a text field being edited, and so do
// Ctrl+Z / Ctrl+Y (the field's own undo); the file commands, F1 and F5 work from anywhere.
inline constexpr Command kEditorCommands[] = {
    {.id = CommandId::kPaintTool,
     .label = "Paint",
     .keys = "P",
     .help = "Paint tool: left drag paints the selected surface over dry ground; Alt+drag also "
             "takes other surfaces' samples (the status line counts them)",
     .menu = Menu::kTools},
    {.id = CommandId::kEraseTool,
     .label = "Erase",
     .keys = "E",
     .help = "Erase tool: left drag dries the selected surface's samples",
     .menu = Menu::kTools},
    {.id = CommandId::kFillTool,
     .label = "Fill",
     .keys = "G",  // F frames the selection, as in Unity, Unreal and Blender; G as Photoshop's fill
     .help = "Fill tool: hover a hollow to see it filled to its spill level, left click fills it "
             "(a new surface, or the selected one grown); Alt+click runs into other surfaces, "
             "Shift+click fills below the selected surface's own level",
     .menu = Menu::kTools},
    {.id = CommandId::kSelectTool,
     .label = "Select",
     .keys = "S",
     .help = "Select tool: left click on water selects its surface and drops a ripple",
     .menu = Menu::kTools},
    {.id = CommandId::kLevelDrag,
     .gesture = "Alt+Left drag",
     .help = "With the Select tool: drag up / down raises / lowers the selected surface's level, "
             "its water following the ground from its lowest sample; it stops at the spill level, "
             "Shift held runs over it and merges with what it floods"},
    {.id = CommandId::kEyedropper,
     .label = "Level from ground",
     .keys = "L",
     .help = "Eyedropper: the selected surface's level becomes the ground height under the cursor",
     .menu = Menu::kTools,
     .separator_before = true},
    {.id = CommandId::kFlowTool,
     .label = "Flow",
     .keys = "V",
     .help = "Flow tool: left drag paints the selected surface's water flowing the way you drag, "
             "at the Flow speed (0 paints still water)",
     .menu = Menu::kTools},
    {.id = CommandId::kBrushSmaller, .keys = "[", .help = "Brush radius smaller", .repeats = true},
    {.id = CommandId::kBrushLarger, .keys = "]", .help = "Brush radius larger", .repeats = true},
    {.id = CommandId::kBrushWheel, .gesture = "Ctrl+Wheel", .help = "Brush radius"},
    {.id = CommandId::kFlyDrag,
     .gesture = "Right drag",
     .help = "Fly mode: look around; while the button is held W A S D move forward / left / back "
             "/ right, Q / E down / up, Shift 4x faster (in top-down view the drag pans and "
             "W A S D move over the map)"},
    {.id = CommandId::kOrbitDrag,
     .gesture = "Alt+Right drag",
     .help = "Orbit the camera around its target (pans in top-down view)"},
    {.id = CommandId::kPanDrag, .gesture = "Middle drag, Shift+Right drag", .help = "Pan"},
    {.id = CommandId::kZoomWheel,
     .gesture = "Wheel",
     .help = "Zoom toward the point under the cursor"},
    {.id = CommandId::kFrameSelected,
     .label = "Frame selected",
     .keys = "F",
     .help = "Frame the selection: the selected prop, else the selected surface's painted water "
             "(double-clicking a surface in the list does the same)",
     .menu = Menu::kView},
    {.id = CommandId::kTopDown,
     .label = "Top-down",
     .keys = "T",
     .help = "Top-down view on / off",
     .menu = Menu::kView},
    {.id = CommandId::kResetView,
     .label = "Reset view",
     .keys = "R",
     .help = "Reset the view to the whole terrain",
     .menu = Menu::kView},
    {.id = CommandId::kMaskTint,
     .label = "Mask tint",
     .keys = "M",
     .help = "Mask tint on / off",
     .menu = Menu::kView},
    {.id = CommandId::kHeightsView,
     .label = "Heights view",
     .keys = "H",
     .help = "Heights view on / off: the water coloured by its simulated height (red up, blue "
             "down, 5 cm at full colour)",
     .menu = Menu::kView},
    {.id = CommandId::kTerrainView,
     .label = "Terrain view",
     .keys = "C",
     .help = "Terrain view on / off: contour lines at the chosen interval (every fifth stronger) "
             "and slope shading (red at 45 degrees and steeper); the interval is set under Mask "
             "tint",
     .menu = Menu::kView},
    {.id = CommandId::kPlayWater,
     .label = "Play",  // "Pause" while playing (bound by the UI)
     .keys = "Space",
     .help = "Play / pause the water simulation",
     .menu = Menu::kSimulation},
    {.id = CommandId::kCancel, .keys = "Esc", .help = "Cancel the stroke being painted"},
    {.id = CommandId::kUndo,
     .label = "Undo",  // "Undo <what>" when there is something to undo
     .keys = "Ctrl+Z",
     .help = "Undo",
     .menu = Menu::kEdit,
     .repeats = true},
    {.id = CommandId::kRedo,
     .label = "Redo",
     .keys = "Ctrl+Shift+Z, Ctrl+Y",
     .help = "Redo",
     .menu = Menu::kEdit,
     .repeats = true},
    {.id = CommandId::kNewLevel,
     .label = "New from heightmap...",
     .keys = "Ctrl+N",
     .help = "New level from a heightmap",
     .menu = Menu::kFile,
     .while_typing = true},
    {.id = CommandId::kOpenLevel,
     .label = "Open...",
     .keys = "Ctrl+O",
     .help = "Open a level",
     .menu = Menu::kFile,
     .while_typing = true},
    {.id = CommandId::kSave,
     .label = "Save",
     .keys = "Ctrl+S",
     .help = "Save",
     .menu = Menu::kFile,
     .separator_before = true,
     .while_typing = true},
    {.id = CommandId::kSaveAs,
     .label = "Save as...",
     .keys = "Ctrl+Shift+S",
     .help = "Save as",
     .menu = Menu::kFile,
     .while_typing = true},
    {.id = CommandId::kExport,
     .label = "Export glTF...",
     .help = "Export the level as glTF 2.0 (.glb or .gltf), as tarn-level export does",
     .menu = Menu::kFile},
    {.id = CommandId::kPlay,
     .label = "Play in tarn-viewer",
     .keys = "F5",
     .help = "Play the level in tarn-viewer",
     .menu = Menu::kFile,
     .separator_before = true,
     .while_typing = true},
    {.id = CommandId::kHelp,
     .label = "Help",
     .keys = "F1",
     .help = "Help: this list",
     .menu = Menu::kView,
     .separator_before = true,
     .while_typing = true},
    {.id = CommandId::kQuit,
     .label = "Quit",
     .keys = "Ctrl+Q",
     .help = "Quit (asks about unsaved changes)",
     .menu = Menu::kFile,
     .separator_before = true,
     .while_typing = true},
    {.id = CommandId::kResetWater,
     .label = "Reset water",
     .help = "The water and props back to the level's start",
     .menu = Menu::kSimulation},
};
inline constexpr size_t kCommandCount = std::size(kEditorCommands);

std::span<const Command> editor_commands();
const Command& command(CommandId id);

// What the Help window and the README show in the input column: the keys, else the gesture.
// Empty for a command with neither (it is only in a menu, and not in Help or the README).
std::string_view input_text(const Command& command);

// The command a chord runs, if any (no two commands share a chord: the unit tests check it).
std::optional<CommandId> command_for_chord(KeyChord chord);

// What a command does, and when, as the UI binds it. Unbound commands do nothing.
struct CommandBinding {
  std::function<void()> run = {};
  std::function<bool()> enabled = {};            // none: always enabled
  std::function<bool()> checked = {};            // none: not a toggle
  std::function<std::string()> live_label = {};  // none: the table's label
};

class CommandBindings {
 public:
  void bind(CommandId id, CommandBinding binding);

  bool enabled(CommandId id) const;
  std::optional<bool> checked(CommandId id) const;  // nullopt for a command that is no toggle
  std::string label(CommandId id) const;
  // Runs the command when it is bound and enabled; true when it ran.
  bool run(CommandId id) const;
  // A key press (or, with `repeat`, a held key's repeat) while a text field has the keyboard
  // (`typing`) or not: runs the command the chord is bound to, when the command takes such a
  // press and is enabled. True when one ran.
  bool press(KeyChord chord, bool repeat, bool typing) const;

 private:
  std::array<CommandBinding, kCommandCount> bindings_;
};

}  // namespace tarn::editor
