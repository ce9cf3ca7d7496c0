#pragma once
// The Reflection schedule section of the right panel: the level's schedule settings (policy,
// captures per frame, budget, weights, interpolation; each change one undo step) and a plot
// of the priorities the world's scheduler gave each group in the frames drawn.

#include "model/level_editor.h"
#include "ui/edit_widgets.h"
#include "ui/editor_state.h"

namespace tarn::editor {

void draw_schedule_settings(LevelEditor& editor, const SchedulePreview& preview, StatusLine& status,
                            EditCoalescing& slider_edits);

}  // namespace tarn::editor
