#include "ui/shortcuts.h"

namespace tarn::editor {

std::span<const Shortcut> editor_shortcuts() {
  static constexpr Shortcut kShortcuts[] = {
      {"P", "Paint tool: left drag paints the selected surface"},
      {"E", "Erase tool: left drag dries the selected surface's samples"},
      {"F", "Fill tool: left click fills the low ground below the selected surface's level"},
      {"S", "Select tool: left click on water selects its surface and drops a ripple"},
      {"[ / ]", "Brush radius smaller / larger"},
      {"Ctrl+Wheel", "Brush radius"},
      {"Right drag", "Orbit the camera (pans in top-down view)"},
      {"Middle drag, Shift+Right drag", "Pan"},
      {"Wheel", "Zoom"},
      {"T", "Top-down view on / off"},
      {"R", "Reset the view to the whole terrain"},
      {"M", "Mask tint on / off"},
      {"H", "Heights view on / off: the water coloured by its simulated height"},
      {"Space", "Play / pause the water simulation"},
      {"Esc", "Cancel the stroke being painted"},
      {"Ctrl+Z", "Undo"},
      {"Ctrl+Shift+Z, Ctrl+Y", "Redo"},
      {"Ctrl+N", "New level from a heightmap"},
      {"Ctrl+O", "Open a level"},
      {"Ctrl+S", "Save"},
      {"Ctrl+Shift+S", "Save as"},
      {"F5", "Play the level in tarn-viewer"},
      {"F1", "This help"},
      {"Ctrl+Q", "Quit (asks about unsaved changes)"},
  };
  return kShortcuts;
}

}  // namespace tarn::editor
