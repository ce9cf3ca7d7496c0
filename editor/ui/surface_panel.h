#pragma once
// The Surfaces section of the left panel: the list (select, New surface at the next click,
// Delete) and the selected surface's properties: name, level, fog, simulation and reflection
// settings, each change one undo step (a whole slider drag is one).

#include <optional>
#include <string>

#include "model/level_editor.h"
#include "ui/edit_widgets.h"
#include "ui/editor_state.h"

namespace tarn::editor {

// The name being typed, kept while its field is active so a rename is one edit on Enter.
struct SurfaceNameField {
  char text[128] = {};
  int surface_id = -1;  // whose name `text` holds
};

// The list, its buttons and the selected surface's properties. `status` takes the status
// line's message when the section has something to say. Returns the surface whose row was
// clicked this frame (on a double-click the session frames it, as F does).
std::optional<int> draw_surfaces_section(LevelEditor& editor, ToolState& tools,
                                         SurfaceNameField& name_field, EditCoalescing& slider_edits,
                                         StatusLine& status);

// `status` says when a typed value was clamped to its range.
void draw_surface_properties(const WaterSurface& selected, LevelEditor& editor,
                             SurfaceNameField& name_field, EditCoalescing& slider_edits,
                             StatusLine& status);

}  // namespace tarn::editor
