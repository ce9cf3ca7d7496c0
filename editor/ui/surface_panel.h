#pragma once
// The selected surface's properties in the left panel: name, level, fog, simulation and
// reflection settings, each change one undo step (a whole slider drag is one).

#include "model/level_editor.h"
#include "ui/edit_widgets.h"

namespace tarn::editor {

// The name being typed, kept while its field is active so a rename is one edit on Enter.
struct SurfaceNameField {
  char text[128] = {};
  int surface_id = -1;  // whose name `text` holds
};

void draw_surface_properties(const WaterSurface& selected, LevelEditor& editor,
                             SurfaceNameField& name_field, EditCoalescing& slider_edits);

}  // namespace tarn::editor
