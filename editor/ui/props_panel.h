#pragma once
// The Props section of the right panel: the .gltf/.glb files under the level folder, placing one
// (the next viewport click, see PropTools), and the selected prop's position, yaw, scale and
// floating / obstacle flags, each change one undo step; Move with mouse, Delete prop.

#include <string>

#include "model/document.h"
#include "ui/edit_widgets.h"
#include "ui/editor_state.h"

namespace tarn::editor {

// `status` takes the status line's message when the panel has something to say.
void draw_props_panel(PropTools& props, Document& document, EditCoalescing& slider_edits,
                      StatusLine& status);

// The .gltf/.glb files under the document's folder, sorted (none for an untitled level).
void scan_assets(PropTools& props, const Document& document);

}  // namespace tarn::editor
